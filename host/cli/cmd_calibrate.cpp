// `gbdvib calibrate`: the plan on the terminal (--dry-run), or the calibration run
// (host/cli/cmd_calibrate.hpp).
#include "host/cli/cmd_calibrate.hpp"

#include <cstdio>

#include "host/calibrate/calibrate.hpp"
#include "host/case/text_file.hpp"

namespace gbdvib {
namespace {

std::string wanted(const CalibrationTarget& g) {
  std::string s;
  if (g.value) s = "= " + shortest(*g.value) + " within " + shortest(100 * g.tolerance) + " %";
  if (g.at_least) s += ">= " + shortest(*g.at_least);
  if (g.at_most) s += std::string(g.at_least ? ", " : "") + "<= " + shortest(*g.at_most);
  return s;
}

std::size_t runs_of(const CalibrationPlan& plan, const std::vector<bool>& tests) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < plan.tests.size(); ++i)
    if (tests[i]) n += std::max<std::size_t>(1, plan.tests[i].confining_MPa.size()) * std::max<std::size_t>(1, plan.seeds.size());
  return n;
}

int print_plan(const CalibrationPlan& plan, const std::string& out) {
  std::printf("calibration %s (%s): material %s; outputs in %s/ (%s, calibration.csv, calibration.md)\n", plan.name.c_str(),
              plan.file.c_str(), plan.material.c_str(), out.c_str(), plan.output.c_str());
  std::vector<std::string> seeds;
  for (long long s : plan.seeds) seeds.push_back(std::to_string(s));
  std::printf("  seeds: %s; sets: %s\n", seeds.empty() ? "none (homogeneous)" : join(seeds, ", ").c_str(),
              plan.sets.empty() ? "none" : join(plan.sets, " ").c_str());
  std::printf("  tests:\n");
  for (std::size_t i = 0; i < plan.tests.size(); ++i) {
    const CalibrationTest& t = plan.tests[i];
    std::vector<bool> one(plan.tests.size(), false);
    one[i] = true;
    std::vector<std::string> c;
    for (double x : t.confining_MPa) c.push_back(shortest(x));
    std::printf("    %-10s %s: %zu runs per evaluation%s%s\n", t.name.c_str(), t.case_path.c_str(), runs_of(plan, one),
                c.empty() ? "" : ", confining pressures (MPa) ", join(c, ", ").c_str());
  }
  std::printf("  parameters:\n");
  for (const CalibrationParameter& p : plan.parameters) {
    std::vector<std::string> keys;
    for (std::size_t k = 0; k < p.keys.size(); ++k) keys.push_back(p.keys[k] + " (" + shortest(p.base[k]) + ")");
    std::printf("    %-10s %s in [%s, %s], start %s: %s%s\n", p.name.c_str(), p.scale ? "factor" : "value",
                shortest(p.lower).c_str(), shortest(p.upper).c_str(), parameter_text(p, p.start).c_str(),
                p.scale ? "x on " : "", join(keys, ", ").c_str());
  }
  std::printf("  targets:\n");
  for (const CalibrationTarget& g : plan.targets) {
    const CalibrationTest& t = plan.tests[g.test];
    const std::string at = g.confining >= 0 ? " at sigma3 " + shortest(t.confining_MPa[g.confining]) + " MPa" : "";
    std::printf("    %-10s %s %s%s %s, weight %s\n", g.name.c_str(), t.name.c_str(), g.figure.c_str(), at.c_str(),
                wanted(g).c_str(), shortest(g.weight).c_str());
  }
  std::printf("  stages:\n");
  std::size_t most = 0;
  for (std::size_t s = 0; s < plan.stages.size(); ++s) {
    const CalibrationStage& st = plan.stages[s];
    std::vector<std::string> t, p;
    for (std::size_t i : st.targets) t.push_back(plan.targets[i].name);
    for (std::size_t i : st.parameters) p.push_back(plan.parameters[i].name);
    const std::size_t per = runs_of(plan, tests_of(plan, st.targets));
    most += per * std::size_t(st.max_evaluations);
    std::printf("    %zu %-10s %-10s %s by %s: at most %d evaluations x %zu runs\n", s + 1, st.name.c_str(),
                method_name(st.method), join(t, ", ").c_str(), join(p, ", ").c_str(), st.max_evaluations, per);
  }
  if (plan.final_check) {
    std::vector<std::size_t> all;
    for (std::size_t i = 0; i < plan.targets.size(); ++i) all.push_back(i);
    const std::size_t per = runs_of(plan, tests_of(plan, all));
    most += per;
    std::printf("    then the final check of every target: %zu runs\n", per);
  }
  std::printf("calibration %s: valid; at most %zu runs (fewer where stages stop early or runs repeat; dry run: nothing ran)\n",
              plan.name.c_str(), most);
  return 0;
}

}  // namespace

int cmd_calibrate(const std::string& path, const std::string& out_dir, int jobs, bool dry_run) {
  const CalibrationPlan plan = load_calibration(path);  // every problem before any run
  CalibrationOptions opt;
  opt.out_dir = out_dir;
  opt.jobs = jobs;
  opt.handle_signals = true;
  if (dry_run) return print_plan(plan, calibration_out_dir(plan, opt));
  return run_calibration(plan, opt).exit_code();
}

}  // namespace gbdvib
