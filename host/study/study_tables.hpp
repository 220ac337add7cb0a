// The study's tables, study.csv and study_summary.csv, from the rows alone, so a resumed study
// writes the same bytes.
#pragma once
#include <string>
#include <vector>

#include "host/study/study_plan.hpp"
#include "host/study/study_row.hpp"

namespace gbdvib {

// The headline figures' names over the rows, in the order first seen.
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

// Writes a table whole (host/case/atomic_file.hpp) under the temporary name path.tmp.<pid>: shards
// may write the same table at once. Throws std::runtime_error naming path.
void write_table(const std::string& path, const std::string& text);

}  // namespace gbdvib
