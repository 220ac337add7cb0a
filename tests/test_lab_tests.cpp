// Whole runs of the lab tests on small homogeneous specimens: the modulus is the same in
// tension and compression and converges with the mesh; the energy balance closes over a UCS.
#include <gtest/gtest.h>

#include "host/run.hpp"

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
