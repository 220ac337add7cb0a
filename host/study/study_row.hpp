// A run's row.toml: its result as a study or a calibration keeps it; a run is finished while its
// row.toml holds the digest of its case.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "host/run/run.hpp"

namespace gbdvib {

// A run's result as its row.toml holds it.
struct StudyRow {
  std::string label;
  // "completed", "blow-up" (finished), "failed" (the run threw, or its own UCS gave no reference:
  // a study keeps its row.toml so that every shard's tables hold it, and runs it again)
  std::string status;
  std::string message; // stop reason, blow-up diagnosis or failure
  std::vector<HeadlineFigure> figures;
  double wall_s = 0;   // run_wall_s of its row.toml: the run's wall time when it ran
  // The build that ran it (host/version.hpp), kept in row.toml: a study resumed by a newer build
  // still says which rows the older one gave. "" in a row from before these keys.
  std::string gbdvib_version{}, source_commit{};
};

// The figure of that name in the row, or nullptr.
const HeadlineFigure* find_figure(const StudyRow& r, const std::string& name);

// Reads DIR/runs/<label>/row.toml: true, with `row` filled, when it exists and holds `digest`
// (whatever its status).
bool read_row(const std::string& run_dir, const std::string& digest, StudyRow& row);
// read_row of a finished run: status "completed" or "blow-up". A failed run is not finished.
bool read_finished_row(const std::string& run_dir, const std::string& digest, StudyRow& row);
// The status in run_dir/row.toml, whatever its digest; "" when there is none or it does not parse.
std::string row_status(const std::string& run_dir);
// read_row of a run that failed (status "failed").
bool read_failed_row(const std::string& run_dir, const std::string& digest, StudyRow& row);

// What a row.toml holds beside a StudyRow (a study's runs and a calibration's alike).
struct RowRecord {
  std::string header;  // comment lines at the top, each ending in a newline
  std::string digest;  // case_digest of the run's case
  std::string seed;    // grains.seed as text; "" for a homogeneous case
  double wall_s = 0;
  std::vector<std::pair<std::string, std::string>> parameters;  // key, value as TOML text
};
// Writes run_dir/row.toml atomically: with status "completed" or "blow-up", the run is finished
// for read_finished_row.
void write_row_file(const std::string& run_dir, const StudyRow& row, const RowRecord& rec);

}  // namespace gbdvib
