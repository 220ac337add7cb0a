// The case-file reader: a TOML case file (with the files it includes) plus
// `--set section.key=value` overrides, validated completely and resolved into a CaseSpec in SI
// units. The schema is in host/case/case_keys.cpp, includes in host/case/case_include.cpp, the rest in
// host/case/case_file.cpp (host/case/case_reader.hpp says how they fit).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "host/case/case_spec.hpp"

namespace gbdvib {

// Every problem found in a case, one line each, in the shape
// `<file or --set ...>: <section.key> = <value as written>: <what is allowed>`, the file being
// the one the value came from (an included file, too); a [[minerals]] entry's key reads
// `minerals[2].eps_r` (entries counted from 1). what() is the lines joined by newlines.
struct CaseError : std::runtime_error {
  std::vector<std::string> lines;
  explicit CaseError(std::vector<std::string> l);
};

// Reads the file at `path` and its includes (`include = "granite.toml"` at the top level: that
// file, relative to the including file's folder, is read first and the including file's keys
// are merged over it, key by key; at most kMaxIncludeDepth, 16, deep), applies the overrides
// (`--set minerals.quartz.E_GPa=21` selects a [[minerals]] entry by name), validates, resolves
// defaults and converts to SI. Throws CaseError listing every problem found (not only the
// first), before any work.
CaseSpec load_case(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from text: `source_name` is what errors name as the file (and whose stem is the
// default case name); `base_dir` is the folder the text's relative include and mesh.file (and
// a --set mesh.file) are taken from.
CaseSpec parse_case(const std::string& toml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides, const std::string& base_dir);

}  // namespace gbdvib
