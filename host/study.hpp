// Parameter studies (`gbdvib study`): a study file's plan (parameter values × seeds over a base
// case, every run validated before any starts), the runner that skips finished runs, and the
// tables (study.csv, study_summary.csv, hoek_brown.json).
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "case_spec.hpp"
#include "hoek_brown.hpp"
#include "run.hpp"

namespace gbdvib {

// One [[study.parameter]]: a case key as --set takes it and the values it goes through.
struct StudyParameter {
  std::string key;                  // "geometry.height_mm"
  std::vector<std::string> values;  // TOML text of each value as --set takes it: 20.0, "quad"
  std::vector<std::string> cells;   // the same for tables: strings without their quotes
  std::vector<double> numbers;      // the value as a number (NaN for a string or boolean)
  std::vector<std::string> labels;  // one per value: given, or "<key>=<value>"
};

enum class StudyMode { grid, zip };

// One run of the plan: a combination of parameter values, and a seed.
struct StudyRun {
  std::string label;              // unique; the run's folder DIR/runs/<label>
  std::size_t combination = 0;    // index into StudyPlan::combination_labels
  std::vector<std::size_t> value; // per parameter: the index of its value
  std::string seed;               // grains.seed as text; "" for a homogeneous case
  std::vector<std::string> sets;  // the run's overrides: the study's set, parameters, seed
  CaseSpec cs;                    // the base case with `sets` applied, validated
  std::string digest;             // case_digest(cs)
};

struct StudyPlan {
  std::string file;  // the study file as given
  std::string name;
  std::string base;  // the base case's path (from the study file's folder)
  StudyMode mode = StudyMode::grid;
  std::vector<StudyParameter> parameters;
  std::vector<long long> seeds;  // empty: the base's own seed
  std::vector<std::string> sets;
  std::vector<std::string> combination_labels;  // one per combination of parameter values
  std::vector<StudyRun> runs;  // combination by combination, seeds inner
};

// Reads and validates a study file: its keys, then every run's case (load_case of the base with
// the run's overrides). Throws CaseError with one line per problem, each naming the study file,
// the key, the value and what is allowed, before any run.
StudyPlan load_study(const std::string& path);
// The same from text: `source_name` is what errors name (and whose stem is the default name),
// `dir` the folder the base path is taken from.
StudyPlan parse_study(const std::string& text, const std::string& source_name, const std::string& dir);

// FNV-1a (64 bit, hex) of the resolved case text: a run is finished only for the same case.
std::string case_digest(const CaseSpec& cs);

// A run's result as its row.toml holds it.
struct StudyRow {
  std::string label;
  std::string status;  // "completed", "blow-up" (both have a row.toml), "failed" (none)
  std::string message; // stop reason, blow-up diagnosis or failure
  std::vector<Figure> figures;
  double wall_s = 0;   // run_wall_s of its row.toml: the run's wall time when it ran
  // The build that ran it (host/version.hpp), kept in row.toml: a study resumed by a newer build
  // still says which rows the older one gave. "" in a row from before these keys.
  std::string gbdvib_version{}, source_commit{};
};

struct StudyOptions {
  std::string out_dir;          // DIR; empty: out/study/<name>
  bool handle_signals = false;  // SIGINT/SIGTERM end the running run and the study (the CLI)
  std::FILE* log = stdout;      // the progress lines; nullptr: none
  long long interrupt_at_step = 0;  // > 0: every run behaves as if SIGINT came after this step (tests)
  // --shard K/N: this process runs only the plan's runs i (from 0) with i mod N = K − 1; the
  // others' finished rows are read from disk, so the tables (written from the row files, in
  // plan order) are the same bytes whichever process writes them last, and whatever N.
  int shard = 1, shards = 1;
};

struct StudyOutcome {
  int ran = 0, skipped = 0, failed = 0, blew_up = 0;
  int other_finished = 0, other_pending = 0;  // runs of other shards: on disk, or not yet
  int interrupted_by = 0;       // the signal that stopped the study, or 0
  std::vector<StudyRow> rows;   // the runs that have a result, in plan order
  std::string out_dir;
  int exit_code() const;        // 0 all completed, 1 a run failed or blew up, 128 + signal
};

std::string study_out_dir(const StudyPlan& plan, const StudyOptions& opt);
// Parses "K/N" (1 ≤ K ≤ N); false with `why` set otherwise.
bool parse_shard(const std::string& text, int& shard, int& shards, std::string& why);
std::string run_dir(const std::string& out_dir, const StudyRun& run);

// Reads DIR/runs/<label>/row.toml: true, with `row` filled, when it exists and holds `digest`.
bool read_finished_row(const std::string& run_dir, const std::string& digest, StudyRow& row);

// What a row.toml holds beside a StudyRow (a study's runs and a calibration's alike).
struct RowRecord {
  std::string header;  // comment lines at the top, each ending in a newline
  std::string digest;  // case_digest of the run's case
  std::string seed;    // grains.seed as text; "" for a homogeneous case
  double wall_s = 0;
  std::vector<std::pair<std::string, std::string>> parameters;  // key, value as TOML text
};
// Writes run_dir/row.toml atomically: the run is finished for read_finished_row.
void write_row_file(const std::string& run_dir, const StudyRow& row, const RowRecord& rec);

// An interrupted run (a checkpoint.h5, no row.toml) continues from its checkpoint when that is
// of this case (checkpoint.hpp: the same case apart from [stop] and [output]): its path; "" otherwise.
std::string resumable_checkpoint(const std::string& run_dir, const CaseSpec& cs);

// Runs what is not finished, one run after another (Kokkos must be initialised), and writes
// the tables. A blow-up is recorded and the study goes on; an interrupted run stops it, and
// the next call continues that run from its checkpoint.h5.
StudyOutcome run_study(const StudyPlan& plan, const StudyOptions& opt);

// ---- tables (from the rows alone, so a resumed study writes the same bytes) ----

// Figure names over the rows, in the order first seen.
std::vector<std::string> figure_names(const std::vector<StudyRow>& rows);

// Per combination of parameter values: completed runs and, per figure (figure_names order),
// the mean and sample standard deviation over them (NaN where undefined).
struct CombinationSummary {
  std::size_t runs = 0, n = 0;
  std::vector<double> mean, sd;
};
std::vector<CombinationSummary> summarise(const StudyPlan& plan, const std::vector<StudyRow>& rows,
                                          const std::vector<std::string>& names);

void write_study_csv(const std::string& path, const StudyPlan& plan, const std::vector<StudyRow>& rows);
void write_summary_csv(const std::string& path, const StudyPlan& plan, const std::vector<StudyRow>& rows);

// The Hoek–Brown fits of a study over loading.confining_pressure_MPa: one per combination of
// the other parameters, over σ3 = the confining pressure and σ1 = the mean peak_stress_MPa of
// each combination's completed runs.
constexpr const char* kConfiningKey = "loading.confining_pressure_MPa";
struct HoekBrownGroup {
  std::string group;              // the other parameters, "key=value, ..."; "" when none
  std::vector<std::string> group_keys, group_values;
  std::vector<double> sigma3_MPa, sigma1_MPa;  // the points, as the tables hold them
  bool ok = false;
  HoekBrownFit fit;
  std::string error;              // why there is no fit
};
bool has_confining_parameter(const StudyPlan& plan);
std::vector<HoekBrownGroup> study_hoek_brown(const StudyPlan& plan, const std::vector<StudyRow>& rows);
void write_hoek_brown_json(const std::string& path, const std::vector<HoekBrownGroup>& fits);

}  // namespace gbdvib
