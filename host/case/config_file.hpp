// The small TOML files that drive commands over many runs (a study, a calibration): reading
// them, and their problems in the case files' shape, one line each:
// `<file>: <key> = <value as written>: <what is allowed>` (host/case/case_file.hpp).
#pragma once
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace gbdvib {

// The file's text; CaseError "<path>: cannot read the <kind> file" when it cannot be read.
std::string read_config_text(const std::string& path, const std::string& kind);
// The TOML document; CaseError "<source>:<line>:<column>: not valid TOML: …" on a syntax error.
toml::table parse_config(const std::string& text, const std::string& source_name);

// A value as written in `text` (its source region), for error lines; toml++'s printing where
// the region is unknown.
std::string written(const toml::node& n, const std::string& text);

// A label names a folder: [A-Za-z0-9_.=+-]+, not "." or "..".
bool label_char(char c);
bool label_chars(const std::string& s);
// A name that becomes a folder and needs no quoting: [A-Za-z0-9_.-]+, not "." or "..".
bool name_chars(const std::string& s);

// Collects the problems of one file; `kind` ("study", "calibration") is how messages name it.
class ConfigReader {
 public:
  ConfigReader(std::string file, std::string dir, const std::string& text, std::string kind);
  std::vector<std::string> errors;

  // One line: "<file>: <key> = <value as written>: <allowed>" (no " = …" when n is null).
  void fail(const std::string& key, const toml::node* n, const std::string& allowed);
  // A line for each key of `t` that is not in `allowed`; `label` is what precedes the key
  // ("study", "targets[2]"), `where` how the table is named ("[study]").
  void unknown_keys(const toml::table& t, const std::string& label, const std::vector<std::string>& allowed,
                    const std::string& where);
  // `section`.name: a string of [A-Za-z0-9_.-] naming the output folder <folder>/<name>; the
  // file's stem when the table has no name.
  std::string folder_name(const toml::table& t, const std::string& section, const std::string& folder);
  // A case file's path from `n` (relative to the file's folder), normalised; a line and the
  // path as far as known when it is not a string or names no existing file.
  std::string case_path(const std::string& key, const toml::node* n);
  // A list of grains.seed values: integers in [0, 4294967295], each once.
  std::vector<long long> seeds(const std::string& key, const toml::node& n);
  // A list of "section.key=value" overrides as gbdvib run --set takes them.
  std::vector<std::string> sets(const std::string& key, const toml::node& n);

  const std::string& file() const { return file_; }
  const std::string& dir() const { return dir_; }
  const std::string& text() const { return text_; }

 protected:
  std::string file_, dir_;
  const std::string& text_;
  std::string kind_;
};

// The key of a "section.key=value" override, without spaces.
std::string set_key(const std::string& s);

}  // namespace gbdvib
