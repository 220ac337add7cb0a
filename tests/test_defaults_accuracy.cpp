// The defaults' accuracy, held to what docs/performance.md claims: the paper's granite UCS
// (cases/paper/ucs.toml) on the 40 × 20 mm specimen of bench_accuracy, at the case's own
// settings (mesh, platen velocity, safety factor, precision, damping), against the same case
// loaded 4x slower (0.05 m/s) at the same mesh. The page's "at the default mesh" rows measure
// the defaults against the slowest loading (0.0125 m/s) and show 0.05 m/s within 1 % of it, so
// 0.05 m/s stands in for the slow reference here at a tenth of its cost. If someone makes the
// defaults faster or coarser than the page says is safe, this test fails; rerun bench_accuracy
// and scripts/perf_page.py before widening the tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "host/case_file.hpp"
#include "host/run.hpp"

using namespace gbdvib;

namespace {

// The claims of docs/performance.md ("Run time against error", UCS and E, rows at the default
// mesh), read by scripts/perf_page.py from this file so that page and test say the same:
// measured +13.5 % (UCS) and -3.5 % (E) of the defaults against 0.05 m/s on the bench machine.
constexpr double kClaimedUcsErrorPct = 15.0;
constexpr double kClaimedModulusErrorPct = 5.0;
constexpr double kSlowVelocity = 0.05;  // m/s

CaseSpec ucs(const std::vector<std::string>& extra) {
  std::vector<std::string> sets = {"geometry.height_mm=40", "geometry.thickness_mm=20", "output.progress=false",
                                   "output.pictures=false", "output.snapshot_events=false"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/ucs.toml", sets);
}

}  // namespace

TEST(DefaultsAccuracy, UcsAndModulusAtTheDefaultsWithinTheClaimedError) {
  const CaseSpec quick = ucs({});
  ASSERT_GT(quick.platen_velocity, kSlowVelocity) << "the defaults are already as slow as the reference";
  const RunResult q = run_case(quick, RunOptions{});
  const RunResult r = run_case(ucs({"loading.platen_velocity_m_s=" + std::to_string(kSlowVelocity)}), RunOptions{});
  ASSERT_FALSE(q.blew_up) << q.diagnosis;
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  const double ucs_err = 100 * (q.peak_stress / r.peak_stress - 1);
  const double e_err = 100 * (q.youngs_modulus / r.youngs_modulus - 1);
  std::printf("defaults (mesh %g mm, v %g m/s, safety %g, damping %g): UCS %.2f MPa, E %.2f GPa; at v %g m/s: UCS "
              "%.2f MPa, E %.2f GPa; errors %+.2f %% (UCS), %+.2f %% (E)\n",
              quick.mesh_size * 1e3, quick.platen_velocity, quick.safety_factor, quick.damping, q.peak_stress * 1e-6,
              q.youngs_modulus * 1e-9, kSlowVelocity, r.peak_stress * 1e-6, r.youngs_modulus * 1e-9, ucs_err, e_err);
  EXPECT_LE(std::abs(ucs_err), kClaimedUcsErrorPct);
  EXPECT_LE(std::abs(e_err), kClaimedModulusErrorPct);
}
