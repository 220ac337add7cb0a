// Every TOML file the project ships under cases/ is read by the reader its top-level table calls
// for ([study]: a study, [calibration]: a calibration, otherwise a case, materials included), so a
// key renamed in the code, a value outside its range or a broken include in a shipped file fails
// here rather than in a user's first run. A study or calibration is loaded whole: each of its
// cases resolved with its overrides.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "host/calibrate/calibrate.hpp"
#include "host/case/case_file.hpp"
#include "host/study/study_plan.hpp"

using namespace gbdvib;
namespace fs = std::filesystem;

TEST(ShippedFiles, EveryCaseStudyAndCalibrationFileLoads) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(GBDVIB_SOURCE_DIR) / "cases"))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  ASSERT_GT(files.size(), 20u);
  int studies = 0, calibrations = 0, cases = 0;
  for (const fs::path& f : files) {
    const toml::table doc = toml::parse_file(f.string());
    try {
      if (doc.contains("study")) {
        EXPECT_GT(load_study(f.string()).runs.size(), 0u) << f;
        ++studies;
      } else if (doc.contains("calibration")) {
        load_calibration(f.string());
        ++calibrations;
      } else {
        load_case(f.string());
        ++cases;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
  EXPECT_GT(studies, 0);
  EXPECT_GT(calibrations, 0);
  EXPECT_GT(cases, 0);
}
