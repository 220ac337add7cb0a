// The crack faces of ruptured bonds through the engine: repulsion when closed, a shear spring
// capped by Coulomb friction, positive friction work. The laws alone: tests/kernels/.
#include <gtest/gtest.h>

#include <cmath>

#include "common/cell_layout.hpp"
#include "tests/support/test_util.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;

namespace {
Mesh one_triangle() {
  Mesh m;
  m.x = {0.0, 1e-3, 0.3e-3};
  m.y = {0.0, 0.0, 0.9e-3};
  m.tri = {0, 1, 2};
  return m;
}
}  // namespace

TEST(CrackFace, RupturedCellPushedClosedRepels) {
  const HostModel m = model_of(one_triangle(), material(0.2));
  auto e = free_engine(m, 1e-9);
  std::vector<double> x(3), y(3);
  for (int n = 0; n < 3; ++n) {  // uniform contraction by 1e-3 about the centroid
    x[n] = m.x[n] - 1e-3 * (m.x[n] - 0.433e-3);
    y[n] = m.y[n] - 1e-3 * (m.y[n] - 0.3e-3);
  }
  StateSnapshot st = at_rest(m, x, y);
  st.rupture_mask = {7u};  // all three bonds ruptured: only crack faces act
  e->set_state(st);
  ASSERT_TRUE(e->crack_faces_active());
  e->compute_forces();
  std::vector<double> fx, fy;
  e->node_forces(fx, fy);
  // analytic: each bond pushes its ends apart with A (l0 − r) along the bond
  std::vector<double> ax(3, 0.0), ay(3, 0.0);
  for (int b = 0; b < 3; ++b) {
    const int i = CellTopology<3>::bi(b), j = CellTopology<3>::bj(b);
    const double dx = x[j] - x[i], dy = y[j] - y[i], r = std::hypot(dx, dy);
    const double f = m.tri.A[b] * (r - m.tri.l0[b]) / r;
    ax[i] += f * dx; ay[i] += f * dy; ax[j] -= f * dx; ay[j] -= f * dy;
  }
  for (int n = 0; n < 3; ++n) {
    EXPECT_NEAR(fx[n], ax[n], 1e-9 * std::abs(ax[0]));
    EXPECT_NEAR(fy[n], ay[n], 1e-9 * std::abs(ax[0]));
  }
  // node 0 is pushed away from the others (−x, −y quadrant)
  EXPECT_LT(fx[0], 0.0);
  EXPECT_LT(fy[0], 0.0);
}

TEST(CrackFace, SlidingUnderNormalLoadCappedByFriction) {
  const HostModel m = model_of(one_triangle(), material(0.2));
  const double dt = 1e-8;
  EngineOptions o;
  o.dt = dt;
  o.contact.k_s = 1e13;  // stiff enough that the friction cap is reached within ~100 increments
  auto e = make_engine(m, Constraints{}, o);
  std::vector<double> x = m.x, y = m.y;
  x[1] -= 1e-6;  // bond 0 (nodes 0–1, along x) closed by 1e-6 m
  StateSnapshot st = at_rest(m, x, y);
  st.rupture_mask = {1u};  // bond 0 ruptured
  st.vy[1] = 2.0;    // node 1 slides along +y, tangential to bond 0
  const double l0 = m.tri.l0[0], r = l0 - 1e-6;
  const double fn = m.tri.A[0] * (r - l0);
  const double tan_phi = std::tan(28.0 * M_PI / 180.0);
  const double ks = o.contact.k_s * m.tri.Ac[0];
  double fs = 0.0;
  for (int k = 1; k <= 300; ++k) {
    StateSnapshot now = e->current_state(0, 0);
    st.shear_force = now.shear_force;
    e->set_state(st);  // same positions, same velocities: one more sliding increment each time
    e->compute_forces();
    fs = e->current_state(0, 0).shear_force[0];
    const double expect = std::min(ks * 2.0 * dt * k, tan_phi * std::abs(fn));
    ASSERT_NEAR(fs, expect, 1e-9 * tan_phi * std::abs(fn)) << "increment " << k;
  }
  EXPECT_NEAR(fs, tan_phi * std::abs(fn), 1e-9 * std::abs(fn));
  e->compute_forces();
  EXPECT_GT(e->advance_sampled(1.0).friction_dissipation, 0.0);
}
