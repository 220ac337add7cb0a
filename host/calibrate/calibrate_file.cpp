// Calibration files (host/calibrate/calibrate.hpp): reading and validating them before any run (the
// tests' cases at every parameter's bounds, the material's base values), and the case-key
// helpers the calibrated case file shares (host/calibrate/calibrate_keys.hpp).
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
#include <optional>

namespace gbdvib {

namespace fs = std::filesystem;

namespace calibrate_detail {

const std::vector<std::string> kMaterialSections = {"material", "minerals", "grains", "grain_boundary"};

bool contains(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

std::string key_section(const std::string& key) { return key.substr(0, key.find('.')); }

// The node of a case key in a resolved case: section.key, or minerals.<name>.key.
const toml::node* resolved_node(const toml::table& doc, const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return nullptr;
  const std::string sec = key.substr(0, dot), rest = key.substr(dot + 1);
  if (sec == "minerals") {
    const auto d2 = rest.find('.');
    const toml::array* a = doc.get_as<toml::array>("minerals");
    for (std::size_t i = 0; a && d2 != std::string::npos && i < a->size(); ++i) {
      const toml::table* t = a->get(i)->as_table();
      if (t && (*t)["name"].value_or(std::string()) == rest.substr(0, d2)) return t->get(rest.substr(d2 + 1));
    }
    return nullptr;
  }
  const toml::table* t = doc.get_as<toml::table>(sec);
  return t ? t->get(rest) : nullptr;
}

// A value of a resolved case as TOML text.
std::string value_text(const toml::node& n) {
  if (const auto i = n.value_exact<long long>()) return std::to_string(*i);
  if (const auto f = n.value_exact<double>()) return toml_float(*f);
  if (const auto b = n.value_exact<bool>()) return *b ? "true" : "false";
  return toml_string(n.value_or(std::string()));
}

}  // namespace calibrate_detail

using namespace calibrate_detail;

namespace {

const std::vector<std::string> kTopKeys = {"calibration", "tests", "targets", "parameters", "stages"};
const std::vector<std::string> kCalibrationKeys = {"name", "material", "output", "seeds", "sets", "final_check"};
const std::vector<std::string> kTestKeys = {"case", "sets", "confining_MPa"};
const std::vector<std::string> kTargetKeys = {"name",    "test",      "figure", "value",        "at_least",
                                              "at_most", "tolerance", "weight", "confining_MPa"};
const std::vector<std::string> kParameterKeys = {"name", "keys", "scale", "lower", "upper", "start"};
const std::vector<std::string> kStageKeys = {"name", "targets", "parameters", "method", "max_evaluations", "initial_step"};
const std::vector<std::string> kMethods = {"linear", "bobyqa", "cobyla", "neldermead"};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}



std::optional<double> number_of(const toml::node* n) {
  if (!n) return std::nullopt;
  if (const auto i = n->value_exact<long long>()) return double(*i);
  if (const auto f = n->value_exact<double>()) return *f;
  return std::nullopt;
}



std::string key_unit(const std::string& key) {
  static const std::vector<std::pair<std::string, std::string>> units = {
      {"_MPa_per_mm", "MPa/mm"}, {"_kPa_per_mm", "kPa/mm"}, {"_GPa", "GPa"}, {"_MPa", "MPa"},
      {"_kg_m3", "kg/m^3"},      {"_deg", "deg"},           {"_mm", "mm"}};
  for (const auto& [suffix, unit] : units)
    if (ends_with(key, suffix)) return unit;
  return "";
}

// What a figure can be, by its name: a fraction in [0, 1], a positive number, or one >= 0.
struct FigureRange {
  double lo, hi;
  bool lo_open;
  std::string what;
};
std::optional<FigureRange> figure_range(const std::string& f) {
  const double inf = std::numeric_limits<double>::infinity();
  if (ends_with(f, "_fraction")) return FigureRange{0, 1, false, "a fraction, in [0, 1]"};
  for (const char* p : {"youngs_modulus_GPa", "peak_stress_MPa", "strain_at_peak", "hoek_brown_sigma_c_MPa", "hoek_brown_m_i"})
    if (f == p) return FigureRange{0, inf, true, "positive"};
  for (const char* s : {"_MPa", "_GPa", "_mm2", "_J_per_m", "_kg_per_m", "_m_s", "_ratio"})
    if (ends_with(f, s)) return FigureRange{0, inf, false, ">= 0"};
  for (const char* p : {"broken_bonds", "broken_angles", "intra_granular_tensile", "intra_granular_shear",
                        "inter_granular_tensile", "inter_granular_shear", "fragments", "ejected_fragments", "steps"})
    if (f == p) return FigureRange{0, inf, false, "a count, >= 0"};
  return std::nullopt;
}

bool below(const FigureRange& r, double x) { return r.lo_open ? x <= r.lo : x < r.lo; }

// Whether the case file `file` includes `target`, directly or through its includes.
std::string identity(const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return (ec ? p.lexically_normal() : c).string();
}
bool includes(const fs::path& file, const std::string& target, int depth) {
  if (depth > 8) return false;
  toml::table doc;
  try {
    doc = toml::parse_file(file.string());
  } catch (const std::exception&) {
    return false;
  }
  const auto inc = doc["include"].value<std::string>();
  if (!inc) return false;
  const fs::path next = (file.parent_path() / *inc).lexically_normal();
  return identity(next) == target || includes(next, target, depth + 1);
}

class CalibrationReader : public ConfigReader {
 public:
  CalibrationReader(std::string file, std::string dir, const std::string& text)
      : ConfigReader(std::move(file), std::move(dir), text, "calibration") {}

  // The file's own keys and values, before any case is read.
  void read(const toml::table& doc, CalibrationPlan& p) {
    p.file = file_;
    p.dir = dir_;
    for (const auto& [k, v] : doc)
      if (!contains(kTopKeys, std::string(k.str())))
        fail(std::string(k.str()), &v,
             "unknown top-level key; a calibration file holds [calibration], [tests.<name>], [[targets]], "
             "[[parameters]] and [[stages]]");
    read_calibration(doc, p);
    read_tests(doc, p);
    read_parameters(doc, p);
    read_targets(doc, p);
    read_stages(doc, p);
  }

  // The cases: the material's base values, every test, every parameter at its bounds.
  void check_cases(CalibrationPlan& p);

 private:
  // Positions of the accepted entries in the file, for their keys in later lines.
  std::vector<std::size_t> target_at_, parameter_at_;
  // Every entry's name as given, accepted or not: a stage naming a rejected one adds no line.
  std::vector<std::string> given_targets_, given_parameters_;

  const toml::array* tables(const toml::table& doc, const char* name) {
    const toml::node* n = doc.get(name);
    if (!n) return nullptr;
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) {
      fail(name, nullptr, std::string("must be [[") + name + "]] tables");
      return nullptr;
    }
    return a;
  }

  // Each [[<section>]] entry after the checks they share: its label ("targets[2]"), its unknown
  // keys, its name (unique; "" after a line); every name as given goes to `given`.
  // read(table, label, name, index in the file).
  template <class Read>
  void entries(const toml::table& doc, const char* section, const std::vector<std::string>& keys, const std::string& missing,
               std::vector<std::string>& given, Read read) {
    const toml::array* a = tables(doc, section);
    if (!a) {
      if (!doc.contains(section)) errors.push_back(file_ + ": " + section + ": missing; " + missing);
      return;
    }
    std::vector<std::string> seen;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::table& t = *a->get(i)->as_table();
      const std::string lab = std::string(section) + "[" + std::to_string(i + 1) + "]";
      unknown_keys(t, lab, keys, "[[" + std::string(section) + "]]");
      const std::string nm = name(t, lab, seen);
      seen.push_back(nm);
      given.push_back(t["name"].value_or(std::string()));
      read(t, lab, nm, i);
    }
  }

  std::optional<double> number(const toml::table& t, const std::string& lab, const char* key, const std::string& allowed) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const auto x = number_of(n);
    if (!x || !std::isfinite(*x)) fail(lab + "." + key, n, allowed);
    return x && std::isfinite(*x) ? x : std::nullopt;
  }

  // A required string naming something: [A-Za-z0-9_.-]+, unique among `seen`.
  std::string name(const toml::table& t, const std::string& lab, const std::vector<std::string>& seen) {
    const toml::node* n = t.get("name");
    const std::string s = n ? n->value_or(std::string()) : std::string();
    if (!n || !n->is_string() || !name_chars(s)) {
      fail(lab + ".name", n, "must be a string matching [A-Za-z0-9_.-]+ (it names columns and folders)");
      return "";
    }
    if (contains(seen, s)) {
      fail(lab + ".name", n, "must be unique; an earlier entry has the same name");
      return "";
    }
    return s;
  }

  // A list of names, each one of `known`; one of `given` but not known (an entry with its own
  // error line) is left out quietly, with `incomplete` set.
  std::vector<std::size_t> names(const toml::table& t, const std::string& lab, const char* key,
                                 const std::vector<std::string>& known, const std::vector<std::string>& given,
                                 const std::string& what, bool& incomplete) {
    std::vector<std::size_t> out;
    const toml::node* n = t.get(key);
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!a || a->empty()) {
      fail(lab + "." + key, n, "must be a non-empty list of " + what + " names (" + join(known, ", ") + ")");
      return out;
    }
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const std::string s = e.value_or(std::string());
      const auto it = std::find(known.begin(), known.end(), s);
      const std::string k = lab + "." + key + "[" + std::to_string(i + 1) + "]";
      if (e.is_string() && it == known.end() && contains(given, s))
        incomplete = true;
      else if (!e.is_string() || it == known.end())
        fail(k, &e, "must name a " + what + "; the " + what + "s are: " + (known.empty() ? "(none)" : join(known, ", ")));
      else if (std::find(out.begin(), out.end(), std::size_t(it - known.begin())) != out.end())
        fail(k, &e, "must be unique; it is listed twice");
      else
        out.push_back(std::size_t(it - known.begin()));
    }
    return out;
  }

  void read_calibration(const toml::table& doc, CalibrationPlan& p) {
    const toml::table* c = doc.get_as<toml::table>("calibration");
    if (!c) {
      errors.push_back(file_ + ": calibration: missing; a calibration file holds a [calibration] table with name, "
                               "material, output, seeds, sets and final_check");
      return;
    }
    unknown_keys(*c, "calibration", kCalibrationKeys, "[calibration]");
    p.name = folder_name(*c, "calibration", "out/calibrate");
    p.material = case_path("calibration.material", c->get("material"));
    p.output = p.name + "_calibrated.toml";
    if (const toml::node* n = c->get("output")) {
      const std::string s = n->value_or(std::string());
      if (!n->is_string() || !name_chars(s) || !ends_with(s, ".toml") || s == ".toml")
        fail("calibration.output", n, "must be a file name ending in .toml, of [A-Za-z0-9_.-] (it is written into the output folder)");
      else
        p.output = s;
    }
    if (const toml::node* n = c->get("seeds")) {
      p.seeds = seeds("calibration.seeds", *n);
      const toml::array* a = n->as_array();
      if (a && a->empty())
        fail("calibration.seeds", n, "must hold at least one grains.seed (or leave seeds out: a homogeneous material has none)");
    }
    if (const toml::node* n = c->get("sets")) p.sets = sets("calibration.sets", *n);
    if (const toml::node* n = c->get("final_check")) {
      if (const auto b = n->value_exact<bool>()) p.final_check = *b;
      else fail("calibration.final_check", n, "must be true or false");
    }
    for (const std::string& s : p.sets)
      if (set_key(s) == "grains.seed" && !p.seeds.empty())
        fail("calibration.sets", nullptr, toml_string(s) + " sets grains.seed, which calibration.seeds sets already; drop one of them");
  }

  void read_tests(const toml::table& doc, CalibrationPlan& p) {
    const toml::node* n = doc.get("tests");
    const toml::table* tt = n ? n->as_table() : nullptr;
    if (!tt || tt->empty()) {
      fail("tests", n, "must hold [tests.<name>] tables, each with case (and optionally sets, confining_MPa)");
      return;
    }
    // toml++ keeps keys sorted; the tests go in the file's order.
    std::vector<std::pair<toml::source_index, std::string>> order;
    for (const auto& [k, v] : *tt) order.push_back({v.source().begin.line, std::string(k.str())});
    std::sort(order.begin(), order.end());
    for (const auto& [line, tn] : order) {
      const toml::node& v = *tt->get(tn);
      const std::string lab = "tests." + tn;
      const toml::table* t = v.as_table();
      if (!t || !name_chars(tn)) {
        fail(lab, &v, "must be a table [tests.<name>], the name matching [A-Za-z0-9_.-]+");
        continue;
      }
      unknown_keys(*t, lab, kTestKeys, "[tests.<name>]");
      CalibrationTest test;
      test.name = tn;
      test.case_path = case_path(lab + ".case", t->get("case"));
      if (const toml::node* s = t->get("sets")) test.sets = sets(lab + ".sets", *s);
      if (const toml::node* c = t->get("confining_MPa")) {
        const toml::array* a = c->as_array();
        if (!a || a->empty()) fail(lab + ".confining_MPa", c, "must be a non-empty list of confining pressures (MPa, >= 0)");
        for (std::size_t i = 0; a && i < a->size(); ++i) {
          const auto x = number_of(a->get(i));
          const std::string key = lab + ".confining_MPa[" + std::to_string(i + 1) + "]";
          if (!x || !(*x >= 0) || !std::isfinite(*x)) fail(key, a->get(i), "must be a number >= 0 (MPa)");
          else if (std::find(test.confining_MPa.begin(), test.confining_MPa.end(), *x) != test.confining_MPa.end())
            fail(key, a->get(i), "must be unique; it is listed twice");
          else test.confining_MPa.push_back(*x);
        }
        for (const std::string& s : p.sets)
          if (set_key(s) == kConfiningKey)
            fail(lab + ".confining_MPa", c, "calibration.sets sets " + std::string(kConfiningKey) + " too; drop it there");
        for (const std::string& s : test.sets)
          if (set_key(s) == kConfiningKey)
            fail(lab + ".confining_MPa", c, lab + ".sets sets " + std::string(kConfiningKey) + " too; drop it there");
      }
      p.tests.push_back(std::move(test));
    }
  }

  std::vector<std::string> test_names(const CalibrationPlan& p) const {
    std::vector<std::string> v;
    for (const CalibrationTest& t : p.tests) v.push_back(t.name);
    return v;
  }

  void read_parameters(const toml::table& doc, CalibrationPlan& p) {
    std::vector<std::string> all_keys;
    entries(doc, "parameters", kParameterKeys, "give [[parameters]] tables, each with name, keys, lower and upper",
            given_parameters_, [&](const toml::table& t, const std::string& lab, const std::string& nm, std::size_t i) {
      CalibrationParameter par;
      par.name = nm;
      bool ok = !par.name.empty();
      const toml::node* kn = t.get("keys");
      const toml::array* ka = kn ? kn->as_array() : nullptr;
      if (!ka || ka->empty()) {
        fail(lab + ".keys", kn, "must be a non-empty list of case keys as --set takes them, e.g. [\"grain_boundary.cohesion_MPa\"]");
        ok = false;
      }
      for (std::size_t j = 0; ka && j < ka->size(); ++j) {
        const toml::node& e = *ka->get(j);
        const std::string k = e.value_or(std::string()), kl = lab + ".keys[" + std::to_string(j + 1) + "]";
        if (!e.is_string() || k.find('.') == std::string::npos || k.find_first_of("= \t") != std::string::npos) {
          fail(kl, &e, "must be a case key as --set takes it, section.key or minerals.<name>.key");
          ok = false;
        } else if (!contains(kMaterialSections, key_section(k))) {
          fail(kl, &e, "must be a key of the material (sections " + join(kMaterialSections, ", ") +
                           "): the calibrated file replaces the material file");
          ok = false;
        } else if (contains(all_keys, k)) {
          fail(kl, &e, "must be unique; it is a key of this or an earlier parameter already");
          ok = false;
        } else {
          par.keys.push_back(k);
          all_keys.push_back(k);
        }
      }
      if (const toml::node* s = t.get("scale")) {
        if (const auto b = s->value_exact<bool>()) par.scale = *b;
        else fail(lab + ".scale", s, "must be true (one factor on every key's base value) or false (the value itself)");
      }
      const auto lo = number(t, lab, "lower", "must be a number"), hi = number(t, lab, "upper", "must be a number");
      if (!t.contains("lower")) fail(lab + ".lower", nullptr, "missing: every parameter needs lower and upper bounds");
      if (!t.contains("upper")) fail(lab + ".upper", nullptr, "missing: every parameter needs lower and upper bounds");
      ok = ok && lo && hi;
      if (lo && hi && !(*lo < *hi)) {
        fail(lab + ".lower", t.get("lower"), "must be below upper = " + written(*t.get("upper"), text_) + " (the bounds are reversed or equal)");
        ok = false;
      }
      if (lo && par.scale && !(*lo > 0)) {
        fail(lab + ".lower", t.get("lower"), "must be > 0 for a scale parameter (a factor on the keys' values)");
        ok = false;
      }
      if (lo) par.lower = *lo;
      if (hi) par.upper = *hi;
      par.start = std::numeric_limits<double>::quiet_NaN();
      if (t.contains("start")) {
        const auto s = number(t, lab, "start", "must be a number");
        if (s && lo && hi && (*s < *lo || *s > *hi)) {
          fail(lab + ".start", t.get("start"), "must be within [lower, upper] = [" + shortest(*lo) + ", " + shortest(*hi) + "]");
          ok = false;
        }
        if (s) par.start = *s;
      }
      par.unit = par.scale ? "x" : par.keys.empty() ? "" : key_unit(par.keys[0]);
      if (!ok) return;
      p.parameters.push_back(std::move(par));
      parameter_at_.push_back(i);
    });
    for (const CalibrationParameter& par : p.parameters)
      for (const std::string& k : par.keys) {
        for (const std::string& s : p.sets)
          if (set_key(s) == k) fail("calibration.sets", nullptr, toml_string(s) + " sets " + k + ", which parameter " + par.name + " calibrates; drop it");
        for (const CalibrationTest& t : p.tests)
          for (const std::string& s : t.sets)
            if (set_key(s) == k) fail("tests." + t.name + ".sets", nullptr, toml_string(s) + " sets " + k + ", which parameter " + par.name + " calibrates; drop it");
      }
  }

  void read_targets(const toml::table& doc, CalibrationPlan& p) {
    const std::vector<std::string> tests = test_names(p);
    entries(doc, "targets", kTargetKeys, "give [[targets]] tables, each with name, test, figure and value (or at_least / at_most)",
            given_targets_, [&](const toml::table& t, const std::string& lab, const std::string& nm, std::size_t i) {
      CalibrationTarget g;
      g.name = nm;
      bool ok = !g.name.empty();
      const toml::node* tn = t.get("test");
      const auto it = std::find(tests.begin(), tests.end(), tn ? tn->value_or(std::string()) : std::string());
      if (!tn || !tn->is_string() || it == tests.end()) {
        fail(lab + ".test", tn, "must name a [tests.<name>] table; the tests are: " + (tests.empty() ? "(none)" : join(tests, ", ")));
        ok = false;
      } else {
        g.test = std::size_t(it - tests.begin());
      }
      const toml::node* fn = t.get("figure");
      const std::string f = fn ? fn->value_or(std::string()) : std::string();
      if (!fn || !fn->is_string() || f.empty() ||
          !std::all_of(f.begin(), f.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; })) {
        fail(lab + ".figure", fn, "must be a figure's name as summary.json's \"figures\" holds it (e.g. \"peak_stress_MPa\"), "
                                  "or hoek_brown_sigma_c_MPa / hoek_brown_m_i");
        ok = false;
      }
      g.figure = f;
      g.value = number(t, lab, "value", "must be a number");
      g.at_least = number(t, lab, "at_least", "must be a number");
      g.at_most = number(t, lab, "at_most", "must be a number");
      const bool bounds = t.contains("at_least") || t.contains("at_most");
      if (t.contains("value") == bounds) {
        fail(lab, nullptr, bounds ? "give either value (a figure to reach) or at_least / at_most (a bound), not both"
                                  : "missing value: a target needs value (reached within tolerance) or at_least / at_most (a bound)");
        ok = false;
      }
      for (const char* k : {"value", "at_least", "at_most"})
        if (number_of(t.get(k)).value_or(1.0) == 0.0) {
          fail(lab + "." + k, t.get(k), "must not be 0: the tolerance is relative to it");
          ok = false;
        }
      if (const auto tol = number(t, lab, "tolerance", "must be a number > 0 (relative)")) {
        if (!(*tol > 0)) fail(lab + ".tolerance", t.get("tolerance"), "must be > 0 (relative: 0.05 is 5 %)");
        else g.tolerance = *tol;
      }
      if (const auto w = number(t, lab, "weight", "must be a number > 0")) {
        if (!(*w > 0)) fail(lab + ".weight", t.get("weight"), "must be > 0");
        else g.weight = *w;
      }
      ok = ok && unreachable(t, lab, g);
      if (ok && it != tests.end()) ok = confining(t, lab, g, p.tests[g.test]);
      if (!ok) return;
      p.targets.push_back(std::move(g));
      target_at_.push_back(i);
    });
  }

  // False, with a line, for a target no run can reach.
  bool unreachable(const toml::table& t, const std::string& lab, const CalibrationTarget& g) {
    if (g.at_least && g.at_most && *g.at_least > *g.at_most) {
      fail(lab + ".at_least", t.get("at_least"), "unreachable: above at_most = " + shortest(*g.at_most) + "; no figure is both");
      return false;
    }
    const auto r = figure_range(g.figure);
    if (!r) return true;
    const std::string is = ": unreachable: " + g.figure + " is " + r->what;
    if (g.value && (below(*r, *g.value) || *g.value > r->hi)) {
      fail(lab + ".value", t.get("value"), is.substr(2));
      return false;
    }
    if (g.at_least && *g.at_least > r->hi) {
      fail(lab + ".at_least", t.get("at_least"), is.substr(2) + "; it cannot be at least this");
      return false;
    }
    if (g.at_most && below(*r, *g.at_most)) {
      fail(lab + ".at_most", t.get("at_most"), is.substr(2) + "; it cannot be at most this");
      return false;
    }
    return true;
  }

  // The confining pressure of a target on a test that runs several.
  bool confining(const toml::table& t, const std::string& lab, CalibrationTarget& g, const CalibrationTest& test) {
    const toml::node* c = t.get("confining_MPa");
    const std::vector<double>& list = test.confining_MPa;
    std::string values;
    for (double x : list) values += (values.empty() ? "" : ", ") + shortest(x);
    if (g.hoek_brown()) {
      if (list.size() < 2) {
        fail(lab + ".figure", t.get("figure"), "a Hoek–Brown figure needs a test over at least 2 confining pressures; tests." +
                                                   test.name + " has no confining_MPa list of 2 or more");
        return false;
      }
      if (c) {
        fail(lab + ".confining_MPa", c, "not for a Hoek–Brown figure: the fit is over all of tests." + test.name + ".confining_MPa");
        return false;
      }
      return true;
    }
    if (!c && !list.empty()) {
      fail(lab, nullptr, "tests." + test.name + " runs at confining pressures " + values +
                             " MPa: give confining_MPa (which of them) or a Hoek–Brown figure (hoek_brown_sigma_c_MPa, hoek_brown_m_i)");
      return false;
    }
    if (!c) return true;
    const auto x = number_of(c);
    const auto at = x ? std::find(list.begin(), list.end(), *x) : list.end();
    if (at == list.end()) {
      fail(lab + ".confining_MPa", c, list.empty() ? "tests." + test.name + " lists no confining_MPa; drop it here"
                                                   : "must be one of tests." + test.name + ".confining_MPa: " + values);
      return false;
    }
    g.confining = int(at - list.begin());
    return true;
  }

  void read_stages(const toml::table& doc, CalibrationPlan& p) {
    std::vector<std::string> targets, parameters, given;
    for (const CalibrationTarget& g : p.targets) targets.push_back(g.name);
    for (const CalibrationParameter& q : p.parameters) parameters.push_back(q.name);
    entries(doc, "stages", kStageKeys, "give [[stages]] tables, each with name, targets, parameters and method", given,
            [&](const toml::table& t, const std::string& lab, const std::string& nm, std::size_t) {
      CalibrationStage s;
      s.name = nm;
      bool ok = !s.name.empty() && s.name != "final";
      if (s.name == "final") fail(lab + ".name", t.get("name"), "\"final\" names the final check; choose another name");
      bool incomplete = false;
      s.targets = names(t, lab, "targets", targets, given_targets_, "target", incomplete);
      s.parameters = names(t, lab, "parameters", parameters, given_parameters_, "parameter", incomplete);
      ok = ok && !incomplete && !s.targets.empty() && !s.parameters.empty();
      const toml::node* m = t.get("method");
      const auto mi = std::find(kMethods.begin(), kMethods.end(), m ? m->value_or(std::string()) : std::string());
      if (!m || mi == kMethods.end()) {
        fail(lab + ".method", m, "must be one of \"linear\" (a figure proportional to one parameter), \"bobyqa\", \"cobyla\", "
                                 "\"neldermead\" (NLopt's derivative-free optimisers)");
        ok = false;
      } else {
        s.method = static_cast<CalibrationMethod>(mi - kMethods.begin());
      }
      s.max_evaluations = s.method == CalibrationMethod::linear ? 3 : 20;
      if (const toml::node* n = t.get("max_evaluations")) {
        const auto v = n->value_exact<long long>();
        if (!v || *v < 1 || *v > 100000) fail(lab + ".max_evaluations", n, "must be an integer in [1, 100000]");
        else s.max_evaluations = int(*v);
      }
      if (const auto x = number(t, lab, "initial_step", "must be a number in (0, 1]")) {
        if (!(*x > 0 && *x <= 1)) fail(lab + ".initial_step", t.get("initial_step"), "must be in (0, 1]: a fraction of each parameter's range");
        else s.initial_step = *x;
      }
      if (ok && s.method == CalibrationMethod::linear) {
        if (s.parameters.size() != 1 || s.targets.size() != 1 || !p.targets[s.targets[0]].value) {
          fail(lab + ".method", m, "\"linear\" takes one parameter and one target with a value (the figure proportional to the "
                                   "parameter, as E to a scale on every modulus); this stage has " +
                                       std::to_string(s.parameters.size()) + " parameters and " + std::to_string(s.targets.size()) + " targets");
          ok = false;
        }
      }
      if (ok) p.stages.push_back(std::move(s));
    });
  }

  std::vector<std::string> material_sets(const CalibrationPlan& p) const {
    std::vector<std::string> v;
    for (const std::string& s : p.sets)
      if (contains(kMaterialSections, key_section(set_key(s)))) v.push_back(s);
    return v;
  }

  void prefixed(const std::string& prefix, const CaseError& e) {
    for (const std::string& l : e.lines) errors.push_back(file_ + ": " + prefix + l);
  }
};

void CalibrationReader::check_cases(CalibrationPlan& p) {
  // The material: its resolved keys are the base values.
  const std::vector<std::string> mat_sets = material_sets(p);
  CaseSpec mat;
  try {
    mat = load_case(p.material, mat_sets);
  } catch (const CaseError& e) {
    prefixed("calibration.material " + p.material + ": ", e);
    return;
  }
  p.material_resolved = mat.resolved_toml;
  if (!p.seeds.empty() && !mat.has_grains()) {
    std::vector<std::string> s;
    for (long long x : p.seeds) s.push_back(std::to_string(x));
    errors.push_back(file_ + ": calibration.seeds = [" + join(s, ", ") + "]: the material " + p.material +
                     " is homogeneous (no [[minerals]]), so it has no grains.seed to set; drop seeds");
  }
  const toml::table doc = toml::parse(p.material_resolved);
  for (std::size_t i = 0; i < p.parameters.size(); ++i) {
    CalibrationParameter& par = p.parameters[i];
    const std::string lab = "parameters[" + std::to_string(parameter_at_[i] + 1) + "]";
    for (std::size_t k = 0; k < par.keys.size(); ++k) {
      const std::string& key = par.keys[k];
      const std::string kl = lab + ".keys[" + std::to_string(k + 1) + "] = " + toml_string(key) + ": ";
      const toml::node* n = resolved_node(doc, key);
      if (!n) {
        std::string why = "the material has no such key";
        try {
          std::vector<std::string> s = mat_sets;
          s.push_back(key + "=1.0");
          load_case(p.material, s);
        } catch (const CaseError& e) {
          why = e.lines.empty() ? why : e.lines[0];
        }
        errors.push_back(file_ + ": " + kl + "unknown parameter key: " + why);
        par.base.push_back(0);
        continue;
      }
      const auto x = number_of(n);
      if (!x) {
        errors.push_back(file_ + ": " + kl + "must be a numeric key; the material " + p.material + " has " + value_text(*n));
        par.base.push_back(0);
        continue;
      }
      if (par.scale && *x == 0)
        errors.push_back(file_ + ": " + kl + "is 0 in the material: a scale parameter multiplies it, so it would stay 0");
      par.base.push_back(*x);
    }
    if (par.base.size() != par.keys.size()) continue;
    if (std::isnan(par.start)) {
      if (par.scale) par.start = 1.0;
      else if (std::all_of(par.base.begin(), par.base.end(), [&](double b) { return b == par.base[0]; })) par.start = par.base[0];
      else errors.push_back(file_ + ": " + lab + ": its keys have different values in the material; a parameter sets them to "
                                                 "one value: give start, or make it a scale parameter (scale = true)");
      if (!std::isnan(par.start) && (par.start < par.lower || par.start > par.upper))
        errors.push_back(file_ + ": " + lab + ".start: the material's value " + shortest(par.start) +
                         (par.scale ? " (the factor 1)" : "") + " is outside [lower, upper] = [" + shortest(par.lower) + ", " +
                         shortest(par.upper) + "]; give start, or widen the bounds");
    }
  }
  if (!errors.empty()) return;

  // The tests: each includes the material and keeps its calibrated keys.
  const std::string mat_id = identity(p.material);
  for (CalibrationTest& t : p.tests) {
    const std::string lab = "tests." + t.name + ".case = " + toml_string(t.case_path) + ": ";
    std::vector<std::string> s = p.sets;
    s.insert(s.end(), t.sets.begin(), t.sets.end());
    CaseSpec cs;
    try {
      cs = load_case(t.case_path, s);
    } catch (const CaseError& e) {
      prefixed(lab, e);
      continue;
    }
    t.has_grains = cs.has_grains();
    if (!includes(t.case_path, mat_id, 0))
      errors.push_back(file_ + ": " + lab + "does not include the material " + p.material +
                       " (directly or through its includes); the calibrated file replaces the material, so every test "
                       "must take its material from it");
    if (!t.confining_MPa.empty() && cs.test != TestKind::confined_compression)
      errors.push_back(file_ + ": tests." + t.name + ".confining_MPa: the case's loading.test is \"" + test_name(cs.test) +
                       "\"; confining pressures need \"confined_compression\"");
    const toml::table tdoc = toml::parse(cs.resolved_toml);
    for (const CalibrationParameter& par : p.parameters)
      for (std::size_t k = 0; k < par.keys.size(); ++k) {
        const auto x = number_of(resolved_node(tdoc, par.keys[k]));
        if (!x || *x != par.base[k])
          errors.push_back(file_ + ": " + lab + par.keys[k] + " is " + (x ? shortest(*x) : "missing") + " in this test but " +
                           shortest(par.base[k]) + " in the material: a test must take the calibrated keys from the "
                           "material (drop its override)");
      }
  }
  if (!errors.empty()) return;

  // Every parameter at each bound, the others at their start, in every test.
  const std::vector<bool> all(p.tests.size(), true);
  std::vector<std::string> seen;
  for (std::size_t i = 0; i < p.parameters.size(); ++i) {
    for (int side = 0; side < 2; ++side) {
      std::vector<double> x = p.start();
      x[i] = side ? p.parameters[i].upper : p.parameters[i].lower;
      const std::string lab = "parameters[" + std::to_string(parameter_at_[i] + 1) + "]." + (side ? "upper" : "lower") +
                              " = " + shortest(x[i]) + ": ";
      CalibrationPlan one = p;  // the first seed and confining pressure of each test are enough
      if (!one.seeds.empty()) one.seeds.resize(1);
      for (CalibrationTest& t : one.tests)
        if (!t.confining_MPa.empty()) t.confining_MPa.resize(1);
      try {
        evaluation_runs(one, x, all);
      } catch (const CaseError& e) {
        for (const std::string& l : e.lines) {
          const std::string line = file_ + ": " + lab + "a case rejects this bound: " + l.substr(file_.size() + 2);
          if (!contains(seen, line)) errors.push_back(line);
          seen.push_back(line);
        }
      }
    }
  }
  if (!errors.empty()) return;
  try {
    evaluation_runs(p, p.start(), all);
  } catch (const CaseError& e) {
    for (const std::string& l : e.lines) errors.push_back(l);
  }
}

}  // namespace

CalibrationPlan parse_calibration(const std::string& text, const std::string& source_name, const std::string& dir) {
  const toml::table doc = parse_config(text, source_name);
  CalibrationReader r(source_name, dir, text);
  CalibrationPlan p;
  r.read(doc, p);
  if (r.errors.empty() && p.stages.empty())
    r.errors.push_back(source_name + ": stages: none; give at least one [[stages]] table");
  if (r.errors.empty()) r.check_cases(p);
  if (!r.errors.empty()) throw CaseError(std::move(r.errors));
  return p;
}

CalibrationPlan load_calibration(const std::string& path) {
  return parse_calibration(read_config_text(path, "calibration"), path, fs::path(path).parent_path().string());
}


}  // namespace gbdvib
