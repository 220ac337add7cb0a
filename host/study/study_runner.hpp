// Running a study (`gbdvib study`): the runs one after another, finished runs skipped, then the
// tables (host/study/study_tables.hpp) and, over a confining pressure, the Hoek–Brown fits.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "host/case/case_spec.hpp"
#include "host/study/study_plan.hpp"
#include "host/study/study_row.hpp"

namespace gbdvib {

struct StudyOptions {
  std::string out_dir;          // DIR; empty: out/study/<name>
  bool handle_signals = false;  // SIGINT/SIGTERM end the running run and the study (the CLI)
  std::FILE* log = stdout;      // the progress lines; nullptr: none
  long long interrupt_at_step = 0;  // > 0: every run behaves as if SIGINT came after this step (tests)
  // --shard K/N: this process runs only the plan's runs i (from 0) with i mod N = K − 1; the
  // others' finished and failed rows are read from disk, so the tables (written from the row files, in
  // plan order) are the same bytes whichever process writes them last, and whatever N.
  int shard = 1, shards = 1;
  // --tables: run nothing; every run is read from disk as another shard's would be, and the
  // tables are written from what has finished or failed so far (a study still running elsewhere).
  bool tables_only = false;
};

struct StudyOutcome {
  int ran = 0, skipped = 0, failed = 0, blew_up = 0;
  int references_ran = 0;       // own UCS runs (sfut_reference = "own_ucs") run by this call
  // Runs this call did not run (other shards', or all with tables_only): finished, failed, not yet.
  int other_finished = 0, other_failed = 0, other_pending = 0;
  int interrupted_by = 0;       // the signal that stopped the study, or 0
  std::vector<StudyRow> rows;   // the runs that have a result, in plan order
  std::vector<StudyRow> reference_rows;  // their own UCS runs that have a result (own_ucs), in plan order
  std::string out_dir;
  int exit_code() const;        // 0 all completed, 1 a run failed or blew up, 128 + signal
};

std::string study_out_dir(const StudyPlan& plan, const StudyOptions& opt);
// Parses "K/N" (1 ≤ K ≤ N); false with `why` set otherwise.
bool parse_shard(const std::string& text, int& shard, int& shards, std::string& why);
std::string run_dir(const std::string& out_dir, const StudyRun& run);
// sfut_reference = "own_ucs": the run's own UCS run, DIR/reference_runs/<label>.
std::string reference_run_dir(const std::string& out_dir, const StudyRun& run);

// An interrupted run (a checkpoint.h5; no row.toml, or a failed try's) continues from its checkpoint when that is
// of this case (checkpoint.hpp: the same case apart from [stop] and [output]): its path; "" otherwise.
std::string resumable_checkpoint(const std::string& run_dir, const CaseSpec& cs);

// Runs what is not finished, one run after another (Kokkos must be initialised), and writes
// the tables. A blow-up is recorded and the study goes on; a run that fails is recorded as failed
// (row.toml, in every shard's tables) and run again by the next call; an interrupted run stops
// the study, and the next call continues that run from its checkpoint.h5.
StudyOutcome run_study(const StudyPlan& plan, const StudyOptions& opt);

}  // namespace gbdvib
