// The cell kernel (kernels/cell_forces.hpp) on one triangle, on the backend under test: the
// gather, the passes and the slot writes around the laws. Skipped on a host backend of a build
// whose default memory space it cannot reach (a CUDA build's Serial and OpenMP programs).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernels/cell_forces.hpp"
#include "on_device.hpp"

namespace gbdvib::ktest {

constexpr bool kCellsReachable = Kokkos::SpaceAccessibility<TestSpace, MemSpace>::accessible;

template <class T>
View1<T> view_of(const std::vector<T>& v) {
  View1<T> d("cell_test_view", v.size());
  auto h = Kokkos::create_mirror_view(d);
  for (std::size_t i = 0; i < v.size(); ++i) h(i) = v[i];
  Kokkos::deep_copy(d, h);
  return d;
}

// A block's array of n entries per cell, given cell-major (as the host's arrays), as its (cell,
// entry) View in the kernels' layout.
template <class T>
CellView<T> cells_of(const std::vector<T>& v, int n) {
  CellView<T> d("cell_test_cells", v.size() / std::size_t(n), std::size_t(n));
  auto h = Kokkos::create_mirror_view(d);
  for (std::size_t c = 0; c < d.extent(0); ++c)
    for (std::size_t b = 0; b < d.extent(1); ++b) h(c, b) = v[c * std::size_t(n) + b];
  Kokkos::deep_copy(d, h);
  return d;
}

template <class T>
std::vector<T> host_of(const View1<T>& d) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);
  return std::vector<T>(h.data(), h.data() + d.extent(0));
}

// A (cell, entry) View's entries cell-major.
template <class T>
std::vector<T> host_of(const CellView<T>& d) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), d);
  std::vector<T> out;
  for (std::size_t c = 0; c < d.extent(0); ++c)
    for (std::size_t b = 0; b < d.extent(1); ++b) out.push_back(h(c, b));
  return out;
}

// A triangle of reference nodes (0, 0), (1, 0), (0.3, 0.9) mm, bonds (0,1) (0,2) (1,2), one
// material of ε_r, ε_θ; its nodes at x, y. λ = 0 unless given.
struct OneTriangle {
  std::vector<double> rx{0.0, 1e-3, 0.3e-3}, ry{0.0, 0.0, 0.9e-3};
  double A = 5e9, lambda = 0.0, eps_r = 3.6e-3, eps_theta = 3.06e-3, angle_friction = 0.0, angle_confinement = 0.0,
         mu = 0.2;
  std::uint32_t iface = 0;
  std::vector<double> c_n{0, 0, 0}, c_s{0, 0, 0};
  ContactParams<double> cp = {};

  CellBlock<double> cb;
  MaterialTable<double> mat;
  View1<double> x, y, vx, vy, fx, fy;
  std::uint32_t rupture_mask = 0;  // the one the cell starts from

  double l0(int b) const {
    const int i = CellTopology<3>::bi(b), j = CellTopology<3>::bj(b);
    return std::hypot(rx[j] - rx[i], ry[j] - ry[i]);
  }

  void place(const std::vector<double>& px, const std::vector<double>& py) {
    cb.N = 3;
    cb.ncell = 1;
    cb.nodes = cells_of<int>({0, 1, 2}, 3);
    std::vector<double> l(3), ex(3), ey(3);
    for (int b = 0; b < 3; ++b) {
      const int i = CellTopology<3>::bi(b), j = CellTopology<3>::bj(b);
      l[b] = l0(b);
      ex[b] = (rx[j] - rx[i]) / l[b];
      ey[b] = (ry[j] - ry[i]) / l[b];
    }
    cb.l0 = cells_of(l, 3);
    cb.A = cells_of<double>({A, A, A}, 3);
    cb.e0x = cells_of(ex, 3);
    cb.e0y = cells_of(ey, 3);
    cb.bond_mat = cells_of<std::uint8_t>({0, 0, 0}, 3);
    cb.lambda = cells_of<double>({lambda, lambda, lambda}, 3);
    cb.angle_mat = cells_of<std::uint8_t>({0, 0, 0}, 3);
    cb.rupture_mask = view_of<std::uint32_t>({rupture_mask});
    cb.rupture_energy = view_of<double>({0.0});
    cb.energy = view_of<double>({0.0});
    cb.iface = view_of<std::uint32_t>({iface});
    cb.c_n = cells_of(c_n, 3);
    cb.c_s = cells_of(c_s, 3);
    cb.Ac = cells_of<double>({1e-4, 1e-4, 1e-4}, 3);
    cb.fs = cells_of<double>({0, 0, 0}, 3);
    cb.friction = view_of<double>({0.0});
    mat.eps_r = view_of<double>({eps_r});
    mat.eps_theta = view_of<double>({eps_theta});
    mat.angle_friction = view_of<double>({angle_friction});
    mat.angle_confinement = view_of<double>({angle_confinement});
    mat.confinement_weight = view_of<double>({confinement_trace_weight(mu)});
    mat.confined = angle_confinement > 0;
    x = view_of(px);
    y = view_of(py);
    vx = view_of<double>({0, 0, 0});
    vy = view_of<double>({0, 0, 0});
    fx = view_of<double>({0, 0, 0});
    fy = view_of<double>({0, 0, 0});
  }

  template <bool WithAngles, bool EnergyOnly, bool WithInterfaces = false, bool FacesEverywhere = false>
  void run() {
    CellForces<double, 3, WithAngles, EnergyOnly, WithInterfaces, FacesEverywhere> f{cb, mat, x, y, fx, fy, cp, vx, vy, 1e-9};
    Kokkos::parallel_for("one_cell", Kokkos::RangePolicy<TestSpace>(0, 1), f);
    Kokkos::fence();
  }
};

#define GBDVIB_NEEDS_CELLS() \
  if (!kCellsReachable) GTEST_SKIP() << "the cell views live in a memory space this backend cannot reach"

TEST(CellKernel, StretchedBondPullsItsEndsTogether) {
  GBDVIB_NEEDS_CELLS();
  OneTriangle t;
  const double dx = 1e-6;  // bond 0 (nodes 0–1, along x) stretched by 1e-6 m
  t.place({0.0, 1e-3 + dx, 0.3e-3}, {0.0, 0.0, 0.9e-3});
  t.run<false, false>();
  const auto fx = host_of(t.fx), fy = host_of(t.fy);
  // bonds 1 and 2 are stretched too, a little: the whole force is the three bonds' A s along e
  double ex[3] = {0, 0, 0}, ey[3] = {0, 0, 0};
  const std::vector<double> px{0.0, 1e-3 + dx, 0.3e-3}, py{0.0, 0.0, 0.9e-3};
  for (int b = 0; b < 3; ++b) {
    const int i = CellTopology<3>::bi(b), j = CellTopology<3>::bj(b);
    const double vx = px[j] - px[i], vy = py[j] - py[i], r = std::hypot(vx, vy);
    const double f = t.A * (r - t.l0(b)) / r;
    ex[i] += f * vx, ey[i] += f * vy, ex[j] -= f * vx, ey[j] -= f * vy;
  }
  for (int n = 0; n < 3; ++n) {
    EXPECT_NEAR(fx[n], ex[n], 1e-9 * t.A * dx) << n;
    EXPECT_NEAR(fy[n], ey[n], 1e-9 * t.A * dx) << n;
  }
  EXPECT_GT(fx[0], 0.0);
  EXPECT_EQ(host_of(t.cb.rupture_mask)[0], 0u);
}

TEST(CellKernel, RuptureSetsTheBitAndReleasesTheEnergy) {
  GBDVIB_NEEDS_CELLS();
  OneTriangle t;
  const double dx = 5e-6;  // strain 5e-3 > ε_r on bond 0
  t.place({0.0, 1e-3 + dx, 0.3e-3}, {0.0, 0.0, 0.9e-3});
  t.run<false, false>();
  const std::uint32_t mask = host_of(t.cb.rupture_mask)[0];
  EXPECT_TRUE(mask & rupture_mask::bond_bit(0));
  EXPECT_EQ(mask & ~rupture_mask::bond_bit(0), 0u);  // nothing else, no angle with λ = 0
  EXPECT_NEAR(host_of(t.cb.rupture_energy)[0], 0.5 * t.A * dx * dx, 1e-6 * 0.5 * t.A * dx * dx);
}

TEST(CellKernel, InterfaceBondFailsInShearWithItsShearBit) {
  GBDVIB_NEEDS_CELLS();
  OneTriangle t;
  t.iface = rupture_mask::bond_bit(0);
  t.c_s = {1e4, 0, 0};  // τ = f_n · 1e4, σ_n = 0: fails when |f_n| > c/1e4
  t.cp.cohesion = 45e6;
  t.cp.tensile_strength = 1e30;
  const double dx = -2e-6;  // compressed: f_n = −1e4 N per m, |τ| = 100 MPa > c
  t.place({0.0, 1e-3 + dx, 0.3e-3}, {0.0, 0.0, 0.9e-3});
  t.run<false, false, true>();
  const std::uint32_t mask = host_of(t.cb.rupture_mask)[0];
  EXPECT_TRUE(mask & rupture_mask::bond_bit(0));
  EXPECT_TRUE(mask & rupture_mask::shear_bit(0));
  EXPECT_EQ(bond_crack(mask, t.iface, 0), BondCrack::inter_shear);
}

TEST(CellKernel, EnergyModeSumsTheBondsAndAngles) {
  GBDVIB_NEEDS_CELLS();
  OneTriangle t;
  t.lambda = 0.7;
  const std::vector<double> px{0.0, 1e-3 + 1e-6, 0.3e-3 + 2e-7}, py{0.0, 3e-7, 0.9e-3};
  t.place(px, py);
  t.run<true, true>();
  double e = 0.0, dphi[3];
  for (int b = 0; b < 3; ++b) {
    const int i = CellTopology<3>::bi(b), j = CellTopology<3>::bj(b);
    const double vx = px[j] - px[i], vy = py[j] - py[i], s = std::hypot(vx, vy) - t.l0(b);
    e += 0.5 * t.A * s * s;
    dphi[b] = std::atan2(vy, vx) - std::atan2(t.ry[j] - t.ry[i], t.rx[j] - t.rx[i]);
  }
  for (int a = 0; a < 3; ++a) {
    const int c0 = CellTopology<3>::ac(a);
    const int b1 = CellTopology<3>::bond_of(c0, CellTopology<3>::ai(a)), b2 = CellTopology<3>::bond_of(c0, CellTopology<3>::ak(a));
    // a bond points from its lower node: seen from a centre at its upper end it is turned by π,
    // which the difference of the two rotations does not see
    const double d = dphi[b2] - dphi[b1];
    e += 0.5 * t.lambda * d * d;
  }
  EXPECT_NEAR(host_of(t.cb.energy)[0], e, 1e-9 * e);
}

TEST(CellKernel, AngleMomentsAreBalanced) {
  GBDVIB_NEEDS_CELLS();
  OneTriangle t;
  t.lambda = 0.7;
  const std::vector<double> px{0.0, 1e-3, 0.3e-3 + 1e-6}, py{0.0, 0.0, 0.9e-3};  // the apex sheared sideways
  t.place(px, py);
  t.run<true, false>();
  const auto fx = host_of(t.fx), fy = host_of(t.fy);
  double sx = 0, sy = 0, torque = 0, scale = 0;
  for (int n = 0; n < 3; ++n) {
    sx += fx[n];
    sy += fy[n];
    torque += px[n] * fy[n] - py[n] * fx[n];
    scale += std::abs(fx[n]) + std::abs(fy[n]);
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_NEAR(sx, 0.0, 1e-12 * scale);
  EXPECT_NEAR(sy, 0.0, 1e-12 * scale);
  EXPECT_NEAR(torque, 0.0, 1e-12 * scale * 1e-3);
}

// The cell's node forces are minus the slope of its stored energy, F = −∂E/∂x, through the
// kernel's own two modes: the energy of the EnergyOnly pass at x ± h e_n against the force pass
// at x, bonds and angles together, for a triangle deformed by ~1e-3 (below ε_r and ε_θ) and
// for the same triangle turned by 0.5 rad (its bonds' rotations then take the atan2 branch).
// E is smooth and nearly quadratic at this scale: with h = 1e-10 m the central difference's
// truncation and rounding stay below 1e-6 of the largest force.
TEST(CellKernel, ForcesAreMinusTheSlopeOfTheEnergy) {
  GBDVIB_NEEDS_CELLS();
  const std::vector<double> dx{2e-7, -5e-7, 3e-7}, dy{-1e-7, 4e-7, -6e-7};
  for (double turn : {0.0, 0.5}) {
    OneTriangle t;
    t.lambda = 0.1 * t.A * 1e-6;  // λ ~ A l0² / 10, as the elasticity gives: angle forces a
                                  // good part of the bonds', so a wrong moment shows
    std::vector<double> px(3), py(3);
    for (int n = 0; n < 3; ++n) {
      const double X = t.rx[n] + dx[n], Y = t.ry[n] + dy[n];
      px[n] = std::cos(turn) * X - std::sin(turn) * Y;
      py[n] = std::sin(turn) * X + std::cos(turn) * Y;
    }
    auto energy_at = [&](std::vector<double> qx, std::vector<double> qy) {
      OneTriangle e;
      e.lambda = t.lambda;
      e.place(qx, qy);
      e.run<true, true>();
      return host_of(e.cb.energy)[0];
    };
    t.place(px, py);
    t.run<true, false>();
    ASSERT_EQ(host_of(t.cb.rupture_mask)[0], 0u) << "the test's deformation must stay below rupture";
    const auto fx = host_of(t.fx), fy = host_of(t.fy);
    double largest = 0.0;
    for (int n = 0; n < 3; ++n) largest = std::max({largest, std::abs(fx[n]), std::abs(fy[n])});
    const double h = 1e-10;
    for (int n = 0; n < 3; ++n) {
      auto xp = px, xm = px, yp = py, ym = py;
      xp[n] += h, xm[n] -= h, yp[n] += h, ym[n] -= h;
      EXPECT_NEAR(fx[n], -(energy_at(xp, py) - energy_at(xm, py)) / (2 * h), 1e-6 * largest) << "turn " << turn << ", node " << n;
      EXPECT_NEAR(fy[n], -(energy_at(px, yp) - energy_at(px, ym)) / (2 * h), 1e-6 * largest) << "turn " << turn << ", node " << n;
    }
  }
}

// Crack faces are switched on per cell by its own rupture mask: a cell whose bond 0 ruptured
// earlier and is now pushed closed gets the face's repulsion A (r − l0) along the bond from the
// instance without FacesEverywhere, the same bits as with it; the other two bonds act as bonds.
TEST(CellKernel, ARupturedBondsFaceActsWithoutAnySwitch) {
  GBDVIB_NEEDS_CELLS();
  const double dx = -2e-6;  // bond 0 (nodes 0–1, along x) closed by 2e-6 m
  const std::vector<double> px{0.0, 1e-3 + dx, 0.3e-3}, py{0.0, 0.0, 0.9e-3};
  OneTriangle t, everywhere;
  t.rupture_mask = everywhere.rupture_mask = rupture_mask::bond_bit(0);
  t.place(px, py);
  everywhere.place(px, py);
  t.run<false, false>();
  everywhere.run<false, false, false, true>();
  const auto fx = host_of(t.fx), fy = host_of(t.fy), ex = host_of(everywhere.fx), ey = host_of(everywhere.fy);
  double ax[3] = {0, 0, 0}, ay[3] = {0, 0, 0};
  for (int b = 0; b < 3; ++b) {  // the face of bond 0 with the bond's own A, as the intact bonds
    const int i = CellTopology<3>::bi(b), j = CellTopology<3>::bj(b);
    const double vx = px[j] - px[i], vy = py[j] - py[i], r = std::hypot(vx, vy);
    const double f = t.A * (r - t.l0(b)) / r;
    ax[i] += f * vx, ay[i] += f * vy, ax[j] -= f * vx, ay[j] -= f * vy;
  }
  for (int n = 0; n < 3; ++n) {
    EXPECT_NEAR(fx[n], ax[n], 1e-9 * t.A * 2e-6) << n;
    EXPECT_NEAR(fy[n], ay[n], 1e-9 * t.A * 2e-6) << n;
    EXPECT_TRUE(same_bits(fx[n], ex[n]) && same_bits(fy[n], ey[n])) << n;
  }
  EXPECT_LT(fx[0], 0.0);  // node 0 pushed away from node 1
  EXPECT_EQ(host_of(t.cb.rupture_mask)[0], rupture_mask::bond_bit(0));
}

// A cell without a ruptured bond skips the face terms: the same bits as running them, with
// angles (whose forces the face term would be added to) and without.
TEST(CellKernel, AnIntactCellGivesTheSameBitsWithTheFaceTermsSkipped) {
  GBDVIB_NEEDS_CELLS();
  const std::vector<double> px{1e-7, 1e-3 - 3e-7, 0.3e-3 + 2e-7}, py{-2e-7, 1e-7, 0.9e-3 + 4e-7};
  for (double lambda : {0.0, 500.0}) {
    OneTriangle skip, run;
    skip.lambda = run.lambda = lambda;
    skip.place(px, py);
    run.place(px, py);
    skip.run<true, false>();
    run.run<true, false, false, true>();
    const auto a = host_of(skip.fx), b = host_of(run.fx), c = host_of(skip.fy), d = host_of(run.fy);
    for (int n = 0; n < 3; ++n) EXPECT_TRUE(same_bits(a[n], b[n]) && same_bits(c[n], d[n])) << "λ " << lambda << ", node " << n;
  }
}

// The change θ − θ0 of angle a of triangle t placed at (px, py), from atan2 of its two edge vectors
// (independent of the kernel's bond rotations).
inline double triangle_angle_change(const OneTriangle& t, const std::vector<double>& px, const std::vector<double>& py,
                                    int a) {
  using Topo = CellTopology<3>;
  const int c0 = Topo::ac(a), i = Topo::ai(a), k = Topo::ak(a);
  const auto angle = [&](const std::vector<double>& X, const std::vector<double>& Y) {
    const double ux = X[i] - X[c0], uy = Y[i] - Y[c0], wx = X[k] - X[c0], wy = Y[k] - Y[c0];
    return std::atan2(ux * wy - uy * wx, ux * wx + uy * wy);
  };
  return angle(px, py) - angle(t.rx, t.ry);
}

// The angle friction in the cell: a triangle compressed by 2e-3 and sheared by γ, whose
// angles change by up to about γ. Which angles rupture is worked out here from the positions
// alone (each angle's change from atan2 of its two edge vectors, each bond's strain from its
// length): |θ − θ0| > ε_θ + β ⟨−(ε_1 + ε_2)/2⟩. With β = 0 some angles rupture; with β = 1 the
// compression lifts their threshold past their change and fewer do (none here).
TEST(CellKernel, AngleFrictionLiftsTheAnglesThresholdByItsBondsCompression) {
  GBDVIB_NEEDS_CELLS();
  using Topo = CellTopology<3>;
  const double e = 2e-3, gamma = 4.2e-3;
  for (double beta : {0.0, 1.0}) {
    OneTriangle t;
    t.lambda = 0.1 * t.A * 1e-6;
    t.eps_r = 1e-2;  // no bond ruptures: the angles alone
    t.angle_friction = beta;
    std::vector<double> px(3), py(3);
    for (int n = 0; n < 3; ++n) {  // x' = (1 − e)(x + γ y), y' = (1 − e) y
      px[n] = (1 - e) * (t.rx[n] + gamma * t.ry[n]);
      py[n] = (1 - e) * t.ry[n];
    }
    t.place(px, py);
    t.run<true, false>();
    std::uint32_t expected = 0;
    int ruptured = 0;
    const auto strain_of = [&](int b) {
      const int i = Topo::bi(b), j = Topo::bj(b);
      return (std::hypot(px[j] - px[i], py[j] - py[i]) - t.l0(b)) / t.l0(b);
    };
    for (int a = 0; a < Topo::NA; ++a) {
      const int c0 = Topo::ac(a), i = Topo::ai(a), k = Topo::ak(a);
      const double d = triangle_angle_change(t, px, py, a);
      const double comp = -0.5 * (strain_of(Topo::bond_of(c0, i)) + strain_of(Topo::bond_of(c0, k)));
      const double threshold = t.eps_theta + beta * std::max(0.0, comp);
      EXPECT_GT(comp, 1e-3) << a;                                   // the bonds are compressed
      EXPECT_GT(std::abs(std::abs(d) - threshold), 1e-5) << a;     // no angle on the edge
      if (std::abs(d) > threshold) {
        expected |= rupture_mask::angle_bit(Topo::NB, a);
        ++ruptured;
      }
    }
    EXPECT_EQ(host_of(t.cb.rupture_mask)[0], expected) << "beta " << beta;
    if (beta == 0.0) {
      EXPECT_GT(ruptured, 0);
    }
    if (beta == 1.0) {
      EXPECT_EQ(ruptured, 0);
    }
  }
}

// The angle confinement in the cell: a triangle strained by x' = x + εxx x + γ y, y' = (1 + εyy) y,
// a homogeneous strain (εxx, εyy, γ/2). Which angles rupture is worked out from the positions
// (each angle's change from atan2 of its edge vectors) against ε_θ + β_c χ, χ the confinement of
// the strain imposed (not of the kernel's fit to the bond lengths). Compressed both ways (χ 2.0e-3):
// β_c = 0 and 0.3 let the most sheared angle rupture, β_c = 1 lifts its threshold past its change.
// Compressed along y with a lateral expansion (χ = 0): two angles rupture, and β_c = 50 changes nothing.
TEST(CellKernel, AngleConfinementLiftsTheAnglesThresholdByTheCellsConfinement) {
  GBDVIB_NEEDS_CELLS();
  using Topo = CellTopology<3>;
  const double gamma = 4.2e-3, w = confinement_trace_weight(0.2);
  struct Case {
    double exx, eyy, beta_c;
    int ruptured;
  };
  for (const Case& k : {Case{-2e-3, -3e-3, 0.0, 1}, Case{-2e-3, -3e-3, 0.3, 1}, Case{-2e-3, -3e-3, 1.0, 0},
                        Case{1e-3, -3e-3, 0.0, 2}, Case{1e-3, -3e-3, 50.0, 2}}) {
    OneTriangle t;
    t.lambda = 0.1 * t.A * 1e-6;
    t.eps_r = 1e-2;  // no bond ruptures: the angles alone
    t.angle_confinement = k.beta_c;
    t.mu = 0.2;
    std::vector<double> px(3), py(3);
    for (int n = 0; n < 3; ++n) {
      px[n] = t.rx[n] + k.exx * t.rx[n] + gamma * t.ry[n];
      py[n] = (1 + k.eyy) * t.ry[n];
    }
    t.place(px, py);
    t.run<true, false>();
    const double half = 0.5 * (k.exx - k.eyy), exy = 0.5 * gamma;
    const double s_max = w * (k.exx + k.eyy) + 0.5 * (k.exx + k.eyy) + std::sqrt(half * half + exy * exy);
    const double chi = std::max(0.0, -s_max);
    std::uint32_t expected = 0;
    int ruptured = 0;
    for (int a = 0; a < Topo::NA; ++a) {
      const double d = triangle_angle_change(t, px, py, a);
      const double threshold = t.eps_theta + k.beta_c * chi;
      EXPECT_GT(std::abs(std::abs(d) - threshold), 1e-4) << a;  // no angle near the edge
      if (std::abs(d) > threshold) {
        expected |= rupture_mask::angle_bit(Topo::NB, a);
        ++ruptured;
      }
    }
    EXPECT_EQ(host_of(t.cb.rupture_mask)[0], expected) << "beta_c " << k.beta_c << ", exx " << k.exx;
    EXPECT_EQ(ruptured, k.ruptured) << "beta_c " << k.beta_c << ", exx " << k.exx;
    if (k.exx < 0) {
      EXPECT_NEAR(chi, 2.008e-3, 1e-6);
    } else {
      EXPECT_EQ(chi, 0.0);
    }
  }
}

// The cell reading of the grain-boundary stress (ContactParams::cell_stress): an interface bond
// fails by the traction n·σ·n (or s·σ·n) of the cell's stress σ = S/V, where S, the virial of
// the cell's forces, is the slope of its stored energy under a homogeneous strain δ of its
// current positions, S = ∂E/∂δ (x → (I + δ) x). S is taken here by central differences of the
// kernel's EnergyOnly pass, and σ̄_n (then c) set 1e-4 below and above the traction it gives:
// the two interface bonds of node 0 (in its own grain) fail together, in the mode asked, or not
// at all. With angles (λ ~ A l0²/10), so their share of S is in it.
TEST(CellKernel, CellReadingFailsTheBoundaryByItsCellsTraction) {
  GBDVIB_NEEDS_CELLS();
  const double lambda = 0.1 * 5e9 * 1e-6;
  const double exx = 1.2e-3, eyy = -0.7e-3, exy = 0.4e-3;  // a homogeneous strain, below ε_r
  OneTriangle ref;
  std::vector<double> px(3), py(3);
  for (int n = 0; n < 3; ++n) {
    px[n] = ref.rx[n] + exx * ref.rx[n] + exy * ref.ry[n];
    py[n] = ref.ry[n] + exy * ref.rx[n] + eyy * ref.ry[n];
  }
  auto energy_at = [&](double dxx, double dxy, double dyx, double dyy) {
    OneTriangle e;
    e.lambda = lambda;
    std::vector<double> qx(3), qy(3);
    for (int n = 0; n < 3; ++n) {
      qx[n] = px[n] + dxx * px[n] + dxy * py[n];
      qy[n] = py[n] + dyx * px[n] + dyy * py[n];
    }
    e.place(qx, qy);
    e.run<true, true>();
    return host_of(e.cb.energy)[0];
  };
  const double h = 1e-7;
  const double Sxx = (energy_at(h, 0, 0, 0) - energy_at(-h, 0, 0, 0)) / (2 * h);
  const double Syy = (energy_at(0, 0, 0, h) - energy_at(0, 0, 0, -h)) / (2 * h);
  const double Sxy = 0.5 * ((energy_at(0, h, 0, 0) - energy_at(0, -h, 0, 0)) / (2 * h) +
                            (energy_at(0, 0, h, 0) - energy_at(0, 0, -h, 0)) / (2 * h));
  const double V = 0.5 * 1e-3 * 0.9e-3;  // the reference triangle's area × t (t = 1 m)
  const double nx = std::cos(0.3), ny = std::sin(0.3);
  const double sigma_n = (nx * nx * Sxx + 2 * nx * ny * Sxy + ny * ny * Syy) / V;
  const double tau = (nx * ny * (Syy - Sxx) + (nx * nx - ny * ny) * Sxy) / V;
  ASSERT_GT(sigma_n, 0.0) << "the test's strain must pull the boundary open";
  ASSERT_GT(std::abs(tau), 0.0);
  const std::uint32_t across = rupture_mask::bond_bit(0) | rupture_mask::bond_bit(1);  // node 0 vs nodes 1, 2
  auto failed = [&](double tensile, double cohesion) {
    OneTriangle t;
    t.lambda = lambda;
    t.iface = across;
    t.c_n = {nx / std::sqrt(V), nx / std::sqrt(V), 0.0};
    t.c_s = {ny / std::sqrt(V), ny / std::sqrt(V), 0.0};
    t.cp.cell_stress = true;
    t.cp.tensile_strength = tensile;
    t.cp.cohesion = cohesion;
    t.place(px, py);
    t.run<true, false, true>();
    return host_of(t.cb.rupture_mask)[0];
  };
  constexpr double margin = 1e-4;
  EXPECT_EQ(failed(sigma_n * (1 + margin), 1e30), 0u);
  EXPECT_EQ(failed(sigma_n * (1 - margin), 1e30), across) << "tensile: both bonds, no shear bit";
  EXPECT_EQ(failed(1e30, std::abs(tau) * (1 + margin)), 0u);
  EXPECT_EQ(failed(1e30, std::abs(tau) * (1 - margin)),
            across | rupture_mask::shear_bit(0) | rupture_mask::shear_bit(1));
}

#undef GBDVIB_NEEDS_CELLS

}  // namespace gbdvib::ktest
