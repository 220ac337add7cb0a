// The case-file reader: a TOML case file plus `--set section.key=value` overrides, validated
// completely and resolved into a CaseSpec in SI units (the schema is in host/case_file.cpp).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "case_spec.hpp"

namespace gbdvib {

// Every problem found in a case, one line each, in the shape
// `<file or --set ...>: <section.key> = <value as written>: <what is allowed>`.
// what() is the lines joined by newlines.
struct CaseError : std::runtime_error {
  std::vector<std::string> lines;
  explicit CaseError(std::vector<std::string> l);
};

// Reads the file at `path`, applies the overrides, validates, resolves defaults and converts to
// SI. Throws CaseError listing every problem found (not only the first), before any work.
CaseSpec load_case(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from text: `source_name` is what errors name as the file (and whose stem is the
// default case name); `base_dir` is the folder a relative mesh.file is taken from.
CaseSpec parse_case(const std::string& toml_text, const std::string& source_name,
                    const std::vector<std::string>& overrides, const std::string& base_dir);

}  // namespace gbdvib
