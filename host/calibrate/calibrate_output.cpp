// The calibration's tables (host/calibrate/calibrate.hpp): calibration.csv, one row an evaluation, and
// calibration.md, what was reached against what was wanted.
#include "host/calibrate/calibrate.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "host/case/text_file.hpp"

namespace gbdvib {

// ---- outputs ----

std::string parameter_text(const CalibrationParameter& p, double x) {
  char b[48];
  if (p.scale) std::snprintf(b, sizeof b, "x%.6g", x);
  else std::snprintf(b, sizeof b, "%.6g%s%s", x, p.unit.empty() ? "" : " ", p.unit.c_str());
  return b;
}

namespace {

std::string unit_header(const CalibrationParameter& p) {
  std::string u = p.unit;
  for (std::size_t at; (at = u.find('/')) != std::string::npos;) u.replace(at, 1, "_per_");
  for (char& c : u)
    if (c == '^') c = '_';
  while (u.find("__") != std::string::npos) u.erase(u.find("__"), 1);
  return u.empty() ? p.name : p.name + "_" + u;
}

std::string cell(double x) { return std::isfinite(x) ? shortest(x) : ""; }

std::string g6(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

}  // namespace

std::string calibration_csv(const CalibrationPlan& plan, const std::vector<CalibrationEvaluation>& evals) {
  std::string t = "stage,eval,stage_eval,status";
  for (const CalibrationParameter& p : plan.parameters) t += "," + csv_field(unit_header(p));
  for (const CalibrationTarget& g : plan.targets) t += "," + csv_field(g.name + "_mean") + "," + csv_field(g.name + "_std");
  t += ",objective,runs,seeds,runs_wall_s\n";
  std::vector<std::string> seeds;
  for (long long s : plan.seeds) seeds.push_back(std::to_string(s));
  for (const CalibrationEvaluation& e : evals) {
    t += csv_field(stage_name(plan, e.stage)) + "," + std::to_string(e.number) + "," + std::to_string(e.stage_number) + "," + e.status;
    for (double x : e.x) t += "," + shortest(x);
    for (const TargetFigure& f : e.figures)
      t += f.evaluated && f.n > 0 ? "," + cell(f.mean) + "," + cell(f.sd) : std::string(",,");
    t += "," + shortest(e.objective) + "," + std::to_string(e.runs) + "," + join(seeds, " ") + "," + shortest(e.runs_wall_s) + "\n";
  }
  return t;
}

namespace {

std::string wanted_text(const CalibrationTarget& g) {
  char b[96];
  if (g.value) {
    std::snprintf(b, sizeof b, "%.6g ± %.3g %%", *g.value, 100 * g.tolerance);
    return b;
  }
  std::string s;
  if (g.at_least) s += "≥ " + shortest(*g.at_least);
  if (g.at_most) s += std::string(s.empty() ? "" : ", ") + "≤ " + shortest(*g.at_most);
  return s;
}

std::string figure_text(const TargetFigure& f) {
  if (!f.evaluated || f.n == 0) return "—";
  char b[96];
  if (f.n > 1) std::snprintf(b, sizeof b, "%.6g ± %.3g (n = %zu)", f.mean, f.sd, f.n);
  else std::snprintf(b, sizeof b, "%.6g (n = 1)", f.mean);
  return b;
}

}  // namespace

std::string calibration_markdown(const CalibrationPlan& plan, const CalibrationOutcome& out) {
  const std::vector<CalibrationEvaluation>& ev = out.evaluations;
  // Per target, the evaluation that says what was reached: the final check, else the last
  // evaluation of the last stage that scored it (at that stage's best values).
  std::vector<const CalibrationEvaluation*> reached(plan.targets.size(), nullptr);
  for (const CalibrationEvaluation& e : ev)
    for (std::size_t i : e.scored)
      if (e.status == "ok" && (!reached[i] || e.stage > reached[i]->stage ||
                               (e.stage == reached[i]->stage && e.objective < reached[i]->objective)))
        reached[i] = &e;
  std::string t = "# Calibration " + plan.name + "\n\n";
  t += "From `" + plan.file + "`: the material `" + plan.material + "`, " + std::to_string(plan.stages.size()) + " stages, " +
       std::to_string(ev.size()) + " evaluations" + (plan.final_check ? " (the last the final check of every target)" : "") + ". ";
  std::vector<std::string> seeds;
  for (long long s : plan.seeds) seeds.push_back(std::to_string(s));
  t += seeds.empty() ? "One run per test and evaluation (a homogeneous material: no seeds).\n\n"
                     : "Seeds " + join(seeds, ", ") + ": a figure is the mean over them, ± the sample standard deviation.\n\n";
  char b[256];
  std::snprintf(b, sizeof b,
                "Cost: %zu runs (%d run by this call, %d read from earlier ones), %.1f s of run time in all (one thread "
                "each); this call took %.1f s with %d job%s.\n\n",
                out.distinct_runs, out.ran, out.reused, out.run_wall_s, out.wall_s, out.jobs, out.jobs == 1 ? "" : "s");
  t += b;

  t += "## Targets\n\n| target | test | figure | wanted | reached | within tolerance | at |\n|---|---|---|---|---|---|---|\n";
  bool all = true;
  for (std::size_t i = 0; i < plan.targets.size(); ++i) {
    const CalibrationTarget& g = plan.targets[i];
    const CalibrationEvaluation* e = reached[i];
    std::string fig = g.figure;
    if (g.confining >= 0) fig += " at σ3 = " + shortest(plan.tests[g.test].confining_MPa[g.confining]) + " MPa";
    const bool met = e && e->met[i];
    all = all && met;
    t += "| " + g.name + " | " + plan.tests[g.test].name + " | " + fig + " | " + wanted_text(g) + " | " +
         (e ? figure_text(e->figures[i]) : "—") + " | " + (met ? "yes" : "no") + " | " +
         (e ? stage_name(plan, e->stage) + " #" + std::to_string(e->number) : "not evaluated") + " |\n";
  }
  t += all ? "\nEvery target is within its tolerance.\n" : "\nNot every target is within its tolerance.\n";

  t += "\n## Parameters\n\n| parameter | key | material | calibrated | bounds |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
    const CalibrationParameter& p = plan.parameters[i];
    const double x = out.calibrated.empty() ? p.start : out.calibrated[i];
    const std::string bounds = "[" + shortest(p.lower) + ", " + shortest(p.upper) + "]" + (p.scale ? " (factor)" : "");
    if (p.scale) t += "| " + p.name + " | (factor on its keys) | x1 | " + parameter_text(p, x) + " | " + bounds + " |\n";
    for (std::size_t k = 0; k < p.keys.size(); ++k)
      t += "| " + (p.scale ? std::string() : p.name) + " | `" + p.keys[k] + "` | " + g6(p.base[k]) + " | " +
           g6(p.key_value(k, x)) + " | " + (p.scale ? std::string() : bounds) + " |\n";
  }

  t += "\n## Stages\n\n| stage | method | targets | parameters | evaluations | best objective | targets met |\n"
       "|---|---|---|---|---|---|---|\n";
  for (std::size_t s = 0; s <= plan.stages.size(); ++s) {
    if (s == plan.stages.size() && !plan.final_check) break;
    const CalibrationEvaluation* best = nullptr;
    int n = 0;
    for (const CalibrationEvaluation& e : ev)
      if (e.stage == s) {
        ++n;
        if (e.status == "ok" && (!best || e.objective < best->objective)) best = &e;
      }
    std::vector<std::string> tn, pn;
    const std::vector<std::size_t>& ts = s < plan.stages.size() ? plan.stages[s].targets : std::vector<std::size_t>{};
    if (s < plan.stages.size()) {
      for (std::size_t i : ts) tn.push_back(plan.targets[i].name);
      for (std::size_t i : plan.stages[s].parameters) pn.push_back(plan.parameters[i].name);
    } else {
      tn.push_back("all");
      pn.push_back("—");
    }
    t += "| " + stage_name(plan, s) + " | " + (s < plan.stages.size() ? method_name(plan.stages[s].method) : "check") + " | " +
         join(tn, ", ") + " | " + join(pn, ", ") + " | " + std::to_string(n) + " | " + (best ? g6(best->objective) : "—") +
         " | " + (best && best->all_met() ? "yes" : "no") + " |\n";
  }
  t += "\nEvery evaluation: `calibration.csv`. The calibrated case file, with the exact values: `" + plan.output + "`.\n";
  return t;
}

}  // namespace gbdvib

