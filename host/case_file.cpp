// The case-file reader (see case_file.hpp). The schema is written twice, kept in step: kSchema
// lists the keys allowed (for unknown-key errors and --set), and resolve() reads each key with
// its type, default and range; resolve() checks that it read exactly kSchema's keys, in order.
#include "case_file.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>
#include <variant>

#include <toml++/toml.h>

namespace gbdvib {

CaseError::CaseError(std::vector<std::string> l)
    : std::runtime_error([&] {
        std::string s;
        for (const auto& line : l) s += (s.empty() ? "" : "\n") + line;
        return s;
      }()),
      lines(std::move(l)) {}

namespace {

namespace fs = std::filesystem;

struct Section {
  const char* name;
  std::vector<const char*> keys;
};
const std::vector<Section> kSchema = {
    {"case", {"name"}},
    {"geometry", {"height_mm", "thickness_mm"}},
    {"mesh", {"size_mm", "element", "file", "file_unit_m"}},
    {"material", {"name", "E_GPa", "mu", "density_kg_m3", "eps_r", "eps_theta"}},
    {"loading", {"test", "platen_velocity_m_s", "ramp_time_s", "platens", "damping"}},
    {"stop", {"post_peak_fraction", "strain", "time_s", "steps"}},
    {"solver", {"safety_factor", "dt_s", "precision"}},
    {"output", {"sample_every", "progress"}},
};

std::string join(const std::vector<const char*>& names, const char* quote = "") {
  std::string s;
  for (const char* n : names) s += (s.empty() ? "" : ", ") + std::string(quote) + n + quote;
  return s;
}

std::string section_names() {
  std::vector<const char*> names;
  for (const auto& s : kSchema) names.push_back(s.name);
  return join(names);
}

const Section* find_section(std::string_view name) {
  for (const auto& s : kSchema)
    if (name == s.name) return &s;
  return nullptr;
}

bool has_key(const Section& s, std::string_view key) {
  return std::find(s.keys.begin(), s.keys.end(), key) != s.keys.end();
}

std::string unknown_section(const std::string& name) {
  return name + ": unknown section; allowed sections: " + section_names();
}

std::string unknown_key(const Section& s, const std::string& key) {
  return std::string(s.name) + "." + key + ": unknown key; allowed in [" + s.name + "]: " +
         join(s.keys);
}

// The shortest text that reads back to the same double (toml++'s printer may give 17 digits).
std::string fmt_number(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// A basic string; its escapes mean the same in TOML and in JSON.
std::string quote(std::string_view s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

using Value = std::variant<double, long long, bool, std::string>;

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

constexpr double kInf = std::numeric_limits<double>::infinity();

// An interval of allowed values; non-finite values (TOML's inf, nan) are never allowed.
struct Range {
  double lo, hi;
  bool lo_open, hi_open;
  bool contains(double x) const {
    return std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  std::string text() const {
    if (hi == kInf) return (lo_open ? "> " : ">= ") + fmt_number(lo);
    return std::string("in ") + (lo_open ? "(" : "[") + fmt_number(lo) + ", " + fmt_number(hi) +
           (hi_open ? ")" : "]");
  }
};
Range above(double lo) { return {lo, kInf, true, true}; }
Range at_least(double lo) { return {lo, kInf, false, true}; }

// Who gave a value (the file, or `--set ...`) and its text as given, for error lines.
struct Site {
  std::string where, written;
};

struct Entry {
  std::string section, key;
  Value value;  // resolved, in the case file's units
  Site site;
  bool ok = true;
};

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
  std::ostringstream os;  // no usable region: toml++'s own rendering
  n.visit([&](const auto& v) { os << v; });
  return os.str();
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1));
}

struct Override {
  std::string text, section, key, value_text;
  toml::table value;  // the value, as the single key "v"
};

// Splits each `section.key=value`; the value is TOML if it parses as one, else a bare string
// (so `--set loading.test=direct_tension` needs no quotes). Malformed ones go to `errors`.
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

// Reads typed keys of the (overridden) document, one Entry each, and collects error lines.
class Reader {
 public:
  Reader(toml::table doc, std::string file, std::string_view text)
      : doc_(std::move(doc)), file_(std::move(file)), text_(text) {}

  std::vector<std::string> errors;
  std::vector<Entry> entries;  // every key read, in reading order

  // Problems of shape: unknown sections and keys, sections that are not tables.
  void check_structure() {
    for (auto&& [k, node] : doc_) {
      const std::string name(k.str());
      const Section* s = find_section(name);
      if (!s) {
        errors.push_back(file_ + ": " + unknown_section(name));
      } else if (const toml::table* t = node.as_table()) {
        for (auto&& [key, value] : *t)
          if (!has_key(*s, key.str())) errors.push_back(file_ + ": " + unknown_key(*s, std::string(key.str())));
      } else {
        errors.push_back(file_ + ": " + name + " = " + written_text(text_, node) +
                         ": must be a table ([" + name + "])");
      }
    }
  }

  void apply(Override& o) {
    const std::string where = "--set " + o.text;
    const Section* s = find_section(o.section);
    if (!s) return errors.push_back(where + ": " + unknown_section(o.section));
    if (!has_key(*s, o.key)) return errors.push_back(where + ": " + unknown_key(*s, o.key));
    toml::node* sec = doc_.get(o.section);
    if (!sec) sec = &doc_.insert(o.section, toml::table{}).first->second;
    toml::table* t = sec->as_table();
    if (!t) return;  // the file's "must be a table" error stands
    o.value.get("v")->visit([&](auto& v) { t->insert_or_assign(o.key, std::move(v)); });
    overridden_[o.section + "." + o.key] = Site{where, o.value_text};
  }

  double number(const char* sec, const char* key, double def, Range range, const char* unit) {
    const toml::node* n = begin(sec, key, def);
    const std::string u = *unit ? std::string(" (") + unit + ")" : "";
    double x = def;
    if (n) {
      if (auto i = n->as_integer()) {
        x = static_cast<double>(i->get());
      } else if (auto f = n->as_floating_point()) {
        x = f->get();
      } else {
        fail("must be a number" + u);
        return def;
      }
    }
    if (!range.contains(x)) fail("must be " + range.text() + u);
    entries.back().value = x;
    return x;
  }

  long long integer(const char* sec, const char* key, long long def, long long min) {
    const toml::node* n = begin(sec, key, def);
    long long x = def;
    if (n) {
      if (auto i = n->as_integer()) x = i->get();
      else x = min - 1;  // a float or other type: reported as the same problem
    }
    if (x < min) {
      fail("must be an integer >= " + std::to_string(min));
      return def;
    }
    entries.back().value = x;
    return x;
  }

  bool boolean(const char* sec, const char* key, bool def) {
    const toml::node* n = begin(sec, key, def);
    if (!n) return def;
    if (auto b = n->as_boolean()) return std::get<bool>(entries.back().value = b->get());
    fail("must be true or false");
    return def;
  }

  std::string string(const char* sec, const char* key, const std::string& def) {
    const toml::node* n = begin(sec, key, def);
    if (!n) return def;
    if (auto s = n->as_string()) return std::get<std::string>(entries.back().value = s->get());
    fail("must be a string");
    return def;
  }

  // The index of the option given, or of the default.
  std::size_t choice(const char* sec, const char* key, const std::vector<const char*>& options,
                     std::size_t def) {
    const toml::node* n = begin(sec, key, std::string(options[def]));
    if (!n) return def;
    if (auto s = n->as_string()) {
      const auto it = std::find(options.begin(), options.end(), s->get());
      if (it != options.end()) {
        entries.back().value = s->get();
        return static_cast<std::size_t>(it - options.begin());
      }
    }
    fail("must be one of " + join(options, "\""));
    return def;
  }

  // Reports a problem of the key read last, or of an earlier one (checks across keys).
  void fail(const std::string& allowed) { fail(entries.back(), allowed); }
  void fail(const char* sec, const char* key, const std::string& allowed) { fail(entry(sec, key), allowed); }
  bool ok(const char* sec, const char* key) { return entry(sec, key).ok; }
  void set(const char* sec, const char* key, Value v) { entry(sec, key).value = std::move(v); }

 private:
  toml::table doc_;
  std::string file_;
  std::string_view text_;
  std::map<std::string, Site> overridden_;  // "section.key" → the --set that gave it

  // Starts the key's Entry (at the default) and returns its node, if given.
  const toml::node* begin(const char* sec, const char* key, Value def) {
    const toml::node* n = doc_[sec][key].node();
    Site site{file_, value_text(def) + " (the default)"};
    if (n) {
      const auto o = overridden_.find(std::string(sec) + "." + key);
      site = o != overridden_.end() ? o->second : Site{file_, written_text(text_, *n)};
    }
    entries.push_back({sec, key, std::move(def), std::move(site)});
    return n;
  }

  Entry& entry(const char* sec, const char* key) {
    for (auto& e : entries)
      if (e.section == sec && e.key == key) return e;
    throw std::logic_error(std::string("case_file: key not read yet: ") + sec + "." + key);
  }

  void fail(Entry& e, const std::string& allowed) {
    if (!e.ok) return;  // one line per key
    e.ok = false;
    errors.push_back(e.site.where + ": " + e.section + "." + e.key + " = " + e.site.written + ": " +
                     allowed);
  }
};

// Names become output folders (out/<name>/): a plain set of characters, and not "." or "..".
bool valid_name(const std::string& s) {
  return !s.empty() && s != "." && s != ".." &&
         std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                  c == '_' || c == '.' || c == '-';
         });
}

// mm → m by dividing by 1000, which is correctly rounded: 100 mm gives exactly the double 0.1.
double mm(double x) { return x / 1000.0; }

CaseSpec resolve(Reader& r, const std::string& source_name, const std::string& base_dir) {
  CaseSpec c;
  c.source_file = source_name;

  c.name = r.string("case", "name", fs::path(source_name).stem().string());
  if (!valid_name(c.name)) r.fail("must match [A-Za-z0-9_.-]+ (and not be . or ..)");

  const double H = r.number("geometry", "height_mm", 100.0, above(0), "mm");
  const double T = r.number("geometry", "thickness_mm", 50.0, above(0), "mm");
  c.height = mm(H);
  c.thickness = mm(T);

  const double size = r.number("mesh", "size_mm", 2.0, above(0), "mm");
  const double size_max = std::min(H, T) / 4;
  if (r.ok("geometry", "height_mm") && r.ok("geometry", "thickness_mm") && size > size_max)
    r.fail("must be > 0 and <= min(height_mm, thickness_mm)/4 = " + fmt_number(size_max) + " (mm)");
  c.mesh_size = mm(size);
  c.shape = r.choice("mesh", "element", {"triangle", "quad"}, 0) == 0 ? CellShape::triangle
                                                                      : CellShape::quad;
  const std::string file = r.string("mesh", "file", "");
  if (!file.empty()) {
    // Absolute, so that the resolved case reads the same mesh from any folder.
    fs::path p = fs::path(base_dir) / file;
    std::error_code ec;
    p = fs::absolute(p, ec).lexically_normal();
    if (!fs::is_regular_file(p, ec))
      r.fail("must be an existing gmsh .msh file (a relative path is taken from the case "
             "file's folder); not found: " + p.string());
    c.mesh_file = p.string();
    r.set("mesh", "file", c.mesh_file);
  }
  c.mesh_file_unit = r.number("mesh", "file_unit_m", 1e-3, above(0), "m");

  Material& m = c.material;
  m.name = r.string("material", "name", "feldspar");
  m.E = r.number("material", "E_GPa", 8.45, above(0), "GPa") * 1e9;
  m.mu = r.number("material", "mu", 0.2, {-1, 0.5, true, true}, "");
  m.rho = r.number("material", "density_kg_m3", 2600.0, above(0), "kg/m^3");
  m.eps_r = r.number("material", "eps_r", 3.6e-3, {0, 1, true, true}, "");
  m.eps_theta = r.number("material", "eps_theta", 3.06e-3, {0, 1, true, true}, "rad");

  c.test = r.choice("loading", "test", {"uniaxial_compression", "direct_tension"}, 0) == 0
               ? TestKind::uniaxial_compression
               : TestKind::direct_tension;
  c.platen_velocity = r.number("loading", "platen_velocity_m_s", 0.05, {0, 10, true, false}, "m/s");
  c.ramp_time = r.number("loading", "ramp_time_s", 0.0, at_least(0), "s");
  c.platens = r.choice("loading", "platens", {"rough", "smooth"}, 0) == 0 ? Platens::rough
                                                                         : Platens::smooth;
  c.damping = r.number("loading", "damping", 0.7, {0, 1, false, true}, "");

  c.stop_post_peak_fraction = r.number("stop", "post_peak_fraction", 0.3, {0, 1, false, true}, "");
  c.stop_strain = r.number("stop", "strain", 0.02, {0, 1, true, true}, "");
  c.stop_time = r.number("stop", "time_s", 1.0, above(0), "s");
  c.stop_steps = r.integer("stop", "steps", 100000000, 1);

  c.safety_factor = r.number("solver", "safety_factor", 0.9, {0, 2, true, false}, "");
  c.dt = r.number("solver", "dt_s", 0.0, at_least(0), "s; 0: from the stability bound");
  c.precision = r.choice("solver", "precision", {"double", "float"}, 0) == 0 ? Precision::f64
                                                                            : Precision::f32;

  c.sample_every = r.integer("output", "sample_every", 200, 1);
  c.progress = r.boolean("output", "progress", true);
  return c;
}

// resolve() must have read kSchema's keys, in its order: anything else is a bug in this file.
void check_schema(const std::vector<Entry>& entries) {
  std::size_t i = 0;
  for (const auto& s : kSchema)
    for (const char* k : s.keys) {
      if (i >= entries.size() || entries[i].section != s.name || entries[i].key != k)
        throw std::logic_error(std::string("case_file: resolve() does not read ") + s.name + "." + k);
      ++i;
    }
  if (i != entries.size()) throw std::logic_error("case_file: resolve() reads keys not in kSchema");
}

std::string to_toml(const std::vector<Entry>& entries) {
  std::string out, section;
  for (const auto& e : entries) {
    if (e.section != section) {
      out += (out.empty() ? "[" : "\n[") + e.section + "]\n";
      section = e.section;
    }
    out += e.key + " = " + value_text(e.value) + "\n";
  }
  return out;
}

std::string to_json(const std::vector<Entry>& entries) {
  std::string out = "{", section;
  for (const auto& e : entries) {
    if (e.section != section) {
      out += (section.empty() ? "\n  " : "\n  },\n  ") + quote(e.section) + ": {";
      section = e.section;
    } else {
      out += ",";
    }
    out += "\n    " + quote(e.key) + ": " + value_text(e.value);
  }
  return out + "\n  }\n}\n";
}

}  // namespace

CaseSpec parse_case(const std::string& toml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides, const std::string& base_dir) {
  std::vector<std::string> override_errors;
  std::vector<Override> ovs = parse_overrides(overrides, override_errors);

  toml::table doc;
  try {
    doc = toml::parse(std::string_view(toml_text), std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    std::string what(e.description());
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::vector<std::string> lines{source_name + ":" + std::to_string(e.source().begin.line) + ":" +
                                   std::to_string(e.source().begin.column) +
                                   ": TOML syntax error: " + what};
    lines.insert(lines.end(), override_errors.begin(), override_errors.end());
    throw CaseError(std::move(lines));
  }

  Reader r(std::move(doc), source_name, toml_text);
  r.check_structure();  // before the overrides, whose keys are checked as they are applied
  r.errors.insert(r.errors.end(), override_errors.begin(), override_errors.end());
  for (auto& o : ovs) r.apply(o);
  CaseSpec c = resolve(r, source_name, base_dir);
  check_schema(r.entries);
  if (!r.errors.empty()) throw CaseError(std::move(r.errors));
  c.resolved_toml = to_toml(r.entries);
  c.resolved_json = to_json(r.entries);
  return c;
}

CaseSpec load_case(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  int err = f ? 0 : errno;
  if (f) {
    char buf[1 << 14];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    if (std::ferror(f)) err = errno ? errno : EIO;  // e.g. EISDIR: a folder opens, does not read
    std::fclose(f);
  }
  if (err) {
    std::vector<std::string> lines{path + ": cannot read the case file: " +
                                   std::generic_category().message(err)};
    parse_overrides(overrides, lines);  // the malformed ones, too
    throw CaseError(std::move(lines));
  }
  return parse_case(text, path, overrides, fs::path(path).parent_path().string());
}

}  // namespace gbdvib
