// What the fuzz targets share: a folder of their own (made once, with a small valid base case
// for the study target to include), since the parsers read the files the input names.
#pragma once
#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace gbdvib::fuzz {

inline const std::string& work_dir() {
  static const std::string dir = [] {
    std::string t = (std::filesystem::temp_directory_path() / "gbdvib_fuzz_XXXXXX").string();
    if (!mkdtemp(t.data())) std::abort();
    std::ofstream(t + "/base.toml") << "[geometry]\nheight_mm = 4.0\nthickness_mm = 2.0\n[mesh]\nsize_mm = 1.0\n"
                                       "[stop]\nsteps = 10\n";
    return t;
  }();
  return dir;
}

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace gbdvib::fuzz
