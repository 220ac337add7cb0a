// A study over loading.confining_pressure_MPa: the Hoek–Brown fits (host/analysis/hoek_brown.hpp) of its
// peak stresses, and hoek_brown.json.
#pragma once
#include <string>
#include <vector>

#include "host/analysis/hoek_brown.hpp"
#include "host/study/study_plan.hpp"
#include "host/study/study_row.hpp"

namespace gbdvib {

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
