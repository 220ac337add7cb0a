// libFuzzer target: the .msh reader (read_msh: our header check, gmsh's parser, then our mesh
// building and checks) on any bytes, written to a file of the target's own folder.
#include <fstream>

#include "host/mesh/mesh.hpp"
#include "tests/fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = gbdvib::fuzz::work_dir() + "/input.msh";
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  try {
    gbdvib::read_msh(path, 1e-3);
  } catch (const std::exception&) {
  }
  return 0;
}
