// The defaults' accuracy, held to what docs/performance.md claims: the paper's granite UCS
// (cases/paper/ucs.toml) on the 40 × 20 mm specimen of the accuracy benches, at the case's own
// mesh, safety factor, precision and damping, loaded at 0.1 m/s (2.5 /s: the rate of the
// ensemble rows nearest above the case's own, 0.2 m/s on 100 mm = 2 /s; the loading error goes
// with v/H) against the same seed 4x slower. The page's ensemble over seeds measured this pair
// for 4 seeds and claims the largest |error| as the bound. If someone makes the case load
// faster than the rate the claim was measured at, or the loading error grows, this test fails;
// rerun bench_ensemble and scripts/perf_page.py before widening the tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "host/case/case_file.hpp"
#include "host/run/run.hpp"

using namespace gbdvib;

namespace {

// The claims of docs/performance.md (ensemble over seeds, the default mesh, 0.1 against 0.025
// m/s: the largest |error| of one seed), read by scripts/perf_page.py from this file so that
// page and test say the same.
constexpr double kClaimedUcsErrorPct = 9.0;      // % (measured at most 8.9 %, seeds 1-4: +2.3, +1.2, +3.7, +8.9)
constexpr double kClaimedModulusErrorPct = 1.5;  // % (measured at most 1.1 %: +1.1, +0.6, +0.8, +0.7)
constexpr double kQuickVelocity = 0.1, kSlowVelocity = 0.025;  // m/s on the 40 mm specimen
constexpr double kSpecimenHeight = 0.040;                       // m

CaseSpec ucs(double v) {
  return load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/ucs.toml",
                   // the readings the ensemble of docs/performance.md was measured with (the
                   // defaults became "tributary" and "layer" after it; the ensemble is to be
                   // rerun), and its loading without a ramp
                   {"grain_boundary.contact_area=\"boundary\"", "grain_boundary.stiffness=\"cell\"",
                    "loading.ramp_time_s=0",
                    "geometry.height_mm=40", "geometry.thickness_mm=20", "output.progress=false",
                    "output.pictures=false", "output.snapshot_events=false",
                    "loading.platen_velocity_m_s=" + std::to_string(v)});
}

}  // namespace

TEST(DefaultsAccuracy, UcsAndModulusAtTheDefaultsWithinTheClaimedError) {
  const CaseSpec paper = load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/ucs.toml", {});
  const double rate = paper.platen_velocity / paper.height, measured = kQuickVelocity / kSpecimenHeight;  // 1/s
  ASSERT_LE(rate, measured * (1 + 1e-12)) << "cases/paper/ucs.toml loads at " << rate << " /s, faster than the "
                                          << measured << " /s the page's claim was measured at: rerun bench_ensemble";
  const CaseSpec quick = ucs(kQuickVelocity);
  const RunResult q = run_case(quick, RunOptions{});
  const RunResult r = run_case(ucs(kSlowVelocity), RunOptions{});
  ASSERT_FALSE(q.blew_up) << q.diagnosis;
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  const double ucs_err = 100 * (q.peak_stress / r.peak_stress - 1);
  const double e_err = 100 * (q.youngs_modulus / r.youngs_modulus - 1);
  std::printf("defaults (mesh %g mm, safety %g, damping %g; the case loads at %g /s): at %g m/s UCS %.2f MPa, E %.2f "
              "GPa; at %g m/s UCS %.2f MPa, E %.2f GPa; errors %+.2f %% (UCS), %+.2f %% (E)\n",
              quick.mesh_size * 1e3, quick.safety_factor, quick.damping, rate, kQuickVelocity, q.peak_stress * 1e-6,
              q.youngs_modulus * 1e-9, kSlowVelocity, r.peak_stress * 1e-6, r.youngs_modulus * 1e-9, ucs_err, e_err);
  EXPECT_LE(std::abs(ucs_err), kClaimedUcsErrorPct);
  EXPECT_LE(std::abs(e_err), kClaimedModulusErrorPct);
}
