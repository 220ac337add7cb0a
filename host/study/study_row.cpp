// A run's row.toml (host/study/study_row.hpp): what a study or a calibration keeps of a finished run,
// and how it is read back.
#include "host/study/study_row.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "host/case/text_file.hpp"

namespace gbdvib {

namespace fs = std::filesystem;

const HeadlineFigure* find_figure(const StudyRow& r, const std::string& name) {
  for (const HeadlineFigure& f : r.figures)
    if (f.name == name) return &f;
  return nullptr;
}

bool read_row(const std::string& dir, const std::string& digest, StudyRow& row) {
  const std::string path = dir + "/row.toml";
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error&) {
    return false;  // a damaged row: the run is neither finished nor failed
  }
  if (t["digest"].value_or(std::string()) != digest) return false;
  row.label = t["label"].value_or(std::string());
  row.status = t["status"].value_or(std::string());
  row.message = t["message"].value_or(std::string());
  row.wall_s = t["run_wall_s"].value_or(0.0);
  row.gbdvib_version = t["gbdvib_version"].value_or(std::string());
  row.source_commit = t["source_commit"].value_or(std::string());
  row.figures.clear();
  if (const toml::table* f = t["figures"].as_table()) {
    // toml++ keeps keys sorted; the file's line order is the run's figure order.
    std::vector<std::pair<std::size_t, HeadlineFigure>> fs;
    for (const auto& [k, v] : *f)
      if (const auto x = v.value<double>()) fs.push_back({v.source().begin.line, {std::string(k.str()), *x}});
    std::stable_sort(fs.begin(), fs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& e : fs) row.figures.push_back(std::move(e.second));
  }
  return true;
}

std::string row_status(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(dir + "/row.toml", ec)) return "";
  try {
    return toml::parse_file(dir + "/row.toml")["status"].value_or(std::string());
  } catch (const toml::parse_error&) {
    return "";
  }
}

bool read_finished_row(const std::string& dir, const std::string& digest, StudyRow& row) {
  return read_row(dir, digest, row) && (row.status == "completed" || row.status == "blow-up");
}

bool read_failed_row(const std::string& dir, const std::string& digest, StudyRow& row) {
  return read_row(dir, digest, row) && row.status == "failed";
}

namespace {
bool bare_key(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}
std::string toml_key(const std::string& s) { return bare_key(s) ? s : toml_string(s); }
}  // namespace

void write_row_file(const std::string& dir, const StudyRow& row, const RowRecord& rec) {
  std::string t = rec.header;
  t += "label = " + toml_string(row.label) + "\n";
  t += "digest = " + toml_string(rec.digest) + "\n";
  t += "status = " + toml_string(row.status) + "\n";
  t += "gbdvib_version = " + toml_string(row.gbdvib_version) + "\n";
  t += "source_commit = " + toml_string(row.source_commit) + "\n";
  t += "message = " + toml_string(row.message) + "\n";
  if (!rec.seed.empty()) t += "seed = " + rec.seed + "\n";
  t += "run_wall_s = " + toml_float(rec.wall_s) + "\n";
  t += "\n[parameters]\n";
  for (const auto& [key, value] : rec.parameters) t += toml_string(key) + " = " + value + "\n";
  t += "\n[figures]  # name (with its unit) = value\n";
  for (const HeadlineFigure& g : row.figures) t += toml_key(g.name) + " = " + toml_float(g.value) + "\n";
  // On disk before it is taken as the run's: a study or calibration resumed after a crash reads
  // a finished run's row, or none (and runs it again), never a lost one it skips.
  write_text_file(dir + "/row.toml", t, /*durable=*/true);
}

}  // namespace gbdvib
