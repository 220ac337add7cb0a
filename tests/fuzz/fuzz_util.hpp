// What the fuzz targets share: a folder of their own (made once, with a small valid base case
// for the study target to include), since the parsers read the files the input names.
#pragma once
#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace gbdvib::fuzz {

// Removed when the program exits (libFuzzer's -max_total_time ends with exit()).
inline const std::string& work_dir() {
  struct Dir {
    std::string path;
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir{[] {
    std::string t = (std::filesystem::temp_directory_path() / "gbdvib_fuzz_XXXXXX").string();
    if (!mkdtemp(t.data())) std::abort();
    std::ofstream(t + "/base.toml") << "[geometry]\nheight_mm = 4.0\nthickness_mm = 2.0\n[mesh]\nsize_mm = 1.0\n"
                                       "[stop]\nsteps = 10\n";
    return t;
  }()};
  return dir.path;
}

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace gbdvib::fuzz
