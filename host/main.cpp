// The command line: gbdvib run | check | grains. Exit codes: 0 done, 1 failure, 2 bad input,
// 3 stopped by the numerical blow-up guard.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>
#include <cstdio>
#include <iostream>

#include "host/case_file.hpp"
#include "host/cmd_grains.hpp"
#include "host/run.hpp"

namespace {

int cmd_check(const std::string& path, const std::vector<std::string>& sets) {
  const gbdvib::CaseSpec cs = gbdvib::load_case(path, sets);
  std::cout << "# " << path << ": valid; the resolved case:\n" << cs.resolved_toml << "\n";
  return 0;
}

int cmd_run(const std::string& path, const std::vector<std::string>& sets, std::string out) {
  const gbdvib::CaseSpec cs = gbdvib::load_case(path, sets);  // validates before any work
  if (out.empty()) out = "out/" + cs.name;
  Kokkos::ScopeGuard kokkos;
  gbdvib::RunOptions opt;
  opt.out_dir = out;
  const gbdvib::RunResult r = gbdvib::run_case(cs, opt);
  if (r.blew_up) {
    std::fprintf(stderr, "gbdvib: %s\ngbdvib: the last good state (step before the failed check) is in %s/last_good_state.h5\n",
                 r.diagnosis.c_str(), out.c_str());
    return 3;
  }
  std::printf("%s: %zu cells, %zu nodes, %lld steps of %.4g s; stopped: %s\n", cs.name.c_str(), r.cells,
              r.nodes, r.steps, r.dt, r.stop_reason.c_str());
  std::printf("  peak stress %.3f MPa at strain %.5f; E %.3f GPa; energy balance error %.3g %%\n",
              r.peak_stress * 1e-6, r.strain_at_peak, r.youngs_modulus * 1e-9, 100 * r.balance_error);
  std::printf("  wall %.2f s (time loop %.2f s, %.3g cell-steps/s); outputs in %s/\n", r.wall_s, r.loop_wall_s,
              r.loop_wall_s > 0 ? double(r.cells) * r.steps / r.loop_wall_s : 0.0, out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gbdvib: grain-based discretized virtual internal bond simulator of rock fracture"};
  app.require_subcommand(1);
  std::string case_path, out;
  std::vector<std::string> sets;

  auto* run = app.add_subcommand("run", "run a case; outputs go to out/<case-name>/ unless --out");
  run->add_option("case", case_path, "case file (TOML)")->required();
  run->add_option("--set", sets, "override a case key: section.key=value (repeatable)");
  run->add_option("--out", out, "output folder");

  auto* check = app.add_subcommand("check", "validate a case and print it resolved; do nothing else");
  check->add_option("case", case_path, "case file (TOML)")->required();
  check->add_option("--set", sets, "override a case key: section.key=value (repeatable)");

  auto* grains = app.add_subcommand("grains", "write the microstructure alone: grains.h5 (+ .xdmf), grains.png, statistics");
  grains->add_option("case", case_path, "case file (TOML) with [[minerals]]")->required();
  grains->add_option("--set", sets, "override a case key: section.key=value (repeatable)");
  grains->add_option("--out", out, "output folder (default out/<case-name>)");

  CLI11_PARSE(app, argc, argv);
  try {
    if (check->parsed()) return cmd_check(case_path, sets);
    if (grains->parsed()) return gbdvib::cmd_grains(case_path, sets, out);
    return cmd_run(case_path, sets, out);
  } catch (const gbdvib::CaseError& e) {
    for (const auto& l : e.lines) std::fprintf(stderr, "error: %s\n", l.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gbdvib: error: %s\n", e.what());
    return 1;
  }
}
