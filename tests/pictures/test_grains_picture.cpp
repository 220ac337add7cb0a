// `gbdvib grains`' comparison of the ideal and the meshed grains: per-grain sizes that add up to
// the specimen and the mesh, the grains touching the sides, the size histogram and the CSV on
// made-up grains, and grains_mesh.png: a grain's mineral colour at its seed on the left, a
// grain cell's and an interface cell's colours at their centroids on the right.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "host/pictures/failure_picture.hpp"  // interface_colour
#include "host/io/grain_sizes.hpp"
#include "host/io/grains_output.hpp"
#include "host/pictures/grains_picture.hpp"
#include "tests/support/grain_test_case.hpp"
#include "tests/support/png_test_util.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;

namespace {

// The shared small case on a 1 mm mesh: a grain of 2 mm is a few cells, as the paper's granite
// is on the quick mesh.
const Built& built() {
  static const Built b = [] {
    CaseSpec cs = small_case();
    cs.name = "grains_picture";
    cs.mesh_size = 1e-3;
    cs.grains.seed = 3;
    return build_grains(cs);
  }();
  return b;
}

double mesh_cell_area(const Mesh& m, std::size_t c) {
  return std::fabs(c < m.num_tri() ? cell_area(m, m.tri, 3, c) : cell_area(m, m.quad, 4, c - m.num_tri()));
}

}  // namespace

TEST(GrainSizes, AddUpToTheSpecimenAndTheMesh) {
  const Built& b = built();
  const std::vector<GrainSize> g = grain_sizes(b.mesh, b.gm, b.cs.thickness, b.cs.height);
  ASSERT_EQ(g.size(), b.gm.grains.poly_x.size());
  const GrainCellFields f = grain_cell_fields(b.mesh, b.gm);
  std::vector<int> cells(g.size(), 0);
  std::vector<double> area(g.size(), 0.0);
  for (std::size_t c = 0; c < b.mesh.num_cells(); ++c) ++cells[f.grain[c]], area[f.grain[c]] += mesh_cell_area(b.mesh, c);
  double ideal = 0, meshed = 0;
  int ncells = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    EXPECT_EQ(g[k].grain, int(k));
    EXPECT_EQ(g[k].mineral, b.gm.grains.grain_mineral[k]);
    EXPECT_EQ(g[k].cells, cells[k]);
    EXPECT_NEAR(g[k].meshed_area, area[k], 1e-18);
    ideal += g[k].ideal_area, meshed += g[k].meshed_area, ncells += g[k].cells;
  }
  const double A = b.cs.thickness * b.cs.height;
  EXPECT_NEAR(ideal, A, 1e-12 * A);
  EXPECT_NEAR(meshed, A, 1e-9 * A);
  EXPECT_EQ(ncells, int(b.mesh.num_cells()));
  // the grain of the corner (0, 0) touches the sides; some grain does not
  int corner = -1;
  double best = 1e300;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double d = std::hypot(b.gm.grains.seed_x[k], b.gm.grains.seed_y[k]);
    if (d < best) best = d, corner = int(k);
  }
  EXPECT_TRUE(g[corner].at_side);
  EXPECT_TRUE(std::any_of(g.begin(), g.end(), [](const GrainSize& s) { return !s.at_side; }));
}

TEST(GrainSizes, HistogramAndCsv) {
  const double pi = M_PI;
  // diameters 0.1, 0.3, 0.3 and 5 m ideal; meshed 0 (no cell), 0.3, 0.3, 0.6
  const auto area = [&](double d) { return pi * d * d / 4; };
  std::vector<GrainSize> g(4);
  const double ideal[] = {0.1, 0.3, 0.3, 5.0}, meshed[] = {0.0, 0.3, 0.3, 0.6};
  for (int k = 0; k < 4; ++k) g[k].grain = k, g[k].mineral = k % 2, g[k].ideal_area = area(ideal[k]), g[k].meshed_area = area(meshed[k]);
  g[3].cells = 7;
  g[3].at_side = true;
  EXPECT_NEAR(equivalent_diameter(area(0.3)), 0.3, 1e-15);
  const SizeHistogram h = size_histogram(g, 0.25, 3);
  EXPECT_EQ(h.ideal, (std::vector<int>{1, 2, 1}));   // 5 m in the last, open bin
  EXPECT_EQ(h.meshed, (std::vector<int>{1, 2, 1}));  // the grain without a cell at 0
  EXPECT_THROW(size_histogram(g, 0.0, 3), std::invalid_argument);
  const std::string csv = grain_sizes_csv(g, {"quartz", "feldspar"});
  std::istringstream in(csv);
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "grain,mineral,ideal_area_mm2,ideal_diameter_mm,cells,meshed_area_mm2,meshed_diameter_mm,at_side");
  for (int k = 0; k < 4; ++k) std::getline(in, row);
  EXPECT_EQ(row.substr(0, 11), "3,feldspar,");
  EXPECT_NE(row.find(",5000,7,"), std::string::npos) << row;  // the diameter in mm, the cells
  EXPECT_EQ(row.substr(row.size() - 2), ",1");
}

TEST(GrainsPicture, IdealOnTheLeftMeshedOnTheRight) {
  const Built& b = built();
  const std::string path = temp_png("grains_beside");
  const int width = 900;
  draw_grains_beside_mesh_png(path, b.mesh, b.gm, b.cs, width);
  const GrainsBesideLayout L = grains_beside_layout(b.cs, width);
  Png p(path);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.width(), width);
  EXPECT_EQ(p.height(), L.left.height_px);
  EXPECT_GT(L.right_dx_px, L.left.right_px() - L.left.left_px());  // the panels apart
  EXPECT_LT(L.left.right_px() + L.right_dx_px, width);

  // left: the seed of the biggest grain in its mineral's colour
  const Microstructure& g = b.gm.grains;
  std::size_t big = 0;
  for (std::size_t k = 0; k < g.grain_area.size(); ++k)
    if (g.grain_area[k] > g.grain_area[big]) big = k;
  EXPECT_TRUE(colour_near(p, L.left.x_px(g.seed_x[big]), L.left.y_px(g.seed_y[big]), mineral_colour(g.grain_mineral[big]), 0,
                          2.0 / 255));
  // right: the largest grain cell and the largest interface cell, at their centroids
  const GrainCellFields f = grain_cell_fields(b.mesh, b.gm);
  for (int iface : {0, 1}) {
    std::size_t pick = b.mesh.num_cells();
    for (std::size_t c = 0; c < b.mesh.num_cells(); ++c)
      if (f.interface[c] == iface && (pick == b.mesh.num_cells() || mesh_cell_area(b.mesh, c) > mesh_cell_area(b.mesh, pick)))
        pick = c;
    ASSERT_LT(pick, b.mesh.num_cells());
    const int* nd = &b.mesh.tri[3 * pick];
    const double cx = (b.mesh.x[nd[0]] + b.mesh.x[nd[1]] + b.mesh.x[nd[2]]) / 3;
    const double cy = (b.mesh.y[nd[0]] + b.mesh.y[nd[1]] + b.mesh.y[nd[2]]) / 3;
    const auto want = iface ? interface_colour(f.mineral[pick]) : mineral_colour(f.mineral[pick]);
    // the ideal boundaries are drawn over the cells: a pixel of the fill within 2 px of the centroid
    EXPECT_TRUE(colour_near(p, L.left.x_px(cx) + L.right_dx_px, L.left.y_px(cy), want, 2, 2.0 / 255))
        << (iface ? "interface" : "grain") << " cell " << pick;
  }
  std::remove(path.c_str());
}
