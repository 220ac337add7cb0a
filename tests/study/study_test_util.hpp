// What the study tests share: a temp folder per program, a study over a base case written beside it,
// its error lines, and its CSV tables read back.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "host/case/case_file.hpp"
#include "host/study/study.hpp"
#include "tests/support/temp_dir.hpp"

namespace gbdvib::study_test {

namespace fs = std::filesystem;
using namespace gbdvib;

// A fresh folder per test program, removed at its exit.
inline const fs::path& temp_dir() { return gbdvib::testing::program_temp_dir("gbdvib_study_"); }

using gbdvib::testing::read;
using gbdvib::testing::write;

// A quick homogeneous case (cases/ucs_homogeneous.toml shrunk to 10 mm × 20 mm at 2 mm).
const std::string kHomogeneous = R"(
[case]
name = "tiny"
[geometry]
height_mm = 20.0
thickness_mm = 10.0
[mesh]
size_mm = 2.0
[loading]
platens = "smooth"
[stop]
steps = 300
[output]
progress = false
)";

// The same specimen in the paper's granite, with grains of a few mm: a seed changes it.
inline std::string granite(long long steps) {
  return "include = \"" + (fs::path(GBDVIB_SOURCE_DIR) / "cases" / "granite.toml").string() + "\"\n" +
         R"(
[case]
name = "tiny_granite"
[geometry]
height_mm = 20.0
thickness_mm = 10.0
[mesh]
size_mm = 2.0
[grains]
mean_size_mm = 4.0
[loading]
platens = "smooth"
[output]
progress = false
[stop]
steps = )" + std::to_string(steps) + "\n";
}

// A study in `folder` of the temp dir, over a base case beside it.
inline StudyPlan plan_of(const std::string& folder, const std::string& base_text, const std::string& study_text) {
  const fs::path dir = temp_dir() / folder;
  write(dir / "base.toml", base_text);
  write(dir / "study.toml", study_text);
  return load_study((dir / "study.toml").string());
}

inline std::vector<std::string> errors_of(const std::string& study_text, const std::string& base_text = kHomogeneous) {
  try {
    plan_of("errors", base_text, study_text);
  } catch (const CaseError& e) {
    return e.lines;
  }
  ADD_FAILURE() << "no CaseError for:\n" << study_text;
  return {};
}

// The study fails with exactly one line, holding every one of `parts`.
inline void expect_one(const std::string& study_text, const std::vector<std::string>& parts,
                const std::string& base_text = kHomogeneous) {
  const auto lines = errors_of(study_text, base_text);
  ASSERT_EQ(lines.size(), 1u) << ::testing::PrintToString(lines);
  for (const auto& p : parts) EXPECT_NE(lines[0].find(p), std::string::npos) << "'" << p << "' not in: " << lines[0];
}

inline std::vector<std::string> labels(const StudyPlan& p) {
  std::vector<std::string> l;
  for (const StudyRun& r : p.runs) l.push_back(r.label);
  return l;
}

using Table = std::vector<std::vector<std::string>>;
inline Table csv(const fs::path& p) {
  Table t;
  std::istringstream in(read(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) row.push_back(cell);
    if (!line.empty() && line.back() == ',') row.push_back("");
    t.push_back(row);
  }
  return t;
}
inline std::size_t column(const Table& t, const std::string& name) {
  for (std::size_t k = 0; k < t[0].size(); ++k)
    if (t[0][k] == name) return k;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// Two study tables hold the same cells, all but the runs' wall times.
inline void expect_same_but_wall_time(const Table& a, const Table& b) {
  ASSERT_EQ(a.size(), b.size());
  const std::size_t wall = column(a, "wall_time_s");
  for (std::size_t r = 0; r < a.size(); ++r)
    for (std::size_t c = 0; c < a[r].size(); ++c)
      if (c != wall || r == 0) {
        EXPECT_EQ(a[r][c], b[r][c]) << "row " << r << " column " << a[0][c];
      }
}

}  // namespace gbdvib::study_test
