// The command line: gbdvib run | check | grains | pictures | study | calibrate. Exit codes: 0 done, 1 failure,
// 2 bad input (the command line too), 3 stopped by the numerical blow-up guard, 130 / 143
// interrupted by SIGINT / SIGTERM (README.md, "Exit codes", has every command's).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "host/case/case_file.hpp"
#include "host/case/case_warnings.hpp"
#include "host/cli/cmd_calibrate.hpp"
#include "host/cli/cmd_grains.hpp"
#include "host/cli/cmd_pictures.hpp"
#include "host/cli/cmd_study.hpp"
#include "host/run/interrupt.hpp"
#include "host/cli/openmp_env.hpp"
#include "host/run/run.hpp"
#include "host/run/run_folder.hpp"
#include "host/case/text_file.hpp"
#include "host/version.hpp"
#include "kernels/engine.hpp"

namespace {

void print_warnings(const gbdvib::CaseSpec& cs) {
  for (const std::string& w : gbdvib::case_warnings(cs)) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

int cmd_check(const std::string& path, const std::vector<std::string>& sets) {
  const gbdvib::CaseSpec cs = gbdvib::load_case(path, sets);
  print_warnings(cs);
  std::cout << "# " << path << ": valid; the resolved case:\n" << cs.resolved_toml << "\n";
  return 0;
}

// The command that continues an interrupted run: this program as it was called, the case, every
// --set in its order, --out and the checkpoint, each word quoted for the shell where needed.
std::string restart_command(const std::string& exe, const std::string& path, const std::vector<std::string>& sets,
                            const std::string& out) {
  std::string c = gbdvib::shell_word(exe) + " run " + gbdvib::shell_word(path);
  for (const std::string& s : sets) c += " --set " + gbdvib::shell_word(s);
  return c + " --out " + gbdvib::shell_word(out) + " --restart " + gbdvib::shell_word(out + "/checkpoint.h5");
}

int cmd_run(const std::string& exe, const std::string& path, const std::vector<std::string>& sets, std::string out,
            const std::string& restart, bool overwrite) {
  const gbdvib::CaseSpec cs = gbdvib::load_case(path, sets);  // validates before any work
  if (out.empty()) out = "out/" + cs.name;
  if (!restart.empty() && !std::filesystem::is_regular_file(restart)) {
    std::fprintf(stderr, "error: --restart %s: no such checkpoint file (a run writes out/<case>/checkpoint.h5 "
                         "with output.checkpoint_every_steps > 0, and when interrupted)\n", restart.c_str());
    return 2;
  }
  gbdvib::claim_run_folder(out, overwrite, restart);  // another run's files are not mixed with this one's
  print_warnings(cs);
  gbdvib::exit_on_interrupt();  // nothing is written before the run's loop: a signal ends it at once
  gbdvib::KernelScope kernels;
  gbdvib::RunOptions opt;
  opt.out_dir = out;
  opt.restart = restart;
  opt.handle_signals = true;
  const gbdvib::RunResult r = gbdvib::run_case(cs, opt);
  if (r.interrupted_by) {
    std::fprintf(stderr, "gbdvib: %s at step %lld (t = %.9g s); the time series is flushed and the state is in "
                         "%s/checkpoint.h5: continue with\n  %s\n",
                 r.stop_reason.c_str(), r.steps, r.time, out.c_str(), restart_command(exe, path, sets, out).c_str());
    return 128 + r.interrupted_by;
  }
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
  if (cs.approach_velocity > 0) {
    if (!r.approach.done)
      std::printf("  the approach at %.4g m/s never reached %.4g MPa: the whole run was at the approach speed\n",
                  cs.approach_velocity, cs.approach_stress * 1e-6);
    else
      std::printf("  approach at %.4g m/s to %.4g MPa (step %lld), then %.4g m/s%s\n", cs.approach_velocity,
                  r.approach.stress * 1e-6, r.approach.step, cs.platen_velocity,
                  r.approach.broken_bonds ? "" : "; no bond had broken");
    if (r.approach.broken_bonds > 0)
      std::fprintf(stderr, "warning: %lld bonds broke during the approach at %.4g m/s (before the platen slowed at "
                           "%.4g MPa): they cracked at the approach speed; lower loading.approach_stress_MPa\n",
                   r.approach.broken_bonds, cs.approach_velocity, cs.approach_stress * 1e-6);
  }
  if (r.nonlocal_cell_passes > 0)  // the screen of kernels/nonlocal_screen.hpp: what it saved
    std::printf("  nonlocal averages taken in %.3g %% of the interface cell-steps (the rest screened)\n",
                100.0 * double(r.nonlocal_averages) / double(r.nonlocal_cell_passes));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  gbdvib::apply_openmp_defaults(argv);  // first: it may start the program again
  CLI::App app{"gbdvib: grain-based discretized virtual internal bond simulator of rock fracture"};
  app.require_subcommand(1);
  app.set_version_flag("--version", gbdvib::version_line(), "print the version and the source commit of this build");
  std::string case_path, out;
  std::vector<std::string> sets;

  auto* run = app.add_subcommand("run", "run a case; outputs go to out/<case-name>/ unless --out");
  run->add_option("case", case_path, "case file (TOML)")->required();
  run->add_option("--set", sets, "override a case key: section.key=value (repeatable)");
  run->add_option("--out", out, "output folder");
  std::string restart;
  run->add_option("--restart", restart, "continue from a checkpoint.h5 of this case (bitwise the same as not stopping)");
  bool overwrite = false;
  run->add_flag("--overwrite", overwrite, "replace the run that --out holds (only gbdvib's own files there are removed)");

  auto* check = app.add_subcommand("check", "validate a case and print it resolved; do nothing else");
  check->add_option("case", case_path, "case file (TOML)")->required();
  check->add_option("--set", sets, "override a case key: section.key=value (repeatable)");

  auto* grains = app.add_subcommand("grains", "write the microstructure alone: grains.h5 (+ .xdmf), grains.png, statistics");
  grains->add_option("case", case_path, "case file (TOML) with [[minerals]]")->required();
  grains->add_option("--set", sets, "override a case key: section.key=value (repeatable)");
  grains->add_option("--out", out, "output folder (default out/<case-name>)");

  auto* study = app.add_subcommand("study", "run a parameter study (values x seeds over a base case); finished runs are skipped");
  std::string study_path;
  bool dry_run = false;
  study->add_option("study", study_path, "study file (TOML) with [study] and [[study.parameter]]")->required();
  study->add_option("--out", out, "output folder (default out/study/<study-name>)");
  study->add_flag("--dry-run", dry_run, "validate every run and print the plan; run nothing");
  std::string shard;
  auto* shard_opt = study->add_option("--shard", shard, "K/N: run only the runs K, K+N, ... (several processes or a job "
                                                       "array run a study together; the tables hold every finished or failed run)");
  bool tables_only = false;
  study->add_flag("--tables", tables_only, "run nothing: write the tables from the runs finished (or failed) so far")
      ->excludes(shard_opt)
      ->excludes("--dry-run");

  auto* calibrate = app.add_subcommand(
      "calibrate", "fit the material's parameters to targets, stage by stage; finished runs are read, not rerun");
  std::string calibration_path;
  int jobs = 1;
  calibrate->add_option("calibration", calibration_path, "calibration file (TOML): [calibration], [tests.*], [[targets]], "
                                                         "[[parameters]], [[stages]] (docs/calibration.md)")->required();
  calibrate->add_option("--jobs", jobs, "runs at once, each a process with one thread (default 1)")->check(CLI::Range(1, 1024));
  calibrate->add_option("--out", out, "output folder (default out/calibrate/<name>)");
  calibrate->add_flag("--dry-run", dry_run, "validate, print the plan; run nothing");

  auto* pictures = app.add_subcommand(
      "pictures", "draw a run's pictures from OUT_DIR/snapshots.h5: failure_<event>_<step>.png, frames/, animation.mp4");
  std::string pictures_dir;
  gbdvib::PicturesOptions pictures_opt;
  bool no_animation = false, no_inset = false;
  pictures->add_option("run_dir", pictures_dir, "the run's output folder (holding snapshots.h5)")->required();
  pictures->add_option("--out", pictures_opt.out, "folder for the pictures (default: the run's folder)");
  pictures->add_option("--colour-by", pictures_opt.colour_by,
                       "cells coloured by mineral (default), damage, displacement, velocity or fragment");
  pictures->add_flag("--cracks-only", pictures_opt.cracks_only, "cells pale grey, only the cracks in colour");
  pictures->add_option("--ejection-speed", pictures_opt.ejection_speed,
                       "m/s out of the free face (+x) above which a piece is marked ejected (default 1)")
      ->check(CLI::PositiveNumber);
  pictures->add_flag("--no-inset", no_inset, "frames without the stress-strain inset");
  pictures->add_option("--every", pictures_opt.every, "frames of every K-th snapshot (default 1)")->check(CLI::PositiveNumber);
  pictures->add_flag("--no-animation", no_animation, "no animation.mp4 (ffmpeg not needed)");
  pictures->add_option("--width", pictures_opt.width_px, "picture width in px (default 1000)")->check(CLI::Range(200, 8000));
  pictures->add_option("--magnify", pictures_opt.magnification, "displacements drawn x this (default 1)")
      ->check(CLI::PositiveNumber);

  // A word where the subcommand goes that names none: CLI11 would say "A subcommand is required".
  std::string names;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known |= argc > 1 && sub->get_name() == argv[1];
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::fprintf(stderr, "error: unknown subcommand '%s'; the subcommands are %s (gbdvib --help)\n", argv[1],
                 names.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a syntax error is bad input like any other: 2, not CLI11's own codes.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (check->parsed()) return cmd_check(case_path, sets);
    if (grains->parsed()) return gbdvib::cmd_grains(case_path, sets, out);
    if (pictures->parsed()) {
      pictures_opt.animation = !no_animation;
      pictures_opt.inset = !no_inset;
      return gbdvib::cmd_pictures(pictures_dir, pictures_opt);
    }
    if (study->parsed()) return gbdvib::cmd_study(study_path, out, dry_run, shard, tables_only);
    if (calibrate->parsed()) return gbdvib::cmd_calibrate(calibration_path, out, jobs, dry_run);
    return cmd_run(argv[0], case_path, sets, out, restart, overwrite);
  } catch (const gbdvib::CaseError& e) {
    for (const auto& l : e.lines) std::fprintf(stderr, "error: %s\n", l.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gbdvib: error: %s\n", e.what());
    return 1;
  }
}
