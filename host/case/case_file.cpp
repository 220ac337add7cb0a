// The case-file reader (see case_file.hpp): text helpers, --set overrides, the typed Reader,
// the resolved output and the API. The schema and what each key means are in case_keys.cpp,
// includes in case_include.cpp; case_reader.hpp says how the parts fit.
#include "host/case/case_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "host/case/case_reader.hpp"
#include "host/case/text_file.hpp"

namespace gbdvib {

CaseError::CaseError(std::vector<std::string> l)
    : std::runtime_error([&] {
        std::string s;
        for (const auto& line : l) s += (s.empty() ? "" : "\n") + line;
        return s;
      }()),
      lines(std::move(l)) {}

namespace case_detail {

// ---- text ----

// The shortest text that reads back to the same double (toml++'s printer may give 17 digits):
// the program's one number formatter (host/case/text_file.hpp).
std::string fmt_number(double x) { return shortest(x); }

// A basic string; its escapes mean the same in TOML and in JSON (host/case/text_file.hpp).
std::string quote(std::string_view s) { return toml_string(std::string(s)); }

// A value as TOML text; the same text is valid JSON (floats keep a '.', so they stay floats).
std::string value_text(const Value& v) {
  if (auto d = std::get_if<double>(&v)) {
    std::string s = fmt_number(*d);
    return s.find_first_of(".e") == std::string::npos ? s + ".0" : s;
  }
  if (auto i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return quote(std::get<std::string>(v));
}

// toml++'s own rendering of a node, where no text as written is at hand.
static std::string rendered(const toml::node& n) {
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });
  return os.str();
}

// The text of a node as written in the file. toml++ regions are 1-based lines and columns
// counted in code points, the end exclusive.
std::string written_text(std::string_view text, const toml::node& n) {
  const auto offset = [&](const toml::source_position& p) {
    std::size_t i = 0;
    for (toml::source_index line = 1; line < p.line; ++line) {
      i = text.find('\n', i);
      if (i == std::string_view::npos) return i;
      ++i;
    }
    for (toml::source_index col = 1; col < p.column; ++col) {
      if (i >= text.size()) return std::string_view::npos;
      ++i;
      while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) ++i;
    }
    return i;
  };
  const std::size_t b = offset(n.source().begin), e = offset(n.source().end);
  if (b != std::string_view::npos && e != std::string_view::npos && e > b && e <= text.size()) {
    std::string_view s = text.substr(b, e - b);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    if (!s.empty()) return std::string(s);
  }
  return rendered(n);
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1));
}

bool Range::contains(double x) const {
  return std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
}

std::string Range::text() const {
  if (hi == kInf) return (lo_open ? "> " : ">= ") + fmt_number(lo);
  return std::string("in ") + (lo_open ? "(" : "[") + fmt_number(lo) + ", " + fmt_number(hi) +
         (hi_open ? ")" : "]");
}

std::string Key::label() const {
  return section + (index >= 0 ? "[" + std::to_string(index + 1) + "]" : "") + "." + key;
}

// ---- overrides ----

// Splits each `section.key=value`; the value is TOML if it parses as one, else a bare string
// (so `--set loading.test=direct_tension` needs no quotes). Malformed ones go to `errors`.
// For an array section the key is `<name>.<key>` (the entry by its name), split in apply().
std::vector<Override> parse_overrides(const std::vector<std::string>& texts,
                                      std::vector<std::string>& errors) {
  std::vector<Override> out;
  for (const auto& text : texts) {
    const auto eq = text.find('=');
    const std::string lhs = trim(std::string_view(text).substr(0, eq));
    const auto dot = lhs.find('.');
    Override o{text, trim(lhs.substr(0, dot)), "", "", {}};
    if (dot != std::string::npos) o.key = trim(lhs.substr(dot + 1));
    if (eq == std::string::npos || o.section.empty() || o.key.empty()) {
      errors.push_back("--set " + text +
                       ": malformed override; expected section.key=value, e.g. "
                       "--set mesh.size_mm=0.25");
      continue;
    }
    o.value_text = trim(std::string_view(text).substr(eq + 1));
    try {
      o.value = toml::parse(std::string_view("v = " + o.value_text));
    } catch (const toml::parse_error&) {
    }
    if (o.value.size() != 1 || !o.value.contains("v")) o.value = toml::table{{"v", o.value_text}};
    out.push_back(std::move(o));
  }
  return out;
}

// ---- the Reader ----

Reader::Reader(Document d, std::string file, std::string base_dir)
    : d_(std::move(d)), file_(std::move(file)), base_dir_(std::move(base_dir)) {}

const std::string& Reader::origin(const std::string& section) const {
  const auto it = d_.origins.find(section);
  return it != d_.origins.end() ? it->second : file_;
}

void Reader::apply(Override& o) {
  const std::string where = "--set " + o.text;
  const Section* s = find_section(o.section);
  if (!s) return errors.push_back(where + ": " + unknown_section(o.section));
  if (s->array) return apply_mineral(o, where);
  if (!has_key(*s, o.key))
    return errors.push_back(where + ": " + unknown_key(*s, o.section, o.key));
  toml::node* sec = d_.doc.get(o.section);
  if (!sec) {
    sec = &d_.doc.insert(o.section, toml::table{}).first->second;
    d_.origins[o.section] = where;
  }
  toml::table* t = sec->as_table();
  if (!t) return;  // the file's "must be a table" error stands
  o.value.get("v")->visit([&](auto& v) { t->insert_or_assign(o.key, std::move(v)); });
  d_.sites[Key(o.section, o.key).label()] = Site{where, o.value_text, base_dir_};
}

// `--set minerals.quartz.E_GPa=21`: the entry whose name is "quartz".
void Reader::apply_mineral(Override& o, const std::string& where) {
  const Section& s = *find_section(o.section);
  const auto dot = o.key.find('.');
  if (dot == std::string::npos)
    return errors.push_back(where + ": " + o.section + "." + o.key + ": a [[" + o.section +
                            "]] key is set through its entry's name: " + o.section +
                            ".<name>.<key>=value, e.g. --set minerals.quartz.E_GPa=21");
  const std::string name = trim(o.key.substr(0, dot)), key = trim(o.key.substr(dot + 1));
  const std::string label = o.section + "." + name;
  if (!has_key(s, key)) return errors.push_back(where + ": " + unknown_key(s, label, key));
  toml::array* a = d_.doc.get_as<toml::array>(o.section);
  if (!a && d_.doc.contains(o.section)) return;  // the file's "must be an array" error stands
  std::vector<std::string> names;
  for (std::size_t i = 0; a && i < a->size(); ++i) {
    toml::table* t = (*a)[i].as_table();
    const auto n = t ? (*t)["name"].value<std::string>() : std::nullopt;
    if (!n) continue;
    if (*n == name) {
      o.value.get("v")->visit([&](auto& v) { t->insert_or_assign(key, std::move(v)); });
      d_.sites[Key(o.section, static_cast<int>(i), key).label()] =
          Site{where, o.value_text, base_dir_};
      return;
    }
    names.push_back(*n);
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  errors.push_back(where + ": " + label + ": no [[" + o.section + "]] entry is named " +
                   quote(name) +
                   (names.empty() ? "; this case has no [[" + o.section + "]] entries"
                                  : "; the names are: " + list));
}

const toml::node* Reader::begin(const char* key, std::optional<Value> def,
                                const std::string& allowed) {
  Key k(section_, index_, key);
  const toml::node* n = index_ < 0 ? d_.doc[section_][key].node()
                                   : d_.doc[section_][static_cast<std::size_t>(index_)][key].node();
  Site site;
  if (n) {
    const auto it = d_.sites.find(k.label());
    site = it != d_.sites.end() ? it->second : Site{file_, rendered(*n), base_dir_};
  } else if (def) {
    site = Site{file_, value_text(*def) + " (the default)", base_dir_};
  } else {
    site = Site{origin(section_), "", base_dir_};
    errors.push_back(site.where + ": " + k.label() + ": missing: required" +
                     (index_ >= 0 ? " in every [[" + section_ + "]] entry" : "") + "; " + allowed);
  }
  const bool missing = !n && !def;
  entries.push_back({std::move(k), def ? std::move(*def) : Value{std::string()}, std::move(site)});
  entries.back().ok = !missing;
  entries.back().given = n != nullptr;
  return n;
}

double Reader::number(const char* key, std::optional<double> def, Range range, const char* unit) {
  const std::string u = *unit ? std::string(" (") + unit + ")" : "";
  const std::string allowed = "must be " + range.text() + u;
  const toml::node* n = begin(key, def ? std::optional<Value>(*def) : std::nullopt, allowed);
  if (!n && !def) return std::nan("");
  double x = def.value_or(0.0);
  if (n) {
    if (auto i = n->as_integer()) {
      x = static_cast<double>(i->get());
    } else if (auto f = n->as_floating_point()) {
      x = f->get();
    } else {
      fail("must be a number" + u);
      return x;
    }
  }
  if (!range.contains(x)) fail(allowed);
  entries.back().value = x;
  return x;
}

long long Reader::integer(const char* key, long long def, long long min, long long max) {
  const std::string allowed =
      max == std::numeric_limits<long long>::max()
          ? "must be an integer >= " + std::to_string(min)
          : "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  const toml::node* n = begin(key, def, allowed);
  if (!n) return def;
  const auto i = n->as_integer();
  if (!i || i->get() < min || i->get() > max) {  // a float or other type: the same problem
    fail(allowed);
    return def;
  }
  entries.back().value = i->get();
  return i->get();
}

bool Reader::boolean(const char* key, bool def) {
  const toml::node* n = begin(key, def, "must be true or false");
  if (!n) return def;
  if (auto b = n->as_boolean()) return std::get<bool>(entries.back().value = b->get());
  fail("must be true or false");
  return def;
}

std::string Reader::string(const char* key, std::optional<std::string> def) {
  const toml::node* n =
      begin(key, def ? std::optional<Value>(*def) : std::nullopt, "must be a string");
  if (!n) return def.value_or("");
  if (auto s = n->as_string()) return std::get<std::string>(entries.back().value = s->get());
  fail("must be a string");
  return def.value_or("");
}

std::size_t Reader::choice(const char* key, const std::vector<const char*>& options,
                           std::size_t def) {
  const std::string allowed = "must be one of " + join(options, "\"");
  const toml::node* n = begin(key, std::string(options[def]), allowed);
  if (!n) return def;
  if (auto s = n->as_string()) {
    const auto it = std::find(options.begin(), options.end(), s->get());
    if (it != options.end()) {
      entries.back().value = s->get();
      return static_cast<std::size_t>(it - options.begin());
    }
  }
  fail(allowed);
  return def;
}

double Reader::number_or_name(const char* key, const std::string& def,
                              const std::vector<std::pair<const char*, double>>& names,
                              Range range, const std::string& allowed) {
  const auto named = [&](const std::string& s) -> std::optional<double> {
    for (const auto& [name, x] : names)
      if (s == name) return x;
    return std::nullopt;
  };
  const double x_def = named(def).value();
  const toml::node* n = begin(key, def, allowed);
  if (!n) return x_def;
  if (auto s = n->as_string()) {
    if (const auto x = named(s->get())) {
      entries.back().value = s->get();
      return *x;
    }
  } else if (n->is_number()) {
    const double x = n->is_integer() ? static_cast<double>(n->as_integer()->get())
                                     : n->as_floating_point()->get();
    if (range.contains(x)) {
      entries.back().value = x;
      return x;
    }
  }
  fail(allowed);
  return x_def;
}

Entry& Reader::entry(const Key& k) {
  for (auto& e : entries)
    if (e.key.section == k.section && e.key.index == k.index && e.key.key == k.key) return e;
  throw std::logic_error("case_file: key not read yet: " + k.label());
}

void Reader::fail(Entry& e, const std::string& allowed) {
  if (!e.ok) return;  // one line per key
  e.ok = false;
  errors.push_back(e.site.where + ": " + e.key.label() + " = " + e.site.written + ": " + allowed);
}

// ---- resolved output ----

// Sections in reading order; the entries of an array section as [[section]] tables.
std::string to_toml(const std::vector<Entry>& entries) {
  std::string out, section;
  int index = -1;
  for (const auto& e : entries) {
    if (e.key.section != section || e.key.index != index) {
      section = e.key.section;
      index = e.key.index;
      out += (out.empty() ? "" : "\n") +
             (index >= 0 ? "[[" + section + "]]\n" : "[" + section + "]\n");
    }
    out += e.key.key + " = " + value_text(e.value) + "\n";
  }
  return out;
}

// An object per section; an array section as an array of objects.
std::string to_json(const std::vector<Entry>& entries) {
  std::string out = "{", section;
  int index = -1;
  const auto close = [&] {
    if (!section.empty()) out += index >= 0 ? "\n    }\n  ]" : "\n  }";
  };
  for (const auto& e : entries) {
    bool first = true;
    if (e.key.section != section) {
      close();
      out += (section.empty() ? "\n  " : ",\n  ") + quote(e.key.section) +
             (e.key.index >= 0 ? ": [\n    {" : ": {");
    } else if (e.key.index != index) {
      out += "\n    },\n    {";
    } else {
      first = false;
    }
    section = e.key.section;
    index = e.key.index;
    out += std::string(first ? "" : ",") + (index >= 0 ? "\n      " : "\n    ") + quote(e.key.key) +
           ": " + value_text(e.value);
  }
  close();
  return out + "\n}\n";
}

}  // namespace case_detail

using namespace case_detail;

CaseSpec parse_case(const std::string& toml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides, const std::string& base_dir) {
  std::vector<std::string> override_errors;
  std::vector<Override> ovs = parse_overrides(overrides, override_errors);

  Document d;
  std::vector<std::string> errors;  // the files' own problems come first
  const bool readable = load_document(toml_text, source_name, base_dir, d, errors);
  errors.insert(errors.end(), override_errors.begin(), override_errors.end());
  if (!readable) throw CaseError(std::move(errors));

  Reader r(std::move(d), source_name, base_dir);
  r.errors = std::move(errors);
  for (auto& o : ovs) r.apply(o);  // after the merge: --set wins over every file
  CaseSpec c = resolve(r, source_name);
  if (!r.errors.empty()) throw CaseError(std::move(r.errors));
  check_schema(r.entries);
  c.resolved_toml = to_toml(r.entries);
  c.resolved_json = to_json(r.entries);
  return c;
}

CaseSpec load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text, why;
  if (!read_text(path, text, why)) {
    std::vector<std::string> lines{path + ": cannot read the case file: " + why};
    parse_overrides(overrides, lines);  // the malformed ones, too
    throw CaseError(std::move(lines));
  }
  // A file that sets nothing would run every default: far more likely a wrong or truncated file
  // than a case. (parse_case takes empty text: the defaults, for the tests and the resolved case.)
  bool sets_nothing = false;
  try {
    sets_nothing = toml::parse(text, path).empty();
  } catch (const toml::parse_error&) {
    // parse_case names the syntax error
  }
  if (sets_nothing) {
    std::vector<std::string> lines{path + ": the case file sets no keys (it is empty, or comments only): a case of "
                                          "all defaults is not run; start from a shipped case, e.g. cases/ucs_homogeneous.toml"};
    parse_overrides(overrides, lines);  // the malformed ones, too
    throw CaseError(std::move(lines));
  }
  return parse_case(text, path, overrides, std::filesystem::path(path).parent_path().string());
}

}  // namespace gbdvib
