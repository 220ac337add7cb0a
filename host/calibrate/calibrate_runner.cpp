// The calibration runner (host/calibrate/calibrate.hpp): an evaluation's runs as child processes of the
// gbdvib binary (`gbdvib run CASE --set … --out DIR`, one OpenMP thread each, at most --jobs at
// once), each run's row.toml (the study's, so a finished run is read and not run again), the
// figures and objective of an evaluation, and the stages: linear, or NLopt's BOBYQA, COBYLA and
// Nelder–Mead over the stage's parameters normalised to [0, 1].
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlopt.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "host/calibrate/calibrate.hpp"
#include "host/calibrate/linear_step.hpp"
#include "host/case/case_file.hpp"
#include "host/analysis/hoek_brown.hpp"
#include "host/run/interrupt.hpp"
#include "host/study/study.hpp"
#include "host/case/text_file.hpp"

extern char** environ;

namespace gbdvib {

namespace fs = std::filesystem;

int CalibrationOutcome::exit_code() const { return interrupted_by ? 128 + interrupted_by : 0; }

std::string calibration_out_dir(const CalibrationPlan& plan, const CalibrationOptions& opt) {
  return opt.out_dir.empty() ? "out/calibrate/" + plan.name : opt.out_dir;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// ---- summary.json ----

// A JSON string at `i` (just past its opening quote); `i` ends past the closing quote.
std::string json_string(const std::string& s, std::size_t& i) {
  std::string o;
  while (i < s.size() && s[i] != '"') {
    if (s[i] == '\\' && i + 1 < s.size()) {
      const char c = s[++i];
      o += c == 'n' ? '\n' : c == 't' ? '\t' : c;
    } else {
      o += s[i];
    }
    ++i;
  }
  ++i;
  return o;
}

// The string value of a top-level "key": "…" of summary.json; "" when it has none.
std::string json_field(const std::string& s, const std::string& key) {
  std::size_t at = s.find("\n  \"" + key + "\": \"");
  if (at == std::string::npos) return "";
  at += key.size() + 8;
  return json_string(s, at);
}

// summary.json's "figures" object, as write_summary writes it: {"name": number, …} on one line.
bool json_figures(const std::string& s, std::vector<HeadlineFigure>& out) {
  std::size_t i = s.find("\"figures\": {");
  if (i == std::string::npos) return false;
  i += 12;
  for (;;) {
    while (i < s.size() && (s[i] == ' ' || s[i] == ',')) ++i;
    if (i >= s.size()) return false;
    if (s[i] == '}') return true;
    if (s[i] != '"') return false;
    ++i;
    HeadlineFigure f;
    f.name = json_string(s, i);
    while (i < s.size() && (s[i] == ' ' || s[i] == ':')) ++i;
    if (s.compare(i, 4, "null") == 0) {  // a figure that is not finite (json_number)
      f.value = std::numeric_limits<double>::quiet_NaN();
      i += 4;
      out.push_back(std::move(f));
      continue;
    }
    char* end = nullptr;
    f.value = std::strtod(s.c_str() + i, &end);
    if (end == s.c_str() + i) return false;
    i = std::size_t(end - s.c_str());
    out.push_back(std::move(f));
  }
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string last_line(const std::string& path) {
  std::istringstream in(read_file(path));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

const HeadlineFigure* figure_of(const StudyRow& r, const std::string& name) {
  for (const HeadlineFigure& f : r.figures)
    if (f.name == name) return &f;
  return nullptr;
}

// The environment of a run: one OpenMP thread, not bound (with OMP_PROC_BIND, each one-thread
// child would be pinned to the first core, all of them to the same one).
std::vector<std::string> child_environment() {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string s = *e;
    const std::string k = s.substr(0, s.find('='));
    if (k != "OMP_NUM_THREADS" && k != "OMP_PROC_BIND" && k != "OMP_PLACES") env.push_back(s);
  }
  env.push_back("OMP_NUM_THREADS=1");
  env.push_back("OMP_PROC_BIND=false");
  return env;
}

struct Interrupted {
  int signal;
};

// ---- the runs of one evaluation, as child processes ----

class Runner {
 public:
  Runner(const CalibrationPlan& plan, const CalibrationOptions& opt, std::string out_dir)
      : plan_(plan), opt_(opt), out_(std::move(out_dir)), env_(child_environment()) {
    exe_ = opt.executable;
    if (exe_.empty()) {
      std::error_code ec;
      exe_ = fs::read_symlink("/proc/self/exe", ec).string();
      if (ec) throw std::runtime_error("calibrate: cannot find this program's path (/proc/self/exe): " + ec.message());
    }
  }
  int ran = 0;                        // runs started by this call
  std::size_t reused() const { return read_.size(); }  // finished runs of earlier calls, read

  std::string dir_of(const CalibrationRun& r) const { return out_ + "/runs/" + r.label + "_" + r.digest; }

  // Every run's row: read where finished, else run (at most opt.jobs at once). `fresh` counts
  // the runs started. Throws Interrupted after the running ones have stopped.
  std::vector<StudyRow> run(const std::vector<CalibrationRun>& runs, const std::vector<std::string>& params,
                            std::size_t& fresh) {
    std::vector<StudyRow> rows(runs.size());
    std::vector<std::size_t> unfinished;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const std::string dir = dir_of(runs[i]);
      if (!read_finished_row(dir, runs[i].digest, rows[i])) unfinished.push_back(i);
      else if (!mine_.count(dir)) read_.insert(dir);
    }
    fresh = unfinished.size();
    struct Child {
      pid_t pid;
      std::size_t run;
      Clock::time_point t0;
    };
    std::vector<Child> running;
    std::size_t next = 0;
    int signal = 0;
    bool forwarded = false;
    while (next < unfinished.size() || !running.empty()) {
      if (opt_.handle_signals && interrupt_signal()) signal = interrupt_signal();
      while (!signal && running.size() < std::size_t(std::max(1, opt_.jobs)) && next < unfinished.size()) {
        const std::size_t i = unfinished[next++];
        running.push_back({spawn(runs[i]), i, Clock::now()});
      }
      if (signal && !forwarded) {  // a SIGTERM to this process alone reaches the runs too
        for (const Child& c : running) kill(c.pid, signal);
        forwarded = true;
      }
      if (running.empty()) break;
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid == 0 || (pid < 0 && errno == EINTR)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      if (pid < 0) throw std::runtime_error(std::string("calibrate: waitpid: ") + std::strerror(errno));
      const auto it = std::find_if(running.begin(), running.end(), [&](const Child& c) { return c.pid == pid; });
      if (it == running.end()) continue;
      const Child c = *it;
      running.erase(it);
      ++ran;
      mine_.insert(dir_of(runs[c.run]));
      rows[c.run] = finish(runs[c.run], params, status, since(c.t0), signal != 0);
    }
    if (signal) throw Interrupted{signal};
    return rows;
  }

 private:
  const CalibrationPlan& plan_;
  const CalibrationOptions& opt_;
  std::string out_, exe_;
  std::vector<std::string> env_;
  std::set<std::string> mine_, read_;  // run folders: run by this call, read from earlier calls

  pid_t spawn(const CalibrationRun& r) {
    const std::string dir = dir_of(r);
    fs::create_directories(dir);
    std::vector<std::string> args = {exe_, "run", plan_.tests[r.test].case_path};
    for (const std::string& s : r.sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    args.push_back("--out");
    args.push_back(dir);
    const std::string restart = resumable_checkpoint(dir, r.cs);
    if (!restart.empty()) {
      args.push_back("--restart");
      args.push_back(restart);
    } else {
      args.push_back("--overwrite");  // the folder is this run's: what an earlier, failed try left goes
    }
    std::vector<char*> argv, envp;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (std::string& e : env_) envp.push_back(e.data());
    envp.push_back(nullptr);
    const std::string log = dir + "/run.log";
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = 0;
    const int err = posix_spawn(&pid, exe_.c_str(), &fa, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&fa);
    if (err != 0) throw std::runtime_error("calibrate: cannot start " + exe_ + ": " + std::strerror(err));
    return pid;
  }

  // The row of a run that has ended: completed (exit 0) or blow-up (exit 3) get a row.toml.
  StudyRow finish(const CalibrationRun& r, const std::vector<std::string>& params, int status, double wall,
                  bool interrupted) {
    const std::string dir = dir_of(r);
    StudyRow row;
    row.label = r.label;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code == 0 || code == 3) {
      const std::string s = read_file(dir + "/summary.json");
      std::vector<HeadlineFigure> figures;
      if (json_figures(s, figures)) {
        row.status = code == 3 ? "blow-up" : "completed";
        row.message = code == 3 ? json_field(s, "diagnosis") : json_field(s, "stop_reason");
        row.figures = std::move(figures);
        row.gbdvib_version = json_field(s, "gbdvib_version");  // the child's build
        row.source_commit = json_field(s, "source_commit");
        RowRecord rec;
        rec.header = "# One run of calibration " + plan_.name + " (gbdvib calibrate): written after the run; the "
                     "calibration reads it\n# instead of running the case again while this file holds its digest.\n";
        rec.digest = r.digest;
        rec.seed = r.seed >= 0 ? std::to_string(r.seed) : "";
        rec.wall_s = wall;
        for (const std::string& p : params) rec.parameters.push_back({p.substr(0, p.find('=')), p.substr(p.find('=') + 1)});
        write_row_file(dir, row, rec);
        // What the evaluation sees is what row.toml holds: a later call reads the same numbers.
        if (!read_finished_row(dir, r.digest, row)) throw std::runtime_error(dir + "/row.toml: cannot read back the run's row");
        return row;
      }
      row.status = "failed";
      row.message = "exit code " + std::to_string(code) + " but no figures in " + dir + "/summary.json";
      return row;
    }
    row.status = interrupted ? "interrupted" : "failed";
    row.message = "exit code " + std::to_string(code) + " (" + dir + "/run.log: " + last_line(dir + "/run.log") + ")";
    return row;
  }
};

// ---- the calibration ----

class Calibration {
 public:
  Calibration(const CalibrationPlan& plan, const CalibrationOptions& opt, CalibrationOutcome& out)
      : plan_(plan), opt_(opt), out_(out), runner_(plan, opt, out.out_dir) {}

  void run() {
    std::vector<double> x = plan_.start();
    for (std::size_t s = 0; s < plan_.stages.size(); ++s) {
      const CalibrationStage& st = plan_.stages[s];
      say(opt_.log, "calibrate %s: stage %s (%s, at most %d evaluations): %s\n", plan_.name.c_str(), st.name.c_str(),
          method_name(st.method), st.max_evaluations, stage_text(st).c_str());
      if (st.method == CalibrationMethod::linear) linear(s, x);
      else optimise(s, x);
      x = best(s).x;
    }
    if (plan_.final_check) {
      std::vector<std::size_t> all;
      for (std::size_t i = 0; i < plan_.targets.size(); ++i) all.push_back(i);
      say(opt_.log, "calibrate %s: final check of every target at the calibrated values\n", plan_.name.c_str());
      evaluate(plan_.stages.size(), x, all);
    }
    out_.calibrated = x;
  }

 private:
  const CalibrationPlan& plan_;
  const CalibrationOptions& opt_;
  CalibrationOutcome& out_;
  Runner runner_;
  std::map<std::string, double> run_walls_;  // every run's folder → its wall time

  std::string stage_text(const CalibrationStage& st) const {
    std::vector<std::string> t, p;
    for (std::size_t i : st.targets) t.push_back(plan_.targets[i].name);
    for (std::size_t i : st.parameters) p.push_back(plan_.parameters[i].name);
    return join(t, ", ") + " by " + join(p, ", ");
  }

  const CalibrationEvaluation& best(std::size_t stage) const {
    const CalibrationEvaluation* b = nullptr;
    for (const CalibrationEvaluation& e : out_.evaluations)
      if (e.stage == stage && e.status == "ok" && (!b || e.objective < b->objective)) b = &e;
    if (!b)
      throw std::runtime_error("calibrate " + plan_.name + ": stage " + stage_name(plan_, stage) +
                               ": no evaluation completed (every one had a run that failed or blew up; calibration.csv "
                               "and the runs' run.log say which); the calibration cannot go on");
    return *b;
  }

  // One evaluation at x, scored on `scored`: its runs, figures, objective; recorded, printed,
  // and calibration.csv rewritten.
  const CalibrationEvaluation& evaluate(std::size_t stage, const std::vector<double>& x,
                                        const std::vector<std::size_t>& scored) {
    const auto t0 = Clock::now();
    CalibrationEvaluation e;
    e.stage = stage;
    e.number = int(out_.evaluations.size()) + 1;
    for (const CalibrationEvaluation& o : out_.evaluations) e.stage_number += o.stage == stage;
    ++e.stage_number;
    e.x = x;
    e.scored = scored;
    std::vector<CalibrationRun> runs;
    try {
      runs = evaluation_runs(plan_, x, tests_of(plan_, scored));
    } catch (const CaseError& err) {
      // Each parameter was checked at its bounds with the others at their start; a combination
      // that a case rejects is an evaluation that failed.
      e.status = "failed";
      e.message = "a case rejects these values: " + (err.lines.empty() ? std::string() : err.lines[0]);
    }
    std::size_t fresh = 0;
    const std::vector<StudyRow> rows = runner_.run(runs, parameter_sets(plan_, x), fresh);
    e.runs = runs.size();
    e.new_runs = fresh;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const StudyRow& r = rows[i];
      if (r.status == "completed" || r.status == "blow-up") {
        e.runs_wall_s += r.wall_s;
        run_walls_[runner_.dir_of(runs[i])] = r.wall_s;
      }
      if (r.status == "completed" || e.status == "failed") continue;
      e.status = r.status == "blow-up" ? "blow-up" : "failed";
      e.message = "run " + r.label + ": " + r.status + ": " + r.message;
    }
    figures(runs, rows, e);
    e.met.assign(plan_.targets.size(), false);
    for (std::size_t i = 0; i < plan_.targets.size(); ++i)
      e.met[i] = e.figures[i].evaluated && e.figures[i].n > 0 && target_met(plan_.targets[i], e.figures[i].mean);
    e.objective = 0;
    for (std::size_t i : scored) e.objective += target_term(plan_.targets[i], e.figures[i].mean);
    if (e.status != "ok" || !std::isfinite(e.objective)) {
      if (e.status == "ok") {
        e.status = "failed";
        e.message = "a figure is not finite";
      }
      e.objective = kFailedObjective;
    }
    out_.evaluations.push_back(e);
    out_.distinct_runs = run_walls_.size();
    out_.run_wall_s = 0;
    for (const auto& [dir, w] : run_walls_) out_.run_wall_s += w;
    write_text_file(out_.out_dir + "/calibration.csv", calibration_csv(plan_, out_.evaluations));
    print(out_.evaluations.back(), since(t0));
    return out_.evaluations.back();
  }

  // Every target whose test ran: its figure per seed, then the mean and sample standard deviation.
  void figures(const std::vector<CalibrationRun>& runs, const std::vector<StudyRow>& rows, CalibrationEvaluation& e) {
    e.figures.assign(plan_.targets.size(), TargetFigure{});
    for (std::size_t ti = 0; ti < plan_.targets.size(); ++ti) {
      const CalibrationTarget& g = plan_.targets[ti];
      const bool scored = std::find(e.scored.begin(), e.scored.end(), ti) != e.scored.end();
      std::map<long long, std::vector<std::pair<double, double>>> by_seed;  // seed → (σ3, figure)
      bool ran = false;
      for (std::size_t i = 0; i < runs.size(); ++i) {
        const CalibrationRun& r = runs[i];
        if (r.test != g.test || (g.confining >= 0 && r.confining != g.confining)) continue;
        ran = true;
        if (rows[i].status != "completed") continue;
        const std::string name = g.hoek_brown() ? "peak_stress_MPa" : g.figure;
        const HeadlineFigure* f = figure_of(rows[i], name);
        if (!f) {
          if (!scored) continue;
          std::vector<std::string> have;
          for (const HeadlineFigure& h : rows[i].figures) have.push_back(h.name);
          throw CaseError({plan_.file + ": target " + g.name + ": figure \"" + name + "\" is not among the figures of test " +
                           plan_.tests[g.test].name + "'s run " + runner_.dir_of(r) + " (its summary.json and row.toml " +
                           "hold: " + join(have, ", ") + ")"});
        }
        const double s3 = r.confining >= 0 ? plan_.tests[r.test].confining_MPa[r.confining] : 0.0;
        by_seed[r.seed].push_back({s3, f->value});
      }
      TargetFigure& tf = e.figures[ti];
      tf.evaluated = ran;
      std::vector<double> v;
      for (const auto& [seed, points] : by_seed) {
        if (!g.hoek_brown()) {
          for (const auto& p : points) v.push_back(p.second);
          continue;
        }
        if (points.size() != plan_.tests[g.test].confining_MPa.size()) continue;  // a run of this seed did not complete
        std::vector<double> s3, s1;
        for (const auto& p : points) {
          s3.push_back(p.first * 1e6);
          s1.push_back(p.second * 1e6);
        }
        try {
          const HoekBrownFit fit = fit_hoek_brown(s3, s1);
          v.push_back(g.figure == "hoek_brown_m_i" ? fit.m_i : fit.sigma_c * 1e-6);
        } catch (const std::invalid_argument& ex) {
          if (scored && e.status == "ok") {
            e.status = "failed";
            e.message = "target " + g.name + ", seed " + std::to_string(seed) + ": " + ex.what();
          }
        }
      }
      tf.n = v.size();
      tf.mean = tf.sd = std::numeric_limits<double>::quiet_NaN();
      if (v.empty()) continue;
      double m = 0;
      for (double y : v) m += y;
      tf.mean = m / double(v.size());
      if (v.size() > 1) {
        double ss = 0;
        for (double y : v) ss += (y - tf.mean) * (y - tf.mean);
        tf.sd = std::sqrt(ss / double(v.size() - 1));
      }
    }
  }

  void print(const CalibrationEvaluation& e, double wall) const {
    std::vector<std::string> xs, fs;
    const std::vector<std::size_t>& ps = e.stage < plan_.stages.size() ? plan_.stages[e.stage].parameters : std::vector<std::size_t>{};
    for (std::size_t i = 0; i < plan_.parameters.size(); ++i)
      if (e.stage >= plan_.stages.size() || std::find(ps.begin(), ps.end(), i) != ps.end())
        xs.push_back(plan_.parameters[i].name + " " + parameter_text(plan_.parameters[i], e.x[i]));
    for (std::size_t i : e.scored) {
      const CalibrationTarget& g = plan_.targets[i];
      const TargetFigure& f = e.figures[i];
      char b[160];
      const std::string want = g.value ? shortest(*g.value)
                                       : (g.at_least ? ">=" + shortest(*g.at_least) : "") + (g.at_least && g.at_most ? " " : "") +
                                             (g.at_most ? "<=" + shortest(*g.at_most) : "");
      if (f.n == 0) std::snprintf(b, sizeof b, "%s - [%s]", g.name.c_str(), want.c_str());
      else if (f.n > 1)
        std::snprintf(b, sizeof b, "%s %.5g±%.2g [%s %s]", g.name.c_str(), f.mean, f.sd, want.c_str(), e.met[i] ? "ok" : "off");
      else std::snprintf(b, sizeof b, "%s %.5g [%s %s]", g.name.c_str(), f.mean, want.c_str(), e.met[i] ? "ok" : "off");
      fs.push_back(b);
    }
    const std::string failed = e.status == "ok" ? "" : " | " + e.status + " (" + e.message + "): counted as objective 1e6";
    say(opt_.log, "calibrate %s: %s #%d (%d in stage): %s | %s | objective %.4g%s | %zu run%s, %zu new, %.1f s\n",
        plan_.name.c_str(), stage_name(plan_, e.stage).c_str(), e.number, e.stage_number, join(xs, ", ").c_str(),
        join(fs, ", ").c_str(), e.objective, failed.c_str(), e.runs, e.runs == 1 ? "" : "s", e.new_runs, wall);
  }

  // Evaluate, step (proportional from one point, a secant from two: linear_step.hpp), evaluate
  // again, while the target is missed and the figure follows the parameter.
  void linear(std::size_t s, std::vector<double> x) {
    const CalibrationStage& st = plan_.stages[s];
    const std::size_t pi = st.parameters[0], ti = st.targets[0];
    const CalibrationParameter& p = plan_.parameters[pi];
    const double want = *plan_.targets[ti].value;
    std::vector<LinearPoint> history;
    for (int k = 0; k < st.max_evaluations; ++k) {
      const CalibrationEvaluation& e = evaluate(s, x, st.targets);
      if (e.all_met() || e.status != "ok") return;
      const TargetFigure& f = e.figures[ti];
      history.push_back({x[pi], f.mean, f.sd, f.n});
      if (k + 1 == st.max_evaluations) return;
      const LinearStep next = linear_step(history, want, p.lower, p.upper);
      if (!next.x) {
        say(opt_.log, "calibrate %s: stage %s: %s by %s: %s; the stage stops\n", plan_.name.c_str(), st.name.c_str(),
            plan_.targets[ti].figure.c_str(), p.name.c_str(), next.why.c_str());
        return;
      }
      x[pi] = *next.x;
    }
  }

  struct Context {
    Calibration* self;
    std::size_t stage;
    std::vector<double> x, u0;  // the stage's start (every parameter), its normalised point
    std::exception_ptr error;
  };

  static double objective(const std::vector<double>& u, std::vector<double>&, void* data) {
    Context& c = *static_cast<Context*>(data);
    const CalibrationStage& st = c.self->plan_.stages[c.stage];
    std::vector<double> x = c.x;
    for (std::size_t j = 0; j < st.parameters.size(); ++j) {
      const CalibrationParameter& p = c.self->plan_.parameters[st.parameters[j]];
      // The start point exactly: no rounding through [0, 1], so its runs are the previous stage's.
      if (u[j] != c.u0[j]) x[st.parameters[j]] = std::clamp(p.lower + u[j] * (p.upper - p.lower), p.lower, p.upper);
    }
    try {
      const CalibrationEvaluation& e = c.self->evaluate(c.stage, x, st.targets);
      if (e.all_met()) throw nlopt::forced_stop();
      return e.objective;
    } catch (const nlopt::forced_stop&) {
      throw;
    } catch (...) {
      c.error = std::current_exception();
      throw nlopt::forced_stop();
    }
  }

  void optimise(std::size_t s, const std::vector<double>& x) {
    const CalibrationStage& st = plan_.stages[s];
    const std::size_t n = st.parameters.size();
    const nlopt::algorithm alg = st.method == CalibrationMethod::bobyqa ? nlopt::LN_BOBYQA
                                 : st.method == CalibrationMethod::cobyla ? nlopt::LN_COBYLA
                                                                          : nlopt::LN_NELDERMEAD;
    nlopt::opt o(alg, unsigned(n));
    o.set_lower_bounds(std::vector<double>(n, 0.0));
    o.set_upper_bounds(std::vector<double>(n, 1.0));
    o.set_maxeval(st.max_evaluations);
    o.set_initial_step(st.initial_step);
    o.set_xtol_abs(1e-4);
    Context c{this, s, x, {}, {}};
    for (std::size_t j = 0; j < n; ++j) {
      const CalibrationParameter& p = plan_.parameters[st.parameters[j]];
      c.u0.push_back(std::clamp((x[st.parameters[j]] - p.lower) / (p.upper - p.lower), 0.0, 1.0));
    }
    o.set_min_objective(&Calibration::objective, &c);
    std::vector<double> u = c.u0;
    double f = 0;
    std::string why;
    try {
      const nlopt::result r = o.optimize(u, f);
      why = r == nlopt::MAXEVAL_REACHED ? "max_evaluations reached" : "NLopt converged (code " + std::to_string(int(r)) + ")";
    } catch (const nlopt::forced_stop&) {
      why = "every target within tolerance";
    } catch (const std::exception& e) {
      why = std::string("NLopt stopped: ") + e.what();
    }
    if (c.error) std::rethrow_exception(c.error);
    say(opt_.log, "calibrate %s: stage %s: %s\n", plan_.name.c_str(), st.name.c_str(), why.c_str());
  }

 public:
  int ran() const { return runner_.ran; }
  int reused() const { return int(runner_.reused()); }
};

}  // namespace

CalibrationOutcome run_calibration(const CalibrationPlan& plan, const CalibrationOptions& opt) {
  const auto t0 = Clock::now();
  CalibrationOutcome out;
  out.out_dir = calibration_out_dir(plan, opt);
  out.jobs = std::max(1, opt.jobs);
  fs::create_directories(out.out_dir + "/runs");
  if (opt.handle_signals) install_interrupt_handlers();
  Calibration cal(plan, opt, out);
  say(opt.log, "calibrate %s: %zu stages, %zu parameters, %zu targets; runs in %s/runs/, %d at a time\n", plan.name.c_str(),
      plan.stages.size(), plan.parameters.size(), plan.targets.size(), out.out_dir.c_str(), out.jobs);
  try {
    cal.run();
  } catch (const Interrupted& i) {
    out.interrupted_by = i.signal;
    out.ran = cal.ran();
    out.reused = cal.reused();
    out.wall_s = since(t0);
    say(opt.log, "calibrate %s: interrupted (signal %d) after %zu evaluations; the runs left checkpoints, and the same "
                 "command goes on from here\n", plan.name.c_str(), i.signal, out.evaluations.size());
    return out;
  }
  out.ran = cal.ran();
  out.reused = cal.reused();
  out.wall_s = since(t0);
  const int n = int(out.evaluations.size());
  write_text_file(out.out_dir + "/" + plan.output, calibrated_case_text(plan, out.calibrated, out.out_dir, n));
  write_text_file(out.out_dir + "/calibration.md", calibration_markdown(plan, out));
  out.finished = true;
  const CalibrationEvaluation& last = out.evaluations.back();
  bool all = true;
  for (std::size_t i = 0; i < plan.targets.size(); ++i) all = all && (plan.final_check ? last.met[i] : true);
  std::vector<std::string> xs;
  for (std::size_t i = 0; i < plan.parameters.size(); ++i)
    xs.push_back(plan.parameters[i].name + " " + parameter_text(plan.parameters[i], out.calibrated[i]));
  say(opt.log, "calibrate %s: done: %d evaluations, %zu runs (%d run now, %d read from earlier calls), %.1f s; %s%s\n",
      plan.name.c_str(), n, out.distinct_runs, out.ran, out.reused, out.wall_s, join(xs, ", ").c_str(),
      plan.final_check ? (all ? "; every target within tolerance" : "; NOT every target within tolerance") : "");
  say(opt.log, "calibrate %s: wrote %s/calibration.csv, calibration.md and %s\n", plan.name.c_str(), out.out_dir.c_str(),
      plan.output.c_str());
  return out;
}

}  // namespace gbdvib
