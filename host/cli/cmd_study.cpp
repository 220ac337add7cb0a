// `gbdvib study`: the plan on the terminal (--dry-run), or the study run (host/cli/cmd_study.hpp).
#include "host/cli/cmd_study.hpp"

#include <cstdio>
#include <filesystem>

#include "kernels/engine.hpp"
#include "host/study/study.hpp"

namespace gbdvib {
namespace {

const char* mode_name(StudyMode m) { return m == StudyMode::zip ? "zip" : "grid"; }

int print_plan(const StudyPlan& plan, const std::string& out) {
  std::size_t finished = 0;
  const std::string seeds = plan.seeds.empty() ? "" : ", x " + std::to_string(plan.seeds.size()) + " seeds";
  std::printf("study %s: %zu runs (%zu combinations, %s%s) of %s; outputs in %s/\n", plan.name.c_str(),
              plan.runs.size(), plan.combination_labels.size(), mode_name(plan.mode), seeds.c_str(), plan.base.c_str(),
              out.c_str());
  if (plan.sfut_reference == SfutReference::own_ucs)
    std::printf("study %s: sfut_reference = \"own_ucs\": each SFUT is released at sfut.release_fraction of the peak of "
                "its own specimen's uniaxial run (loading.test = \"uniaxial_compression\", run first, in %s/reference_runs/)\n",
                plan.name.c_str(), out.c_str());
  for (const StudyRun& run : plan.runs) {
    const std::string dir = run_dir(out, run);
    StudyRow row;
    const bool done = read_finished_row(dir, run.digest, row);
    std::error_code ec;
    // "failed": it failed last time (row.toml says why) and runs again; "changed": a row.toml of
    // another case (the base or a value changed since): it reruns.
    StudyRow failed;
    const char* state = done                                        ? "finished"
                        : read_failed_row(dir, run.digest, failed)  ? "failed"
                        : std::filesystem::exists(dir + "/row.toml", ec) ? "changed"
                                                                         : "to run";
    finished += done;
    std::string sets, own;
    for (const std::string& s : run.sets) sets += " --set " + s;
    if (plan.sfut_reference == SfutReference::own_ucs && !done) {  // its own UCS run first, then the SFUT
      const std::string udir = reference_run_dir(out, run);
      StudyRow urow;
      const bool ucs_done = read_finished_row(udir, run.ucs_digest, urow);
      StudyRow ufailed;
      own = std::string(" (its own UCS run: ") +
            (ucs_done                                          ? "finished"
             : read_failed_row(udir, run.ucs_digest, ufailed)  ? "failed"
             : std::filesystem::exists(udir + "/row.toml", ec) ? "changed"
                                                               : "to run") +
            ")";
    }
    std::printf("  %-9s %s%s:%s\n", state, run.label.c_str(), own.c_str(), sets.c_str());
    if (!done && !failed.message.empty()) std::printf("            it failed last time: %s\n", failed.message.c_str());
  }
  std::printf("study %s: valid; %zu of %zu runs finished, %zu to run (dry run: nothing ran)\n", plan.name.c_str(),
              finished, plan.runs.size(), plan.runs.size() - finished);
  return 0;
}

}  // namespace

int cmd_study(const std::string& study_path, const std::string& out_dir, bool dry_run, const std::string& shard,
              bool tables_only) {
  StudyOptions opt;
  if (!shard.empty()) {
    std::string why;
    if (!parse_shard(shard, opt.shard, opt.shards, why)) {
      std::fprintf(stderr, "error: %s\n", why.c_str());
      return 2;
    }
  }
  const StudyPlan plan = load_study(study_path);  // every run validated before any starts
  opt.out_dir = out_dir;
  opt.handle_signals = true;
  if (dry_run) return print_plan(plan, study_out_dir(plan, opt));
  opt.tables_only = tables_only;
  // --tables runs nothing on the device: it reads rows and writes tables, so it starts no Kokkos (no
  // device context beside the shards running on it, none needed on a login node without a GPU).
  if (tables_only) return run_study(plan, opt).exit_code();  // 0: no run of this call failed
  KernelScope kernels;
  return run_study(plan, opt).exit_code();
}

}  // namespace gbdvib
