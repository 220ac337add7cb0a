// Writes the snapshot fixture (tests/support/snapshot_fixture.hpp) to DIR/snapshots.h5 + .xdmf:
// the input of the XDMF check (check_xdmf.py) and of the `gbdvib pictures` test.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "tests/support/snapshot_fixture.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_snapshot_fixture DIR\n");
    return 2;
  }
  try {
    const std::string dir = argv[1];
    std::filesystem::create_directories(dir);
    const gbdvib::testing::SnapshotFixture f = gbdvib::testing::make_snapshot_fixture();
    gbdvib::SnapshotWriter w(dir + "/snapshots.h5", dir + "/snapshots.xdmf", f.model());
    w.set_case_name(f.cs.name);
    for (std::size_t s = 0; s < f.states.size(); ++s) w.write(f.states[s], f.metas[s]);
    std::printf("make_snapshot_fixture: %zu snapshots of %zu cells, %zu nodes in %s/snapshots.h5\n", w.count(),
                f.model().num_cells(), f.model().num_nodes(), dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_snapshot_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
