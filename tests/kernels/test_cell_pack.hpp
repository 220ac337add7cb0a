// The cells' packed path (kernels/cell_pack.hpp) against the one-cell kernel, on the backend
// under test: a block of triangles, one full pack and a partial one, each cell deformed its own
// way; the slots, masks and accounts must have the one-cell kernel's bits, in lanes that hold and
// in those it sends back (a ruptured bond, a rupture now, a rigid rotation past the series, an
// angle past ε_θ, λ = 0, a position not finite).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "kernels/cell_pack.hpp"
#include "test_cell.hpp"

namespace gbdvib::ktest {

// kCells triangles of their own three nodes, the reference triangle of OneTriangle displaced by
// a small strain of its own, and in some cells more than that.
struct PackOfTriangles {
  static constexpr int kCells = kPackWidth + 3;
  std::vector<double> px, py;
  std::vector<std::uint32_t> masks = std::vector<std::uint32_t>(kCells, 0u);
  std::vector<double> lambda = std::vector<double>(3 * kCells, 0.7);
  std::vector<std::uint32_t> iface = std::vector<std::uint32_t>(kCells, 0u);
  std::vector<double> c_s = std::vector<double>(3 * kCells, 0.0);

  PackOfTriangles() {
    const OneTriangle ref;
    for (int c = 0; c < kCells; ++c) {
      const double e = 1e-4 * (c + 1), turn = c == 6 ? 0.5 : 1e-3 * c;  // cell 6 turns by 0.5 rad
      for (int a = 0; a < 3; ++a) {
        double x = ref.rx[a] * (1 + e), y = ref.ry[a] * (1 - 0.3 * e);
        if (c == 4 && a == 1) x += 5e-6;  // bond 0 past ε_r: it ruptures now
        if (c == 8 && a == 2) x += 8e-6;  // the apex sheared: angles past ε_θ
        px.push_back(std::cos(turn) * x - std::sin(turn) * y);
        py.push_back(std::sin(turn) * x + std::cos(turn) * y);
      }
    }
    px[3 * 10] = std::nan("");              // cell 10 blown up: NaN forces, the one-cell kernel's bits
    masks[2] = rupture_mask::bond_bit(1);  // ruptured before: its crack face acts
    for (int a = 0; a < 3; ++a) lambda[3 * 9 + a] = 0.0;
  }

  struct Block {
    CellBlock<double> cb;
    MaterialTable<double> mat;
    View1<double> x, y, vx, vy, fx, fy;
  };

  Block block() const {
    const OneTriangle ref;
    std::vector<int> nodes;
    std::vector<double> l0, ex, ey, zeros(3 * kCells, 0.0);
    for (int c = 0; c < kCells; ++c)
      for (int b = 0; b < 3; ++b) {
        nodes.push_back(3 * c + b);
        const int i = CellTopology<3>::bi(b), j = CellTopology<3>::bj(b);
        l0.push_back(ref.l0(b));
        ex.push_back((ref.rx[j] - ref.rx[i]) / ref.l0(b));
        ey.push_back((ref.ry[j] - ref.ry[i]) / ref.l0(b));
      }
    Block k;
    k.cb.N = 3;
    k.cb.ncell = kCells;
    k.cb.slot_offset = 0;
    k.cb.nodes = cells_of(nodes, 3);
    k.cb.l0 = cells_of(l0, 3);
    k.cb.A = cells_of(std::vector<double>(3 * kCells, ref.A), 3);
    k.cb.e0x = cells_of(ex, 3);
    k.cb.e0y = cells_of(ey, 3);
    k.cb.bond_mat = cells_of(std::vector<std::uint8_t>(3 * kCells, 0), 3);
    k.cb.lambda = cells_of(lambda, 3);
    k.cb.angle_mat = cells_of(std::vector<std::uint8_t>(3 * kCells, 0), 3);
    k.cb.rupture_mask = view_of(masks);
    k.cb.rupture_energy = view_of(std::vector<double>(kCells, 0.0));
    k.cb.energy = view_of(std::vector<double>(kCells, 0.0));
    k.cb.iface = view_of(iface);
    k.cb.c_n = cells_of(zeros, 3);
    k.cb.c_s = cells_of(c_s, 3);
    k.cb.Ac = cells_of(std::vector<double>(3 * kCells, 1e-4), 3);
    k.cb.fs = cells_of(zeros, 3);
    k.cb.friction = view_of(std::vector<double>(kCells, 0.0));
    k.mat.eps_r = view_of<double>({ref.eps_r});
    k.mat.eps_theta = view_of<double>({ref.eps_theta});
    k.mat.angle_friction = view_of<double>({0.0});
    k.mat.angle_confinement = view_of<double>({0.0});
    k.mat.confinement_weight = view_of<double>({0.25});
    k.x = view_of(px);
    k.y = view_of(py);
    k.vx = view_of(zeros);
    k.vy = view_of(zeros);
    k.fx = view_of(zeros);
    k.fy = view_of(zeros);
    return k;
  }
};

template <bool WithAngles, bool WithInterfaces = false, bool FacesEverywhere = false>
void expect_packed_as_one_cell() {
  PackOfTriangles p;
  if (WithInterfaces) {  // an interface bond that fails in shear (c = 0, τ = f_n · 1e4)
    p.iface[1] = rupture_mask::bond_bit(0);
    p.c_s[3 * 1] = 1e4;
  }
  ContactParams<double> cp = {};
  cp.k_s = 1e12;
  cp.tan_phi = 0.6;
  auto one = p.block(), packed = p.block();
  using Cell = CellForces<double, 3, WithAngles, false, WithInterfaces, FacesEverywhere>;
  const Cell f1{one.cb, one.mat, one.x, one.y, one.fx, one.fy, cp, one.vx, one.vy, 1e-9};
  Kokkos::parallel_for("one_cell", Kokkos::RangePolicy<TestSpace>(0, p.kCells), f1);
  const Cell f2{packed.cb, packed.mat, packed.x, packed.y, packed.fx, packed.fy, cp, packed.vx, packed.vy, 1e-9};
  using Pack = CellPackForces<double, 3, WithAngles, WithInterfaces, FacesEverywhere>;
  Kokkos::parallel_for("packed_cells", Kokkos::RangePolicy<TestSpace>(0, Pack::packs(p.kCells)), Pack{f2});
  Kokkos::fence();
  const auto fx1 = host_of(one.fx), fy1 = host_of(one.fy), fx2 = host_of(packed.fx), fy2 = host_of(packed.fy);
  for (std::size_t s = 0; s < fx1.size(); ++s) {
    EXPECT_TRUE(same_bits(fx1[s], fx2[s])) << "slot " << s << ": " << fx1[s] << " vs " << fx2[s];
    EXPECT_TRUE(same_bits(fy1[s], fy2[s])) << "slot " << s << ": " << fy1[s] << " vs " << fy2[s];
    EXPECT_NE(fx2[s], 0.0) << "slot " << s;
  }
  EXPECT_EQ(host_of(one.cb.rupture_mask), host_of(packed.cb.rupture_mask));
  const auto e1 = host_of(one.cb.rupture_energy), e2 = host_of(packed.cb.rupture_energy);
  for (int c = 0; c < p.kCells; ++c) EXPECT_TRUE(same_bits(e1[c], e2[c])) << "cell " << c;
  const auto s1 = host_of(one.cb.fs), s2 = host_of(packed.cb.fs);
  for (std::size_t k = 0; k < s1.size(); ++k) EXPECT_TRUE(same_bits(s1[k], s2[k])) << "bond " << k;
  // the scene holds what it is meant to: ruptures now (cell 4, and angles of cell 8; cell 1's
  // interface bond)
  const auto m = host_of(packed.cb.rupture_mask);
  if (WithInterfaces) {
    EXPECT_TRUE(m[1] & rupture_mask::shear_bit(0));
  }
  EXPECT_TRUE(m[4] & rupture_mask::bond_bit(0));
  if (WithAngles) {
    EXPECT_NE(m[8] & rupture_mask::angle_bits(3), 0u);
  }
}

TEST(CellPack, SameBitsAsOneCellWithAngles) {
  if (!kCellsReachable) GTEST_SKIP() << "the cell views live in a memory space this backend cannot reach";
  expect_packed_as_one_cell<true>();
}

TEST(CellPack, SameBitsAsOneCellWithTheSkipsOff) {
  if (!kCellsReachable) GTEST_SKIP() << "the cell views live in a memory space this backend cannot reach";
  expect_packed_as_one_cell<true, true, false>();   // the contact criterion in every cell
  expect_packed_as_one_cell<true, false, true>();   // crack faces in every cell
  expect_packed_as_one_cell<false, true, true>();
}

TEST(CellPack, SameBitsAsOneCellWithoutAngles) {
  if (!kCellsReachable) GTEST_SKIP() << "the cell views live in a memory space this backend cannot reach";
  expect_packed_as_one_cell<false>();
}

}  // namespace gbdvib::ktest
