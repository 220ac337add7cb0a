// The study file (host/study/study_plan.hpp): its keys read and checked, each problem one line, then
// the plan expanded and every run's case validated (host/study/study_plan.cpp).
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <limits>

#include "host/case/case_file.hpp"
#include "host/case/config_file.hpp"
#include "host/study/study_plan.hpp"
#include "host/case/text_file.hpp"

namespace gbdvib {

namespace {

const std::vector<std::string> kStudyKeys = {"name", "base", "mode", "seeds", "set", "sfut_reference", "reference_set",
                                             "parameter"};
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

    if (const toml::node* n = st->get("sfut_reference")) {
      const std::string m = n->value_or(std::string());
      if (m == "case") p.sfut_reference = SfutReference::case_file;
      else if (m == "own_ucs") p.sfut_reference = SfutReference::own_ucs;
      else fail("study.sfut_reference", n, "must be \"case\" (the release at the case's sfut.reference_ucs_MPa or "
                "reference_summary) or \"own_ucs\" (at the peak of a uniaxial run of each run's own specimen, run first)");
    }

    if (const toml::node* n = st->get("reference_set")) {
      p.reference_sets = sets("study.reference_set", *n);
      if (p.sfut_reference != SfutReference::own_ucs)
        fail("study.reference_set", n, "is for the own UCS runs: only with sfut_reference = \"own_ucs\"");
      for (const std::string& s : p.reference_sets)
        if (set_key(s) == "loading.test")
          errors.push_back(file_ + ": study.reference_set = " + toml_string(s) +
                           ": the own UCS run is loading.test = \"uniaxial_compression\"; drop it");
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
    if (p.sfut_reference == SfutReference::own_ucs) {  // its own UCS run sets the reference
      const auto reference_key = [](const std::string& k) { return k.rfind("sfut.reference_", 0) == 0; };
      for (const std::string& s : p.sets)
        if (reference_key(set_key(s)))
          errors.push_back(file_ + ": study.set = " + toml_string(s) + ": with sfut_reference = \"own_ucs\" each run's "
                           "own UCS run sets the reference; drop it");
      for (std::size_t i = 0; i < p.parameters.size(); ++i)
        if (reference_key(p.parameters[i].key))
          errors.push_back(file_ + ": " + name(i) + ".key = " + toml_string(p.parameters[i].key) +
                           ": with sfut_reference = \"own_ucs\" each run's own UCS run sets the reference; drop it");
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

}  // namespace

StudyPlan parse_study(const std::string& text, const std::string& source_name, const std::string& dir) {
  const toml::table doc = parse_config(text, source_name);
  StudyReader r(source_name, dir, text);
  StudyPlan p = r.read(doc);
  if (!r.errors.empty()) throw CaseError(std::move(r.errors));
  expand_study(p);
  return p;
}

StudyPlan load_study(const std::string& path) {
  return parse_study(read_config_text(path, "study"), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace gbdvib
