// A study whose SFUTs are released at each specimen's own UCS (sfut_reference = "own_ucs"): the
// plan's checks, the reference from the own UCS run, resume, a changed own UCS, and the runs that
// give no reference (failed: in every shard's tables).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "host/case/case_file.hpp"
#include "host/case/text_file.hpp"
#include "host/study/study.hpp"
#include "host/version.hpp"
#include "tests/study/study_test_util.hpp"

using namespace gbdvib;
using namespace gbdvib::study_test;
using gbdvib::testing::read;

namespace {

TEST(StudyErrors, TheOwnUcsReferenceIsOfAnSfut) {
  expect_one("[study]\nbase = \"base.toml\"\nsfut_reference = \"mine\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\n"
             "values = [20.0]\n",
             {"study.sfut_reference = \"mine\"", "\"case\"", "\"own_ucs\""});
  expect_one("[study]\nbase = \"base.toml\"\nreference_set = [\"stop.steps=10\"]\n[[study.parameter]]\n"
             "key = \"geometry.height_mm\"\nvalues = [20.0]\n",
             {"study.reference_set = [\"stop.steps=10\"]", "only with sfut_reference = \"own_ucs\""});
  expect_one("[study]\nbase = \"base.toml\"\nsfut_reference = \"own_ucs\"\nreference_set = [\"loading.test=\\\"sfut\\\"\"]\n"
             "[[study.parameter]]\nkey = \"geometry.height_mm\"\nvalues = [20.0]\n",
             {"study.reference_set = \"loading.test=\\\"sfut\\\"\"", "uniaxial_compression", "drop it"});
  // Its own UCS run sets the reference: a reference in set or a parameter would be overridden.
  expect_one("[study]\nbase = \"base.toml\"\nsfut_reference = \"own_ucs\"\nset = [\"sfut.reference_ucs_MPa=150\"]\n"
             "[[study.parameter]]\nkey = \"geometry.height_mm\"\nvalues = [20.0]\n",
             {"study.set = \"sfut.reference_ucs_MPa=150\"", "own UCS run sets the reference; drop it"});
  // The base is a UCS: there is no release to refer to its own strength.
  expect_one("[study]\nbase = \"base.toml\"\nsfut_reference = \"own_ucs\"\n[[study.parameter]]\nkey = \"geometry.height_mm\"\n"
             "values = [20.0, 30.0]\n",
             {"study.toml: every run: study.sfut_reference = \"own_ucs\"", "loading.test = \"uniaxial_compression\"",
              "must be loading.test = \"sfut\""});
}

// The paper releases the face "when the axial stress reaches about 80 % of the UCS of the
// specimen" (section 4): with sfut_reference = "own_ucs" every SFUT run is preceded by a
// uniaxial run of its own specimen, and released at its fraction of that run's peak.
const std::string kOwnUcsSets =
    "set = [\"geometry.height_mm=40\", \"geometry.thickness_mm=20\", \"mesh.size_mm=2.0\", "
    "\"loading.platen_velocity_m_s=0.2\", \"sfut.after_failure_time_s=2e-4\", "
    "\"output.progress=false\", \"output.pictures=false\", \"output.snapshot_events=false\", \"output.sample_every=100\"";

// The paper's SFUT without a reference UCS: alone it could not run; its own UCS run gives one.
std::string paper_sfut() {
  return "include = \"" + (fs::path(GBDVIB_SOURCE_DIR) / "cases" / "paper" / "sfut.toml").string() + "\"\n" +
         "[sfut]\nreference_ucs_MPa = 0.0\n";
}

TEST(StudyRun, OwnUcsReleasesEachSpecimenAtItsOwnStrength) {
  const std::string study = "[study]\nbase = \"base.toml\"\nseeds = [1, 2]\nsfut_reference = \"own_ucs\"\n" + kOwnUcsSets + "]\n";
  const StudyPlan plan = plan_of("own_ucs", paper_sfut(), study);
  ASSERT_EQ(plan.runs.size(), 2u);
  // reference_set reaches the own UCS runs only.
  const StudyPlan early = plan_of("own_ucs_early", paper_sfut(),
                                  "[study]\nbase = \"base.toml\"\nseeds = [1, 2]\nsfut_reference = \"own_ucs\"\n"
                                  "reference_set = [\"stop.post_peak_fraction=0.9\"]\n" + kOwnUcsSets + "]\n");
  EXPECT_EQ(early.runs[0].ucs_cs.stop_post_peak_fraction, 0.9);
  EXPECT_EQ(early.runs[0].cs.stop_post_peak_fraction, plan.runs[0].cs.stop_post_peak_fraction);
  EXPECT_NE(plan.runs[0].ucs_cs.stop_post_peak_fraction, 0.9);
  EXPECT_NE(early.runs[0].ucs_digest, plan.runs[0].ucs_digest);
  StudyOptions opt;
  opt.log = nullptr;
  opt.out_dir = (temp_dir() / "own_ucs" / "out").string();
  const StudyOutcome o = run_study(plan, opt);
  EXPECT_EQ(o.exit_code(), 0);
  EXPECT_EQ(o.ran, 2);
  EXPECT_EQ(o.references_ran, 2);
  const fs::path out(opt.out_dir);
  const Table t = csv(out / "study.csv"), u = csv(out / "reference_ucs.csv");
  ASSERT_EQ(t.size(), 3u);
  ASSERT_EQ(u.size(), 3u);
  const std::size_t ref = column(t, "reference_ucs_MPa"), release = column(t, "release_stress_MPa");
  std::vector<double> refs, releases;
  for (std::size_t r = 1; r < 3; ++r) {
    EXPECT_EQ(t[r][0], u[r][0]);
    // The reference is its own UCS run's peak, to the bit (row.toml keeps the shortest text).
    EXPECT_EQ(t[r][ref], u[r][column(u, "peak_stress_MPa")]);
    // That run is the run's own specimen loaded uniaxially: the same case with loading.test =
    // "uniaxial_compression", run here on its own, gives the same peak.
    std::vector<std::string> sets = plan.runs[r - 1].sets;
    sets.push_back("loading.test=\"uniaxial_compression\"");
    const RunResult alone = run_case(load_case((temp_dir() / "own_ucs" / "base.toml").string(), sets), RunOptions{});
    EXPECT_EQ(shortest(alone.peak_stress * 1e-6), t[r][ref]);
    // Released at 80 % of it: the release is checked every step, so it comes within the stress
    // the platen adds in a few steps (measured 0.15 % and 0.26 % over at 2 mm and 0.2 m/s).
    refs.push_back(std::stod(t[r][ref]));
    releases.push_back(std::stod(t[r][release]));
    EXPECT_GE(releases.back(), 0.8 * refs.back());
    EXPECT_LT(releases.back(), 0.8 * refs.back() * 1.01);
  }
  // The seeds' specimens differ in strength, so their releases do: each at its own.
  EXPECT_NE(refs[0], refs[1]);
  EXPECT_NE(releases[0], releases[1]);

  // A second call runs nothing and writes the same bytes.
  const std::string csv1 = read(out / "study.csv"), ucs1 = read(out / "reference_ucs.csv");
  const StudyOutcome again = run_study(plan_of("own_ucs", paper_sfut(), study), opt);
  EXPECT_EQ(again.ran + again.references_ran, 0);
  EXPECT_EQ(again.skipped, 2);
  EXPECT_EQ(read(out / "study.csv"), csv1);
  EXPECT_EQ(read(out / "reference_ucs.csv"), ucs1);

  // Sharded into the same folder after the SFUT rows are gone: each shard runs its SFUT from the
  // finished own UCS runs (none run again), and the tables are the same bytes.
  for (const StudyRun& r : plan.runs) fs::remove(fs::path(run_dir(opt.out_dir, r)) / "row.toml");
  opt.shards = 2;
  for (int k = 1; k <= 2; ++k) {
    opt.shard = k;
    const StudyOutcome s = run_study(plan, opt);
    EXPECT_EQ(s.ran, 1) << "shard " << k;
    EXPECT_EQ(s.references_ran, 0) << "shard " << k;
  }
  EXPECT_EQ(read(out / "reference_ucs.csv"), ucs1);
  expect_same_but_wall_time(csv(out / "study.csv"), t);
}

TEST(StudyRun, OwnUcsSfutResumesAfterItsUcsAndNotAfterTheUcsChanged) {
  const std::string head = "[study]\nbase = \"base.toml\"\nseeds = [1]\nsfut_reference = \"own_ucs\"\n";
  const std::string study = head + kOwnUcsSets + "]\n";
  const StudyPlan plan = plan_of("own_resume", paper_sfut(), study);
  StudyOptions opt;
  opt.log = nullptr;
  opt.out_dir = (temp_dir() / "own_resume" / "out").string();
  const StudyOutcome whole = run_study(plan, opt);
  ASSERT_EQ(whole.exit_code(), 0);
  ASSERT_EQ(whole.rows.size(), 1u);
  const fs::path sfut = run_dir(opt.out_dir, plan.runs[0]);
  const auto interrupt_sfut = [&](const StudyPlan& p) {  // its UCS finished, the SFUT cut after step 600
    fs::remove(sfut / "row.toml");
    fs::remove(sfut / "checkpoint.h5");  // the last cut's, which a run that went on to its end leaves
    StudyOptions cut = opt;
    cut.interrupt_at_step = 600;
    const StudyOutcome o = run_study(p, cut);
    EXPECT_EQ(o.interrupted_by, SIGINT);
    EXPECT_TRUE(fs::exists(sfut / "checkpoint.h5"));
  };
  interrupt_sfut(plan);
  const StudyOutcome resumed = run_study(plan, opt);
  EXPECT_EQ(resumed.ran, 1);
  EXPECT_EQ(resumed.references_ran, 0);
  EXPECT_NE(read(sfut / "summary.json").find("\"restarted_from\""), std::string::npos);
  ASSERT_EQ(resumed.rows.size(), 1u);
  for (const HeadlineFigure& f : whole.rows[0].figures)
    if (f.name != "wall_time_s") {
      const HeadlineFigure* g = find_figure(resumed.rows[0], f.name);
      ASSERT_NE(g, nullptr) << f.name;
      EXPECT_EQ(g->value, f.value) << f.name;
    }

  // The own UCS changes (its loading rate): it runs again, and the cut SFUT starts afresh at the
  // new reference instead of going on from a checkpoint released at the old one.
  interrupt_sfut(plan);
  const StudyPlan slower = plan_of("own_resume", paper_sfut(),
                                   head + "reference_set = [\"loading.platen_velocity_m_s=0.1\"]\n" + kOwnUcsSets + "]\n");
  const StudyOutcome changed = run_study(slower, opt);
  EXPECT_EQ(changed.references_ran, 1);
  EXPECT_EQ(changed.ran, 1);
  EXPECT_EQ(read(sfut / "summary.json").find("\"restarted_from\""), std::string::npos);
  const double old_ref = find_figure(whole.rows[0], "reference_ucs_MPa")->value;
  const double new_ref = find_figure(changed.rows[0], "reference_ucs_MPa")->value;
  EXPECT_NE(new_ref, old_ref);
  EXPECT_GE(find_figure(changed.rows[0], "release_stress_MPa")->value, 0.8 * new_ref);
  EXPECT_LT(find_figure(changed.rows[0], "release_stress_MPa")->value, 0.8 * new_ref * 1.01);
}

TEST(StudyRun, OwnUcsThatDidNotPassItsPeakOrBlewUpReleasesNothing) {
  // An own UCS run that stopped at a limit before its peak (its largest stress is not its UCS),
  // or blew up: that run's SFUT fails, saying why; the study goes on.
  for (const auto& [extra, part] : std::vector<std::pair<std::string, std::string>>{
           {"stop.steps=200", "ended by \"step limit (stop.steps)\", not past its peak"},
           {"solver.dt_s=1e-5", "its own UCS run blew up"}}) {
    StudyOptions opt;
    opt.log = nullptr;
    opt.out_dir = (temp_dir() / "own_limit" / extra).string();
    const StudyOutcome o = run_study(
        plan_of("own_limit", paper_sfut(),
                "[study]\nbase = \"base.toml\"\nseeds = [1]\nsfut_reference = \"own_ucs\"\nreference_set = [\"" + extra +
                    "\"]\n" + kOwnUcsSets + "]\n"),
        opt);
    EXPECT_EQ(o.references_ran, 1) << extra;
    EXPECT_EQ(o.ran, 0) << extra;
    EXPECT_EQ(o.exit_code(), 1) << extra;
    ASSERT_EQ(o.rows.size(), 1u);
    EXPECT_EQ(o.rows[0].status, "failed");
    EXPECT_NE(o.rows[0].message.find(part), std::string::npos) << o.rows[0].message;
  }
}

TEST(StudyRun, AFailedRunIsInEveryShardsTablesAndRunsAgain) {
  // Two runs that fail (their own UCS runs stop at a step limit before the peak), one a shard: the
  // second shard's tables hold the first shard's failed row as the first shard wrote it (status
  // and build, from its row.toml), the same bytes as a study run whole in one process; the next
  // call runs the failed runs again.
  const std::string study = "[study]\nbase = \"base.toml\"\nseeds = [1, 2]\nsfut_reference = \"own_ucs\"\n"
                            "reference_set = [\"stop.steps=200\"]\n" + kOwnUcsSets + "]\n";
  const StudyPlan plan = plan_of("own_failed", paper_sfut(), study);
  StudyOptions opt;
  opt.log = nullptr;
  opt.out_dir = (temp_dir() / "own_failed" / "sharded").string();
  opt.shards = 2;
  for (int k = 1; k <= 2; ++k) {
    opt.shard = k;
    const StudyOutcome o = run_study(plan, opt);
    EXPECT_EQ(o.failed, 1) << "shard " << k;
    EXPECT_EQ(o.other_failed, k - 1) << "shard " << k;
    EXPECT_EQ(o.other_pending, 2 - k) << "shard " << k;
  }
  const Table sharded = csv(fs::path(opt.out_dir) / "study.csv");
  ASSERT_EQ(sharded.size(), 3u);  // the header and both failed runs
  const std::size_t status = column(sharded, "status"), build = column(sharded, "gbdvib_version");
  for (std::size_t r = 1; r < 3; ++r) {
    EXPECT_EQ(sharded[r][status], "failed") << "row " << r;
    EXPECT_EQ(sharded[r][build], gbdvib::version()) << "row " << r;
  }
  StudyOptions whole;
  whole.log = nullptr;
  whole.out_dir = (temp_dir() / "own_failed" / "whole").string();
  const StudyOutcome w = run_study(plan, whole);
  EXPECT_EQ(w.failed, 2);
  EXPECT_EQ(read(fs::path(whole.out_dir) / "study.csv"), read(fs::path(opt.out_dir) / "study.csv"));
  EXPECT_EQ(read(fs::path(whole.out_dir) / "study_summary.csv"), read(fs::path(opt.out_dir) / "study_summary.csv"));
  // The failed run's row.toml keeps the reason; the next call tries its SFUT again, from its own UCS
  // run's finished row (that run ended by its step limit: finished, not failed, so not run again).
  StudyRow row;
  ASSERT_TRUE(read_failed_row(run_dir(whole.out_dir, plan.runs[0]), plan.runs[0].digest, row));
  EXPECT_NE(row.message.find("not past its peak"), std::string::npos) << row.message;
  EXPECT_FALSE(read_finished_row(run_dir(whole.out_dir, plan.runs[0]), plan.runs[0].digest, row));
  const StudyOutcome again = run_study(plan, whole);
  EXPECT_EQ(again.skipped, 0);
  EXPECT_EQ(again.failed, 2);
  EXPECT_EQ(again.references_ran, 0);
}

TEST(StudyRun, OwnUcsThatPutsTheApproachAboveTheReleaseFailsThatRun) {
  // The plan is valid (the reference is not known before the UCS run); with the own UCS of about
  // 38-40 MPa the release is at 30-32 MPa, below the approach's 35 MPa: that run fails, saying so.
  const std::string study = "[study]\nbase = \"base.toml\"\nseeds = [1]\nsfut_reference = \"own_ucs\"\n" + kOwnUcsSets +
                            ", \"loading.approach_velocity_m_s=0.4\", \"loading.approach_stress_MPa=35\"]\n";
  StudyOptions opt;
  opt.log = nullptr;
  opt.out_dir = (temp_dir() / "own_ucs_approach" / "out").string();
  const StudyOutcome o = run_study(plan_of("own_ucs_approach", paper_sfut(), study), opt);
  EXPECT_EQ(o.exit_code(), 1);
  EXPECT_EQ(o.references_ran, 1);
  ASSERT_EQ(o.rows.size(), 1u);
  EXPECT_EQ(o.rows[0].status, "failed");
  for (const char* part : {"with its own UCS of ", "loading.approach_stress_MPa = 35", "must be below the SFUT's release stress"})
    EXPECT_NE(o.rows[0].message.find(part), std::string::npos) << part << " not in " << o.rows[0].message;
}

}  // namespace
