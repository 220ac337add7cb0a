// The tiled schedule of a host step (kernels/fused_step.hpp): the cells cut into tiles along
// the mesh's Hilbert order, the tiles into parts, and each free node listed under the tile
// after which nothing reads it any more. A part is one work item: it runs its tiles' cells and,
// after each tile, the nodes listed under it, while the tile's slots, positions and velocities
// are still in the core's cache (unfused, the node update gathers slots written a whole cell
// pass earlier: at 380k cells out of cache, measured 2× the cost per node of a 38k-cell mesh).
//
// Why it is the same step: a cell reads the positions and velocities of its own nodes only, and
// a node update writes only its own node. A node listed under tile t of part p has all its cells
// in tiles ≤ t of p, so every cell that reads it has run before it moves and none runs after;
// no other part reads it. A node whose cells lie in two parts (or that has none) is "late":
// updated after every part. So each cell and each node does the unfused step's operations on
// the same values: the same bits, for any tile size and thread count. Plain C++, no Kokkos: the
// plan is made once on the host from the model's arrays.
#pragma once
#include <array>
#include <vector>

#include "common/cell_layout.hpp"

namespace gbdvib {

// What the plan needs of a cell block: its cell count, nodes per cell and first force slot
// (the block's cell c writes slots cell_slot(order, slot_offset, ncell, N, c, a), order the
// options' cell_order).
struct TileBlock {
  int ncell = 0, N = 0, slot_offset = 0;
};

struct StepTiles {
  int ntile = 0, npart = 0;
  std::array<std::vector<int>, 4> cell_begin;  // per block: tile t is cells [cell_begin[t], cell_begin[t+1])
  std::vector<int> part_begin;                 // part p is tiles [part_begin[p], part_begin[p+1])
  std::vector<int> tile_node_ptr;              // tile t's nodes: tile_nodes[tile_node_ptr[t] … tile_node_ptr[t+1])
  std::vector<int> tile_nodes;                 // free nodes, ascending within a tile
  std::vector<int> late_nodes;                 // free nodes updated after every part, ascending
};

struct TilePlanOptions {
  int tile_cells = 2048;  // cells per tile, all blocks together (a tile's data in a core's L2)
  int part_tiles = 8;     // tiles per part, at most
  int min_parts = 1;      // at least this many parts where there are tiles enough (a work item each)
  int align = 1;          // block tile boundaries at multiples of this (the packed path's width)
  CellOrder cell_order = CellOrder::cell_major;  // the slots' order (ModelArrays::cell_order)
};

// The plan for `blocks` (in ModelArrays::blocks() order), the node → slot CSR and the free
// nodes (is_free per node). Throws std::invalid_argument on inconsistent sizes or options.
StepTiles plan_step_tiles(const std::array<TileBlock, 4>& blocks, const std::vector<int>& slot_ptr,
                          const std::vector<int>& slot_idx, const std::vector<char>& is_free,
                          const TilePlanOptions& opt);

}  // namespace gbdvib
