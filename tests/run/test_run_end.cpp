// The step a run ends at: stop.steps = S runs exactly S steps, stop.time_s ends at the first
// step at or past the limit, and an end criterion seen in a sample ends at the next step; in
// every case the last time-series row, summary.json and final_state.h5 describe that step.
#include <gtest/gtest.h>

#include <regex>

#include "host/case/case_file.hpp"
#include "host/run/run.hpp"
#include "host/io/state_file.hpp"
#include "tests/support/temp_dir.hpp"

using namespace gbdvib;
using gbdvib::testing::TempDir;

namespace {

const std::string kCase = std::string(GBDVIB_SOURCE_DIR) + "/cases/ucs_homogeneous.toml";

RunResult run(const std::vector<std::string>& more, const TempDir& d) {
  std::vector<std::string> sets{"geometry.height_mm=20", "geometry.thickness_mm=10", "mesh.size_mm=1",
                                "output.progress=false", "output.pictures=false", "output.sample_every=7"};
  sets.insert(sets.end(), more.begin(), more.end());
  RunOptions opt;
  opt.out_dir = d.path.string();
  return run_case(load_case(kCase, sets), opt);
}

// A number of summary.json's top level ("steps", "simulated_time_s").
double summary_number(const TempDir& d, const std::string& key) {
  const std::string s = gbdvib::testing::read(d.path / "summary.json");
  std::smatch m;
  if (!std::regex_search(s, m, std::regex("\n  \"" + key + "\": ([-+0-9.eE]+)"))) return -1;
  return std::stod(m[1]);
}

// The last row's time (s) of timeseries.csv.
double last_row_time(const TempDir& d) {
  std::string s = gbdvib::testing::read(d.path / "timeseries.csv");
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return std::stod(s.substr(s.rfind('\n') + 1));
}

void expect_one_step(const RunResult& r, const TempDir& d, long long steps) {
  EXPECT_EQ(r.steps, steps);
  EXPECT_EQ(summary_number(d, "steps"), double(steps));
  const StateSnapshot fin = read_state(d / "final_state.h5");
  EXPECT_EQ(fin.step, steps);
  ASSERT_FALSE(r.series.empty());
  EXPECT_DOUBLE_EQ(r.series.back().time, fin.time);
  EXPECT_NEAR(fin.time, double(steps) * r.dt, 1e-9 * fin.time);
  EXPECT_NEAR(summary_number(d, "simulated_time_s"), fin.time, 1e-8 * fin.time);
  EXPECT_NEAR(last_row_time(d), fin.time, 1e-8 * fin.time);
}

}  // namespace

TEST(RunEnd, StepLimitRunsExactlyThatManySteps) {
  TempDir d("run_end_steps");
  const RunResult r = run({"stop.steps=10"}, d);
  EXPECT_EQ(r.stop_reason, "step limit (stop.steps)");
  expect_one_step(r, d, 10);
}

TEST(RunEnd, TimeLimitEndsAtTheFirstStepPastIt) {
  TempDir d("run_end_time");
  const RunResult probe = run({"stop.steps=1"}, d);
  const double dt = probe.dt;
  const RunResult r = run({"stop.time_s=" + std::to_string(12.5 * dt)}, d);
  EXPECT_EQ(r.stop_reason, "time limit (stop.time_s)");
  expect_one_step(r, d, 13);
}

TEST(RunEnd, StrainLimitEndsOneStepAfterTheSampleThatSawIt) {
  TempDir d("run_end_strain");
  const RunResult r = run({"stop.strain=0.0002"}, d);
  EXPECT_EQ(r.stop_reason, "strain limit (stop.strain)");
  ASSERT_GE(r.series.size(), 2u);
  expect_one_step(r, d, r.steps);
  // The sample that saw the strain is the row before the last, one step earlier.
  const SeriesRow& seen = r.series[r.series.size() - 2];
  EXPECT_GE(seen.strain, 2e-4);
  EXPECT_NEAR(seen.time, double(r.steps - 1) * r.dt, 1e-9 * seen.time);
}
