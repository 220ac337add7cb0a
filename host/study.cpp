// Parameter studies (host/study.hpp): reading and validating the study file, expanding it into
// runs, running what is not finished, and the tables written from the runs' row.toml files.
#include "study.hpp"

#include <unistd.h>

#include <toml++/toml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <system_error>

#include "case_file.hpp"
#include "checkpoint.hpp"
#include "config_file.hpp"
#include "interrupt.hpp"
#include "run_folder.hpp"
#include "text_file.hpp"
#include "version.hpp"

namespace gbdvib {

namespace fs = std::filesystem;

namespace {

// ---- text ----

// A value's text for a label: characters outside the label set become '_'.
std::string label_text(std::string s) {
  for (char& c : s)
    if (!label_char(c)) c = '_';
  return s;
}

// ---- reading the study file ----

const std::vector<std::string> kStudyKeys = {"name", "base", "mode", "seeds", "set", "parameter"};
const std::vector<std::string> kParameterKeys = {"key", "values", "labels"};

class StudyReader : public ConfigReader {
 public:
  StudyReader(std::string file, std::string dir, const std::string& text)
      : ConfigReader(std::move(file), std::move(dir), text, "study") {}

  StudyPlan read(const toml::table& doc) {
    StudyPlan p;
    p.file = file_;
    for (const auto& [k, v] : doc)
      if (k.str() != "study")
        fail(std::string(k.str()), &v, "unknown top-level key; a study file holds one [study] table");
    const toml::table* st = doc.get_as<toml::table>("study");
    if (!st) {
      errors.push_back(file_ + ": study: missing; a study file holds a [study] table with name, base, "
                               "seeds, set, mode and [[study.parameter]] entries");
      return p;
    }
    unknown_keys(*st, "study", kStudyKeys, "[study]");

    p.name = folder_name(*st, "study", "out/study");

    p.base = case_path("study.base", st->get("base"));

    if (const toml::node* n = st->get("mode")) {
      const std::string m = n->value_or(std::string());
      if (m == "grid") p.mode = StudyMode::grid;
      else if (m == "zip") p.mode = StudyMode::zip;
      else fail("study.mode", n, "must be \"grid\" (every combination of the values) or \"zip\" (the i-th values together)");
    }

    if (const toml::node* n = st->get("seeds")) p.seeds = seeds("study.seeds", *n);
    if (const toml::node* n = st->get("set")) p.sets = sets("study.set", *n);

    if (const toml::node* n = st->get("parameter")) {
      const toml::array* a = n->as_array();
      if (!a || !a->is_array_of_tables()) fail("study.parameter", nullptr, "must be [[study.parameter]] tables, each with key and values");
      for (std::size_t i = 0; a && a->is_array_of_tables() && i < a->size(); ++i)
        read_parameter(*a->get(i)->as_table(), i, p);
    }

    const toml::array* given = st->get_as<toml::array>("parameter");
    const toml::array* seeds = st->get_as<toml::array>("seeds");
    if ((!given || given->empty()) && (!seeds || seeds->empty()))
      errors.push_back(file_ + ": study: no [[study.parameter]] and no seeds; a study needs at least one of them");
    if (p.mode == StudyMode::zip) {
      for (std::size_t i = 1; i < p.parameters.size(); ++i)
        if (p.parameters[i].values.size() != p.parameters[0].values.size())
          errors.push_back(file_ + ": " + name(i) + ".values: " + std::to_string(p.parameters[i].values.size()) +
                           " values where " + name(0) + " has " +
                           std::to_string(p.parameters[0].values.size()) +
                           "; mode = \"zip\" takes the i-th values together, so every parameter needs as many");
    }
    for (std::size_t i = 0; i < p.parameters.size(); ++i) {
      const std::string& key = p.parameters[i].key;
      if (key == "grains.seed" && !p.seeds.empty())
        errors.push_back(file_ + ": " + name(i) + ".key = \"grains.seed\": study.seeds sets it already; drop one of them");
      for (const std::string& s : p.sets)
        if (set_key(s) == key)
          errors.push_back(file_ + ": study.set = " + toml_string(s) + ": sets " + name(i) + ".key " + toml_string(key) +
                           " too; drop it from set");
    }
    if (!p.seeds.empty())
      for (const std::string& s : p.sets)
        if (set_key(s) == "grains.seed")
          errors.push_back(file_ + ": study.set = " + toml_string(s) + ": study.seeds sets grains.seed already; drop one of them");
    return p;
  }

 private:
  std::vector<std::size_t> index_;  // per accepted parameter: its place in the file, from 0

  std::string name(std::size_t accepted) const {
    return "study.parameter[" + std::to_string(index_[accepted] + 1) + "]";
  }

  void read_parameter(const toml::table& t, std::size_t i, StudyPlan& p) {
    const std::string lab = "study.parameter[" + std::to_string(i + 1) + "]";
    unknown_keys(t, lab, kParameterKeys, "[[study.parameter]]");
    StudyParameter par;
    bool ok = true;
    const toml::node* key = t.get("key");
    const std::string k = key ? key->value_or(std::string()) : std::string();
    const auto dot = k.find('.');
    if (!key || !key->is_string() || dot == std::string::npos || dot == 0 || dot + 1 == k.size() ||
        k.find_first_of("= \t") != std::string::npos) {
      fail(lab + ".key", key, "must be a case key as --set takes it, section.key, e.g. \"geometry.height_mm\"");
      ok = false;
    } else {
      for (const StudyParameter& q : p.parameters)
        if (q.key == k) {
          fail(lab + ".key", key, "must be unique; an earlier [[study.parameter]] has the same key");
          ok = false;
        }
      par.key = k;
    }
    const toml::node* values = t.get("values");
    const toml::array* va = values ? values->as_array() : nullptr;
    if (!va || va->empty()) {
      fail(lab + ".values", values, "must be a non-empty list of values (numbers, strings or booleans)");
      return;
    }
    for (std::size_t j = 0; j < va->size(); ++j) {
      const toml::node& e = *va->get(j);
      std::string text, cell;
      double number = std::numeric_limits<double>::quiet_NaN();
      if (const auto iv = e.value_exact<long long>()) {
        text = cell = std::to_string(*iv);
        number = double(*iv);
      } else if (const auto fv = e.value_exact<double>()) {
        text = toml_float(*fv);
        cell = shortest(*fv);
        number = *fv;
      } else if (const auto bv = e.value_exact<bool>()) {
        text = cell = *bv ? "true" : "false";
      } else if (const auto sv = e.value_exact<std::string>()) {
        text = toml_string(*sv);
        cell = *sv;
      } else {
        fail(lab + ".values[" + std::to_string(j + 1) + "]", &e, "must be a number, a string or a boolean");
        ok = false;
        continue;
      }
      par.values.push_back(text);
      par.cells.push_back(cell);
      par.numbers.push_back(number);
    }
    if (const toml::node* labels = t.get("labels")) {
      const toml::array* la = labels->as_array();
      if (!la || la->size() != va->size()) {
        fail(lab + ".labels", labels, "must be a list of " + std::to_string(va->size()) +
                                          " strings, one per value");
        ok = false;
      } else {
        for (std::size_t j = 0; j < la->size(); ++j) {
          const toml::node& e = *la->get(j);
          const std::string s = e.value_or(std::string());
          if (!e.is_string() || !label_chars(s)) {
            fail(lab + ".labels[" + std::to_string(j + 1) + "]", &e,
                 "must be a string matching [A-Za-z0-9_.=+-]+ (it names the run's folder)");
            ok = false;
          } else if (std::find(par.labels.begin(), par.labels.end(), s) != par.labels.end()) {
            fail(lab + ".labels[" + std::to_string(j + 1) + "]", &e, "must be unique within the parameter");
            ok = false;
          }
          par.labels.push_back(s);
        }
      }
    }
    if (!ok) return;
    p.parameters.push_back(std::move(par));
    index_.push_back(i);
  }
};

// Default labels "<key>=<value>", the key shortened to its last part where that is unique.
void default_labels(StudyPlan& p) {
  auto short_key = [](const std::string& k) { return k.substr(k.rfind('.') + 1); };
  for (StudyParameter& par : p.parameters) {
    if (!par.labels.empty()) continue;
    std::string name = short_key(par.key);
    for (const StudyParameter& q : p.parameters)
      if (&q != &par && short_key(q.key) == name) name = par.key;
    for (const std::string& c : par.cells) par.labels.push_back(label_text(name + "=" + c));
  }
}

// Combinations of value indices: the cartesian product (last parameter fastest) or the zip.
std::vector<std::vector<std::size_t>> combinations(const StudyPlan& p) {
  std::vector<std::vector<std::size_t>> out;
  const std::size_t np = p.parameters.size();
  if (np == 0) return {{}};
  if (p.mode == StudyMode::zip) {
    for (std::size_t j = 0; j < p.parameters[0].values.size(); ++j) out.emplace_back(np, j);
    return out;
  }
  std::vector<std::size_t> idx(np, 0);
  for (;;) {
    out.push_back(idx);
    std::size_t k = np;
    while (k > 0 && ++idx[k - 1] == p.parameters[k - 1].values.size()) idx[--k] = 0;
    if (k == 0) return out;
  }
}

// Problems of the runs' cases, each line once, with the runs it shows in.
class RunErrors {
 public:
  void add(const std::string& label, const std::vector<std::string>& lines) {
    for (const std::string& l : lines) {
      auto it = std::find_if(lines_.begin(), lines_.end(), [&](const auto& e) { return e.first == l; });
      if (it == lines_.end()) lines_.push_back({l, {label}});
      else it->second.push_back(label);
    }
  }
  std::vector<std::string> text(const std::string& file, std::size_t runs) const {
    std::vector<std::string> out;
    for (const auto& [line, labels] : lines_) {
      std::string who;
      if (labels.size() == runs && runs > 1) {
        who = "every run";
      } else {
        std::vector<std::string> shown(labels.begin(), labels.begin() + std::min<std::size_t>(3, labels.size()));
        who = (labels.size() == 1 ? "run " : "runs ") + join(shown, ", ") +
              (labels.size() > 3 ? " and " + std::to_string(labels.size() - 3) + " more" : "");
      }
      out.push_back(file + ": " + who + ": " + line);
    }
    return out;
  }
 private:
  std::vector<std::pair<std::string, std::vector<std::string>>> lines_;
};

// A plan this large is a slip (a list where a range was meant, one parameter too many): every run
// is validated here, and held, before any starts, so it would take minutes and gigabytes to say so.
constexpr std::size_t kMaxStudyRuns = 10000;

void check_size(const StudyPlan& p) {
  std::size_t runs = p.seeds.empty() ? 1 : p.seeds.size();
  std::string product = p.seeds.empty() ? "" : std::to_string(p.seeds.size()) + " seeds";
  // The zip's values go together: the first parameter's count. Stops once past the limit (the
  // product of many parameters could overflow).
  const std::size_t factors = p.mode == StudyMode::zip ? std::min<std::size_t>(1, p.parameters.size()) : p.parameters.size();
  std::size_t k = 0;
  for (; k < factors && runs <= kMaxStudyRuns; ++k) {
    runs *= std::max<std::size_t>(1, p.parameters[k].values.size());
    product += (product.empty() ? "" : " x ") + std::to_string(p.parameters[k].values.size()) + " " + p.parameters[k].key;
  }
  if (runs > kMaxStudyRuns)
    throw CaseError({p.file + ": study: more than " + std::to_string(kMaxStudyRuns) + " runs (" + product +
                     (k < factors ? " x ..." : "") + " values): at most " + std::to_string(kMaxStudyRuns) +
                     " in one study; split it into several"});
}

void expand(StudyPlan& p) {
  default_labels(p);
  check_size(p);
  const auto combos = combinations(p);
  std::vector<std::string> errors;
  // The base with the fixed overrides first: a homogeneous case has no grains.seed to set.
  bool base_ok = true, grain_case = false;
  try {
    grain_case = load_case(p.base, p.sets).has_grains();
  } catch (const CaseError&) {
    base_ok = false;  // its lines are reported below, with the runs they spoil
  }
  if (base_ok && !grain_case && !p.seeds.empty()) {
    std::string list;
    for (long long s : p.seeds) list += (list.empty() ? "" : ", ") + std::to_string(s);
    throw CaseError({p.file + ": study.seeds = [" + list + "]: the base case " + p.base +
                     " is homogeneous (no [[minerals]]), so it has no grains.seed to set; drop seeds "
                     "(a homogeneous run is deterministic) or use a grain case"});
  }

  const std::vector<long long> seeds = p.seeds.empty() ? std::vector<long long>{-1} : p.seeds;
  RunErrors run_errors;
  std::set<std::string> seen;  // a vector's find made a large plan's check quadratic
  for (std::size_t c = 0; c < combos.size(); ++c) {
    std::vector<std::string> pieces;
    for (std::size_t k = 0; k < p.parameters.size(); ++k) pieces.push_back(p.parameters[k].labels[combos[c][k]]);
    p.combination_labels.push_back(pieces.empty() ? "base" : join(pieces, "_"));
    for (long long seed : seeds) {
      StudyRun r;
      r.combination = c;
      r.value = combos[c];
      r.sets = p.sets;
      for (std::size_t k = 0; k < p.parameters.size(); ++k)
        r.sets.push_back(p.parameters[k].key + "=" + p.parameters[k].values[combos[c][k]]);
      std::vector<std::string> lp = pieces;
      if (seed >= 0) {
        r.sets.push_back("grains.seed=" + std::to_string(seed));
        lp.push_back("seed=" + std::to_string(seed));
      }
      r.label = lp.empty() ? "base" : join(lp, "_");
      if (!seen.insert(r.label).second)
        errors.push_back(p.file + ": run " + r.label + ": two runs have this label (values that read the same, "
                                  "e.g. 2 and 2.0); give the parameter labels");
      try {
        r.cs = load_case(p.base, r.sets);
        r.digest = case_digest(r.cs);
        r.seed = r.cs.has_grains() ? std::to_string(r.cs.grains.seed) : "";
      } catch (const CaseError& e) {
        run_errors.add(r.label, e.lines);
      }
      p.runs.push_back(std::move(r));
    }
  }
  for (const std::string& l : run_errors.text(p.file, p.runs.size())) errors.push_back(l);
  if (!errors.empty()) throw CaseError(std::move(errors));
}

// ---- row.toml ----

void write_row(const std::string& dir, const StudyPlan& plan, const StudyRun& run, const StudyRow& row, double wall_s) {
  RowRecord rec;
  rec.header = "# One run of study " + plan.name + " (gbdvib study): written after the run; the study skips the run\n"
               "# while this file holds the digest of its case.\n";
  rec.digest = run.digest;
  rec.seed = run.seed;
  rec.wall_s = wall_s;
  for (std::size_t k = 0; k < plan.parameters.size(); ++k)
    rec.parameters.push_back({plan.parameters[k].key, plan.parameters[k].values[run.value[k]]});
  write_row_file(dir, row, rec);
}

using Clock = std::chrono::steady_clock;

const Figure* find_figure(const StudyRow& r, const std::string& name) {
  for (const Figure& f : r.figures)
    if (f.name == name) return &f;
  return nullptr;
}

std::string peak_text(const StudyRow& r) {
  const Figure* p = find_figure(r, "peak_stress_MPa");
  if (!p) return "";
  char b[48];
  std::snprintf(b, sizeof b, " (peak %.4g MPa)", p->value);
  return b;
}

}  // namespace

// ---- the plan ----

StudyPlan parse_study(const std::string& text, const std::string& source_name, const std::string& dir) {
  const toml::table doc = parse_config(text, source_name);
  StudyReader r(source_name, dir, text);
  StudyPlan p = r.read(doc);
  if (!r.errors.empty()) throw CaseError(std::move(r.errors));
  expand(p);
  return p;
}

StudyPlan load_study(const std::string& path) {
  return parse_study(read_config_text(path, "study"), path, fs::path(path).parent_path().string());
}

std::string case_digest(const CaseSpec& cs) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : cs.resolved_toml) h = (h ^ c) * 1099511628211ull;
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", (unsigned long long)h);
  return b;
}

// ---- running ----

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

bool read_finished_row(const std::string& dir, const std::string& digest, StudyRow& row) {
  const std::string path = dir + "/row.toml";
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error&) {
    return false;  // a damaged row: the run is not finished
  }
  if (t["digest"].value_or(std::string()) != digest) return false;
  row.label = t["label"].value_or(std::string());
  row.status = t["status"].value_or(std::string());
  row.message = t["message"].value_or(std::string());
  row.wall_s = t["run_wall_s"].value_or(0.0);
  row.gbdvib_version = t["gbdvib_version"].value_or(std::string());
  row.source_commit = t["source_commit"].value_or(std::string());
  row.figures.clear();
  if (const toml::table* f = t["figures"].as_table()) {
    // toml++ keeps keys sorted; the file's line order is the run's figure order.
    std::vector<std::pair<std::size_t, Figure>> fs;
    for (const auto& [k, v] : *f)
      if (const auto x = v.value<double>()) fs.push_back({v.source().begin.line, {std::string(k.str()), *x}});
    std::stable_sort(fs.begin(), fs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& e : fs) row.figures.push_back(std::move(e.second));
  }
  return row.status == "completed" || row.status == "blow-up";
}

namespace {
bool bare_key(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}
std::string toml_key(const std::string& s) { return bare_key(s) ? s : toml_string(s); }
}  // namespace

void write_row_file(const std::string& dir, const StudyRow& row, const RowRecord& rec) {
  std::string t = rec.header;
  t += "label = " + toml_string(row.label) + "\n";
  t += "digest = " + toml_string(rec.digest) + "\n";
  t += "status = " + toml_string(row.status) + "\n";
  t += "gbdvib_version = " + toml_string(row.gbdvib_version) + "\n";
  t += "source_commit = " + toml_string(row.source_commit) + "\n";
  t += "message = " + toml_string(row.message) + "\n";
  if (!rec.seed.empty()) t += "seed = " + rec.seed + "\n";
  t += "run_wall_s = " + toml_float(rec.wall_s) + "\n";
  t += "\n[parameters]\n";
  for (const auto& [key, value] : rec.parameters) t += toml_string(key) + " = " + value + "\n";
  t += "\n[figures]  # name (with its unit) = value\n";
  for (const Figure& g : row.figures) t += toml_key(g.name) + " = " + toml_float(g.value) + "\n";
  write_text_file(dir + "/row.toml", t);
}

std::string resumable_checkpoint(const std::string& dir, const CaseSpec& cs) {
  const std::string cp = dir + "/checkpoint.h5";
  std::error_code ec;
  if (fs::exists(dir + "/row.toml", ec) || !fs::is_regular_file(cp, ec)) return "";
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
  const std::size_t total = plan.runs.size();
  // A signal between two runs is seen here; one during a run's set-up, by its time loop.
  if (opt.handle_signals) install_interrupt_handlers();
  for (std::size_t i = 0; i < total; ++i) {
    const StudyRun& run = plan.runs[i];
    if (opt.handle_signals && interrupt_signal() != 0) {
      out.interrupted_by = interrupt_signal();
      say(opt.log, "study %s: interrupted (signal %d) before run %zu/%zu; a later call goes on from here\n",
          plan.name.c_str(), out.interrupted_by, i + 1, total);
      break;
    }
    const std::string dir = run_dir(out.out_dir, run);
    StudyRow row;
    if (int(i % std::size_t(opt.shards)) != opt.shard - 1) {  // another shard's run
      if (read_finished_row(dir, run.digest, row)) {
        ++out.other_finished;
        out.rows.push_back(std::move(row));
      } else {
        ++out.other_pending;
      }
      continue;
    }
    say(opt.log, "study %s: run %zu/%zu %s ...", plan.name.c_str(), i + 1, total, run.label.c_str());
    if (read_finished_row(dir, run.digest, row)) {
      ++out.skipped;
      if (row.status == "blow-up") ++out.blew_up;
      say(opt.log, " skipped (finished%s)\n", row.status == "blow-up" ? ", blow-up" : "");
      out.rows.push_back(std::move(row));
      continue;
    }
    RunOptions ro;
    ro.out_dir = dir;
    ro.handle_signals = opt.handle_signals;
    ro.restart = resumable_checkpoint(dir, run.cs);
    ro.interrupt_at_step = opt.interrupt_at_step;
    if (!ro.restart.empty()) say(opt.log, " continuing from its checkpoint.h5 ...");
    else remove_run_files(dir);  // a run of another case, or one that failed: its files are not this run's
    // The run's own progress line (stderr) comes between the two halves of ours.
    const bool run_progress = run.cs.progress;
    if (run_progress) say(opt.log, "\n");
    const auto t0 = Clock::now();
    RunResult r;
    std::string failure;
    try {
      r = run_case(run.cs, ro);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const std::string again =
        run_progress ? "study " + plan.name + ": run " + std::to_string(i + 1) + "/" + std::to_string(total) + " " +
                           run.label + " ..."
                     : "";
    if (!failure.empty()) {
      ++out.failed;
      say(opt.log, "%s failed after %.1f s: %s\n", again.c_str(), wall, failure.c_str());
      out.rows.push_back({run.label, "failed", failure, {}});
      continue;
    }
    if (r.interrupted_by) {
      out.interrupted_by = r.interrupted_by;
      say(opt.log, "%s interrupted after %.1f s (signal %d); the study stops, and a later call goes on from here\n",
          again.c_str(), wall, r.interrupted_by);
      break;
    }
    row.label = run.label;
    row.status = r.blew_up ? "blow-up" : "completed";
    row.message = r.blew_up ? r.diagnosis : r.stop_reason;
    row.figures = r.figures;
    row.gbdvib_version = version();  // run_case ran in this process: this build
    row.source_commit = source_commit();
    write_row(dir, plan, run, row, wall);
    // The tables are written from what row.toml holds, so a resumed study gives the same bytes.
    if (!read_finished_row(dir, run.digest, row)) throw std::runtime_error(dir + "/row.toml: cannot read back the study row");
    ++out.ran;
    if (r.blew_up) {
      ++out.blew_up;
      say(opt.log, "%s blow-up after %.1f s, recorded: %s\n", again.c_str(), wall, r.diagnosis.c_str());
    } else {
      say(opt.log, "%s done in %.1f s%s\n", again.c_str(), wall, peak_text(row).c_str());
    }
    out.rows.push_back(std::move(row));
  }

  if (opt.shards > 1)
    say(opt.log, "study %s: shard %d/%d; of the other shards' %d runs, %d are finished and %d not yet: the tables "
                 "hold every finished run\n",
        plan.name.c_str(), opt.shard, opt.shards, out.other_finished + out.other_pending, out.other_finished,
        out.other_pending);
  write_study_csv(out.out_dir + "/study.csv", plan, out.rows);
  write_summary_csv(out.out_dir + "/study_summary.csv", plan, out.rows);
  say(opt.log, "study %s: %d ran, %d skipped (finished), %d failed, %d blew up; tables in %s/study.csv and "
               "study_summary.csv\n",
      plan.name.c_str(), out.ran, out.skipped, out.failed, out.blew_up, out.out_dir.c_str());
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

// ---- tables ----

namespace {

const StudyRow* row_of(const std::vector<StudyRow>& rows, const std::string& label) {
  for (const StudyRow& r : rows)
    if (r.label == label) return &r;
  return nullptr;
}

std::string number_cell(double x) { return std::isnan(x) ? "" : shortest(x); }

std::FILE* open_table(const std::string& path, std::string& tmp) {
  tmp = path + ".tmp." + std::to_string(::getpid());  // shards may write the same table at once
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write the study table");
  return f;
}

void close_table(std::FILE* f, const std::string& tmp, const std::string& path) {
  const bool ok = std::fflush(f) == 0;
  std::fclose(f);
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot write the study table");
}

}  // namespace

std::vector<std::string> figure_names(const std::vector<StudyRow>& rows) {
  std::vector<std::string> names;
  for (const StudyRow& r : rows)
    for (const Figure& f : r.figures)
      if (std::find(names.begin(), names.end(), f.name) == names.end()) names.push_back(f.name);
  return names;
}

void write_study_csv(const std::string& path, const StudyPlan& plan, const std::vector<StudyRow>& rows) {
  const std::vector<std::string> names = figure_names(rows);
  std::string tmp;
  std::FILE* f = open_table(path, tmp);
  std::string head = "label";
  for (const StudyParameter& p : plan.parameters) head += "," + csv_field(p.key);
  head += ",seed,status,gbdvib_version,source_commit";
  for (const std::string& n : names) head += "," + csv_field(n);
  std::fprintf(f, "%s\n", head.c_str());
  for (const StudyRun& run : plan.runs) {
    const StudyRow* r = row_of(rows, run.label);
    if (!r) continue;  // not reached (an interrupted study)
    std::string line = csv_field(run.label);
    for (std::size_t k = 0; k < plan.parameters.size(); ++k) line += "," + csv_field(plan.parameters[k].cells[run.value[k]]);
    line += "," + run.seed + "," + r->status + "," + csv_field(r->gbdvib_version) + "," + csv_field(r->source_commit);
    for (const std::string& n : names) {
      const Figure* g = find_figure(*r, n);
      line += "," + (g ? shortest(g->value) : std::string());
    }
    std::fprintf(f, "%s\n", line.c_str());
  }
  close_table(f, tmp, path);
}

std::vector<CombinationSummary> summarise(const StudyPlan& plan, const std::vector<StudyRow>& rows,
                                          const std::vector<std::string>& names) {
  std::vector<CombinationSummary> out(plan.combination_labels.size());
  std::vector<std::vector<std::vector<double>>> values(out.size(), std::vector<std::vector<double>>(names.size()));
  for (const StudyRun& run : plan.runs) {
    CombinationSummary& s = out[run.combination];
    ++s.runs;
    const StudyRow* r = row_of(rows, run.label);
    if (!r || r->status != "completed") continue;  // a blow-up's figures stop at the blow-up
    ++s.n;
    for (std::size_t k = 0; k < names.size(); ++k)
      if (const Figure* g = find_figure(*r, names[k])) values[run.combination][k].push_back(g->value);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t c = 0; c < out.size(); ++c) {
    for (const std::vector<double>& v : values[c]) {
      double mean = nan, sd = nan;
      if (!v.empty()) {
        mean = 0;
        for (double x : v) mean += x;
        mean /= double(v.size());
      }
      if (v.size() >= 2) {  // the sample standard deviation, n − 1 in the denominator
        double ss = 0;
        for (double x : v) ss += (x - mean) * (x - mean);
        sd = std::sqrt(ss / double(v.size() - 1));
      }
      out[c].mean.push_back(mean);
      out[c].sd.push_back(sd);
    }
  }
  return out;
}

void write_summary_csv(const std::string& path, const StudyPlan& plan, const std::vector<StudyRow>& rows) {
  const std::vector<std::string> names = figure_names(rows);
  const std::vector<CombinationSummary> sum = summarise(plan, rows, names);
  std::string tmp;
  std::FILE* f = open_table(path, tmp);
  std::string head = "combination";
  for (const StudyParameter& p : plan.parameters) head += "," + csv_field(p.key);
  head += ",runs,n";
  for (const std::string& n : names) head += "," + csv_field(n + "_mean") + "," + csv_field(n + "_std");
  std::fprintf(f, "%s\n", head.c_str());
  for (std::size_t c = 0; c < sum.size(); ++c) {
    const StudyRun* first = nullptr;
    for (const StudyRun& r : plan.runs)
      if (r.combination == c) {
        first = &r;
        break;
      }
    std::string line = csv_field(plan.combination_labels[c]);
    for (std::size_t k = 0; k < plan.parameters.size(); ++k)
      line += "," + csv_field(first ? plan.parameters[k].cells[first->value[k]] : std::string());
    line += "," + std::to_string(sum[c].runs) + "," + std::to_string(sum[c].n);
    for (std::size_t k = 0; k < names.size(); ++k) line += "," + number_cell(sum[c].mean[k]) + "," + number_cell(sum[c].sd[k]);
    std::fprintf(f, "%s\n", line.c_str());
  }
  close_table(f, tmp, path);
}

// ---- Hoek–Brown over the confining pressure ----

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
  std::string tmp;
  std::FILE* f = open_table(path, tmp);
  auto list = [](const std::vector<double>& v, double scale) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + shortest(v[i] * scale);
    return s + "]";
  };
  std::fprintf(f, "{\n  \"criterion\": \"sigma1 = sigma3 + sigma_c * sqrt(m_i * sigma3 / sigma_c + 1)\",\n");
  std::fprintf(f, "  \"sigma3\": %s,\n  \"sigma1\": \"the mean peak_stress_MPa of the completed runs at each sigma3\",\n",
               toml_string(kConfiningKey).c_str());
  std::fprintf(f, "  \"fits\": [");
  for (std::size_t i = 0; i < fits.size(); ++i) {
    const HoekBrownGroup& g = fits[i];
    std::string group = "{";
    for (std::size_t k = 0; k < g.group_keys.size(); ++k)
      group += (k ? ", " : "") + toml_string(g.group_keys[k]) + ": " + g.group_values[k];
    group += "}";
    std::fprintf(f, "%s\n    {\"group\": %s, \"sigma3_MPa\": %s, \"sigma1_MPa\": %s", i ? "," : "", group.c_str(),
                 list(g.sigma3_MPa, 1.0).c_str(), list(g.sigma1_MPa, 1.0).c_str());
    if (g.ok)
      std::fprintf(f, ",\n     \"sigma_c_MPa\": %s, \"m_i\": %s, \"residuals_MPa\": %s, \"rms_residual_MPa\": %s, \"r2\": %s}",
                   shortest(g.fit.sigma_c * 1e-6).c_str(), shortest(g.fit.m_i).c_str(), list(g.fit.residuals, 1e-6).c_str(),
                   shortest(g.fit.rms_residual * 1e-6).c_str(), shortest(g.fit.r2).c_str());
    else
      std::fprintf(f, ",\n     \"error\": %s}", toml_string(g.error).c_str());
  }
  std::fprintf(f, "\n  ]\n}\n");
  close_table(f, tmp, path);
}

}  // namespace gbdvib
