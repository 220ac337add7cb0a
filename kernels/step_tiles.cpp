#include "step_tiles.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace gbdvib {
namespace {

// The tile of a cell from its block's boundaries: the last t with cell_begin[t] <= c.
int tile_of(const std::vector<int>& cell_begin, int c) {
  return int(std::upper_bound(cell_begin.begin(), cell_begin.end(), c) - cell_begin.begin()) - 1;
}

}  // namespace

StepTiles plan_step_tiles(const std::array<TileBlock, 4>& blocks, const std::vector<int>& slot_ptr,
                          const std::vector<int>& slot_idx, const std::vector<char>& is_free,
                          const TilePlanOptions& opt) {
  if (opt.tile_cells < 1 || opt.part_tiles < 1 || opt.min_parts < 1 || opt.align < 1)
    throw std::invalid_argument("plan_step_tiles: tile_cells, part_tiles, min_parts and align must be >= 1");
  const std::size_t nnode = is_free.size();
  if (slot_ptr.size() != nnode + 1 || std::size_t(slot_ptr.back()) != slot_idx.size())
    throw std::invalid_argument("plan_step_tiles: the slot CSR does not match the node count");
  long long total = 0;
  for (const TileBlock& b : blocks) total += b.ncell;

  StepTiles p;
  p.ntile = int(std::max<long long>(1, (total + opt.tile_cells - 1) / opt.tile_cells));
  p.npart = std::min(p.ntile, std::max((p.ntile + opt.part_tiles - 1) / opt.part_tiles, opt.min_parts));
  // Each block cut at the same fractions of its cells: the blocks are subsequences of one
  // Hilbert order (host/mesh/mesh_order.cpp), so tile t of every block covers about the same
  // stretch of the curve. Boundaries round down to `align`; the last is the block's end.
  for (int k = 0; k < 4; ++k) {
    std::vector<int>& cb = p.cell_begin[std::size_t(k)];
    cb.resize(std::size_t(p.ntile) + 1);
    const long long n = blocks[std::size_t(k)].ncell;
    for (int t = 0; t < p.ntile; ++t) cb[std::size_t(t)] = int(n * t / p.ntile / opt.align * opt.align);
    cb[std::size_t(p.ntile)] = int(n);
  }
  p.part_begin.resize(std::size_t(p.npart) + 1);
  for (int q = 0; q <= p.npart; ++q) p.part_begin[std::size_t(q)] = int((long long)p.ntile * q / p.npart);
  std::vector<int> part_of_tile(std::size_t(p.ntile));
  for (int q = 0; q < p.npart; ++q)
    for (int t = p.part_begin[std::size_t(q)]; t < p.part_begin[std::size_t(q) + 1]; ++t) part_of_tile[std::size_t(t)] = q;

  // Slot → (block, cell) → tile.
  std::vector<int> node_tile(nnode, -1);  // the tile of the node's last cell; -2: late
  for (std::size_t n = 0; n < nnode; ++n) {
    if (!is_free[n]) continue;
    int last = -1, part = -1;
    bool late = slot_ptr[n] == slot_ptr[n + 1];  // a node of no cell: nothing reads it
    for (int s = slot_ptr[n]; s < slot_ptr[n + 1] && !late; ++s) {
      const int slot = slot_idx[std::size_t(s)];
      int t = -1;
      for (int k = 0; k < 4 && t < 0; ++k) {
        const TileBlock& b = blocks[std::size_t(k)];
        if (slot >= b.slot_offset && slot < b.slot_offset + b.ncell * b.N)
          t = tile_of(p.cell_begin[std::size_t(k)], slot_cell(opt.cell_order, b.slot_offset, b.ncell, b.N, slot));
      }
      if (t < 0) throw std::invalid_argument("plan_step_tiles: slot " + std::to_string(slot) + " of node " +
                                             std::to_string(n) + " is in no block");
      const int q = part_of_tile[std::size_t(t)];
      if (part >= 0 && q != part) late = true;
      part = q;
      last = std::max(last, t);
    }
    node_tile[n] = late ? -2 : last;
  }
  p.tile_node_ptr.assign(std::size_t(p.ntile) + 1, 0);
  for (std::size_t n = 0; n < nnode; ++n)
    if (node_tile[n] >= 0) ++p.tile_node_ptr[std::size_t(node_tile[n]) + 1];
  for (int t = 0; t < p.ntile; ++t) p.tile_node_ptr[std::size_t(t) + 1] += p.tile_node_ptr[std::size_t(t)];
  p.tile_nodes.resize(std::size_t(p.tile_node_ptr.back()));
  std::vector<int> fill(p.tile_node_ptr.begin(), p.tile_node_ptr.end() - 1);
  for (std::size_t n = 0; n < nnode; ++n) {  // ascending n: ascending within each tile
    if (node_tile[n] >= 0) p.tile_nodes[std::size_t(fill[std::size_t(node_tile[n])]++)] = int(n);
    else if (node_tile[n] == -2) p.late_nodes.push_back(int(n));
  }
  return p;
}

}  // namespace gbdvib
