// Internals of the case-file reader (host/case/case_file.hpp), shared by its three parts:
//   case_file.cpp     text helpers, --set overrides, the typed Reader, resolved output, the API
//   case_include.cpp  reading a file with its includes into one merged Document
//   case_keys.cpp     the schema (kSchema) and resolve(), which reads every key into a CaseSpec
// Not part of the public interface.
#pragma once
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <toml++/toml.h>

#include "host/case/case_spec.hpp"

namespace gbdvib::case_detail {

// ---- the schema (case_keys.cpp) ----

struct Section {
  const char* name;
  std::vector<const char*> keys;
  bool array = false;  // an array of tables ([[minerals]]); its entries hold `keys`
};
extern const std::vector<Section> kSchema;

const Section* find_section(std::string_view name);
bool has_key(const Section& s, std::string_view key);
std::string join(const std::vector<const char*>& names, const char* quote = "");
std::string unknown_section(const std::string& name);
// `label` is what precedes the key: "mesh", "minerals[2]", "minerals.quartz".
std::string unknown_key(const Section& s, const std::string& label, const std::string& key);

// ---- text (case_file.cpp) ----

std::string fmt_number(double x);       // the shortest text that reads back to the same double
std::string quote(std::string_view s);  // a basic string, the same in TOML and JSON
using Value = std::variant<double, long long, bool, std::string>;
std::string value_text(const Value& v);  // TOML text that is JSON text too
std::string written_text(std::string_view text, const toml::node& n);  // as written in `text`
std::string trim(std::string_view s);

// ---- where values come from ----

// Who gave a value (a file, or `--set ...`), its text as given, and the folder relative paths
// in it are taken from.
struct Site {
  std::string where, written, dir;
};

// A key of a section, or of entry `index` (from 0) of an array section.
struct Key {
  std::string section;
  int index = -1;
  std::string key;
  Key(std::string s, std::string k) : section(std::move(s)), key(std::move(k)) {}
  Key(std::string s, int i, std::string k) : section(std::move(s)), index(i), key(std::move(k)) {}
  // "mesh.size_mm"; "minerals[2].eps_r" for the second [[minerals]] entry (counted from 1, as
  // a reader of the file counts them).
  std::string label() const;
};

// A case file merged with its includes: the TOML document, the Site of every value in it (by
// Key::label()), and the file (or --set) that gave each section (by section name).
struct Document {
  toml::table doc;
  std::map<std::string, Site> sites;
  std::map<std::string, std::string> origins;
};

// ---- files (case_include.cpp) ----

// A calibration's result includes the material it started from, which may itself be a calibration's:
// cases/paper/calibrated_bounded/ucs.toml -> granite_bounded -> calibrated_paper_angles ->
// calibrated_intact -> calibrated_nl -> calibrated_mc2 -> calibrated_mc -> calibrated_cell ->
// granite_continuum -> granite is 9 deep. The bound is there to name a runaway chain, not to
// limit calibrating on from a calibration.
constexpr int kMaxIncludeDepth = 16;

// The file's bytes, or false with `why` (strerror text).
bool read_text(const std::string& path, std::string& text, std::string& why);

// Parses `text` (errors name it `name`; its relative includes are taken from `dir`), reads its
// includes, and merges it over them. Every problem goes to `errors`; returns false when one of
// them leaves the case unreadable (a syntax error, an include that cannot be read).
bool load_document(const std::string& text, const std::string& name, const std::string& dir,
                   Document& out, std::vector<std::string>& errors);

// ---- overrides (case_file.cpp) ----

struct Override {
  std::string text, section, key, value_text;
  toml::table value;  // the value, as the single key "v"
};
std::vector<Override> parse_overrides(const std::vector<std::string>& texts,
                                      std::vector<std::string>& errors);

// ---- reading typed keys (case_file.cpp) ----

constexpr double kInf = std::numeric_limits<double>::infinity();

// An interval of allowed values; non-finite values (TOML's inf, nan) are never allowed.
struct Range {
  double lo, hi;
  bool lo_open, hi_open;
  bool contains(double x) const;
  std::string text() const;
};
inline Range above(double lo) { return {lo, kInf, true, true}; }
inline Range at_least(double lo) { return {lo, kInf, false, true}; }

struct Entry {
  Key key;
  Value value;  // resolved, in the case file's units
  Site site;
  bool ok = true;
  bool given = false;  // in a file or a --set (not the default)
};

// Reads typed keys of the (merged, overridden) document, one Entry each, and collects error
// lines. Keys are read in the section chosen by in(); a missing key takes the default given,
// or, where the default is std::nullopt, is an error (a required key).
class Reader {
 public:
  Reader(Document d, std::string file, std::string base_dir);

  std::vector<std::string> errors;
  std::vector<Entry> entries;  // every key read, in reading order

  void apply(Override& o);  // a --set, after the files were merged

  // The document's shape, for checks across sections.
  bool has(const std::string& section) const { return d_.doc.contains(section); }
  const toml::array* array(const std::string& section) const {
    return d_.doc.get_as<toml::array>(section);
  }
  const std::string& origin(const std::string& section) const;  // the file or --set that gave it

  void in(std::string section, int index = -1) { section_ = std::move(section), index_ = index; }

  double number(const char* key, std::optional<double> def, Range range, const char* unit);
  long long integer(const char* key, long long def, long long min,
                    long long max = std::numeric_limits<long long>::max());
  bool boolean(const char* key, bool def);
  std::string string(const char* key, std::optional<std::string> def);
  // The index of the option given, or of the default.
  std::size_t choice(const char* key, const std::vector<const char*>& options, std::size_t def);
  // A number in `range`, or one of `names`, each standing for a number; the entry keeps the
  // value as given. `allowed` is the error text.
  double number_or_name(const char* key, const std::string& def,
                        const std::vector<std::pair<const char*, double>>& names, Range range,
                        const std::string& allowed);

  // Reports a problem of the key read last, or of an earlier one (checks across keys).
  void fail(const std::string& allowed) { fail(entries.back(), allowed); }
  void fail(const Key& k, const std::string& allowed) { fail(entry(k), allowed); }
  bool ok(const Key& k) { return entry(k).ok; }
  bool given(const Key& k) { return entry(k).given; }
  void set(const Key& k, Value v) { entry(k).value = std::move(v); }
  const Entry& last() const { return entries.back(); }

 private:
  Document d_;
  std::string file_, base_dir_;
  std::string section_;
  int index_ = -1;

  const toml::node* begin(const char* key, std::optional<Value> def, const std::string& allowed);
  Entry& entry(const Key& k);
  void fail(Entry& e, const std::string& allowed);
  void apply_mineral(Override& o, const std::string& where);
};

// ---- resolving (case_keys.cpp) and output (case_file.cpp) ----

CaseSpec resolve(Reader& r, const std::string& source_name);
// resolve() must have read the schema's keys, section by section in its order: anything else
// is a bug in case_keys.cpp (std::logic_error).
void check_schema(const std::vector<Entry>& entries);
std::string to_toml(const std::vector<Entry>& entries);
std::string to_json(const std::vector<Entry>& entries);

}  // namespace gbdvib::case_detail
