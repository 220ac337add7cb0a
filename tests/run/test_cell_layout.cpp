// The cell arrays' layout is only a layout (kernels/device_state.hpp): this program's kernels are
// the second build of tests/CMakeLists.txt, LayoutLeft on the host backend (CUDA's order, the
// cells' entries and force slots entry-major); gbdvib, a child process, has the natural
// LayoutRight. The same small runs in both must give the same bits: the final state (its
// digest) and every time-series row. An index right in one layout only (a (c, b) read as (b, c),
// a slot outside cell_slot) breaks them. Here the fused step runs on 64-cell tiles (the plan's
// slot → cell map on many parts; the tile size changes no bits: test_skips_bitwise). Small
// specimens: a few seconds on one thread.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "host/case/case_file.hpp"
#include "host/run/run.hpp"
#include "kernels/engine.hpp"
#include "tests/support/temp_dir.hpp"

using namespace gbdvib;
using gbdvib::testing::read;
using gbdvib::testing::TempDir;

namespace {

// The "state_digest" of a summary.json ("" if none).
std::string summary_digest(const std::string& summary) {
  const std::string key = "\"state_digest\": \"";
  const std::size_t at = summary.find(key);
  return at == std::string::npos ? "" : summary.substr(at + key.size(), 16);
}

// Case `file` (under cases/) with `sets` here, in this program's layout, and in gbdvib's.
void expect_same_runs(const std::string& name, const std::string& file, std::vector<std::string> sets) {
  ASSERT_EQ(kernel_cell_order(), CellOrder::entry_major) << "this program must link the LayoutLeft kernels";
  sets.push_back("output.progress=false");
  const TempDir dir("cell_layout_" + name);
  const std::string path = std::string(GBDVIB_SOURCE_DIR) + "/cases/" + file;
  RunOptions opt;
  opt.out_dir = dir / "left";
  opt.quiet = true;
  opt.tile_cells = 64;
  const RunResult left = run_case(load_case(path, sets), opt);
  ASSERT_FALSE(left.blew_up) << left.diagnosis;
  ASSERT_GT(left.series.back().broken_bonds, 0) << "the run must break bonds, or the crack faces are not tested";

  std::string cmd = "OMP_NUM_THREADS=1 " + std::string(GBDVIB_EXE) + " run " + path;
  for (const std::string& s : sets) cmd += " --set " + s;
  cmd += " --out " + (dir / "natural") + " > " + (dir / "natural.log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir / "natural.log");
  EXPECT_EQ(left.state_digest, summary_digest(read(dir / "natural/summary.json")));
  EXPECT_EQ(summary_digest(read(dir / "left/summary.json")), left.state_digest);
  const std::string series = read(dir / "left/timeseries.csv");
  EXPECT_FALSE(series.empty());
  EXPECT_TRUE(series == read(dir / "natural/timeseries.csv")) << "the time series differ";
}

}  // namespace

// Grains of the calibrated granite in tension: triangles, angles with their friction, the cell
// reading of the grain boundary, its ruptures and crack faces.
TEST(CellLayout, GraniteTensionSameBits) {
  expect_same_runs("tension", "paper/calibrated_mc2/tension.toml",
                   {"geometry.height_mm=20", "geometry.thickness_mm=10", "mesh.size_mm=1"});
}

// Quads, the nonlocal reading's virial pass, in float (pulled 4× faster: a third of the steps).
TEST(CellLayout, QuadsNonlocalFloatSameBits) {
  expect_same_runs("quads", "paper/calibrated_mc2/tension.toml",
                   {"geometry.height_mm=20", "geometry.thickness_mm=10", "mesh.size_mm=1", "mesh.element=quad",
                    "loading.platen_velocity_m_s=0.2", "grain_boundary.nonlocal_length_mm=2", "solver.precision=float"});
}

// Compression of the paper's granite: crack faces in contact, sliding with friction (their
// shear forces in the state), angles ruptured by ε_θ.
TEST(CellLayout, GraniteUcsSameBits) {
  expect_same_runs("ucs", "paper/ucs.toml", {"geometry.height_mm=12", "geometry.thickness_mm=6"});
}
