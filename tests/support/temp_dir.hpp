// Temporary folders of the tests: one per test program (program_temp_dir) and one per test
// (TempDir), each removed when it is done with; writing and reading the files in them.
#pragma once
#include <stdlib.h>  // mkdtemp
#include <unistd.h>  // getpid

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace gbdvib::testing {

// A fresh folder <temp>/<prefix>XXXXXX, made at the first call and removed at the program's
// exit; every later call gives back the same folder.
inline const std::filesystem::path& program_temp_dir(const std::string& prefix) {
  namespace fs = std::filesystem;
  struct Dir {
    fs::path path;
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir dir{[&] {
    // mkdtemp replaces the six trailing X of its template with a unique suffix
    std::string tmpl = (fs::temp_directory_path() / prefix).string() + std::string(6, 'X');
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    return fs::path(tmpl);
  }()};
  return dir.path;
}

// Writes `text` to `p`, making its folders.
inline void write(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// The file's bytes ("" when it cannot be read).
inline std::string read(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A fresh folder <temp>/gbdvib_test_<name>_<pid> for one test, removed afterwards.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) {
    namespace fs = std::filesystem;
    path = fs::temp_directory_path() / ("gbdvib_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string operator/(const std::string& f) const { return (path / f).string(); }
  // Whether a temporary file (*.tmp) is left anywhere below the folder.
  bool has_tmp_files() const {
    for (const auto& e : std::filesystem::recursive_directory_iterator(path))
      if (e.path().extension() == ".tmp") return true;
    return false;
  }
};

}  // namespace gbdvib::testing
