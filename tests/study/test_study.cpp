// Parameter studies: plan expansion (grid, zip, labels), validation errors before any run, a
// tiny grain study end to end (tables, mean and standard deviation, resume, rerun of a changed
// case), a recorded blow-up, and the Hoek–Brown fit over the confining pressure.
#include <gtest/gtest.h>

#include <csignal>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "host/case/case_file.hpp"
#include "host/case/text_file.hpp"
#include "host/study/study.hpp"
#include "host/version.hpp"
#include "tests/study/study_test_util.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace gbdvib;

namespace {

using namespace gbdvib::study_test;
using gbdvib::testing::read;
using gbdvib::testing::write;

// ---- plan expansion ----

TEST(StudyPlan, GridIsTheCartesianProductLastParameterFastest) {
  const StudyPlan p = plan_of("grid", kHomogeneous, R"(
[study]
name = "g"
base = "base.toml"
set = ["stop.steps=100"]
[[study.parameter]]
key = "geometry.height_mm"
values = [20.0, 24, 30.5]
[[study.parameter]]
key = "mesh.element"
values = ["triangle", "quad"]
)");
  EXPECT_EQ(p.name, "g");
  EXPECT_EQ(labels(p), (std::vector<std::string>{"height_mm=20_element=triangle", "height_mm=20_element=quad",
                                                 "height_mm=24_element=triangle", "height_mm=24_element=quad",
                                                 "height_mm=30.5_element=triangle", "height_mm=30.5_element=quad"}));
  EXPECT_EQ(p.combination_labels.size(), 6u);
  EXPECT_EQ(p.runs[3].sets,
            (std::vector<std::string>{"stop.steps=100", "geometry.height_mm=24", "mesh.element=\"quad\""}));
  EXPECT_EQ(p.runs[3].cs.height, 0.024);
  EXPECT_EQ(p.runs[3].cs.shape, CellShape::quad);
  EXPECT_EQ(p.runs[3].cs.stop_steps, 100);
  EXPECT_EQ(p.runs[3].seed, "");  // homogeneous: no seed
  EXPECT_EQ(p.runs[4].cs.height, 0.0305);
  // Every run's case differs, and so does its digest.
  for (std::size_t i = 1; i < p.runs.size(); ++i) EXPECT_NE(p.runs[i].digest, p.runs[i - 1].digest);
  EXPECT_EQ(p.runs[0].digest, case_digest(load_case((temp_dir() / "grid" / "base.toml").string(), p.runs[0].sets)));
}

// A plan past 10000 runs is refused before any run's case is read (a 1e5-run study
// took minutes and gigabytes to validate: tests/fuzz/study/too_many_runs.toml); a zip counts its
// first parameter's values.
TEST(StudyPlan, MoreThanTenThousandRunsIsRefused) {
  const auto values = [](int n, int from) {
    std::string v = "[";
    for (int i = 0; i < n; ++i) v += (i ? ", " : "") + std::to_string(from + i);
    return v + "]";
  };
  const auto study = [&](int a, int b, const std::string& mode) {
    return "[study]\nbase = \"base.toml\"\nmode = \"" + mode + "\"\n[[study.parameter]]\nkey = \"stop.steps\"\nvalues = " +
           values(a, 1) + "\n[[study.parameter]]\nkey = \"output.sample_every\"\nvalues = " + values(b, 1) + "\n";
  };
  expect_one(study(101, 100, "grid"),
             {"study.toml: study: more than 10000 runs (101 stop.steps x 100 output.sample_every values): at most "
              "10000 in one study"});
  EXPECT_EQ(plan_of("limit_zip", kHomogeneous, study(200, 200, "zip")).runs.size(), 200u);  // zipped: 200
}

TEST(StudyPlan, ZipTakesTheIthValuesTogetherWithLabels) {
  const StudyPlan p = plan_of("zip", kHomogeneous, R"(
[study]
base = "base.toml"
mode = "zip"
[[study.parameter]]
key = "geometry.height_mm"
values = [20.0, 30.0]
labels = ["short", "tall"]
[[study.parameter]]
key = "loading.platen_velocity_m_s"
values = [0.05, 0.1]
)");
  EXPECT_EQ(p.name, "study");  // the study file's stem
  EXPECT_EQ(labels(p), (std::vector<std::string>{"short_platen_velocity_m_s=0.05", "tall_platen_velocity_m_s=0.1"}));
  EXPECT_EQ(p.runs[1].cs.height, 0.03);
  EXPECT_EQ(p.runs[1].cs.platen_velocity, 0.1);
}

TEST(StudyPlan, SeedsAreTheInnerLoopAndNameTheRuns) {
  const StudyPlan p = plan_of("seeds", granite(100), R"(
[study]
base = "base.toml"
seeds = [7, 3]
[[study.parameter]]
key = "grains.mean_size_mm"
values = [3.0, 4.0]
labels = ["fine", "coarse"]
)");
  EXPECT_EQ(labels(p), (std::vector<std::string>{"fine_seed=7", "fine_seed=3", "coarse_seed=7", "coarse_seed=3"}));
  EXPECT_EQ(p.combination_labels, (std::vector<std::string>{"fine", "coarse"}));
  EXPECT_EQ(p.runs[1].cs.grains.seed, 3u);
  EXPECT_EQ(p.runs[1].seed, "3");
  EXPECT_EQ(p.runs[1].combination, 0u);
  EXPECT_EQ(p.runs[2].cs.grains.mean_size, 0.004);
}

TEST(StudyPlan, EqualShortKeysKeepTheWholeKey) {
  const StudyPlan p = plan_of("short", granite(100), R"(
[study]
base = "base.toml"
mode = "zip"
[[study.parameter]]
key = "minerals.quartz.E_GPa"
values = [20.0]
[[study.parameter]]
key = "minerals.biotite.E_GPa"
values = [7.5]
)");
  EXPECT_EQ(labels(p), (std::vector<std::string>{"minerals.quartz.E_GPa=20_minerals.biotite.E_GPa=7.5"}));
  EXPECT_EQ(p.runs[0].seed, "1");  // the base's own seed
}

// ---- validation ----

TEST(StudyErrors, KeysAndValuesOfTheStudyFile) {
  expect_one("[study]\nbase = \"base.toml\"\nfoo = 1\n[[study.parameter]]\nkey = \"geometry.height_mm\"\nvalues = [20.0]\n",
             {"study.toml: study.foo = 1: unknown key; allowed in [study]: name, base, mode, seeds, set, sfut_reference, reference_set, parameter"});
  expect_one("[study]\nbase = \"base.toml\"\nmode = \"zipper\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\nvalues = [20.0]\n",
             {"study.mode = \"zipper\"", "\"grid\"", "\"zip\""});
  expect_one("[study]\nbase = \"nothere.toml\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\nvalues = [20.0]\n",
             {"study.base = \"nothere.toml\"", "not found", "nothere.toml"});
  expect_one("[study]\nbase = \"base.toml\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\nvalues = []\n",
             {"study.parameter[1].values = []", "non-empty list"});
  expect_one("[study]\nbase = \"base.toml\"\n[[study.parameter]]\nkey = \"height\"\nvalues = [1.0]\n",
             {"study.parameter[1].key = \"height\"", "section.key"});
  expect_one("[study]\nbase = \"base.toml\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\nvalues = [20.0, 30.0]\n"
             "labels = [\"a\"]\n",
             {"study.parameter[1].labels = [\"a\"]", "2 strings, one per value"});
  expect_one("[study]\nbase = \"base.toml\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\nvalues = [20.0]\n"
             "labels = [\"a/b\"]\n",
             {"study.parameter[1].labels[1] = \"a/b\"", "[A-Za-z0-9_.=+-]+"});
  expect_one("[study]\nbase = \"base.toml\"\nmode = \"zip\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\n"
             "values = [20.0, 30.0]\n[[study.parameter]]\nkey = \"mesh.size_mm\"\nvalues = [2.0]\n",
             {"study.parameter[2].values: 1 values where study.parameter[1] has 2", "zip"});
  expect_one("[study]\nbase = \"base.toml\"\n", {"no [[study.parameter]] and no seeds"});
  expect_one("[study]\nbase = \"base.toml\"\nset = [\"geometry.height_mm=30\"]\n[[study.parameter]]\n"
             "key = \"geometry.height_mm\"\nvalues = [20.0]\n",
             {"study.set = \"geometry.height_mm=30\"", "study.parameter[1].key", "too"});
  expect_one("[study]\nbase = \"base.toml\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\nvalues = [20, 20.0]\n",
             {"run height_mm=20", "two runs have this label", "labels"});
  expect_one("[study\nbase = 1\n", {"study.toml:1:", "not valid TOML"});
}

TEST(StudyErrors, SeedsNeedAGrainCase) {
  expect_one("[study]\nbase = \"base.toml\"\nseeds = [1, 2]\n[[study.parameter]]\nkey = \"geometry.height_mm\"\n"
             "values = [20.0]\n",
             {"study.seeds = [1, 2]", "homogeneous", "drop seeds"});
  expect_one("[study]\nbase = \"base.toml\"\nseeds = [1, -2]\n", {"study.seeds[2] = -2", "[0, 4294967295]"},
             granite(100));
}

TEST(StudyErrors, EveryRunsCaseIsCheckedAndNamed) {
  // mesh.size_mm 2 mm is too coarse for a 6 mm high specimen (at most H/4): one run fails, and
  // its line names the study file, the run, the case file, the key and what is allowed.
  const auto lines = errors_of("[study]\nbase = \"base.toml\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\n"
                               "values = [20.0, 6.0, 30.0]\n");
  ASSERT_EQ(lines.size(), 1u) << ::testing::PrintToString(lines);
  for (const char* part : {"study.toml: run height_mm=6: ", "base.toml: mesh.size_mm = 2.0", "<= min(height_mm, thickness_mm)/4"})
    EXPECT_NE(lines[0].find(part), std::string::npos) << part << " not in " << lines[0];
  // A problem of every run is said once.
  const auto all = errors_of("[study]\nbase = \"base.toml\"\nset = [\"stop.steps=0\"]\n[[study.parameter]]\n"
                             "key = \"mesh.nope\"\nvalues = [1, 2]\n");
  ASSERT_EQ(all.size(), 3u) << ::testing::PrintToString(all);
  EXPECT_NE(all[0].find("run nope=1: --set mesh.nope=1: mesh.nope: unknown key"), std::string::npos) << all[0];
  EXPECT_NE(all[1].find("every run: --set stop.steps=0: stop.steps = 0"), std::string::npos) << all[1];
}

// ---- end to end ----

TEST(StudyRun, TinyGrainStudyTablesResumeAndRerun) {
  const fs::path dir = temp_dir() / "e2e", out = dir / "out";
  const std::string study = R"(
[study]
name = "tiny"
base = "base.toml"
seeds = [1, 2]
[[study.parameter]]
key = "grains.mean_size_mm"
values = [3.0, 4.0]
)";
  StudyOptions opt;
  opt.out_dir = out.string();
  opt.log = nullptr;
  const StudyPlan plan = plan_of("e2e", granite(1500), study);
  const StudyOutcome first = run_study(plan, opt);
  EXPECT_EQ(first.ran, 4);
  EXPECT_EQ(first.skipped, 0);
  EXPECT_EQ(first.exit_code(), 0);

  const Table t = csv(out / "study.csv");
  ASSERT_EQ(t.size(), 5u);  // the header and 4 runs
  const std::size_t peak = column(t, "peak_stress_MPa"), seed = column(t, "seed"), status = column(t, "status");
  EXPECT_EQ(column(t, "grains.mean_size_mm"), 1u);
  for (std::size_t r = 1; r < 5; ++r) {
    EXPECT_EQ(t[r][0], plan.runs[r - 1].label);
    EXPECT_EQ(t[r][status], "completed");
    EXPECT_EQ(t[r][seed], r % 2 ? "1" : "2");
    EXPECT_GT(std::stod(t[r][peak]), 0.0);
  }
  EXPECT_NE(t[1][peak], t[2][peak]);  // the seed changes the microstructure, so the strength

  // The summary: per grain size, n = 2, the mean and the sample standard deviation over seeds.
  const Table s = csv(out / "study_summary.csv");
  ASSERT_EQ(s.size(), 3u);
  const std::size_t mean = column(s, "peak_stress_MPa_mean"), sd = column(s, "peak_stress_MPa_std");
  for (std::size_t c = 0; c < 2; ++c) {
    const double a = std::stod(t[1 + 2 * c][peak]), b = std::stod(t[2 + 2 * c][peak]);
    EXPECT_EQ(s[1 + c][0], c == 0 ? "mean_size_mm=3" : "mean_size_mm=4");
    EXPECT_EQ(s[1 + c][column(s, "n")], "2");
    EXPECT_NEAR(std::stod(s[1 + c][mean]), (a + b) / 2, 1e-12 * std::abs(a));
    EXPECT_NEAR(std::stod(s[1 + c][sd]), std::abs(a - b) / std::sqrt(2.0), 1e-9 * std::abs(a));
  }
  EXPECT_FALSE(fs::exists(out / "hoek_brown.json"));  // no confining pressure among the parameters

  // A second call skips every run (row.toml untouched) and writes the same tables.
  const std::string csv1 = read(out / "study.csv"), sum1 = read(out / "study_summary.csv");
  const fs::path row0 = fs::path(run_dir(out.string(), plan.runs[0])) / "row.toml";
  const auto mtime = fs::last_write_time(row0);
  const StudyOutcome second = run_study(plan_of("e2e", granite(1500), study), opt);
  EXPECT_EQ(second.ran, 0);
  EXPECT_EQ(second.skipped, 4);
  EXPECT_EQ(fs::last_write_time(row0), mtime);
  EXPECT_EQ(read(out / "study.csv"), csv1);
  EXPECT_EQ(read(out / "study_summary.csv"), sum1);

  // Each row names the build that ran it, from its row.toml: a row written by another build
  // keeps that build's commit when a later call (this build) writes the tables.
  const std::size_t version = column(t, "gbdvib_version"), commit = column(t, "source_commit");
  for (std::size_t r = 1; r < 5; ++r) {
    EXPECT_EQ(t[r][version], gbdvib::version());
    EXPECT_EQ(t[r][commit], gbdvib::source_commit());
  }
  {
    std::string row = read(row0);
    const std::string line = std::string("source_commit = \"") + gbdvib::source_commit() + "\"";
    ASSERT_NE(row.find(line), std::string::npos) << row;
    row.replace(row.find(line), line.size(), "source_commit = \"0123abcd-dirty\"");
    std::ofstream(row0) << row;
  }
  EXPECT_EQ(run_study(plan_of("e2e", granite(1500), study), opt).skipped, 4);
  const Table older = csv(out / "study.csv");
  EXPECT_EQ(older[1][commit], "0123abcd-dirty");
  EXPECT_EQ(older[2][commit], gbdvib::source_commit());

  // A changed base changes every run's case: all rerun.
  const StudyOutcome third = run_study(plan_of("e2e", granite(1600), study), opt);
  EXPECT_EQ(third.ran, 4);
  EXPECT_EQ(third.skipped, 0);
  EXPECT_NE(read(out / "study.csv"), csv1);
}

TEST(StudyRun, BlowUpIsRecordedAndTheStudyGoesOn) {
  // A hand-set time step far above the stable one (about 3e-7 s here) blows up at once.
  const fs::path out = temp_dir() / "blowup" / "out";
  StudyOptions opt;
  opt.out_dir = out.string();
  opt.log = nullptr;
  const std::string study = "[study]\nbase = \"base.toml\"\n[[study.parameter]]\nkey = \"solver.dt_s\"\n"
                            "values = [1e-5, 0.0]\nlabels = [\"huge_dt\", \"stable_dt\"]\n";
  const StudyOutcome o = run_study(plan_of("blowup", kHomogeneous, study), opt);
  EXPECT_EQ(o.ran, 2);
  EXPECT_EQ(o.blew_up, 1);
  EXPECT_EQ(o.exit_code(), 1);
  ASSERT_EQ(o.rows.size(), 2u);
  EXPECT_EQ(o.rows[0].status, "blow-up");
  EXPECT_NE(o.rows[0].message.find("blow-up"), std::string::npos) << o.rows[0].message;
  EXPECT_EQ(o.rows[1].status, "completed");
  const Table t = csv(out / "study.csv");
  EXPECT_EQ(t[1][column(t, "status")], "blow-up");
  // A blow-up is finished too: the next call skips it.
  const StudyOutcome again = run_study(plan_of("blowup", kHomogeneous, study), opt);
  EXPECT_EQ(again.skipped, 2);
  EXPECT_EQ(again.exit_code(), 1);
  // A blow-up does not enter the summary's statistics.
  const Table s = csv(out / "study_summary.csv");
  EXPECT_EQ(s[1][column(s, "n")], "0");
  EXPECT_EQ(s[2][column(s, "n")], "1");
}

// Two runs of 1,500 steps, at two platen speeds: a study to interrupt.
const std::string kTwoSpeeds = "[study]\nbase = \"base.toml\"\nset = [\"stop.steps=1500\"]\n[[study.parameter]]\n"
                               "key = \"loading.platen_velocity_m_s\"\nvalues = [0.05, 0.1]\n";

TEST(StudyRun, InterruptedRunContinuesFromItsCheckpoint) {
  StudyOptions opt;
  opt.log = nullptr;
  opt.out_dir = (temp_dir() / "resume" / "out").string();
  opt.interrupt_at_step = 600;  // as if Ctrl-C came during the first run
  const StudyPlan plan = plan_of("resume", kHomogeneous, kTwoSpeeds);
  const StudyOutcome cut = run_study(plan, opt);
  EXPECT_EQ(cut.interrupted_by, SIGINT);
  EXPECT_EQ(cut.exit_code(), 128 + SIGINT);
  EXPECT_EQ(cut.ran, 0);
  const fs::path first = run_dir(opt.out_dir, plan.runs[0]);
  EXPECT_TRUE(fs::exists(first / "checkpoint.h5"));
  EXPECT_FALSE(fs::exists(first / "row.toml"));

  opt.interrupt_at_step = 0;
  const StudyOutcome resumed = run_study(plan, opt);
  EXPECT_EQ(resumed.ran, 2);
  EXPECT_EQ(resumed.exit_code(), 0);
  EXPECT_NE(read(first / "summary.json").find("\"restarted_from\""), std::string::npos);  // not from the start

  // The same figures as a study that was never interrupted (all but the wall time).
  StudyOptions fresh = opt;
  fresh.out_dir = (temp_dir() / "resume" / "fresh").string();
  const StudyOutcome whole = run_study(plan, fresh);
  ASSERT_EQ(whole.rows.size(), 2u);
  ASSERT_EQ(resumed.rows.size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    ASSERT_EQ(resumed.rows[r].figures.size(), whole.rows[r].figures.size());
    for (std::size_t k = 0; k < whole.rows[r].figures.size(); ++k) {
      const HeadlineFigure &a = resumed.rows[r].figures[k], &b = whole.rows[r].figures[k];
      EXPECT_EQ(a.name, b.name);
      if (a.name != "wall_time_s") {
        EXPECT_EQ(a.value, b.value) << a.name << " of run " << r;
      }
    }
  }
}

// A shard interrupted in its run still writes the other shards' rows into the tables: it is often the
// last to write them (a job stopped at its time limit), and its tables replace theirs.
TEST(StudyRun, AnInterruptedShardsTablesHoldTheOtherShardsRows) {
  StudyOptions opt;
  opt.log = nullptr;
  opt.out_dir = (temp_dir() / "cut_shard" / "out").string();
  const StudyPlan plan = plan_of("cut_shard", kHomogeneous, kTwoSpeeds);
  opt.shards = 2;
  opt.shard = 2;  // the second run, to its end
  ASSERT_EQ(run_study(plan, opt).ran, 1);
  opt.shard = 1;
  opt.interrupt_at_step = 600;  // the first run, cut by a signal
  const StudyOutcome cut = run_study(plan, opt);
  EXPECT_EQ(cut.interrupted_by, SIGINT);
  ASSERT_EQ(cut.rows.size(), 1u);
  EXPECT_EQ(cut.rows[0].label, plan.runs[1].label);
  const Table t = csv(fs::path(opt.out_dir) / "study.csv");
  ASSERT_EQ(t.size(), 2u);  // the header and the other shard's run
  EXPECT_EQ(t[1][column(t, "label")], plan.runs[1].label);
  EXPECT_EQ(t[1][column(t, "status")], "completed");
}

// ---- Hoek–Brown over the confining pressure ----

TEST(StudyHoekBrown, FitsPerGroupOverTheCombinationMeans) {
  const std::string confined = kHomogeneous + "\n";
  const StudyPlan plan = plan_of("hb", confined, R"(
[study]
base = "base.toml"
set = ["loading.test=\"confined_compression\""]
[[study.parameter]]
key = "mesh.element"
values = ["triangle", "quad"]
[[study.parameter]]
key = "loading.confining_pressure_MPa"
values = [0.0, 10.0, 20.0, 40.0]
)");
  ASSERT_TRUE(has_confining_parameter(plan));
  // σ1 on the criterion σc 184.7 MPa, m_i 23.2 for the triangles; the quads lack their
  // σ3 = 10 and 20 MPa runs (failed, so left out), which leaves 2 points.
  std::vector<StudyRow> rows;
  for (const StudyRun& r : plan.runs) {
    const double s3 = plan.parameters[1].numbers[r.value[1]];
    const double s1 = s3 + 184.7 * std::sqrt(23.2 * s3 / 184.7 + 1);
    const bool quad = r.value[0] == 1;
    const bool failed = quad && (s3 == 10.0 || s3 == 20.0);
    rows.push_back({r.label, failed ? "failed" : "completed", "", {{"peak_stress_MPa", quad ? s1 + 1.0 : s1}}});
  }
  const std::vector<HoekBrownGroup> g = study_hoek_brown(plan, rows);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].group, "mesh.element=triangle");
  ASSERT_TRUE(g[0].ok) << g[0].error;
  EXPECT_NEAR(g[0].fit.sigma_c, 184.7e6, 1e-6 * 184.7e6);
  EXPECT_NEAR(g[0].fit.m_i, 23.2, 1e-6 * 23.2);
  EXPECT_EQ(g[0].sigma3_MPa, (std::vector<double>{0, 10, 20, 40}));
  EXPECT_EQ(g[1].sigma3_MPa, (std::vector<double>{0, 40}));
  EXPECT_TRUE(g[1].ok) << g[1].error;

  const fs::path json = temp_dir() / "hb" / "hoek_brown.json";
  write_hoek_brown_json(json.string(), g);
  const std::string j = read(json);
  for (const char* part : {"\"sigma_c_MPa\": 184.", "\"m_i\": 23.", "\"residuals_MPa\": [", "\"group\": {\"mesh.element\": \"quad\"}"})
    EXPECT_NE(j.find(part), std::string::npos) << part << " not in " << j;

  // One confining pressure left: no fit, and the reason.
  for (StudyRow& r : rows)
    if (r.label.find("confining_pressure_MPa=0") == std::string::npos) r.status = "failed";
  const std::vector<HoekBrownGroup> h = study_hoek_brown(plan, rows);
  EXPECT_FALSE(h[0].ok);
  EXPECT_NE(h[0].error.find("at least 2 distinct sigma3"), std::string::npos) << h[0].error;
}

}  // namespace

TEST(StudyRun, ShardsRunTheirShareAndTheTablesAreTheSameBytes) {
  // --shard K/N: three processes' worth of shards over one folder (after each, --tables writes the
  // same tables without running anything), then the same study unsharded
  // in another folder. Each shard runs only its runs; the last one's tables hold every run; a
  // pass over the folder that runs nothing writes the same bytes; and the figures equal the
  // unsharded study's, every column but the wall time.
  const std::string study = "[study]\nbase = \"base.toml\"\nset = [\"stop.steps=300\"]\n[[study.parameter]]\n"
                            "key = \"loading.platen_velocity_m_s\"\nvalues = [0.05, 0.1, 0.15, 0.2, 0.25]\n";
  const StudyPlan plan = plan_of("shards", kHomogeneous, study);
  ASSERT_EQ(plan.runs.size(), 5u);
  StudyOptions opt;
  opt.log = nullptr;
  opt.out_dir = (temp_dir() / "shards" / "sharded").string();
  opt.shards = 3;
  int ran = 0;
  for (int k = 1; k <= 3; ++k) {
    opt.shard = k;
    const StudyOutcome o = run_study(plan, opt);
    EXPECT_EQ(o.ran, k == 1 ? 2 : k == 2 ? 2 : 1) << "shard " << k;  // runs 0, 3 | 1, 4 | 2
    EXPECT_EQ(o.other_finished, ran) << "shard " << k;
    EXPECT_EQ(o.other_pending, 5 - ran - o.ran) << "shard " << k;
    ran += o.ran;
    EXPECT_EQ(csv(fs::path(opt.out_dir) / "study.csv").size(), std::size_t(1 + ran));  // header + finished rows
    // --tables (tables_only): runs nothing and writes the same bytes from the rows so far.
    const std::string after_shard = read(fs::path(opt.out_dir) / "study.csv");
    StudyOptions tables = opt;
    tables.shard = tables.shards = 1;
    tables.tables_only = true;
    const StudyOutcome t = run_study(plan, tables);
    EXPECT_EQ(t.ran + t.skipped, 0) << "shard " << k;
    EXPECT_EQ(t.other_finished, ran) << "shard " << k;
    EXPECT_EQ(t.other_pending, 5 - ran) << "shard " << k;
    EXPECT_EQ(read(fs::path(opt.out_dir) / "study.csv"), after_shard) << "shard " << k;
  }
  const std::string sharded_csv = read(fs::path(opt.out_dir) / "study.csv");
  const std::string sharded_summary = read(fs::path(opt.out_dir) / "study_summary.csv");
  opt.shard = opt.shards = 1;
  const StudyOutcome again = run_study(plan, opt);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.skipped, 5);
  EXPECT_EQ(read(fs::path(opt.out_dir) / "study.csv"), sharded_csv);
  EXPECT_EQ(read(fs::path(opt.out_dir) / "study_summary.csv"), sharded_summary);

  StudyOptions whole;
  whole.log = nullptr;
  whole.out_dir = (temp_dir() / "shards" / "whole").string();
  EXPECT_EQ(run_study(plan, whole).ran, 5);
  expect_same_but_wall_time(csv(fs::path(opt.out_dir) / "study.csv"), csv(fs::path(whole.out_dir) / "study.csv"));
}

TEST(StudyShard, ParsesKOverN) {
  int k = 0, n = 0;
  std::string why;
  EXPECT_TRUE(parse_shard("2/5", k, n, why));
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 5);
  for (const char* bad : {"0/3", "4/3", "3", "1/0", "a/b", "1/2x", "-1/2"}) {
    EXPECT_FALSE(parse_shard(bad, k, n, why)) << bad;
    EXPECT_NE(why.find("must be K/N"), std::string::npos) << why;
  }
}
