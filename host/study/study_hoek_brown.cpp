// The Hoek–Brown fits of a study over the confining pressure (host/study/study_hoek_brown.hpp).
#include "host/study/study_hoek_brown.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "host/study/study_tables.hpp"
#include "host/case/text_file.hpp"

namespace gbdvib {

bool has_confining_parameter(const StudyPlan& plan) {
  for (const StudyParameter& p : plan.parameters)
    if (p.key == kConfiningKey) return true;
  return false;
}

std::vector<HoekBrownGroup> study_hoek_brown(const StudyPlan& plan, const std::vector<StudyRow>& rows) {
  std::size_t conf = plan.parameters.size();
  for (std::size_t k = 0; k < plan.parameters.size(); ++k)
    if (plan.parameters[k].key == kConfiningKey) conf = k;
  if (conf == plan.parameters.size()) return {};
  const std::vector<std::string> names{"peak_stress_MPa"};
  const std::vector<CombinationSummary> sum = summarise(plan, rows, names);

  std::vector<HoekBrownGroup> groups;
  std::map<std::string, std::size_t> index;  // group text → position in `groups`
  std::vector<bool> done(sum.size(), false);
  for (const StudyRun& run : plan.runs) {
    if (done[run.combination]) continue;
    done[run.combination] = true;
    HoekBrownGroup g;
    for (std::size_t k = 0; k < plan.parameters.size(); ++k) {
      if (k == conf) continue;
      g.group_keys.push_back(plan.parameters[k].key);
      g.group_values.push_back(plan.parameters[k].values[run.value[k]]);
      g.group += (g.group.empty() ? "" : ", ") + plan.parameters[k].key + "=" + plan.parameters[k].cells[run.value[k]];
    }
    auto it = index.find(g.group);
    if (it == index.end()) {
      it = index.emplace(g.group, groups.size()).first;
      groups.push_back(g);
    }
    const CombinationSummary& s = sum[run.combination];
    if (s.n > 0 && !std::isnan(s.mean[0])) {
      groups[it->second].sigma3_MPa.push_back(plan.parameters[conf].numbers[run.value[conf]]);
      groups[it->second].sigma1_MPa.push_back(s.mean[0]);
    }
  }
  for (HoekBrownGroup& g : groups) {
    try {
      std::vector<double> s3, s1;  // Pa
      for (double x : g.sigma3_MPa) s3.push_back(x * 1e6);
      for (double x : g.sigma1_MPa) s1.push_back(x * 1e6);
      g.fit = fit_hoek_brown(s3, s1);
      g.ok = true;
    } catch (const std::invalid_argument& e) {
      g.error = e.what();
    }
  }
  return groups;
}

void write_hoek_brown_json(const std::string& path, const std::vector<HoekBrownGroup>& fits) {
  auto list = [](const std::vector<double>& v, double scale) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + shortest(v[i] * scale);
    return s + "]";
  };
  std::string t = "{\n  \"criterion\": \"sigma1 = sigma3 + sigma_c * sqrt(m_i * sigma3 / sigma_c + 1)\",\n";
  t += "  \"sigma3\": " + toml_string(kConfiningKey) +
       ",\n  \"sigma1\": \"the mean peak_stress_MPa of the completed runs at each sigma3\",\n";
  t += "  \"fits\": [";
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const HoekBrownGroup& g = fits[i];
    std::string group = "{";
    for (std::size_t k = 0; k < g.group_keys.size(); ++k)
      group += (k ? ", " : "") + toml_string(g.group_keys[k]) + ": " + g.group_values[k];
    group += "}";
    t += std::string(i ? "," : "") + "\n    {\"group\": " + group + ", \"sigma3_MPa\": " + list(g.sigma3_MPa, 1.0) +
         ", \"sigma1_MPa\": " + list(g.sigma1_MPa, 1.0);
    if (g.ok)
      t += ",\n     \"sigma_c_MPa\": " + shortest(g.fit.sigma_c * 1e-6) + ", \"m_i\": " + shortest(g.fit.m_i) +
           ", \"residuals_MPa\": " + list(g.fit.residuals, 1e-6) + ", \"rms_residual_MPa\": " +
           shortest(g.fit.rms_residual * 1e-6) + ", \"r2\": " + shortest(g.fit.r2) + "}";
    else
      t += ",\n     \"error\": " + toml_string(g.error) + "}";
  }
  t += "\n  ]\n}\n";
  write_table(path, t);
}

}  // namespace gbdvib
