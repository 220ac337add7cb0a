// Whole runs of the lab tests on small homogeneous specimens: the modulus is the same in
// tension and compression and converges with the mesh; the energy balance closes over a UCS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "host/run/run.hpp"

using namespace gbdvib;

namespace {

CaseSpec specimen(TestKind test, double size, double stop_strain) {
  CaseSpec cs;
  cs.name = "lab";
  cs.height = 0.040;
  cs.thickness = 0.020;
  cs.mesh_size = size;
  cs.test = test;
  cs.platens = Platens::smooth;
  cs.stop_strain = stop_strain;
  cs.sample_every = 50;
  cs.progress = false;
  return cs;
}

}  // namespace

TEST(LabTests, ModulusTensionEqualsCompression) {
  // Elastic range only (strain 1e-3 < ε_r): the same linear stiffness both ways.
  const RunResult c = run_case(specimen(TestKind::uniaxial_compression, 0.001, 1e-3), RunOptions{});
  const RunResult t = run_case(specimen(TestKind::direct_tension, 0.001, 1e-3), RunOptions{});
  ASSERT_GT(c.youngs_modulus, 0.0);
  std::printf("E compression %.4f GPa, E tension %.4f GPa, ratio %.5f\n", c.youngs_modulus * 1e-9,
              t.youngs_modulus * 1e-9, t.youngs_modulus / c.youngs_modulus);
  EXPECT_NEAR(t.youngs_modulus / c.youngs_modulus, 1.0, 0.01)
      << "E compression " << c.youngs_modulus * 1e-9 << " GPa, tension " << t.youngs_modulus * 1e-9 << " GPa";
  EXPECT_EQ(c.series.back().broken_bonds + t.series.back().broken_bonds, 0);
}

TEST(LabTests, ModulusConvergesWithMesh) {
  const RunResult coarse = run_case(specimen(TestKind::uniaxial_compression, 0.001, 1e-3), RunOptions{});
  const RunResult fine = run_case(specimen(TestKind::uniaxial_compression, 0.0005, 1e-3), RunOptions{});
  std::printf("E at 1 mm %.4f GPa (%zu cells), at 0.5 mm %.4f GPa (%zu cells), ratio %.5f\n",
              coarse.youngs_modulus * 1e-9, coarse.cells, fine.youngs_modulus * 1e-9, fine.cells,
              fine.youngs_modulus / coarse.youngs_modulus);
  EXPECT_NEAR(fine.youngs_modulus / coarse.youngs_modulus, 1.0, 0.03)
      << "E at 1 mm " << coarse.youngs_modulus * 1e-9 << " GPa, at 0.5 mm " << fine.youngs_modulus * 1e-9 << " GPa";
}

TEST(LabTests, EnergyBalanceClosesOverAWholeUcsRun) {
  CaseSpec cs = specimen(TestKind::uniaxial_compression, 0.001, 0.02);
  cs.stop_post_peak_fraction = 0.5;
  const RunResult r = run_case(cs, RunOptions{});
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  EXPECT_EQ(r.stop_reason, "stress fell below stop.post_peak_fraction of the peak");
  const SeriesRow& end = r.series.back();
  EXPECT_GT(end.broken_bonds, 0);
  EXPECT_GT(end.R, 0.0);
  // work = strain + kinetic + damping + rupture, within 1 % of the work, at every sample
  for (const SeriesRow& row : r.series)
    EXPECT_LT(std::abs(row.W - (row.U + row.K + row.D + row.R)), 0.01 * end.W) << "t " << row.time;
  std::printf("UCS %.3f MPa at strain %.5f; W %.4g J/m, U %.4g, K %.4g, D %.4g, R %.4g; balance error %.3g %%\n",
              r.peak_stress * 1e-6, r.strain_at_peak, end.W, end.U, end.K, end.D, end.R, 100 * r.balance_error);
  EXPECT_LT(r.balance_error, 0.01);
}

TEST(LabTests, FloatPrecisionModulusCloseToDouble) {
  CaseSpec cs = specimen(TestKind::uniaxial_compression, 0.001, 1e-3);
  const RunResult d = run_case(cs, RunOptions{});
  cs.precision = Precision::f32;
  const RunResult f = run_case(cs, RunOptions{});
  std::printf("E double %.6f GPa, float %.6f GPa\n", d.youngs_modulus * 1e-9, f.youngs_modulus * 1e-9);
  // float rounds the bond stretch r − l0 (≈ 1e-3 l0) to about 1e-4 of itself: measured 0.1 %
  EXPECT_NEAR(f.youngs_modulus / d.youngs_modulus, 1.0, 5e-3);
}

namespace {
// The largest |σ − E ε| over the first `window` seconds of a run: the start-up wave on top of
// the quasi-static line, E the run's own fitted modulus (Pa).
double startup_wave(const RunResult& r, double window) {
  double dev = 0.0;
  for (const SeriesRow& row : r.series)
    if (row.time <= window) dev = std::max(dev, std::abs(row.stress - r.youngs_modulus * std::abs(row.strain)));
  return dev;
}
}  // namespace

TEST(LabTests, PlatenRampKeepsTheStartUpWaveSmall) {
  // A sudden platen start sends a wave of about ρ c v; ramped over many transits of the
  // specimen it is gone. 40 mm feldspar (c ≈ 2.3 km/s with the paper's formulas: 17 μs a
  // transit) pulled at 0.05 m/s, elastic range only; ramped over 0.1 ms (6 transits).
  // Measured on the calibrated granite (docs/model.md): 5.2 % of σ_t without, 0.6 % with 0.2 ms.
  CaseSpec cs = specimen(TestKind::direct_tension, 0.001, 2e-4);
  cs.platen_velocity = 0.05;
  cs.sample_every = 5;
  const RunResult sudden = run_case(cs, RunOptions{});
  cs.ramp_time = 1e-4;
  const RunResult ramped = run_case(cs, RunOptions{});
  const double a = startup_wave(sudden, 1e-4), b = startup_wave(ramped, 1e-4);
  const double rho_c_v = 2600.0 * std::sqrt(sudden.youngs_modulus / 2600.0) * 0.05;  // Pa
  std::printf("start-up wave: sudden %.4f MPa (rho c v %.4f MPa), ramped %.4f MPa; E %.3f / %.3f GPa\n", a * 1e-6,
              rho_c_v * 1e-6, b * 1e-6, sudden.youngs_modulus * 1e-9, ramped.youngs_modulus * 1e-9);
  EXPECT_GT(a, 0.3 * rho_c_v) << "a sudden start must show its wave";
  EXPECT_LT(b, 0.25 * a) << "the ramp must take most of it away";
  // the wave spoils the modulus fit of a sudden start (measured 8 % low here); ramped, tension
  // and compression of the same specimen agree
  cs.test = TestKind::uniaxial_compression;
  const RunResult compressed = run_case(cs, RunOptions{});
  std::printf("E: tension sudden %.3f GPa, ramped %.3f GPa, compression ramped %.3f GPa\n", sudden.youngs_modulus * 1e-9,
              ramped.youngs_modulus * 1e-9, compressed.youngs_modulus * 1e-9);
  EXPECT_NEAR(ramped.youngs_modulus / compressed.youngs_modulus, 1.0, 0.015);
}
