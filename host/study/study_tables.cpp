// The study's tables (host/study/study_tables.hpp), written from the rows alone, so a resumed or
// sharded study writes the same bytes.
#include "host/study/study_tables.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "host/case/atomic_file.hpp"
#include "host/case/text_file.hpp"

namespace gbdvib {

namespace {

const StudyRow* row_of(const std::vector<StudyRow>& rows, const std::string& label) {
  for (const StudyRow& r : rows)
    if (r.label == label) return &r;
  return nullptr;
}

std::string number_cell(double x) { return std::isnan(x) ? "" : shortest(x); }

}  // namespace

void write_table(const std::string& path, const std::string& text) {
  AtomicFile file(path, "the study table", ".tmp." + std::to_string(::getpid()));
  std::FILE* f = std::fopen(file.tmp().c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write the study table");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(path + ": cannot write the study table");
  file.commit();
}

std::vector<std::string> figure_names(const std::vector<StudyRow>& rows) {
  std::vector<std::string> names;
  for (const StudyRow& r : rows)
    for (const HeadlineFigure& f : r.figures)
      if (std::find(names.begin(), names.end(), f.name) == names.end()) names.push_back(f.name);
  return names;
}

void write_study_csv(const std::string& path, const StudyPlan& plan, const std::vector<StudyRow>& rows) {
  const std::vector<std::string> names = figure_names(rows);
  std::string head = "label";
  for (const StudyParameter& p : plan.parameters) head += "," + csv_field(p.key);
  head += ",seed,status,gbdvib_version,source_commit";
  for (const std::string& n : names) head += "," + csv_field(n);
  std::string t = head + "\n";
  for (const StudyRun& run : plan.runs) {
    const StudyRow* r = row_of(rows, run.label);
    if (!r) continue;  // not reached (an interrupted study)
    std::string line = csv_field(run.label);
    for (std::size_t k = 0; k < plan.parameters.size(); ++k) line += "," + csv_field(plan.parameters[k].cells[run.value[k]]);
    line += "," + run.seed + "," + r->status + "," + csv_field(r->gbdvib_version) + "," + csv_field(r->source_commit);
    for (const std::string& n : names) {
      const HeadlineFigure* g = find_figure(*r, n);
      line += "," + (g ? shortest(g->value) : std::string());
    }
    t += line + "\n";
  }
  write_table(path, t);
}

std::vector<CombinationSummary> summarise(const StudyPlan& plan, const std::vector<StudyRow>& rows,
                                          const std::vector<std::string>& names) {
  std::vector<CombinationSummary> out(plan.combination_labels.size());
  std::vector<std::vector<std::vector<double>>> values(out.size(), std::vector<std::vector<double>>(names.size()));
  for (const StudyRun& run : plan.runs) {
    CombinationSummary& s = out[run.combination];
    ++s.runs;
    const StudyRow* r = row_of(rows, run.label);
    if (!r || r->status != "completed") continue;  // a blow-up's figures stop at the blow-up
    ++s.n;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (const HeadlineFigure* g = find_figure(*r, names[k])) values[run.combination][k].push_back(g->value);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t c = 0; c < out.size(); ++c) {
    for (const std::vector<double>& v : values[c]) {
      double mean = nan, sd = nan;
      if (!v.empty()) {
        mean = 0;
        for (double x : v) mean += x;
        mean /= double(v.size());
      }
      if (v.size() >= 2) {  // the sample standard deviation, n − 1 in the denominator
        double ss = 0;
        for (double x : v) ss += (x - mean) * (x - mean);
        sd = std::sqrt(ss / double(v.size() - 1));
      }
      out[c].mean.push_back(mean);
      out[c].sd.push_back(sd);
    }
  }
  return out;
}

void write_summary_csv(const std::string& path, const StudyPlan& plan, const std::vector<StudyRow>& rows) {
  const std::vector<std::string> names = figure_names(rows);
  const std::vector<CombinationSummary> sum = summarise(plan, rows, names);
  std::string head = "combination";
  for (const StudyParameter& p : plan.parameters) head += "," + csv_field(p.key);
  head += ",runs,n";
  for (const std::string& n : names) head += "," + csv_field(n + "_mean") + "," + csv_field(n + "_std");
  std::string t = head + "\n";
  for (std::size_t c = 0; c < sum.size(); ++c) {
    const StudyRun* first = nullptr;
    for (const StudyRun& r : plan.runs)
      if (r.combination == c) {
        first = &r;
        break;
      }
    std::string line = csv_field(plan.combination_labels[c]);
    for (std::size_t k = 0; k < plan.parameters.size(); ++k)
      line += "," + csv_field(first ? plan.parameters[k].cells[first->value[k]] : std::string());
    line += "," + std::to_string(sum[c].runs) + "," + std::to_string(sum[c].n);
    for (std::size_t k = 0; k < names.size(); ++k) line += "," + number_cell(sum[c].mean[k]) + "," + number_cell(sum[c].sd[k]);
    t += line + "\n";
  }
  write_table(path, t);
}

}  // namespace gbdvib
