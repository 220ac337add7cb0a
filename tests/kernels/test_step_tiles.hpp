// The fused step's plan (kernels/step_tiles.hpp) on a strip of triangles in two blocks with
// held nodes: the properties the fused step's bits rest on, checked from the mesh itself.
// Every free node is updated once (under one tile or late); a node under tile t of part q has
// every cell in tiles of q no later than t, and one in t; the blocks' tiles partition their cells
// at the packed path's alignment; the parts partition the tiles. Host code (the plan is made on
// the host), built with every backend's program like the other kernel tests.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "kernels/step_tiles.hpp"

namespace gbdvib::ktest {

// A strip of 2·M triangles over a 2 × (M + 1) node grid (node 2i bottom, 2i + 1 top); every
// third cell in block 2 (an interface block), the rest in block 0; the first and last columns
// held; node `lonely` belongs to no cell. The slots in the given cell order.
struct Strip {
  std::array<TileBlock, 4> blocks;
  std::vector<std::array<int, 3>> cells[4];
  std::vector<int> slot_ptr, slot_idx;
  std::vector<char> is_free;
  int lonely = 0;

  explicit Strip(int M, CellOrder order = CellOrder::cell_major) {
    const int nnode = 2 * (M + 1) + 1;
    lonely = nnode - 1;
    for (int i = 0; i < M; ++i) {
      const std::array<int, 3> lower{2 * i, 2 * i + 2, 2 * i + 1}, upper{2 * i + 2, 2 * i + 3, 2 * i + 1};
      for (const auto& c : {lower, upper}) {
        const int k = (cells[0].size() + cells[2].size()) % 3 == 2 ? 2 : 0;
        cells[k].push_back(c);
      }
    }
    int offset = 0;
    for (int k = 0; k < 4; ++k) {
      blocks[std::size_t(k)] = {int(cells[k].size()), 3, offset};
      offset += 3 * int(cells[k].size());
    }
    std::vector<std::vector<int>> slots(static_cast<std::size_t>(nnode));
    for (int k = 0; k < 4; ++k)
      for (std::size_t c = 0; c < cells[k].size(); ++c)
        for (int a = 0; a < 3; ++a)
          slots[std::size_t(cells[k][c][std::size_t(a)])].push_back(
              cell_slot(order, blocks[std::size_t(k)].slot_offset, blocks[std::size_t(k)].ncell, 3, int(c), a));
    slot_ptr.push_back(0);
    for (const auto& s : slots) {
      slot_idx.insert(slot_idx.end(), s.begin(), s.end());
      slot_ptr.push_back(int(slot_idx.size()));
    }
    is_free.assign(std::size_t(nnode), 1);
    for (int n : {0, 1, 2 * M, 2 * M + 1}) is_free[std::size_t(n)] = 0;
  }
};

int tile_of_cell(const StepTiles& p, int k, int c) {
  const auto& cb = p.cell_begin[std::size_t(k)];
  return int(std::upper_bound(cb.begin(), cb.end(), c) - cb.begin()) - 1;
}
int part_of_tile(const StepTiles& p, int t) {
  return int(std::upper_bound(p.part_begin.begin(), p.part_begin.end(), t) - p.part_begin.begin()) - 1;
}

void expect_valid_plan(const Strip& s, const StepTiles& p, int align) {
  ASSERT_EQ(p.part_begin.size(), std::size_t(p.npart) + 1);
  EXPECT_EQ(p.part_begin.front(), 0);
  EXPECT_EQ(p.part_begin.back(), p.ntile);
  for (int q = 0; q < p.npart; ++q) EXPECT_LT(p.part_begin[std::size_t(q)], p.part_begin[std::size_t(q) + 1]);
  for (int k = 0; k < 4; ++k) {
    const auto& cb = p.cell_begin[std::size_t(k)];
    ASSERT_EQ(cb.size(), std::size_t(p.ntile) + 1);
    EXPECT_EQ(cb.front(), 0);
    EXPECT_EQ(cb.back(), s.blocks[std::size_t(k)].ncell);
    for (int t = 0; t < p.ntile; ++t) {
      EXPECT_LE(cb[std::size_t(t)], cb[std::size_t(t) + 1]);
      EXPECT_EQ(cb[std::size_t(t)] % align, 0) << "block " << k << " tile " << t;
    }
  }
  // Each free node once; no held node.
  std::vector<int> seen(s.is_free.size(), 0), under(s.is_free.size(), -1);
  ASSERT_EQ(p.tile_node_ptr.size(), std::size_t(p.ntile) + 1);
  for (int t = 0; t < p.ntile; ++t)
    for (int i = p.tile_node_ptr[std::size_t(t)]; i < p.tile_node_ptr[std::size_t(t) + 1]; ++i) {
      const int n = p.tile_nodes[std::size_t(i)];
      ++seen[std::size_t(n)];
      under[std::size_t(n)] = t;
      if (i > p.tile_node_ptr[std::size_t(t)]) {
        EXPECT_LT(p.tile_nodes[std::size_t(i) - 1], n);
      }
    }
  for (int n : p.late_nodes) ++seen[std::size_t(n)];
  for (std::size_t n = 0; n < s.is_free.size(); ++n) EXPECT_EQ(seen[n], s.is_free[n] ? 1 : 0) << "node " << n;
  EXPECT_NE(std::find(p.late_nodes.begin(), p.late_nodes.end(), s.lonely), p.late_nodes.end())
      << "a node of no cell is late";
  // A node under tile t: all its cells in t's part, none after t, one in t.
  for (int k = 0; k < 4; ++k)
    for (std::size_t c = 0; c < s.cells[k].size(); ++c)
      for (int n : s.cells[k][c]) {
        const int t = under[std::size_t(n)];
        if (t < 0) continue;
        const int tc = tile_of_cell(p, k, int(c));
        EXPECT_LE(tc, t) << "node " << n << " moves before its cell " << c << " of block " << k << " runs";
        EXPECT_EQ(part_of_tile(p, tc), part_of_tile(p, t)) << "node " << n << " is read by another part";
      }
  for (std::size_t n = 0; n < s.is_free.size(); ++n) {
    const int t = under[n];
    if (t < 0) continue;
    bool in_t = false;
    for (int k = 0; k < 4; ++k)
      for (std::size_t c = 0; c < s.cells[k].size(); ++c)
        for (int m : s.cells[k][c]) in_t |= m == int(n) && tile_of_cell(p, k, int(c)) == t;
    EXPECT_TRUE(in_t) << "node " << n << " waits past its last cell's tile";
  }
}

TEST(StepTiles, SmallTilesKeepEveryNodeAfterItsCells) {
  const Strip s(200);  // 400 cells
  TilePlanOptions o;
  o.tile_cells = 24;
  o.part_tiles = 3;
  o.align = 8;
  const StepTiles p = plan_step_tiles(s.blocks, s.slot_ptr, s.slot_idx, s.is_free, o);
  EXPECT_EQ(p.ntile, 17);  // ⌈400 / 24⌉
  EXPECT_EQ(p.npart, 6);   // ⌈17 / 3⌉
  expect_valid_plan(s, p, 8);
  EXPECT_FALSE(p.late_nodes.size() <= 1) << "parts meet somewhere: their shared nodes are late";
  EXPECT_LT(p.late_nodes.size(), p.tile_nodes.size()) << "most nodes are updated inside their part";
}

// The slots in the entry-major order (CUDA's, kernels/device_state.hpp), told to the plan: the
// same plan, the cells of each slot found alike.
TEST(StepTiles, EitherCellOrderGivesThePlan) {
  TilePlanOptions o;
  o.tile_cells = 24;
  o.part_tiles = 3;
  o.align = 8;
  const Strip r(200), s(200, CellOrder::entry_major);
  ASSERT_NE(r.slot_idx, s.slot_idx);
  const StepTiles a = plan_step_tiles(r.blocks, r.slot_ptr, r.slot_idx, r.is_free, o);
  o.cell_order = CellOrder::entry_major;
  const StepTiles b = plan_step_tiles(s.blocks, s.slot_ptr, s.slot_idx, s.is_free, o);
  expect_valid_plan(s, b, 8);
  EXPECT_EQ(a.cell_begin, b.cell_begin);
  EXPECT_EQ(a.part_begin, b.part_begin);
  EXPECT_EQ(a.tile_node_ptr, b.tile_node_ptr);
  EXPECT_EQ(a.tile_nodes, b.tile_nodes);
  EXPECT_EQ(a.late_nodes, b.late_nodes);
}

TEST(StepTiles, OneTileHoldsEverything) {
  const Strip s(30);
  TilePlanOptions o;
  o.tile_cells = 1000;
  o.min_parts = 4;  // more parts than tiles: one part a tile
  const StepTiles p = plan_step_tiles(s.blocks, s.slot_ptr, s.slot_idx, s.is_free, o);
  EXPECT_EQ(p.ntile, 1);
  EXPECT_EQ(p.npart, 1);
  expect_valid_plan(s, p, 1);
  EXPECT_EQ(p.late_nodes, std::vector<int>{s.lonely});
}

TEST(StepTiles, MinPartsSplitsTheTiles) {
  const Strip s(100);
  TilePlanOptions o;
  o.tile_cells = 10;
  o.part_tiles = 100;
  o.min_parts = 5;
  const StepTiles p = plan_step_tiles(s.blocks, s.slot_ptr, s.slot_idx, s.is_free, o);
  EXPECT_EQ(p.npart, 5);
  expect_valid_plan(s, p, 1);
}

TEST(StepTiles, RejectsBadInput) {
  const Strip s(10);
  TilePlanOptions o;
  o.tile_cells = 0;
  EXPECT_THROW(plan_step_tiles(s.blocks, s.slot_ptr, s.slot_idx, s.is_free, o), std::invalid_argument);
  std::vector<char> short_free(s.is_free.begin(), s.is_free.end() - 1);
  EXPECT_THROW(plan_step_tiles(s.blocks, s.slot_ptr, s.slot_idx, short_free, TilePlanOptions{}), std::invalid_argument);
}

}  // namespace gbdvib::ktest
