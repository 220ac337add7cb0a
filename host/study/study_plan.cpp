// A study's plan (host/study/study_plan.hpp): default labels, the combinations of parameter values,
// the runs with their overrides, each run's case loaded and checked before any run starts.
#include "host/study/study_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "host/case/case_file.hpp"
#include "host/case/config_file.hpp"
#include "host/case/digest.hpp"
#include "host/case/text_file.hpp"

namespace gbdvib {

namespace {

// A value's text for a label: characters outside the label set become '_'.
std::string label_text(std::string s) {
  for (char& c : s)
    if (!label_char(c)) c = '_';
  return s;
}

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

// An own-UCS SFUT run's reference is not known before its UCS run: its case is checked here with a
// stand-in reference far above any stress (so only the checks that do not depend on it apply) and
// loaded again with the real one when its UCS run has finished (own_ucs_case).
const std::vector<std::string> kStandInReference = {"sfut.reference_summary=\"\"", "sfut.reference_ucs_MPa=1e6"};
const std::vector<std::string> kNoReference = {"sfut.reference_summary=\"\"", "sfut.reference_ucs_MPa=0"};

void add_own_ucs(const StudyPlan& p, StudyRun& r) {
  if (r.cs.test != TestKind::sfut)
    throw CaseError({"study.sfut_reference = \"own_ucs\": the case is loading.test = \"" +
                     std::string(test_name(r.cs.test)) + "\"; the own UCS is the reference of an SFUT's release, so the "
                     "runs must be loading.test = \"sfut\" (or set sfut_reference = \"case\")"});
  // The SFUT's reference means nothing to its UCS run: left out, so that it neither reads the
  // base's reference summary nor reruns when that changes.
  r.ucs_sets = r.sets;
  r.ucs_sets.push_back("loading.test=\"uniaxial_compression\"");
  r.ucs_sets.insert(r.ucs_sets.end(), kNoReference.begin(), kNoReference.end());
  r.ucs_sets.insert(r.ucs_sets.end(), p.reference_sets.begin(), p.reference_sets.end());
  try {
    r.ucs_cs = load_case(p.base, r.ucs_sets);
  } catch (const CaseError& e) {
    std::vector<std::string> lines;
    for (const std::string& l : e.lines)
      lines.push_back("its own UCS case (loading.test = \"uniaxial_compression\" and study.reference_set): " + l);
    throw CaseError(std::move(lines));
  }
  r.ucs_digest = case_digest(r.ucs_cs);
  r.digest = text_digest("own_ucs " + case_digest(r.cs) + " " + r.ucs_digest);
}

}  // namespace

CaseSpec own_ucs_case(const StudyPlan& plan, const StudyRun& run, double own_ucs_MPa) {
  // The value itself, not the summary's path: the resolved case (so a checkpoint's digest) then
  // changes with the own UCS, and not with the study folder's place.
  std::vector<std::string> sets = run.sets;
  sets.push_back("sfut.reference_summary=\"\"");
  sets.push_back("sfut.reference_ucs_MPa=" + toml_float(own_ucs_MPa));
  return load_case(plan.base, sets);
}

void expand_study(StudyPlan& p) {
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
        std::vector<std::string> sets = r.sets;
        if (p.sfut_reference == SfutReference::own_ucs)
          sets.insert(sets.end(), kStandInReference.begin(), kStandInReference.end());
        r.cs = load_case(p.base, sets);
        r.digest = case_digest(r.cs);
        r.seed = r.cs.has_grains() ? std::to_string(r.cs.grains.seed) : "";
        if (p.sfut_reference == SfutReference::own_ucs) add_own_ucs(p, r);
      } catch (const CaseError& e) {
        run_errors.add(r.label, e.lines);
      }
      p.runs.push_back(std::move(r));
    }
  }
  for (const std::string& l : run_errors.text(p.file, p.runs.size())) errors.push_back(l);
  if (!errors.empty()) throw CaseError(std::move(errors));
}

std::string case_digest(const CaseSpec& cs) { return text_digest(cs.resolved_toml); }

}  // namespace gbdvib
