// Calibration (`gbdvib calibrate`): the file's plan, every bad file stopped before any run with a
// line naming the file, the key, the value and what is allowed; the objective; a tiny specimen
// calibrated back to the parameters that produced its targets (the linear stage for the modulus,
// BOBYQA for eps_r), resumed without a single new run, with parallel runs, a blow-up and a
// figure that no run gives. The runs are child processes of the gbdvib binary (GBDVIB_EXE).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "host/calibrate/calibrate.hpp"
#include "host/case/case_file.hpp"
#include "host/study/study.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace gbdvib;

namespace {

const fs::path& temp_dir() { return gbdvib::testing::program_temp_dir("gbdvib_calibrate_"); }

using gbdvib::testing::read;
using gbdvib::testing::write;

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the text";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string material(double E_GPa, double eps_r) {
  return "[material]\nname = \"feldspar\"\nE_GPa = " + std::to_string(E_GPa) + "\neps_r = " + std::to_string(eps_r) + "\n";
}

// A 4 x 2 mm homogeneous specimen at 0.5 mm in direct tension: 86 cells, about 0.3 s a run.
// Slow loading and a sample every step keep the peak a smooth function of eps_r.
const std::string kTension = R"(include = "mat.toml"
[case]
name = "tiny_tension"
[geometry]
height_mm = 4.0
thickness_mm = 2.0
[mesh]
size_mm = 0.5
[loading]
test = "direct_tension"
platen_velocity_m_s = 0.02
platens = "rough"
[stop]
post_peak_fraction = 0.3
strain = 0.02
[output]
progress = false
pictures = false
snapshot_events = false
sample_every = 1
)";

// A valid calibration of that specimen: the modulus by the linear method.
const std::string kBase = R"([calibration]
name = "tiny"
material = "mat.toml"

[tests.tension]
case = "tension.toml"

[[targets]]
name = "E"
test = "tension"
figure = "youngs_modulus_GPa"
value = 15.5

[[parameters]]
name = "modulus"
keys = ["material.E_GPa"]
scale = true
lower = 0.5
upper = 4.0

[[stages]]
name = "elastic"
targets = ["E"]
parameters = ["modulus"]
method = "linear"
)";

const std::string kEpsR = R"(
[[parameters]]
name = "eps_r"
keys = ["material.eps_r"]
lower = 1e-3
upper = 8e-3
)";

// The material, the test case and the calibration file in `folder` of the temp dir.
fs::path setup(const std::string& folder, const std::string& calibration, const std::string& mat = material(5.0, 2.8e-3)) {
  const fs::path dir = temp_dir() / folder;
  write(dir / "mat.toml", mat);
  write(dir / "tension.toml", kTension);
  write(dir / "cal.toml", calibration);
  return dir;
}

std::vector<std::string> errors_of(const std::string& calibration) {
  const fs::path dir = setup("errors", calibration);
  try {
    load_calibration((dir / "cal.toml").string());
  } catch (const CaseError& e) {
    return e.lines;
  }
  ADD_FAILURE() << "no CaseError for:\n" << calibration;
  return {};
}

// The file fails with exactly one line, holding every one of `parts`.
void expect_one(const std::string& calibration, const std::vector<std::string>& parts) {
  const auto lines = errors_of(calibration);
  ASSERT_EQ(lines.size(), 1u) << ::testing::PrintToString(lines);
  for (const auto& p : parts) EXPECT_NE(lines[0].find(p), std::string::npos) << "'" << p << "' not in: " << lines[0];
}

std::size_t stage_evaluations(const CalibrationOutcome& out, std::size_t stage) {
  std::size_t n = 0;
  for (const CalibrationEvaluation& e : out.evaluations) n += e.stage == stage;
  return n;
}

// A figure of a run's summary.json, from its "figures" line, as the text written there.
std::string summary_figure(const fs::path& summary, const std::string& name) {
  const std::string s = read(summary);
  const auto line = s.find("\"figures\": {");
  const auto at = s.find("\"" + name + "\": ", line);
  if (line == std::string::npos || at == std::string::npos) return "";
  const auto b = at + name.size() + 4;
  return s.substr(b, s.find_first_of(",}", b) - b);
}

CalibrationOptions options(const fs::path& out, int jobs = 1) {
  CalibrationOptions opt;
  opt.out_dir = out.string();
  opt.executable = GBDVIB_EXE;
  opt.jobs = jobs;
  return opt;
}

}  // namespace

// ---- the plan ----

TEST(CalibrationPlan, DefaultsBaseValuesAndTheRunsOfAnEvaluation) {
  const fs::path dir = setup("plan", kBase + kEpsR + "\n[[stages]]\nname = \"tension\"\ntargets = [\"E\"]\n"
                                                     "parameters = [\"eps_r\"]\nmethod = \"bobyqa\"\n");
  const CalibrationPlan p = load_calibration((dir / "cal.toml").string());
  EXPECT_EQ(p.name, "tiny");
  EXPECT_EQ(p.output, "tiny_calibrated.toml");
  EXPECT_TRUE(p.final_check);
  EXPECT_TRUE(p.seeds.empty());
  ASSERT_EQ(p.tests.size(), 1u);
  EXPECT_FALSE(p.tests[0].has_grains);
  ASSERT_EQ(p.targets.size(), 1u);
  EXPECT_EQ(p.targets[0].tolerance, 0.05);
  EXPECT_EQ(p.targets[0].weight, 1.0);
  EXPECT_EQ(*p.targets[0].value, 15.5);
  ASSERT_EQ(p.parameters.size(), 2u);
  EXPECT_TRUE(p.parameters[0].scale);
  EXPECT_EQ(p.parameters[0].base, std::vector<double>{5.0});
  EXPECT_EQ(p.parameters[0].start, 1.0);  // a factor starts at 1
  EXPECT_EQ(p.parameters[0].unit, "x");
  EXPECT_EQ(p.parameters[1].start, 2.8e-3);  // a value starts at the material's
  ASSERT_EQ(p.stages.size(), 2u);
  EXPECT_EQ(p.stages[0].method, CalibrationMethod::linear);
  EXPECT_EQ(p.stages[0].max_evaluations, 3);
  EXPECT_EQ(p.stages[1].method, CalibrationMethod::bobyqa);
  EXPECT_EQ(p.stages[1].max_evaluations, 20);
  EXPECT_EQ(p.stages[1].initial_step, 0.1);

  const auto runs = evaluation_runs(p, {1.6, 3.6e-3}, {true});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].label, "tension");
  EXPECT_EQ(runs[0].cs.material.E, 8e9);  // 5 GPa x 1.6
  EXPECT_EQ(runs[0].cs.material.eps_r, 3.6e-3);
  EXPECT_EQ(runs[0].digest, case_digest(runs[0].cs));
  EXPECT_NE(runs[0].digest, evaluation_runs(p, {1.6, 3.7e-3}, {true})[0].digest);
}

TEST(CalibrationPlan, ThePapersGraniteCalibration) {
  const CalibrationPlan p = load_calibration(std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/calibrate_granite.toml");
  ASSERT_EQ(p.tests.size(), 3u);  // in the file's order
  EXPECT_EQ(p.tests[0].name, "tension");
  EXPECT_EQ(p.tests[2].name, "confined");
  EXPECT_EQ(p.tests[2].confining_MPa, (std::vector<double>{0, 10, 20, 40}));
  EXPECT_EQ(p.seeds, (std::vector<long long>{1, 2, 3}));
  ASSERT_EQ(p.stages.size(), 4u);
  EXPECT_EQ(p.stages[0].method, CalibrationMethod::linear);
  EXPECT_EQ(p.parameters[0].base, (std::vector<double>{20.26, 8.45, 7.11, 7.11}));
  const auto runs = evaluation_runs(p, p.start(), std::vector<bool>(3, true));
  ASSERT_EQ(runs.size(), 18u);  // tension 3 + ucs 3 + confined 4 x 3
  const CalibrationRun& r = runs[6 + 3 + 1];  // confined, sigma3 = 10 MPa, seed 2
  EXPECT_EQ(r.label, "confined_s3=10_seed=2");
  EXPECT_EQ(r.cs.confining_pressure, 10e6);
  EXPECT_EQ(r.cs.grains.seed, 2u);
  int hb = 0;
  for (const CalibrationTarget& g : p.targets) hb += g.hoek_brown();
  EXPECT_EQ(hb, 2);
}

TEST(CalibrationObjective, SquaredRelativeMissesAndBounds) {
  CalibrationTarget v;
  v.value = 10.0;
  v.tolerance = 0.1;
  v.weight = 2.0;
  EXPECT_DOUBLE_EQ(target_term(v, 11.0), 2.0);   // one tolerance off, weight 2
  EXPECT_DOUBLE_EQ(target_term(v, 7.0), 18.0);   // three tolerances off
  EXPECT_TRUE(target_met(v, 10.99));
  EXPECT_FALSE(target_met(v, 11.01));
  CalibrationTarget b;
  b.at_least = 0.8;
  b.tolerance = 0.1;
  EXPECT_DOUBLE_EQ(target_term(b, 0.9), 0.0);
  EXPECT_NEAR(target_term(b, 0.72), 1.0, 1e-12);  // 0.08 below, the tolerance 0.08
  EXPECT_TRUE(target_met(b, 0.8));
  EXPECT_FALSE(target_met(b, 0.79));
  EXPECT_FALSE(target_met(b, std::nan("")));
}

// ---- bad files: exit 2 before any run ----

TEST(CalibrationErrors, EveryBadFileIsNamedBeforeAnyRun) {
  expect_one("foo = 1\n" + kBase, {"cal.toml: foo = 1: unknown top-level key"});
  expect_one(replaced(kBase, "name = \"tiny\"\n", "name = \"tiny\"\nsead = 1\n"),
             {"cal.toml: calibration.sead = 1: unknown key; allowed in [calibration]: name, material, output, seeds, sets, final_check"});
  expect_one(replaced(kBase, "value = 15.5", "value = 15.5\ntol = 0.1"), {"targets[1].tol = 0.1: unknown key; allowed in [[targets]]"});
  expect_one(replaced(kBase, "\"material.E_GPa\"", "\"material.E_GP\""),
             {"parameters[1].keys[1] = \"material.E_GP\": unknown parameter key", "material.E_GP: unknown key; allowed in [material]"});
  expect_one(replaced(kBase, "\"material.E_GPa\"", "\"loading.damping\""),
             {"parameters[1].keys[1] = \"loading.damping\"", "must be a key of the material"});
  expect_one(replaced(kBase, "lower = 0.5\nupper = 4.0", "lower = 4.0\nupper = 0.5"),
             {"parameters[1].lower = 4.0: must be below upper = 0.5 (the bounds are reversed or equal)"});
  expect_one(replaced(kBase, "upper = 4.0", "upper = 4.0\nstart = 5.0"),
             {"parameters[1].start = 5.0: must be within [lower, upper] = [0.5, 4]"});
  expect_one(replaced(kBase, "lower = 0.5", "lower = 2.0"),
             {"parameters[1].start: the material's value 1 (the factor 1) is outside [lower, upper] = [2, 4]"});
  expect_one(replaced(kBase, "targets = [\"E\"]", "targets = [\"F\"]"),
             {"stages[1].targets[1] = \"F\": must name a target; the targets are: E"});
  expect_one(replaced(kBase, "parameters = [\"modulus\"]", "parameters = [\"moduli\"]"),
             {"stages[1].parameters[1] = \"moduli\": must name a parameter; the parameters are: modulus"});
  expect_one(replaced(kBase, "method = \"linear\"", "method = \"newton\""), {"stages[1].method = \"newton\"", "\"bobyqa\"", "\"neldermead\""});
  expect_one(replaced(kBase, "value = 15.5\n", ""), {"targets[1]: missing value", "at_least / at_most"});
  expect_one(replaced(kBase, "value = 15.5", "value = 15.5\nat_least = 10"), {"targets[1]: give either value", "not both"});
  expect_one(replaced(kBase, "test = \"tension\"", "test = \"ucs\""), {"targets[1].test = \"ucs\"", "the tests are: tension"});
  // Unreachable targets.
  expect_one(replaced(kBase, "figure = \"youngs_modulus_GPa\"\nvalue = 15.5", "figure = \"onset_first_crack_fraction\"\nvalue = 1.2"),
             {"targets[1].value = 1.2: unreachable: onset_first_crack_fraction is a fraction, in [0, 1]"});
  expect_one(replaced(kBase, "figure = \"youngs_modulus_GPa\"\nvalue = 15.5", "figure = \"onset_first_crack_fraction\"\nat_least = 1.5"),
             {"targets[1].at_least = 1.5: unreachable", "cannot be at least this"});
  expect_one(replaced(kBase, "value = 15.5", "value = -3"), {"targets[1].value = -3: unreachable: youngs_modulus_GPa is positive"});
  expect_one(replaced(kBase, "value = 15.5", "at_least = 20\nat_most = 10"), {"targets[1].at_least = 20: unreachable: above at_most = 10"});
  expect_one(replaced(kBase, "value = 15.5", "value = 15.5\ntolerance = 0"), {"targets[1].tolerance = 0: must be > 0"});
  expect_one(replaced(kBase, "figure = \"youngs_modulus_GPa\"", "figure = \"hoek_brown_m_i\""),
             {"targets[1].figure = \"hoek_brown_m_i\"", "at least 2 confining pressures"});
  // Seeds.
  expect_one(replaced(kBase, "material = \"mat.toml\"", "material = \"mat.toml\"\nseeds = []"),
             {"calibration.seeds = []: must hold at least one grains.seed"});
  expect_one(replaced(kBase, "material = \"mat.toml\"", "material = \"mat.toml\"\nseeds = [1]"),
             {"calibration.seeds = [1]: the material", "is homogeneous", "drop seeds"});
  // Stages.
  expect_one(kBase + kEpsR + "\n[[stages]]\nname = \"both\"\ntargets = [\"E\"]\nparameters = [\"modulus\", \"eps_r\"]\nmethod = \"linear\"\n",
             {"stages[2].method = \"linear\"", "one parameter and one target with a value", "2 parameters"});
  expect_one(replaced(kBase, "name = \"elastic\"", "name = \"final\""), {"stages[1].name = \"final\"", "final check"});
  // A bound that the case rejects (eps_r must be in [0, 1]).
  expect_one(replaced(kBase + kEpsR, "upper = 8e-3", "upper = 2.0"),
             {"parameters[2].upper = 2: a case rejects this bound: run tension: --set material.eps_r=2.0: material.eps_r = 2.0",
              "(0, 1)"});
  expect_one("[calibration\nname = 1\n", {"cal.toml:1:", "not valid TOML"});
}

TEST(CalibrationErrors, TestsMustTakeTheCalibratedKeysFromTheMaterial) {
  // A test case that does not include the material.
  const fs::path dir = temp_dir() / "errors";
  write(dir / "other.toml", replaced(kTension, "include = \"mat.toml\"\n", "[material]\nE_GPa = 5.0\neps_r = 2.8e-3\n"));
  expect_one(replaced(kBase, "case = \"tension.toml\"", "case = \"other.toml\""),
             {"tests.tension.case = ", "other.toml", "does not include the material"});
  // A test case that overrides a calibrated key, in its file or in its sets.
  write(dir / "override.toml", kTension + "[material]\nE_GPa = 7.0\n");
  expect_one(replaced(kBase, "case = \"tension.toml\"", "case = \"override.toml\""),
             {"material.E_GPa is 7 in this test but 5 in the material", "drop its override"});
  expect_one(replaced(kBase, "case = \"tension.toml\"", "case = \"tension.toml\"\nsets = [\"material.E_GPa=7\"]"),
             {"tests.tension.sets: \"material.E_GPa=7\" sets material.E_GPa, which parameter modulus calibrates"});
  // Confining pressures need a confined test; a target on such a test names one of them.
  expect_one(replaced(replaced(kBase, "case = \"tension.toml\"", "case = \"tension.toml\"\nconfining_MPa = [0, 10]"),
                      "value = 15.5", "value = 15.5\nconfining_MPa = 10"),
             {"tests.tension.confining_MPa", "\"direct_tension\"", "confined_compression"});
  write(dir / "confined.toml", replaced(kTension, "test = \"direct_tension\"", "test = \"confined_compression\""));
  const std::string confined = replaced(kBase, "case = \"tension.toml\"", "case = \"confined.toml\"\nconfining_MPa = [0, 10]");
  expect_one(confined, {"targets[1]: tests.tension runs at confining pressures 0, 10 MPa: give confining_MPa"});
  expect_one(replaced(confined, "value = 15.5", "value = 15.5\nconfining_MPa = 5"),
             {"targets[1].confining_MPa = 5: must be one of tests.tension.confining_MPa: 0, 10"});
}

// ---- end to end ----

// Targets from a run at E = 8 GPa, eps_r = 3.6e-3; the material starts at 5 GPa and 2.8e-3.
TEST(CalibrationRun, TinySpecimenRecoversItsParametersAndResumesWithoutRunning) {
  const fs::path dir = setup("e2e", "", material(5.0, 2.8e-3)), out = dir / "out";
  write(dir / "truth.toml", replaced(kTension, "include = \"mat.toml\"\n", "") + material(8.0, 3.6e-3));
  const std::string cmd = "cd " + dir.string() + " && OMP_NUM_THREADS=1 " + GBDVIB_EXE + " run truth.toml --out truth > truth.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir / "truth.log");
  const std::string E = summary_figure(dir / "truth/summary.json", "youngs_modulus_GPa");
  const std::string st = summary_figure(dir / "truth/summary.json", "peak_stress_MPa");
  ASSERT_FALSE(E.empty());
  ASSERT_FALSE(st.empty());
  const std::string cal = replaced(kBase, "value = 15.5", "value = " + E + "\ntolerance = 0.002") + kEpsR +
                          "\n[[targets]]\nname = \"sigma_t\"\ntest = \"tension\"\nfigure = \"peak_stress_MPa\"\nvalue = " + st +
                          "\ntolerance = 0.002\n\n[[stages]]\nname = \"tension\"\ntargets = [\"sigma_t\"]\n"
                          "parameters = [\"eps_r\"]\nmethod = \"bobyqa\"\nmax_evaluations = 15\n";
  write(dir / "cal.toml", cal);
  const CalibrationPlan plan = load_calibration((dir / "cal.toml").string());
  const CalibrationOutcome a = run_calibration(plan, options(out));
  ASSERT_TRUE(a.finished);
  EXPECT_EQ(a.exit_code(), 0);

  // The linear stage: one run, the factor value / figure, one run to confirm: 1.6 within 1 %.
  EXPECT_EQ(stage_evaluations(a, 0), 2u);
  EXPECT_NEAR(a.calibrated[0], 1.6, 0.016);
  // BOBYQA on eps_r: 3.6e-3 within 1 % (the peak is within 0.2 % of the target's).
  EXPECT_NEAR(a.calibrated[1], 3.6e-3, 3.6e-5);
  EXPECT_GE(stage_evaluations(a, 1), 2u);
  EXPECT_LE(stage_evaluations(a, 1), 15u);
  // The final check: every target within its tolerance at the calibrated values.
  const CalibrationEvaluation& last = a.evaluations.back();
  EXPECT_EQ(last.stage, plan.stages.size());
  EXPECT_TRUE(last.all_met());
  EXPECT_EQ(last.new_runs, 0u);  // the stage's best evaluation ran that case already
  EXPECT_GT(a.ran, 0);
  EXPECT_EQ(std::size_t(a.ran), a.distinct_runs);

  // calibration.csv: a header and a row per evaluation.
  const std::string csv = read(out / "calibration.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "stage,eval,stage_eval,status,modulus_x,eps_r,E_mean,E_std,sigma_t_mean,sigma_t_std,objective,runs,seeds,runs_wall_s");
  EXPECT_EQ(std::size_t(std::count(csv.begin(), csv.end(), '\n')), a.evaluations.size() + 1);
  EXPECT_NE(csv.find("\nelastic,1,1,ok,1,0.0028,"), std::string::npos) << csv;
  // calibration.md: the targets reached, the parameters beside the material's.
  const std::string md = read(out / "calibration.md");
  EXPECT_NE(md.find("Every target is within its tolerance."), std::string::npos) << md;
  EXPECT_NE(md.find("| E | tension | youngs_modulus_GPa | "), std::string::npos) << md;
  EXPECT_NE(md.find("| `material.E_GPa` | 5 | 8.0"), std::string::npos) << md;
  // The calibrated case file: a test case that includes it in place of the material is the
  // final check's run, to the bit.
  const std::string calibrated = read(out / "tiny_calibrated.toml");
  EXPECT_NE(calibrated.find("include = \"../mat.toml\""), std::string::npos) << calibrated;
  write(dir / "tension_calibrated.toml", replaced(kTension, "include = \"mat.toml\"", "include = \"out/tiny_calibrated.toml\""));
  const CaseSpec cs = load_case((dir / "tension_calibrated.toml").string());
  EXPECT_EQ(cs.material.E, 5.0 * a.calibrated[0] * 1e9);
  EXPECT_EQ(cs.material.eps_r, a.calibrated[1]);
  EXPECT_EQ(case_digest(cs), evaluation_runs(plan, a.calibrated, {true})[0].digest);

  // Again: every run is read from its row.toml, none is started, the same bytes come out.
  std::map<std::string, fs::file_time_type> rows;
  for (const auto& d : fs::directory_iterator(out / "runs")) rows[d.path().string()] = fs::last_write_time(d.path() / "row.toml");
  EXPECT_EQ(rows.size(), a.distinct_runs);
  const CalibrationOutcome b = run_calibration(plan, options(out));
  EXPECT_EQ(b.ran, 0);
  EXPECT_EQ(std::size_t(b.reused), a.distinct_runs);
  EXPECT_EQ(b.calibrated, a.calibrated);
  EXPECT_EQ(b.evaluations.size(), a.evaluations.size());
  EXPECT_EQ(read(out / "calibration.csv"), csv);
  std::size_t folders = 0;
  for (const auto& d : fs::directory_iterator(out / "runs")) {
    ++folders;
    EXPECT_EQ(fs::last_write_time(d.path() / "row.toml"), rows[d.path().string()]) << d.path();
  }
  EXPECT_EQ(folders, rows.size());
}

// Two tests in one evaluation, two runs at once: the same figures as one at a time, and each
// run with one OpenMP thread whatever this process has.
TEST(CalibrationRun, ParallelRunsGiveTheSameFigures) {
  std::string cal = replaced(kBase, "case = \"tension.toml\"\n",
                             "case = \"tension.toml\"\n\n[tests.smooth]\ncase = \"tension.toml\"\n"
                             "sets = [\"loading.platens=smooth\"]\n");
  cal = replaced(cal, "targets = [\"E\"]", "targets = [\"E\", \"E2\"]");
  cal = replaced(cal, "method = \"linear\"", "method = \"neldermead\"\nmax_evaluations = 1");
  cal += "\n[[targets]]\nname = \"E2\"\ntest = \"smooth\"\nfigure = \"youngs_modulus_GPa\"\nvalue = 15.5\n";
  const std::string old = std::getenv("OMP_NUM_THREADS") ? std::getenv("OMP_NUM_THREADS") : "";
  setenv("OMP_NUM_THREADS", "2", 1);
  std::vector<std::vector<double>> means;
  for (int jobs : {2, 1}) {
    const fs::path dir = setup("jobs" + std::to_string(jobs), replaced(cal, "name = \"tiny\"", "name = \"tiny\"\nfinal_check = false"));
    const CalibrationPlan plan = load_calibration((dir / "cal.toml").string());
    const CalibrationOutcome o = run_calibration(plan, options(dir / "out", jobs));
    ASSERT_EQ(o.evaluations.size(), 1u);
    const CalibrationEvaluation& e = o.evaluations.back();
    ASSERT_EQ(e.runs, 2u);
    EXPECT_EQ(e.status, "ok");
    means.push_back({e.figures[0].mean, e.figures[1].mean});
    for (const auto& d : fs::directory_iterator(dir / "out" / "runs"))
      EXPECT_NE(read(d.path() / "summary.json").find("\"threads\": 1,"), std::string::npos) << d.path();
  }
  if (old.empty()) unsetenv("OMP_NUM_THREADS");
  else setenv("OMP_NUM_THREADS", old.c_str(), 1);
  EXPECT_EQ(means[0], means[1]);
  EXPECT_NE(means[0][0], means[0][1]);  // rough and smooth platens differ: two different runs
}

// Every run blows up (exit code 3): the evaluation counts as failed, with the large objective,
// and a stage without a completed evaluation stops the calibration.
TEST(CalibrationRun, BlowUpIsAFailedEvaluation) {
  const fs::path dir = setup("blowup", replaced(kBase, "case = \"tension.toml\"", "case = \"tension.toml\"\nsets = [\"solver.safety_factor=1.5\"]"));
  const CalibrationPlan plan = load_calibration((dir / "cal.toml").string());
  try {
    run_calibration(plan, options(dir / "out"));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("stage elastic: no evaluation completed"), std::string::npos) << e.what();
  }
  const std::string csv = read(dir / "out" / "calibration.csv");
  EXPECT_NE(csv.find("\nelastic,1,1,blow-up,1,,,1e+06,1,,"), std::string::npos) << csv;
  std::size_t blown = 0;
  for (const auto& d : fs::directory_iterator(dir / "out" / "runs"))
    blown += read(d.path() / "row.toml").find("status = \"blow-up\"") != std::string::npos;
  EXPECT_EQ(blown, 1u);  // recorded: a later call reads it instead of running it again
}

// A target naming a figure that the runs do not produce: an error naming both, after the run.
TEST(CalibrationRun, AFigureNoRunGivesIsNamed) {
  std::string cal = replaced(kBase, "figure = \"youngs_modulus_GPa\"\nvalue = 15.5", "figure = \"onset_imaginary_fraction\"\nat_least = 0.5");
  const fs::path dir = setup("nofigure", replaced(cal, "method = \"linear\"", "method = \"bobyqa\""));
  const CalibrationPlan plan = load_calibration((dir / "cal.toml").string());
  try {
    run_calibration(plan, options(dir / "out"));
    FAIL() << "no error";
  } catch (const CaseError& e) {
    ASSERT_EQ(e.lines.size(), 1u);
    for (const char* part : {"cal.toml: target E: figure \"onset_imaginary_fraction\" is not among the figures of test tension's run",
                             "peak_stress_MPa, strain_at_peak, youngs_modulus_GPa"})
      EXPECT_NE(e.lines[0].find(part), std::string::npos) << part << " not in " << e.lines[0];
  }
}
