// Rupture checks on single cells: a bond ruptures the first time r/l0 − 1 > ε_r, an angle the
// first time |θ − θ0| > ε_θ; both stay ruptured after unloading; an angle dies with its bond;
// the energy a ruptured element held is booked as released.
#include <gtest/gtest.h>

#include "common/cell_layout.hpp"
#include "tests/support/test_util.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;

namespace {

Mesh one_triangle() {
  Mesh m;
  m.x = {0.0, 1e-3, 0.3e-3};
  m.y = {0.0, 0.1e-3, 0.9e-3};
  m.tri = {0, 1, 2};
  return m;
}

Mesh one_quad() {
  Mesh m;
  m.x = {0.0, 1e-3, 1.1e-3, 0.05e-3};
  m.y = {0.0, 0.0, 0.9e-3, 1e-3};
  m.quad = {0, 1, 2, 3};
  return m;
}

// Positions after the homogeneous deformation F = [[a, b], [c, d]] of the reference.
StateSnapshot deformed(const HostModel& m, double a, double b, double c, double d) {
  std::vector<double> x(m.num_nodes()), y(m.num_nodes());
  for (std::size_t n = 0; n < x.size(); ++n) {
    x[n] = a * m.x[n] + b * m.y[n];
    y[n] = c * m.x[n] + d * m.y[n];
  }
  return at_rest(m, x, y);
}

struct Evaluated {
  Sample s;
  std::uint32_t mask;
};

// Evaluates the state (forces, ruptures), keeping the engine's rupture state.
Evaluated evaluate(Engine& e, StateSnapshot st) {
  const StateSnapshot now = e.current_state(0, 0);
  st.rupture_mask = now.rupture_mask;
  st.shear_force = now.shear_force;
  e.set_state(st);
  e.compute_forces();
  Evaluated r{e.advance_sampled(1.0), 0};
  const StateSnapshot after = e.current_state(0, 0);
  r.mask = after.rupture_mask[0];
  return r;
}

template <int N>
double max_angle_change(const HostModel& m, const StateSnapshot& s) {
  using T = CellTopology<N>;
  const CellBlockHost& b = N == 3 ? m.tri : m.quad;
  double dmax = 0.0;
  for (int a = 0; a < T::NA; ++a) {
    const int c = b.nodes[T::ac(a)], i = b.nodes[T::ai(a)], k = b.nodes[T::ak(a)];
    const double ux = s.x[i] - s.x[c], uy = s.y[i] - s.y[c], wx = s.x[k] - s.x[c], wy = s.y[k] - s.y[c];
    const double th = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy);
    dmax = std::max(dmax, std::abs(th - b.theta0[a]));
  }
  return dmax;
}

}  // namespace

TEST(Rupture, BondsRuptureAtEpsRAndStayRuptured) {
  const double eps_r = 3.6e-3;
  const HostModel m = model_of(one_triangle(), material(0.2, eps_r, 0.5));
  auto e = free_engine(m);
  // Uniform dilation: every bond at strain ε, no angle changes.
  Evaluated below = evaluate(*e, deformed(m, 1 + eps_r * (1 - 1e-6), 0, 0, 1 + eps_r * (1 - 1e-6)));
  EXPECT_EQ(below.mask, 0u);
  EXPECT_EQ(below.s.broken_bonds, 0);
  EXPECT_GT(below.s.strain_energy, 0.0);
  const double held = below.s.strain_energy;
  Evaluated above = evaluate(*e, deformed(m, 1 + eps_r * (1 + 1e-6), 0, 0, 1 + eps_r * (1 + 1e-6)));
  EXPECT_EQ(above.mask & 7u, 7u);
  EXPECT_EQ(above.s.broken_bonds, 3);
  EXPECT_EQ(above.s.broken_angles, 0);  // the angles died with their bonds; none ruptured by ε_θ
  EXPECT_EQ(above.s.strain_energy, 0.0);
  // The released energy is what the bonds held at rupture: ½ A (r − l0)² each.
  EXPECT_NEAR(above.s.rupture_energy, held, 1e-5 * held);
  // Unloaded: still ruptured, no force.
  Evaluated back = evaluate(*e, deformed(m, 1, 0, 0, 1));
  EXPECT_EQ(back.s.broken_bonds, 3);
  std::vector<double> fx, fy;
  StateSnapshot stretched = deformed(m, 1.001, 0, 0, 1.001);
  stretched.rupture_mask = e->current_state(0, 0).rupture_mask;
  e->set_state(stretched);
  e->compute_forces();
  e->node_forces(fx, fy);
  for (double f : fx) EXPECT_EQ(f, 0.0);
}

TEST(Rupture, OneBondRupturesAlone) {
  const double eps_r = 3.6e-3;
  const HostModel m = model_of(one_triangle(), material(0.2, eps_r, 0.5));
  auto e = free_engine(m);
  // Stretch along x only: the bond of largest x-extent, (0,1), strains most.
  const double l0 = m.tri.l0[0], dx = 1e-3;
  const double stretch_x = 1 + (eps_r * 1.0001) * l0 * l0 / (dx * dx);
  Evaluated r = evaluate(*e, deformed(m, stretch_x, 0, 0, 1));
  EXPECT_EQ(r.s.broken_bonds, 1);
  EXPECT_EQ(r.mask & 7u, 1u);
  // Its two angles (centres 0 and 1) are now inactive; the third (centre 2) still acts.
  StateSnapshot sheared = deformed(m, 1, 0.002, 0, 1);
  sheared.rupture_mask = e->current_state(0, 0).rupture_mask;
  e->set_state(sheared);
  EXPECT_GT(strain_energy(*e), 0.0);
}

TEST(Rupture, AnglesRuptureAtEpsThetaAndStayRuptured) {
  const double eps_theta = 3.06e-3;
  for (const Mesh& mesh : {one_triangle(), one_quad()}) {
    // Bonds never rupture here: only simple shear γ changes the angles.
    const HostModel m = model_of(mesh, material(0.2, 0.5, eps_theta));
    // Find γ* at which the largest angle change reaches ε_θ (bisection on the analytic angles).
    double lo = 0, hi = 0.05;
    for (int it = 0; it < 200; ++it) {
      const double g = 0.5 * (lo + hi);
      const double d = mesh.tri.empty() ? max_angle_change<4>(m, deformed(m, 1, g, 0, 1))
                                        : max_angle_change<3>(m, deformed(m, 1, g, 0, 1));
      (d > eps_theta ? hi : lo) = g;
    }
    auto e = free_engine(m);
    EXPECT_EQ(evaluate(*e, deformed(m, 1, lo * (1 - 1e-6), 0, 1)).s.broken_angles, 0);
    const Evaluated r = evaluate(*e, deformed(m, 1, hi * (1 + 1e-6), 0, 1));
    EXPECT_GE(r.s.broken_angles, 1);
    EXPECT_EQ(r.s.broken_bonds, 0);
    EXPECT_GT(r.s.rupture_energy, 0.0);
    const Evaluated back = evaluate(*e, deformed(m, 1, 0, 0, 1));
    EXPECT_EQ(back.s.broken_angles, r.s.broken_angles);
  }
}
