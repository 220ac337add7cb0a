// Calibrations (host/calibrate/calibrate.hpp): the runs of an evaluation, the objective, and the
// calibrated case file. The file is read in host/calibrate/calibrate_file.cpp, the tables are written in
// host/calibrate/calibrate_output.cpp, the runner is host/calibrate/calibrate_runner.cpp.
#include "host/calibrate/calibrate.hpp"
#include "host/calibrate/calibrate_keys.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <system_error>

#include "host/case/case_file.hpp"
#include "host/case/config_file.hpp"
#include "host/study/study.hpp"
#include "host/case/text_file.hpp"

namespace gbdvib {

namespace fs = std::filesystem;

bool CalibrationTarget::hoek_brown() const { return figure == "hoek_brown_sigma_c_MPa" || figure == "hoek_brown_m_i"; }

const char* method_name(CalibrationMethod m) {
  switch (m) {
    case CalibrationMethod::linear: return "linear";
    case CalibrationMethod::bobyqa: return "bobyqa";
    case CalibrationMethod::cobyla: return "cobyla";
    case CalibrationMethod::neldermead: return "neldermead";
  }
  return "?";
}

std::vector<double> CalibrationPlan::start() const {
  std::vector<double> x;
  for (const CalibrationParameter& p : parameters) x.push_back(p.start);
  return x;
}

std::string stage_name(const CalibrationPlan& plan, std::size_t stage) {
  return stage < plan.stages.size() ? plan.stages[stage].name : "final";
}

using namespace calibrate_detail;

// ---- the runs of an evaluation ----

std::vector<std::string> parameter_sets(const CalibrationPlan& plan, const std::vector<double>& x) {
  std::vector<std::string> s;
  for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
    const CalibrationParameter& p = plan.parameters[i];
    for (std::size_t k = 0; k < p.keys.size(); ++k) s.push_back(p.keys[k] + "=" + toml_float(p.key_value(k, x[i])));
  }
  return s;
}

std::vector<CalibrationRun> evaluation_runs(const CalibrationPlan& plan, const std::vector<double>& x,
                                            const std::vector<bool>& tests) {
  std::vector<CalibrationRun> runs;
  std::vector<std::string> errors;
  const std::vector<std::string> params = parameter_sets(plan, x);
  for (std::size_t ti = 0; ti < plan.tests.size(); ++ti) {
    if (!tests[ti]) continue;
    const CalibrationTest& t = plan.tests[ti];
    const int nc = t.confining_MPa.empty() ? 1 : int(t.confining_MPa.size());
    for (int c = 0; c < nc; ++c) {
      const std::vector<long long> seeds = plan.seeds.empty() ? std::vector<long long>{-1} : plan.seeds;
      for (long long seed : seeds) {
        CalibrationRun r;
        r.test = ti;
        r.confining = t.confining_MPa.empty() ? -1 : c;
        r.seed = seed;
        r.label = t.name;
        r.sets = plan.sets;
        r.sets.insert(r.sets.end(), t.sets.begin(), t.sets.end());
        if (r.confining >= 0) {
          r.sets.push_back(std::string(kConfiningKey) + "=" + toml_float(t.confining_MPa[c]));
          r.label += "_s3=" + shortest(t.confining_MPa[c]);
        }
        if (seed >= 0) {
          r.sets.push_back("grains.seed=" + std::to_string(seed));
          r.label += "_seed=" + std::to_string(seed);
        }
        r.sets.insert(r.sets.end(), params.begin(), params.end());
        try {
          r.cs = load_case(t.case_path, r.sets);
          r.digest = case_digest(r.cs);
        } catch (const CaseError& e) {
          for (const std::string& l : e.lines) errors.push_back(plan.file + ": run " + r.label + ": " + l);
          continue;
        }
        runs.push_back(std::move(r));
      }
    }
  }
  if (!errors.empty()) throw CaseError(std::move(errors));
  return runs;
}

std::vector<bool> tests_of(const CalibrationPlan& plan, const std::vector<std::size_t>& targets) {
  std::vector<bool> t(plan.tests.size(), false);
  for (std::size_t i : targets) t[plan.targets[i].test] = true;
  return t;
}

// ---- the objective ----

double target_term(const CalibrationTarget& t, double f) {
  const auto sq = [&](double excess, double ref) {
    const double z = excess / (t.tolerance * std::abs(ref));
    return t.weight * z * z;
  };
  if (t.value) return sq(f - *t.value, *t.value);
  double s = 0;
  if (t.at_least && f < *t.at_least) s += sq(*t.at_least - f, *t.at_least);
  if (t.at_most && f > *t.at_most) s += sq(f - *t.at_most, *t.at_most);
  return s;
}

bool target_met(const CalibrationTarget& t, double f) {
  if (!std::isfinite(f)) return false;
  if (t.value) return std::abs(f - *t.value) <= t.tolerance * std::abs(*t.value);
  return (!t.at_least || f >= *t.at_least) && (!t.at_most || f <= *t.at_most);
}

bool CalibrationEvaluation::all_met() const {
  return status == "ok" && std::all_of(scored.begin(), scored.end(), [&](std::size_t i) { return met[i]; });
}

std::string calibrated_case_text(const CalibrationPlan& plan, const std::vector<double>& x, const std::string& out_dir,
                                 int evaluations) {
  std::error_code ec;
  const fs::path mat = fs::weakly_canonical(fs::absolute(plan.material, ec), ec);
  const fs::path out = fs::weakly_canonical(fs::absolute(out_dir, ec), ec);
  std::string rel = mat.lexically_relative(out).string();
  if (rel.empty()) rel = mat.string();
  std::string t = "# The material " + plan.material + " calibrated by gbdvib calibrate " + plan.file + " (" +
                  std::to_string(evaluations) + " evaluations;\n# calibration.md beside this file says what was reached). "
                  "A test case includes this file in place of the material.\n";
  t += "include = " + toml_string(rel) + "\n";

  // The calibrated keys and the material keys of calibration.sets, by section.
  std::map<std::string, std::string> values;  // key → TOML text
  std::vector<std::string> order;
  for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
    const CalibrationParameter& p = plan.parameters[i];
    for (std::size_t k = 0; k < p.keys.size(); ++k) {
      values[p.keys[k]] = toml_float(p.key_value(k, x[i]));
      order.push_back(p.keys[k]);
    }
  }
  const toml::table doc = toml::parse(plan.material_resolved);
  for (const std::string& s : plan.sets) {
    const std::string k = set_key(s);
    if (!contains(kMaterialSections, key_section(k)) || values.count(k)) continue;
    if (const toml::node* n = resolved_node(doc, k)) {
      values[k] = value_text(*n);
      order.push_back(k);
    }
  }
  for (const std::string& sec : kMaterialSections) {
    std::vector<std::string> keys;
    for (const std::string& k : order)
      if (key_section(k) == sec) keys.push_back(k);
    if (keys.empty()) continue;
    if (sec != "minerals") {
      t += "\n[" + sec + "]\n";
      for (const std::string& k : keys) t += k.substr(sec.size() + 1) + " = " + values[k] + "\n";
      continue;
    }
    // An including file's [[minerals]] replaces the whole list: every entry, every key.
    const toml::array* a = doc.get_as<toml::array>("minerals");
    for (std::size_t i = 0; a && i < a->size(); ++i) {
      const toml::table& e = *a->get(i)->as_table();
      const std::string name = e["name"].value_or(std::string());
      std::vector<std::pair<toml::source_index, std::string>> lines;  // in the resolved case's order
      for (const auto& [k, v] : e) {
        const std::string key = "minerals." + name + "." + std::string(k.str());
        const auto it = values.find(key);
        lines.push_back({v.source().begin.line, std::string(k.str()) + " = " + (it != values.end() ? it->second : value_text(v))});
      }
      std::sort(lines.begin(), lines.end());
      t += "\n[[minerals]]" + std::string(i == 0 ? "  # the whole list: an including file's [[minerals]] replaces the material's" : "") + "\n";
      for (const auto& l : lines) t += l.second + "\n";
    }
  }
  return t;
}

}  // namespace gbdvib
