// The defaults' accuracy, held to what docs/performance.md claims: the paper's granite UCS
// (cases/paper/ucs.toml) on the 40 × 20 mm specimen of the accuracy benches, at the case's own
// mesh, safety factor, precision and damping and at the case's own strain rate (its platen
// velocity scaled from its 100 mm height to 40 mm: the loading error goes with v/H), against
// the same case loaded 4x slower. The page's ensemble over seeds measures the loading error at
// the default mesh between 0.2 and 0.05 m/s on this specimen (a strain rate of 5 /s, faster
// than the case's 2 /s) and claims its largest value over the seeds as the bound. If someone
// makes the defaults faster or coarser than the page says is safe, this test fails; rerun
// bench_ensemble and scripts/perf_page.py before widening the tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "host/case_file.hpp"
#include "host/run.hpp"

using namespace gbdvib;

namespace {

// The claims of docs/performance.md (ensemble over seeds, the default mesh, 0.2 against 0.05
// m/s, the largest |error| of one seed), read by scripts/perf_page.py from this file so that
// page and test say the same.
constexpr double kClaimedUcsErrorPct = 20.0;  // %
constexpr double kClaimedModulusErrorPct = 5.0;   // %
constexpr double kMeasuredStrainRate = 0.2 / 0.040;  // 1/s: the fastest rate the claim was measured at
constexpr double kSpecimenHeight = 0.040;            // m

CaseSpec ucs(const std::vector<std::string>& extra) {
  std::vector<std::string> sets = {"geometry.height_mm=40", "geometry.thickness_mm=20", "output.progress=false",
                                   "output.pictures=false", "output.snapshot_events=false"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/ucs.toml", sets);
}

}  // namespace

TEST(DefaultsAccuracy, UcsAndModulusAtTheDefaultsWithinTheClaimedError) {
  const CaseSpec paper = load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/ucs.toml", {});
  const double rate = paper.platen_velocity / paper.height;  // 1/s
  ASSERT_LE(rate, kMeasuredStrainRate * (1 + 1e-12))
      << "cases/paper/ucs.toml loads at " << rate << " /s, faster than the " << kMeasuredStrainRate
      << " /s the page's claim was measured at: rerun bench_ensemble";
  const double v_quick = rate * kSpecimenHeight, v_slow = v_quick / 4;  // m/s
  auto vset = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "loading.platen_velocity_m_s=%.17g", v);
    return std::string(b);
  };
  const CaseSpec quick = ucs({vset(v_quick)});
  const RunResult q = run_case(quick, RunOptions{});
  const RunResult r = run_case(ucs({vset(v_slow)}), RunOptions{});
  ASSERT_FALSE(q.blew_up) << q.diagnosis;
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  const double ucs_err = 100 * (q.peak_stress / r.peak_stress - 1);
  const double e_err = 100 * (q.youngs_modulus / r.youngs_modulus - 1);
  std::printf("defaults (mesh %g mm, strain rate %g /s = %g m/s here, safety %g, damping %g): UCS %.2f MPa, E %.2f "
              "GPa; at %g m/s: UCS %.2f MPa, E %.2f GPa; errors %+.2f %% (UCS), %+.2f %% (E)\n",
              quick.mesh_size * 1e3, rate, v_quick, quick.safety_factor, quick.damping, q.peak_stress * 1e-6,
              q.youngs_modulus * 1e-9, v_slow, r.peak_stress * 1e-6, r.youngs_modulus * 1e-9, ucs_err, e_err);
  EXPECT_LE(std::abs(ucs_err), kClaimedUcsErrorPct);
  EXPECT_LE(std::abs(e_err), kClaimedModulusErrorPct);
}
