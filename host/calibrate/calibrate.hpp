// Calibration (`gbdvib calibrate`): a calibration file's plan (the tests, the targets with their
// weights and tolerances, the parameters with their bounds, the stages in the paper's order),
// validated before any run; the runs of one evaluation; the objective; the outputs
// (calibration.csv, calibration.md, the calibrated case file). The runner, which starts the runs
// as child processes and drives the stages (linear, or NLopt's BOBYQA, COBYLA, Nelder–Mead), is
// in host/calibrate/calibrate_runner.cpp. The file format: docs/calibration.md.
#pragma once
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "host/case/case_spec.hpp"

namespace gbdvib {

// A [tests.<name>] table: a case file (including the material file) run at every evaluation
// that needs it, once per seed, and once per confining pressure when it lists them.
struct CalibrationTest {
  std::string name;
  std::string case_path;              // normalised, from the calibration file's folder
  std::vector<std::string> sets;      // its own overrides, after calibration.sets
  std::vector<double> confining_MPa;  // loading.confining_pressure_MPa of each run; empty: the case's
  bool has_grains = false;
};

// A [[targets]] entry: a figure of a test (the mean over the seeds) wanted at `value` within a
// relative `tolerance`, or wanted at least / at most a bound.
struct CalibrationTarget {
  std::string name;
  std::size_t test = 0;       // index into CalibrationPlan::tests
  std::string figure;         // a summary.json figure, or hoek_brown_sigma_c_MPa / hoek_brown_m_i
  int confining = -1;         // index into the test's confining_MPa; -1: none
  std::optional<double> value, at_least, at_most;
  double tolerance = 0.05;    // relative to the value (to the bound for an inequality)
  double weight = 1.0;
  bool hoek_brown() const;    // a figure of the Hoek–Brown fit over the test's confining pressures
};

// A [[parameters]] entry: one number that sets its keys, each to the number itself or, for a
// scale parameter, each to its base value (the material's) times the number.
struct CalibrationParameter {
  std::string name;
  std::vector<std::string> keys;  // case keys as --set takes them: minerals.quartz.E_GPa
  std::vector<double> base;       // each key's value in the material file
  bool scale = false;
  double lower = 0, upper = 1, start = 0;
  std::string unit;               // for the progress lines and tables: "x" for a factor, else the key's
  double key_value(std::size_t k, double x) const { return scale ? base[k] * x : x; }
};

enum class CalibrationMethod { linear, bobyqa, cobyla, neldermead };
const char* method_name(CalibrationMethod m);

struct CalibrationStage {
  std::string name;
  std::vector<std::size_t> targets, parameters;  // indices into the plan's lists
  CalibrationMethod method = CalibrationMethod::bobyqa;
  int max_evaluations = 20;
  double initial_step = 0.1;  // NLopt's first step, in the normalised [0, 1] space of each parameter
};

struct CalibrationPlan {
  std::string file;      // the calibration file as given
  std::string dir;       // its folder
  std::string name;
  std::string material;  // the material file's path (normalised)
  std::string output;    // the calibrated case file's name (in the output folder)
  std::string material_resolved;  // the material's resolved TOML (with calibration.sets' material keys)
  std::vector<long long> seeds;   // empty: the cases' own grains (a homogeneous material)
  std::vector<std::string> sets;
  bool final_check = true;        // an evaluation of every target at the calibrated values
  std::vector<CalibrationTest> tests;
  std::vector<CalibrationTarget> targets;
  std::vector<CalibrationParameter> parameters;
  std::vector<CalibrationStage> stages;
  std::vector<double> start() const;  // every parameter's start value
};

// Reads and validates a calibration file: its keys, the material and test cases, every
// parameter key at both bounds in every test, the runs of the first evaluation. Throws
// CaseError with one line per problem, each naming the file, the key, the value and what is
// allowed, before any run.
CalibrationPlan load_calibration(const std::string& path);
CalibrationPlan parse_calibration(const std::string& text, const std::string& source_name, const std::string& dir);

// ---- the runs of an evaluation ----

struct CalibrationRun {
  std::size_t test = 0;
  int confining = -1;              // index into the test's confining_MPa, or -1
  long long seed = -1;             // -1: the case's own (homogeneous)
  std::string label;               // <test>[_s3=<MPa>][_seed=<seed>]
  std::vector<std::string> sets;   // every override of the run, as --set takes them
  CaseSpec cs;                     // the test case with `sets`, validated
  std::string digest;              // case_digest(cs): the run's folder runs/<label>_<digest>
};

// The --set overrides that put parameter values `x` (one per parameter) on the keys.
std::vector<std::string> parameter_sets(const CalibrationPlan& plan, const std::vector<double>& x);
// The runs of an evaluation at `x` of the tests marked in `tests` (one flag per test): tests in
// plan order, confining pressures, then seeds. Throws CaseError when a case rejects its overrides.
std::vector<CalibrationRun> evaluation_runs(const CalibrationPlan& plan, const std::vector<double>& x,
                                            const std::vector<bool>& tests);
// The tests that the targets need (one flag per test).
std::vector<bool> tests_of(const CalibrationPlan& plan, const std::vector<std::size_t>& targets);

// ---- an evaluation ----

// A target's figure over the seeds: mean, sample standard deviation (NaN with one seed), count.
struct TargetFigure {
  bool evaluated = false;  // its test ran in this evaluation
  double mean = 0, sd = 0;
  std::size_t n = 0;
};

// What a failed evaluation adds to the objective: a target 1000 tolerances off.
constexpr double kFailedObjective = 1e6;

// weight · ((figure − value) / (tolerance · |value|))², or for a bound the same of the excess
// beyond it (0 where the bound holds).
double target_term(const CalibrationTarget& t, double figure);
// |figure − value| ≤ tolerance · |value|, or the bounds hold.
bool target_met(const CalibrationTarget& t, double figure);

struct CalibrationEvaluation {
  std::size_t stage = 0;         // index into the plan's stages; stages.size(): the final check
  int number = 0;                // from 1, over the whole calibration
  int stage_number = 0;          // from 1, within its stage
  std::vector<double> x;         // every parameter's value
  std::vector<TargetFigure> figures;  // one per target of the plan
  std::vector<bool> met;              // per target: within tolerance (false where not evaluated)
  std::vector<std::size_t> scored;    // the targets in the objective (the stage's)
  std::string status = "ok";     // "ok", "blow-up" (a run blew up), "failed" (a run failed)
  std::string message;           // why it failed
  double objective = 0;
  std::size_t runs = 0, new_runs = 0;
  double runs_wall_s = 0;        // the sum of its runs' wall times, as their row.toml files hold them
  bool all_met() const;          // every scored target met (false for a failed evaluation)
};

std::string stage_name(const CalibrationPlan& plan, std::size_t stage);  // "final" for the final check

// ---- running (host/calibrate/calibrate_runner.cpp) ----

struct CalibrationOptions {
  std::string out_dir;          // empty: out/calibrate/<name>
  int jobs = 1;                 // runs at once, each a child process with one OpenMP thread
  std::string executable;       // the gbdvib binary the runs are started with; empty: this program
  bool handle_signals = false;  // SIGINT/SIGTERM stop the runs (they write checkpoints) and the calibration
  std::FILE* log = stdout;      // the progress lines; nullptr: none
};

struct CalibrationOutcome {
  std::string out_dir;
  std::vector<CalibrationEvaluation> evaluations;
  std::vector<double> calibrated;   // every parameter's value at the end
  int ran = 0, reused = 0;          // runs started as processes, runs read from their row.toml
  std::size_t distinct_runs = 0;    // different runs over all evaluations
  double run_wall_s = 0;            // their wall times summed (row.toml), one thread each
  int jobs = 1;
  int interrupted_by = 0;
  bool finished = false;            // every stage ran and the outputs are written
  double wall_s = 0;                // this call's wall time
  int exit_code() const;            // 0 finished; 128 + signal when interrupted
};

std::string calibration_out_dir(const CalibrationPlan& plan, const CalibrationOptions& opt);

// Runs the stages in order, each from the previous one's best values, then the final check;
// writes calibration.csv after every evaluation, calibration.md and the calibrated case file at
// the end. Runs with a row.toml of their case are read, not run again: a second call with the
// same file and folder runs nothing and writes the same calibration.csv. Throws CaseError (bad
// input found only now: a target's figure that the runs do not produce) or std::runtime_error
// (a stage with no completed evaluation, a file that cannot be written).
CalibrationOutcome run_calibration(const CalibrationPlan& plan, const CalibrationOptions& opt);

// ---- outputs ----

std::string calibration_csv(const CalibrationPlan& plan, const std::vector<CalibrationEvaluation>& evals);
// The calibrated case file: include = the material (relative to out_dir), the whole [[minerals]]
// list when a mineral key is calibrated, and the calibrated keys of the other sections.
std::string calibrated_case_text(const CalibrationPlan& plan, const std::vector<double>& x, const std::string& out_dir,
                                 int evaluations);
std::string calibration_markdown(const CalibrationPlan& plan, const CalibrationOutcome& out);

// A parameter's value with its unit: "x1.732", "39.75 MPa".
std::string parameter_text(const CalibrationParameter& p, double x);

}  // namespace gbdvib
