// Time integration: undamped energy conservation, the Gershgorin bound against the true ω_max,
// and the blow-up guard at an unstable safety factor.
#include <gtest/gtest.h>

#include "host/run/run.hpp"
#include "host/model/stable_dt.hpp"
#include "tests/support/test_util.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;

namespace {

struct Drift {
  double secular;      // |mean E over the second half − mean E over the first half| / E(0)
  double fluctuation;  // max |E(t) − E(0)| / E(0)
};

// Undamped free vibration from a smooth, non-uniform initial strain of about `amp`.
Drift energy_drift(double mu, CellShape shape, long steps, double amp = 1e-4) {
  const Mesh mesh = mesh_rectangle(0.020, 0.010, 0.001, shape);
  const HostModel m = model_of(mesh, material(mu, 0.5, 0.5));
  const double dt = stable_dt(m, 0.9);
  auto e = free_engine(m, dt, 0.0);
  std::vector<double> x(m.num_nodes()), y(m.num_nodes());
  for (std::size_t n = 0; n < x.size(); ++n) {
    x[n] = m.x[n] + amp * m.x[n] * (1 + m.y[n] / 0.01);
    y[n] = m.y[n] + 0.5 * amp * std::sin(m.x[n] / 0.02 * M_PI) * 1e-3;
  }
  e->set_state(at_rest(m, x, y));
  std::vector<double> energy;
  for (long s = 0; s <= steps; ++s) {
    e->compute_forces();
    if (s % 10 == 0) {
      const Sample smp = e->advance_sampled(1.0);
      energy.push_back(smp.strain_energy + smp.kinetic_energy);
      EXPECT_EQ(smp.broken_bonds + smp.broken_angles, 0);
    } else {
      e->advance(1.0);
    }
  }
  // Halves, not tenths: the bounded part of leapfrog's energy error beats slowly (λ < 0 has
  // soft modes), and means over a tenth of the run see the beat as a drift (biotite on a
  // Delaunay mesh: 1.6e-5, 3.1e-6, 1.1e-5, 1.3e-5 over 1, 2, 4, 8 × 10⁴ steps: no growth).
  const double e0 = energy.front();
  const std::size_t k = energy.size() / 2;
  double first = 0, last = 0, fl = 0;
  for (std::size_t i = 0; i < k; ++i) {
    first += energy[i] / k;
    last += energy[energy.size() - 1 - i] / k;
  }
  for (double v : energy) fl = std::max(fl, std::abs(v - e0) / e0);
  return {std::abs(last - first) / e0, fl};
}

}  // namespace

// Drift: < 1e-5 over 10⁴ steps. The bounded fluctuation of leapfrog's energy about its
// shadow value grows with the strain amplitude (geometric nonlinearity): < 1e-4 at strain 1e-4.
void expect_conserved(double mu, CellShape shape) {
  const Drift d = energy_drift(mu, shape, 10000);
  std::printf("mu %.2f: secular drift %.3g, fluctuation %.3g (relative)\n", mu, d.secular, d.fluctuation);
  EXPECT_LT(d.secular, 1e-5);
  EXPECT_LT(d.fluctuation, 1e-4);
}

TEST(Dynamics, UndampedEnergyDriftTriangles) { expect_conserved(0.2, CellShape::triangle); }
// λ < 0 (μ 0.3): the bounded error beats slowly, so a 10⁴-step window reads it as a "drift" of
// ~1.4e-5 that does not grow: 1.6e-5, 3.1e-6, 1.1e-5, 1.3e-5 over 1, 2, 4 and 8 × 10⁴ steps on
// this Delaunay mesh. What a non-conservative force would do is grow: a linear drift makes the
// largest error over 4 × 10⁴ steps 4 × that over 10⁴; a bounded one leaves it about the same.
TEST(Dynamics, UndampedEnergyDriftBiotiteNegativeLambda) {
  const Drift d1 = energy_drift(0.3, CellShape::triangle, 10000);
  const Drift d4 = energy_drift(0.3, CellShape::triangle, 40000);
  std::printf("mu 0.30: over 1e4 steps drift %.3g, fluctuation %.3g; over 4e4 steps drift %.3g, fluctuation %.3g\n",
              d1.secular, d1.fluctuation, d4.secular, d4.fluctuation);
  EXPECT_LT(d1.secular, 2e-5);
  EXPECT_LT(d4.secular, 2e-5);
  EXPECT_LT(d1.fluctuation, 1e-4);
  EXPECT_LT(d4.fluctuation, 1.5 * d1.fluctuation) << "the energy error grows with the run: a drift";
}
TEST(Dynamics, UndampedEnergyDriftQuads) { expect_conserved(0.15, CellShape::quad); }

TEST(Dynamics, GershgorinBoundsTheTrueOmegaMax) {
  for (CellShape shape : {CellShape::triangle, CellShape::quad}) {
    for (double mu : {0.15, 0.3}) {
      const HostModel m = model_of(mesh_rectangle(0.010, 0.010, 0.001, shape), material(mu));
      const double wg = omega_max_gershgorin(m), wp = omega_max_power(m, 3000);
      EXPECT_GE(wg, wp * (1 - 1e-9)) << "mu " << mu;
      EXPECT_LT(wg, 2.0 * wp) << "mu " << mu << ": the bound is loose, steps needlessly small";
    }
  }
}

namespace {
CaseSpec small_ucs() {
  CaseSpec cs;
  cs.name = "small_ucs";
  cs.height = 0.020;
  cs.thickness = 0.010;
  cs.mesh_size = 0.001;
  cs.platens = Platens::smooth;
  cs.stop_strain = 0.004;
  cs.progress = false;
  return cs;
}
}  // namespace

TEST(Dynamics, BlowUpGuardCatchesSafetyFactor15) {
  CaseSpec cs = small_ucs();
  cs.safety_factor = 1.5;
  const RunResult r = run_case(cs, RunOptions{});
  ASSERT_TRUE(r.blew_up);
  EXPECT_NE(r.diagnosis.find("numerical blow-up at step"), std::string::npos);
  EXPECT_NE(r.diagnosis.find("safety_factor"), std::string::npos);
  EXPECT_NE(r.diagnosis.find("node"), std::string::npos);
}

TEST(Dynamics, SafetyFactor09RunsClean) {
  const RunResult r = run_case(small_ucs(), RunOptions{});
  EXPECT_FALSE(r.blew_up) << r.diagnosis;
  EXPECT_LT(r.balance_error, 0.01);
}
