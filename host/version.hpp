// Provenance of a build: what `gbdvib --version` prints and every summary.json, study row and
// checkpoint records. Defined in a source file the build generates (cmake/source_commit.cmake).
#pragma once
#include <string>

namespace gbdvib {

// The project's version (CMakeLists.txt's project(VERSION)).
const char* version();
// The source tree's commit at build time: the 40-digit hash, "<hash>-dirty" when tracked files
// had uncommitted changes, "unknown" for a build outside a git checkout.
const char* source_commit();

// "gbdvib <version> (source <commit>)", the --version line.
inline std::string version_line() { return std::string("gbdvib ") + version() + " (source " + source_commit() + ")"; }

}  // namespace gbdvib
