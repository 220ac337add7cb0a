// Running a study (host/study/study_runner.hpp): one run after another, finished runs skipped, an
// interrupted run continued from its checkpoint, then the tables and the Hoek–Brown fits.
#include "host/study/study_runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "host/case/case_file.hpp"
#include "host/run/checkpoint.hpp"
#include "host/run/end_criteria.hpp"
#include "host/run/interrupt.hpp"
#include "host/run/run_folder.hpp"
#include "host/study/study_hoek_brown.hpp"
#include "host/study/study_tables.hpp"
#include "host/case/text_file.hpp"
#include "host/version.hpp"

namespace gbdvib {

namespace fs = std::filesystem;

namespace {

void write_row(const std::string& dir, const StudyPlan& plan, const StudyRun& run, const std::string& digest,
               const StudyRow& row, double wall_s) {
  RowRecord rec;
  rec.header = row.status == "failed"
                   ? "# One run of study " + plan.name + " (gbdvib study): it failed (message); the study's tables (an\n"
                     "# SFUT's, not reference_ucs.csv) hold it as failed, and the next call runs it again.\n"
                   : "# One run of study " + plan.name + " (gbdvib study): written after the run; the study skips the run\n"
                     "# while this file holds the digest of its case.\n";
  rec.digest = digest;
  rec.seed = run.seed;
  rec.wall_s = wall_s;
  for (std::size_t k = 0; k < plan.parameters.size(); ++k)
    rec.parameters.push_back({plan.parameters[k].key, plan.parameters[k].values[run.value[k]]});
  write_row_file(dir, row, rec);
}

using Clock = std::chrono::steady_clock;

// A run that failed: its row.toml says so (status "failed", the reason, this build), read back, so
// that every shard's tables hold the same row for it whichever shard ran it. The run is not
// finished: the next call runs it again and overwrites this row.
StudyRow record_failure(const std::string& dir, const StudyPlan& plan, const StudyRun& run, const std::string& digest,
                        const std::string& why, double wall_s) {
  StudyRow row;
  row.label = run.label;
  row.status = "failed";
  row.message = why;
  row.gbdvib_version = version();
  row.source_commit = source_commit();
  fs::create_directories(dir);
  write_row(dir, plan, run, digest, row, wall_s);
  if (!read_failed_row(dir, digest, row)) throw std::runtime_error(dir + "/row.toml: cannot read back the study row");
  return row;
}

std::string peak_text(const StudyRow& r) {
  const HeadlineFigure* p = find_figure(r, "peak_stress_MPa");
  if (!p) return "";
  char b[48];
  std::snprintf(b, sizeof b, " (peak %.4g MPa)", p->value);
  return b;
}

// One run of `cs` into `dir`, continued from its checkpoint where it has one; a run that ended
// (completed or blow-up) has its row.toml written, with `extra` figures after the run's own, and
// read back. `again_head` repeats the progress line's head after the run's own progress lines;
// `end` ends the line that says how it ended ("\n", or "," when more of the line follows).
struct Executed {
  StudyRow row;            // as its row.toml holds it (a failed run's too)
  std::string failure;     // the run threw: why
  int interrupted_by = 0;  // the signal that stopped it
};

Executed execute(const StudyPlan& plan, const StudyRun& run, const CaseSpec& cs, const std::string& dir,
                 const std::string& digest, const std::string& again_head, const std::vector<HeadlineFigure>& extra,
                 const StudyOptions& opt, const char* end = "\n") {
  Executed out;
  RunOptions ro;
  ro.out_dir = dir;
  ro.handle_signals = opt.handle_signals;
  ro.restart = resumable_checkpoint(dir, cs);
  ro.interrupt_at_step = opt.interrupt_at_step;
  if (!ro.restart.empty()) {
    say(opt.log, " continuing from its checkpoint.h5 ...");
    std::error_code ec;
    fs::remove(dir + "/row.toml", ec);  // that of a try that failed after the checkpoint: this try replaces it
  } else {
    remove_run_files(dir);  // a run of another case, or one that failed: its files are not this run's
  }
  // The run's own progress line (stderr) comes between the two halves of ours.
  const bool run_progress = cs.progress;
  if (run_progress) say(opt.log, "\n");
  const auto t0 = Clock::now();
  RunResult r;
  try {
    r = run_case(cs, ro);
  } catch (const std::exception& e) {
    out.failure = e.what();
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string again = run_progress ? again_head : "";
  if (!out.failure.empty()) {
    say(opt.log, "%s failed after %.1f s: %s\n", again.c_str(), wall, out.failure.c_str());
    out.row = record_failure(dir, plan, run, digest, out.failure, wall);
    return out;
  }
  if (r.interrupted_by) {
    out.interrupted_by = r.interrupted_by;
    say(opt.log, "%s interrupted after %.1f s (signal %d); the study stops, and a later call goes on from here\n",
        again.c_str(), wall, r.interrupted_by);
    return out;
  }
  StudyRow& row = out.row;
  row.label = run.label;
  row.status = r.blew_up ? "blow-up" : "completed";
  row.message = r.blew_up ? r.diagnosis : r.stop_reason;
  row.figures = r.figures;
  row.figures.insert(row.figures.end(), extra.begin(), extra.end());
  row.gbdvib_version = version();  // run_case ran in this process: this build
  row.source_commit = source_commit();
  write_row(dir, plan, run, digest, row, wall);
  // The tables are written from what row.toml holds, so a resumed study gives the same bytes.
  if (!read_finished_row(dir, digest, row)) throw std::runtime_error(dir + "/row.toml: cannot read back the study row");
  if (r.blew_up) say(opt.log, "%s blow-up after %.1f s, recorded: %s%s", again.c_str(), wall, r.diagnosis.c_str(), end);
  else say(opt.log, "%s done in %.1f s%s%s", again.c_str(), wall, peak_text(row).c_str(), end);
  return out;
}

}  // namespace

int StudyOutcome::exit_code() const {
  if (interrupted_by) return 128 + interrupted_by;
  return failed > 0 || blew_up > 0 ? 1 : 0;
}

bool parse_shard(const std::string& text, int& shard, int& shards, std::string& why) {
  int k = 0, n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 1 || k > n) {
    why = "--shard " + text + ": must be K/N with 1 <= K <= N (this process runs the study's runs K, K + N, ...)";
    return false;
  }
  shard = k;
  shards = n;
  return true;
}

std::string study_out_dir(const StudyPlan& plan, const StudyOptions& opt) {
  return opt.out_dir.empty() ? "out/study/" + plan.name : opt.out_dir;
}

std::string run_dir(const std::string& out_dir, const StudyRun& run) { return out_dir + "/runs/" + run.label; }

std::string reference_run_dir(const std::string& out_dir, const StudyRun& run) {
  return out_dir + "/reference_runs/" + run.label;
}

std::string resumable_checkpoint(const std::string& dir, const CaseSpec& cs) {
  const std::string cp = dir + "/checkpoint.h5";
  std::error_code ec;
  if (!fs::is_regular_file(cp, ec)) return "";
  // A finished run's row (or one of another case) ends it; a failed try's row does not: the
  // checkpoint says by its own digest whether it is of this case.
  if (fs::exists(dir + "/row.toml", ec) && row_status(dir) != "failed") return "";
  try {
    EngineCheckpoint e;
    LoopState s;
    read_checkpoint(cp, restart_digest(cs.resolved_toml), e, s);
  } catch (const std::exception&) {
    return "";  // of another case, or unreadable: run from the start
  }
  return cp;
}

StudyOutcome run_study(const StudyPlan& plan, const StudyOptions& opt) {
  StudyOutcome out;
  out.out_dir = study_out_dir(plan, opt);
  fs::create_directories(out.out_dir + "/runs");
  const bool own_ucs = plan.sfut_reference == SfutReference::own_ucs;
  const std::size_t total = plan.runs.size();
  // A signal between two runs is seen here; one during a run's set-up, by its time loop.
  if (opt.handle_signals) install_interrupt_handlers();
  // A run this call does not run enters the tables by what its folders hold: its finished or failed
  // row (in the tables as in those of the shard that ran it) and its own UCS's finished row.
  enum class Held { finished, failed, pending };
  const auto read_held = [&](const StudyRun& run, bool with_reference) {
    StudyRow row, urow;
    if (own_ucs && with_reference && read_finished_row(reference_run_dir(out.out_dir, run), run.ucs_digest, urow))
      out.reference_rows.push_back(std::move(urow));
    const std::string dir = run_dir(out.out_dir, run);
    Held held = Held::pending;
    if (read_finished_row(dir, run.digest, row)) held = Held::finished;
    else if (read_failed_row(dir, run.digest, row)) held = Held::failed;
    if (held != Held::pending) out.rows.push_back(std::move(row));
    return held;
  };
  // Where a signal stopped this call: the runs from there on still enter the tables by what their
  // folders hold, so an interrupted shard, often the last to write, leaves the others' rows in them.
  std::size_t stopped_at = total;
  bool stopped_after_reference = false;  // its own UCS row already in reference_rows
  for (std::size_t i = 0; i < total; ++i) {
    const StudyRun& run = plan.runs[i];
    if (opt.handle_signals && interrupt_signal() != 0) {
      out.interrupted_by = interrupt_signal();
      stopped_at = i;
      say(opt.log, "study %s: interrupted (signal %d) before run %zu/%zu; a later call goes on from here\n",
          plan.name.c_str(), out.interrupted_by, i + 1, total);
      break;
    }
    const std::string dir = run_dir(out.out_dir, run);
    const std::string udir = own_ucs ? reference_run_dir(out.out_dir, run) : "";
    StudyRow row, urow;
    if (opt.tables_only || int(i % std::size_t(opt.shards)) != opt.shard - 1) {  // not this call's run
      const Held held = read_held(run, true);
      ++(held == Held::finished ? out.other_finished : held == Held::failed ? out.other_failed : out.other_pending);
      continue;
    }
    const std::string head = "study " + plan.name + ": run " + std::to_string(i + 1) + "/" + std::to_string(total) +
                             " " + run.label;
    say(opt.log, "%s ...", head.c_str());
    if (read_finished_row(dir, run.digest, row)) {
      if (own_ucs && read_finished_row(udir, run.ucs_digest, urow)) out.reference_rows.push_back(std::move(urow));
      ++out.skipped;
      if (row.status == "blow-up") ++out.blew_up;
      say(opt.log, " skipped (finished%s)\n", row.status == "blow-up" ? ", blow-up" : "");
      out.rows.push_back(std::move(row));
      continue;
    }
    const CaseSpec* cs = &run.cs;
    CaseSpec own;
    std::vector<HeadlineFigure> extra;
    if (own_ucs) {  // the specimen's own UCS first: the SFUT is released at its fraction of it
      if (read_finished_row(udir, run.ucs_digest, urow)) {
        say(opt.log, " its own UCS finished%s,", peak_text(urow).c_str());
      } else {
        say(opt.log, " its own UCS first ...");
        Executed u = execute(plan, run, run.ucs_cs, udir, run.ucs_digest, head + " (its own UCS) ...", {}, opt, ",");
        if (u.interrupted_by) {
          out.interrupted_by = u.interrupted_by;
          stopped_at = i;
          break;
        }
        if (!u.failure.empty()) {
          ++out.failed;
          out.rows.push_back(record_failure(dir, plan, run, run.digest, "its own UCS run failed: " + u.failure, 0));
          continue;
        }
        ++out.references_ran;
        urow = std::move(u.row);
      }
      out.reference_rows.push_back(urow);
      // Its peak is the UCS only when it ended past the peak (not at a strain, time or step limit).
      const HeadlineFigure* peak = find_figure(urow, "peak_stress_MPa");
      std::string why;
      if (urow.status == "blow-up") {
        why = "its own UCS run blew up (" + udir + "/row.toml): no reference to release at";
      } else if (urow.message != kPostPeakStop || !peak || !(peak->value > 0)) {
        why = "its own UCS run (" + udir + ") ended by \"" + urow.message + "\", not past its peak (\"" +
              kPostPeakStop + "\"): its largest stress is not its UCS; raise that limit in study.reference_set";
      } else {
        try {
          own = own_ucs_case(plan, run, peak->value);
          cs = &own;
          extra.push_back({"reference_ucs_MPa", peak->value});
        } catch (const CaseError& e) {
          char ucs[32];
          std::snprintf(ucs, sizeof ucs, "%.4g", peak->value);
          why = "with its own UCS of " + std::string(ucs) + " MPa: " + join(e.lines, "; ");
        }
      }
      if (!why.empty()) {
        ++out.failed;
        say(opt.log, " failed: %s\n", why.c_str());
        out.rows.push_back(record_failure(dir, plan, run, run.digest, why, 0));
        continue;
      }
      char b[96];
      std::snprintf(b, sizeof b, " then the SFUT, released at %.4g MPa ...",
                    cs->sfut.release_fraction * cs->sfut.reference_ucs * 1e-6);
      say(opt.log, "%s", b);
    }
    Executed e = execute(plan, run, *cs, dir, run.digest, head + " ...", extra, opt);
    if (e.interrupted_by) {
      out.interrupted_by = e.interrupted_by;
      stopped_at = i;
      stopped_after_reference = own_ucs;
      break;
    }
    if (!e.failure.empty()) {
      ++out.failed;
      out.rows.push_back(std::move(e.row));
      continue;
    }
    ++out.ran;
    if (e.row.status == "blow-up") ++out.blew_up;
    out.rows.push_back(std::move(e.row));
  }
  for (std::size_t j = stopped_at; j < total; ++j) read_held(plan.runs[j], !(j == stopped_at && stopped_after_reference));

  if (opt.tables_only)
    say(opt.log, "study %s: tables only (nothing ran): of its %zu runs, %d are finished, %d failed and %d not yet\n",
        plan.name.c_str(), total, out.other_finished, out.other_failed, out.other_pending);
  else if (opt.shards > 1)
    say(opt.log, "study %s: shard %d/%d; of the other shards' %d runs, %d are finished, %d failed and %d not yet: "
                 "the tables hold every finished or failed run\n",
        plan.name.c_str(), opt.shard, opt.shards, out.other_finished + out.other_failed + out.other_pending,
        out.other_finished, out.other_failed, out.other_pending);
  write_study_csv(out.out_dir + "/study.csv", plan, out.rows);
  write_summary_csv(out.out_dir + "/study_summary.csv", plan, out.rows);
  if (own_ucs) {  // the own UCS runs in tables of their own: the same labels, one row per run
    write_study_csv(out.out_dir + "/reference_ucs.csv", plan, out.reference_rows);
    write_summary_csv(out.out_dir + "/reference_ucs_summary.csv", plan, out.reference_rows);
  }
  if (opt.tables_only)
    say(opt.log, "study %s: tables in %s/study.csv and study_summary.csv\n", plan.name.c_str(), out.out_dir.c_str());
  else
    say(opt.log, "study %s: %d ran, %d skipped (finished), %d failed, %d blew up; tables in %s/study.csv and "
                 "study_summary.csv\n",
        plan.name.c_str(), out.ran, out.skipped, out.failed, out.blew_up, out.out_dir.c_str());
  if (own_ucs && opt.tables_only)
    say(opt.log, "study %s: %zu own UCS runs have a result; their tables in %s/reference_ucs.csv and "
                 "reference_ucs_summary.csv\n",
        plan.name.c_str(), out.reference_rows.size(), out.out_dir.c_str());
  else if (own_ucs)
    say(opt.log, "study %s: %d own UCS runs ran, %zu have a result; their tables in %s/reference_ucs.csv and "
                 "reference_ucs_summary.csv\n",
        plan.name.c_str(), out.references_ran, out.reference_rows.size(), out.out_dir.c_str());
  if (has_confining_parameter(plan)) {
    const std::vector<HoekBrownGroup> fits = study_hoek_brown(plan, out.rows);
    write_hoek_brown_json(out.out_dir + "/hoek_brown.json", fits);
    for (const HoekBrownGroup& g : fits) {
      const std::string who = g.group.empty() ? "" : " [" + g.group + "]";
      if (!g.ok) {
        say(opt.log, "study %s: Hoek-Brown fit%s: none: %s\n", plan.name.c_str(), who.c_str(), g.error.c_str());
        continue;
      }
      std::string res;
      for (double x : g.fit.residuals) res += (res.empty() ? "" : ", ") + shortest(std::round(x * 1e-3) * 1e-3);
      say(opt.log,
          "study %s: Hoek-Brown fit%s over %zu confining pressures: sigma_c %.4g MPa, m_i %.4g, RMS residual %.3g MPa, "
          "R^2 %.6f; residuals (MPa): %s (%s/hoek_brown.json)\n",
          plan.name.c_str(), who.c_str(), g.sigma3_MPa.size(), g.fit.sigma_c * 1e-6, g.fit.m_i, g.fit.rms_residual * 1e-6,
          g.fit.r2, res.c_str(), out.out_dir.c_str());
    }
  }
  return out;
}

}  // namespace gbdvib
