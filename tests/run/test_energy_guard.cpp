// The energy guard (host/run/energy_guard.hpp) on accounts with a known fault, and the negative-λ
// hinge (kernels/cell_forces.hpp): a biotite specimen (μ 0.3, λ < 0) whose angles never rupture
// by ε_θ loses bonds through the whole post-peak branch; its energy balance must close.
#include <gtest/gtest.h>

#include "host/run/energy_guard.hpp"
#include "host/run/run.hpp"

using namespace gbdvib;

TEST(EnergyGuard, BalancedAccountsPass) {
  // W = U + K + D + R exactly, and within the band
  EXPECT_EQ(check_energy({10.0, 4.0, 1.0, 1.0, 3.0, 2.0}, 1e-6).fault, EnergyFault::none);
  EXPECT_EQ(check_energy({10.0, 4.0, 1.0, 1.0, 3.0, 2.4}, 1e-6).fault, EnergyFault::none);  // +4 %
  EXPECT_EQ(check_energy({10.0, 4.0, 1.0, 1.0, 3.0, 1.6}, 1e-6).fault, EnergyFault::none);  // −4 %
}

TEST(EnergyGuard, EachFaultIsNamed) {
  const EnergyVerdict created = check_energy({10.0, 4.0, 1.0, 2.0, 3.0, 2.0}, 1e-6);  // K_half +1
  EXPECT_EQ(created.fault, EnergyFault::created);
  EXPECT_DOUBLE_EQ(created.amount, 1.0);
  EXPECT_NE(created.text.find("energy created"), std::string::npos) << created.text;
  const EnergyVerdict destroyed = check_energy({10.0, 4.0, 1.0, 1.0, 3.0, 1.0}, 1e-6);  // 1 J/m gone
  EXPECT_EQ(destroyed.fault, EnergyFault::destroyed);
  EXPECT_DOUBLE_EQ(destroyed.amount, 1.0);
  EXPECT_DOUBLE_EQ(destroyed.fraction, 0.1);
  EXPECT_NE(destroyed.text.find("energy destroyed"), std::string::npos) << destroyed.text;
  const EnergyVerdict rupture = check_energy({10.0, 4.0, 1.0, 1.0, 3.0, -48.0}, 1e-6);
  EXPECT_EQ(rupture.fault, EnergyFault::negative_rupture);
  EXPECT_NE(rupture.text.find("rupture account R is negative"), std::string::npos) << rupture.text;
  // with angles of λ < 0 the same R is legitimate: its elements held negative energy
  EXPECT_EQ(check_energy({10.0, 4.0, 1.0, 1.0, 3.0, -48.0}, 1e-6, true).fault, EnergyFault::destroyed);
  EXPECT_EQ(check_energy({10.0, 4.0, 1.0, 1.0, 53.0, -48.0}, 1e-6, true).fault, EnergyFault::none);
  const EnergyVerdict damping = check_energy({10.0, 4.0, 1.0, 1.0, -3.0, 2.0}, 1e-6);
  EXPECT_EQ(damping.fault, EnergyFault::negative_dissipation);
}

TEST(EnergyGuard, BelowTheRoundOffFloorNothingIsAFault) {
  // the start of a run: W tiny, the residual below the specimen's round-off scale
  EXPECT_EQ(check_energy({1e-12, 0.0, 0.0, 0.0, 0.0, 0.0}, 1e-9).fault, EnergyFault::none);
  EXPECT_EQ(check_energy({1e-12, 0.0, 0.0, 0.0, 0.0, 0.0}, 1e-13).fault, EnergyFault::none);  // W < 1000 floors
  EXPECT_EQ(check_energy({1e-9, 0.0, 0.0, 0.0, 0.0, 0.0}, 1e-13).fault, EnergyFault::destroyed);
}

TEST(NegativeLambdaHinge, BiotiteWithUnbreakableAnglesKeepsItsBalance) {
  // Before the fix, an angle of λ < 0 acted on while its own two bonds held, after its cell's
  // third bond had ruptured: a two-bond hinge of negative stiffness that snapped. With ε_θ
  // large every such run blew up (balance error 43–268×).
  CaseSpec cs;
  cs.name = "biotite_hinge";
  cs.height = 0.020;
  cs.thickness = 0.010;
  cs.mesh_size = 0.5e-3;
  cs.test = TestKind::uniaxial_compression;
  cs.material.name = "biotite";
  cs.material.E = 7.11e9;
  cs.material.mu = 0.3;
  cs.material.eps_r = 4.1e-3;
  cs.material.eps_theta = 1.0;  // no angle ruptures: bonds alone fail
  cs.platen_velocity = 0.2;
  cs.ramp_time = 2e-5;
  cs.stop_post_peak_fraction = 0.3;
  cs.stop_strain = 0.03;
  cs.sample_every = 50;
  cs.progress = false;
  cs.pictures = false;
  const RunResult r = run_case(cs, RunOptions{});
  std::printf("biotite, eps_theta 1: peak %.3f MPa, %lld steps, stop: %s, balance error %.4f %%\n",
              r.peak_stress * 1e-6, r.steps, r.stop_reason.c_str(), 100 * r.balance_error);
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  ASSERT_FALSE(r.series.empty());
  EXPECT_GT(r.series.back().broken_bonds, 100) << "the specimen must have failed through its bonds";
  EXPECT_LT(r.balance_error, 0.01);
}
