// The bond and angle forces are minus the gradient of the SW-DVIB energy (finite differences),
// and rigid motions carry no force and no energy.
#include <gtest/gtest.h>

#include "tests/support/test_util.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;

namespace {

struct Case {
  CellShape shape;
  double mu;
};

// −∂U/∂x by central differences on a set of nodes, against the kernel's forces.
double fd_relative_error(const Case& c) {
  const Mesh mesh = mesh_rectangle(0.010, 0.008, 0.0025, c.shape);
  // No rupture in this test: thresholds far above the perturbation's strains.
  const HostModel m = model_of(mesh, material(c.mu, 0.9, 0.9));
  const StateSnapshot s0 = perturbed(m, 0.04 * 0.0025, 7);
  auto e = free_engine(m);
  e->set_state(s0);
  e->compute_forces();
  std::vector<double> fx, fy;
  e->node_forces(fx, fy);
  double fmax = 0.0;
  for (std::size_t n = 0; n < fx.size(); ++n) fmax = std::max({fmax, std::abs(fx[n]), std::abs(fy[n])});
  const double h = 1e-7 * 0.0025;
  double err = 0.0;
  for (std::size_t n = 0; n < m.num_nodes(); n += 3) {
    for (int comp = 0; comp < 2; ++comp) {
      StateSnapshot sp = s0, sm = s0;
      (comp ? sp.y : sp.x)[n] += h;
      (comp ? sm.y : sm.x)[n] -= h;
      e->set_state(sp);
      const double up = strain_energy(*e);
      e->set_state(sm);
      const double um = strain_energy(*e);
      const double fd = -(up - um) / (2 * h);
      err = std::max(err, std::abs(fd - (comp ? fy : fx)[n]) / fmax);
    }
  }
  return err;
}

}  // namespace

TEST(Forces, GradientTrianglesMu015) { EXPECT_LT(fd_relative_error({CellShape::triangle, 0.15}), 1e-6); }
TEST(Forces, GradientTrianglesMu030NegativeLambda) {
  EXPECT_LT(fd_relative_error({CellShape::triangle, 0.3}), 1e-6);
}
TEST(Forces, GradientQuadsMu015) { EXPECT_LT(fd_relative_error({CellShape::quad, 0.15}), 1e-6); }
TEST(Forces, GradientQuadsMu030NegativeLambda) { EXPECT_LT(fd_relative_error({CellShape::quad, 0.3}), 1e-6); }

TEST(Forces, NegativeLambdaForBiotite) {
  // μ > 0.25 makes λ negative (docs/model.md, "Bond cells"): the angle term softens.
  EXPECT_LT(angle_lambda(material(0.3), 1e-6, 3), 0.0);
  EXPECT_GT(angle_lambda(material(0.15), 1e-6, 3), 0.0);
  EXPECT_EQ(angle_lambda(material(0.25), 1e-6, 3), 0.0);
}

class RigidMotion : public ::testing::TestWithParam<std::tuple<CellShape, double>> {};

TEST_P(RigidMotion, NoForceNoEnergy) {
  const auto [shape, degrees] = GetParam();
  const Mesh mesh = mesh_rectangle(0.010, 0.008, 0.0025, shape);
  const HostModel m = model_of(mesh, material(0.3));
  const double a = degrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  std::vector<double> x(m.num_nodes()), y(m.num_nodes());
  for (std::size_t n = 0; n < x.size(); ++n) {  // rotate about a far point, then translate
    const double px = m.x[n] - 0.05, py = m.y[n] + 0.02;
    x[n] = c * px - s * py + 0.3;
    y[n] = s * px + c * py - 0.7;
  }
  auto e = free_engine(m);
  e->set_state(at_rest(m, x, y));
  e->compute_forces();
  std::vector<double> fx, fy;
  e->node_forces(fx, fy);
  // Scale: the force of one bond at a strain of 1e-3.
  const double f_ref = m.tri.ncell ? m.tri.A[0] * m.tri.l0[0] * 1e-3 : m.quad.A[0] * m.quad.l0[0] * 1e-3;
  for (std::size_t n = 0; n < fx.size(); ++n) {
    EXPECT_LT(std::abs(fx[n]), 1e-8 * f_ref) << "node " << n;
    EXPECT_LT(std::abs(fy[n]), 1e-8 * f_ref) << "node " << n;
  }
  // Energy scale: the whole specimen at a strain of 1e-3.
  const double u_ref = 0.5 * 8.45e9 * 1e-6 * 0.010 * 0.008;
  EXPECT_LT(std::abs(strain_energy(*e)), 1e-12 * u_ref);
  // Nothing ruptured: rigid motion changes no bond length and no angle.
  e->compute_forces();
  const Sample smp = e->advance_sampled(1.0);
  EXPECT_EQ(smp.broken_bonds, 0);
  EXPECT_EQ(smp.broken_angles, 0);
}

INSTANTIATE_TEST_SUITE_P(Rotations, RigidMotion,
                         ::testing::Combine(::testing::Values(CellShape::triangle, CellShape::quad),
                                            ::testing::Values(0.0, 1.0, 30.0, 90.0)));
