// Checkpoint and restart: a run interrupted after step K and continued from its checkpoint
// ends in the same bits (state digest) and writes the same time series bytes as a run that was
// never stopped, for K before and after the first rupture; a checkpoint of another case is
// refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "common/held_bits.hpp"
#include "host/case/case_file.hpp"
#include "host/run/checkpoint.hpp"
#include "host/run/run.hpp"

using namespace gbdvib;
namespace fs = std::filesystem;

namespace {

const std::string kCases = std::string(GBDVIB_SOURCE_DIR) + "/cases/";

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// A small granite UCS (15 x 30 mm at 1 mm): ruptures start early.
CaseSpec small_granite(const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets{"geometry.height_mm=30", "geometry.thickness_mm=15", "mesh.size_mm=1",
                                "loading.platen_velocity_m_s=0.2", "output.progress=false", "output.sample_every=50",
                                "output.pictures=false", "output.snapshot_events=false", "stop.strain=0.012"};
  sets.insert(sets.end(), more.begin(), more.end());
  return load_case(kCases + "ucs_granite.toml", sets);
}

std::string dir(const std::string& name) {
  // One folder per process: ctest runs the tests of this file in parallel processes.
  const std::string d = ::testing::TempDir() + "gbdvib_restart_" + std::to_string(::getpid()) + "_" + name;
  fs::remove_all(d);
  return d;
}

// Interrupts a run of cs after step k and continues it from its checkpoint: the continued run's
// result, its time series' bytes in *series.
RunResult interrupted_and_continued(const CaseSpec& cs, long long k, const std::string& name, std::string* series) {
  RunOptions a;
  a.out_dir = dir(name);
  a.interrupt_at_step = k;
  EXPECT_NE(run_case(cs, a).interrupted_by, 0) << "not interrupted after step " << k;
  RunOptions b;
  b.out_dir = a.out_dir;
  b.restart = a.out_dir + "/checkpoint.h5";
  const RunResult c = run_case(cs, b);
  *series = slurp(b.out_dir + "/timeseries.csv");
  return c;
}

}  // namespace

class Restart : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const CaseSpec cs = small_granite();
    RunOptions opt;
    opt.out_dir = dir("reference");
    reference_ = new RunResult(run_case(cs, opt));
    reference_series_ = new std::string(slurp(opt.out_dir + "/timeseries.csv"));
    // The first sample with a ruptured bond: checkpoints go on either side of it.
    for (std::size_t k = 0; k < reference_->series.size(); ++k)
      if (reference_->series[k].broken_bonds + reference_->series[k].broken_angles > 0) {
        first_rupture_step_ = (long long)(k * 50);
        break;
      }
  }
  static void TearDownTestSuite() {
    delete reference_;
    delete reference_series_;
  }

  // Interrupt after step k, restart from the checkpoint, compare with the reference.
  void check_restart_at(long long k, const std::string& name) {
    const CaseSpec cs = small_granite();
    RunOptions a;
    a.out_dir = dir(name);
    a.interrupt_at_step = k;
    const RunResult first = run_case(cs, a);
    ASSERT_NE(first.interrupted_by, 0);
    ASSERT_EQ(first.steps, k);
    ASSERT_TRUE(fs::exists(a.out_dir + "/checkpoint.h5"));
    RunOptions b;
    b.out_dir = a.out_dir;
    b.restart = a.out_dir + "/checkpoint.h5";
    const RunResult second = run_case(cs, b);
    EXPECT_EQ(second.state_digest, reference_->state_digest);
    EXPECT_EQ(second.steps, reference_->steps);
    EXPECT_EQ(second.peak_stress, reference_->peak_stress);
    EXPECT_TRUE(slurp(b.out_dir + "/timeseries.csv") == *reference_series_) << "time series differ";
  }

  static RunResult* reference_;
  static std::string* reference_series_;
  static long long first_rupture_step_;
};
RunResult* Restart::reference_ = nullptr;
std::string* Restart::reference_series_ = nullptr;
long long Restart::first_rupture_step_ = -1;

TEST_F(Restart, ReferenceRupturesMidway) {
  ASSERT_GT(first_rupture_step_, 20);  // a checkpoint fits before it (the grazing interface bonds go early)
  ASSERT_LT(first_rupture_step_, reference_->steps - 1000);
}

TEST_F(Restart, BitwiseBeforeTheFirstRupture) { check_restart_at(first_rupture_step_ / 2 + 7, "before"); }

TEST_F(Restart, BitwiseAfterTheFirstRupture) {
  check_restart_at((first_rupture_step_ + reference_->steps) / 2 + 3, "after");
}

TEST_F(Restart, RefusesACheckpointOfAnotherCase) {
  RunOptions a;
  a.out_dir = dir("other");
  a.interrupt_at_step = 500;
  run_case(small_granite(), a);
  RunOptions b;
  b.out_dir = a.out_dir;
  b.restart = a.out_dir + "/checkpoint.h5";
  try {
    run_case(small_granite({"grains.seed=2"}), b);
    FAIL() << "a checkpoint of another microstructure was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another case"), std::string::npos) << e.what();
  }
  // The stop criteria and output settings may differ: a restart can run longer.
  EXPECT_NO_THROW(run_case(small_granite({"stop.strain=0.002"}), b));
}

// The SFUT through its release, failure and flight: a restart from after the release (a
// changed held mask and damping live in the checkpoint) ends in the same bits.
TEST(RestartSfut, BitwiseAfterTheRelease) {
  const CaseSpec cs = load_case(kCases + "paper/sfut.toml",
                                {"geometry.height_mm=60", "geometry.thickness_mm=30", "sfut.reference_ucs_MPa=40",
                                 "sfut.after_failure_time_s=5e-4", "output.progress=false", "output.sample_every=100",
                                 "output.pictures=false", "output.snapshot_events=false"});
  RunOptions ref;
  ref.out_dir = dir("sfut_reference");
  const RunResult r = run_case(cs, ref);
  ASSERT_TRUE(r.release.done);
  ASSERT_GT(r.steps, r.release.step + 2000);
  RunOptions a;
  a.out_dir = dir("sfut");
  a.interrupt_at_step = r.release.step + 1000 + 13;
  ASSERT_NE(run_case(cs, a).interrupted_by, 0);
  RunOptions b;
  b.out_dir = a.out_dir;
  b.restart = a.out_dir + "/checkpoint.h5";
  const RunResult c = run_case(cs, b);
  EXPECT_EQ(c.state_digest, r.state_digest);
  EXPECT_EQ(c.release.step, r.release.step);
  EXPECT_TRUE(slurp(b.out_dir + "/timeseries.csv") == slurp(ref.out_dir + "/timeseries.csv")) << "time series differ";
  // The release's cell accounts travel in the checkpoint: the account of what flies is the same.
  ASSERT_TRUE(r.flying);
  ASSERT_TRUE(c.flying);
  EXPECT_EQ(c.flying->pieces.size(), r.flying->pieces.size());
  EXPECT_EQ(c.flying->reach_at_release, r.flying->reach_at_release);
  EXPECT_TRUE(slurp(b.out_dir + "/fragments.csv") == slurp(ref.out_dir + "/fragments.csv")) << "fragments.csv differ";
}

// The retreating wall (sfut.release_speed_m_s): which nodes have left it lives in the
// checkpoint's held masks (the device clears a node's bits), its speed comes from the case
// again, so a restart from while the face is unloading ends in the same bits.
TEST(RestartSfut, BitwiseWhileTheWallRetreats) {
  const CaseSpec cs = load_case(kCases + "paper/sfut.toml",
                                {"geometry.height_mm=60", "geometry.thickness_mm=30", "sfut.reference_ucs_MPa=40",
                                 "sfut.release_speed_m_s=0.05", "sfut.after_failure_time_s=5e-4", "output.progress=false",
                                 "output.sample_every=100", "output.pictures=false", "output.snapshot_events=false"});
  RunOptions ref;
  ref.out_dir = dir("wall_reference");
  const RunResult r = run_case(cs, ref);
  ASSERT_TRUE(r.release.done);
  const long long k = r.release.step + (long long)(1e-4 / r.dt) + 13;  // 0.1 ms after the release
  ASSERT_GT(r.steps, k + 1000);
  RunOptions a;
  a.out_dir = dir("wall");
  a.interrupt_at_step = k;
  ASSERT_NE(run_case(cs, a).interrupted_by, 0);
  EngineCheckpoint e;
  LoopState ls;
  read_checkpoint(a.out_dir + "/checkpoint.h5", restart_digest(cs.resolved_toml), e, ls);
  int on_wall = 0;
  for (std::uint8_t m : e.held_mask) on_wall += (m & held_bits::x_wall) != 0;
  EXPECT_GT(on_wall, 0);  // the face is still unloading at the checkpoint
  RunOptions b;
  b.out_dir = a.out_dir;
  b.restart = a.out_dir + "/checkpoint.h5";
  const RunResult c = run_case(cs, b);
  EXPECT_EQ(c.state_digest, r.state_digest);
  EXPECT_TRUE(slurp(b.out_dir + "/timeseries.csv") == slurp(ref.out_dir + "/timeseries.csv")) << "time series differ";
}

// The approach (loading.approach_velocity_m_s): where it ended lives in the checkpoint, so a
// restart from while the platen slows down, and one from before it ends, end in the same bits.
TEST(RestartApproach, BitwiseBeforeAndWhileThePlatenSlows) {
  const CaseSpec cs = small_granite({"loading.approach_velocity_m_s=0.8", "loading.approach_stress_MPa=20",
                                     "loading.ramp_time_s=2e-5"});
  RunOptions ref;
  ref.out_dir = dir("approach_reference");
  const RunResult r = run_case(cs, ref);
  ASSERT_TRUE(r.approach.done);
  const long long slowing = r.approach.step + (long long)(1e-5 / r.dt) + 13;  // halfway down the ramp
  ASSERT_GT(r.steps, slowing + 1000);
  for (const long long k : {r.approach.step / 2 + 7, slowing}) {
    std::string series;
    const RunResult c = interrupted_and_continued(cs, k, "approach_" + std::to_string(k), &series);
    EXPECT_EQ(c.state_digest, r.state_digest) << "restart after step " << k;
    EXPECT_EQ(c.approach.step, r.approach.step);
    EXPECT_TRUE(series == slurp(ref.out_dir + "/timeseries.csv")) << "time series differ";
  }
}

// Confined compression with the hydrostatic stage: a restart from inside the stage (the top face
// free in y, its masks in the checkpoint) and from after it (the platen's masks back) ends in
// the same bits as the run never stopped.
TEST(RestartConfined, BitwiseInsideAndAfterTheHydrostaticStage) {
  const CaseSpec cs = small_granite({"loading.test=\"confined_compression\"", "loading.confining_pressure_MPa=20",
                                     "loading.confining_ramp_time_s=2e-4", "loading.confining_hold_time_s=1e-4",
                                     "loading.confining_stage=\"hydrostatic\"", "stop.strain=0.004"});
  RunOptions ref;
  ref.out_dir = dir("confined_reference");
  const RunResult r = run_case(cs, ref);
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  const long long stage_end = (long long)(3e-4 / r.dt);
  ASSERT_GT(r.steps, stage_end + 1000);
  for (const long long k : {stage_end / 2 + 7, stage_end + 501}) {
    std::string series;
    const RunResult c = interrupted_and_continued(cs, k, "confined_" + std::to_string(k), &series);
    EXPECT_EQ(c.state_digest, r.state_digest) << "restart after step " << k;
    EXPECT_TRUE(series == slurp(ref.out_dir + "/timeseries.csv")) << "time series differ";
  }
}
