// Tests of the gmsh meshes (host/mesh/mesh.cpp) and the locality reordering (host/mesh/mesh_order.cpp).
#include <gmsh.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "host/mesh/mesh.hpp"
#include "host/mesh/mesh_order.hpp"

namespace gbdvib {
namespace {

// EXPECT_THAT/HasSubstr live in gmock, which the tests do not link.
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// ---------------------------------------------------------------- helpers

struct CellView {
  const std::vector<int>* cells;
  int n;
};
std::vector<CellView> lists(const Mesh& m) { return {{&m.tri, 3}, {&m.quad, 4}}; }

double total_area(const Mesh& m) {
  double a = 0;
  for (auto L : lists(m))
    for (std::size_t c = 0; c < L.cells->size() / L.n; ++c) a += cell_area(m, *L.cells, L.n, c);
  return a;
}

double edge_len(const Mesh& m, int a, int b) {
  return std::hypot(m.x[a] - m.x[b], m.y[a] - m.y[b]);
}

// Cell edges as (low, high) node pairs with the number of cells holding each.
std::map<std::pair<int, int>, int> edge_counts(const Mesh& m) {
  std::map<std::pair<int, int>, int> e;
  for (auto L : lists(m))
    for (std::size_t c = 0; c < L.cells->size() / L.n; ++c)
      for (int j = 0; j < L.n; ++j) {
        const int a = (*L.cells)[c * L.n + j], b = (*L.cells)[c * L.n + (j + 1) % L.n];
        ++e[{std::min(a, b), std::max(a, b)}];
      }
  return e;
}

// Mean |i - j| over all node pairs of every cell: small when cells' nodes are numbered close.
double mean_index_gap(const Mesh& m) {
  double sum = 0;
  std::size_t n = 0;
  for (auto L : lists(m))
    for (std::size_t c = 0; c < L.cells->size() / L.n; ++c)
      for (int i = 0; i < L.n; ++i)
        for (int j = i + 1; j < L.n; ++j) {
          sum += std::abs((*L.cells)[c * L.n + i] - (*L.cells)[c * L.n + j]);
          ++n;
        }
  return sum / n;
}

// The cells as coordinate tuples, each rotated to start at its smallest (x, y) node, sorted:
// equal for two meshes exactly when they hold the same cells with the same orientation.
std::vector<std::vector<std::pair<double, double>>> cell_set(const Mesh& m) {
  std::vector<std::vector<std::pair<double, double>>> s;
  for (auto L : lists(m))
    for (std::size_t c = 0; c < L.cells->size() / L.n; ++c) {
      std::vector<std::pair<double, double>> t;
      for (int j = 0; j < L.n; ++j) {
        const int v = (*L.cells)[c * L.n + j];
        t.emplace_back(m.x[v], m.y[v]);
      }
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      s.push_back(t);
    }
  std::sort(s.begin(), s.end());
  return s;
}

// Random renumbering of nodes and shuffling of cells (cyclic node order kept).
Mesh scramble(const Mesh& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<int> perm(m.num_nodes());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);  // new id of old node i is perm[i]
  Mesh s = m;
  for (std::size_t i = 0; i < perm.size(); ++i) {
    s.x[perm[i]] = m.x[i];
    s.y[perm[i]] = m.y[i];
  }
  auto shuffle_cells = [&](const std::vector<int>& in, std::vector<int>& out, int n) {
    std::vector<int> order(in.size() / n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    for (std::size_t k = 0; k < order.size(); ++k)
      for (int j = 0; j < n; ++j) out[k * n + j] = perm[in[order[k] * n + j]];
  };
  shuffle_cells(m.tri, s.tri, 3);
  shuffle_cells(m.quad, s.quad, 4);
  return s;
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "gbdvib_test_mesh_" + std::to_string(getpid()) + "_" + name;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string error_of(const std::string& path) {
  try {
    read_msh(path, 1e-3);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

// ---------------------------------------------------------------- mesh_rectangle

struct RectCase {
  CellShape shape;
  double width, height, size;
};
std::ostream& operator<<(std::ostream& os, const RectCase& c) {
  return os << (c.shape == CellShape::quad ? "quad " : "tri ") << c.width << "x" << c.height << "@"
            << c.size;
}

class RectangleMesh : public ::testing::TestWithParam<RectCase> {
 protected:
  static const Mesh& mesh() {
    // One mesh per parameter: gmsh takes a moment and the tests only read it.
    static std::map<std::tuple<int, double, double, double>, Mesh> cache;
    const RectCase& p = GetParam();
    const auto key = std::make_tuple(static_cast<int>(p.shape), p.width, p.height, p.size);
    auto it = cache.find(key);
    if (it == cache.end())
      it = cache.emplace(key, mesh_rectangle(p.width, p.height, p.size, p.shape)).first;
    return it->second;
  }
};

TEST_P(RectangleMesh, OnlyTheRequestedShape) {
  const Mesh& m = mesh();
  if (GetParam().shape == CellShape::triangle) {
    EXPECT_GT(m.num_tri(), 0u);
    EXPECT_EQ(m.num_quad(), 0u);
  } else {
    EXPECT_EQ(m.num_tri(), 0u);
    EXPECT_GT(m.num_quad(), 0u);
  }
  EXPECT_EQ(m.x.size(), m.y.size());
}

TEST_P(RectangleMesh, AreasSumToRectangleAndAllCounterClockwise) {
  const Mesh& m = mesh();
  const RectCase& p = GetParam();
  double sum = 0;
  for (auto L : lists(m))
    for (std::size_t c = 0; c < L.cells->size() / L.n; ++c) {
      const double a = cell_area(m, *L.cells, L.n, c);
      ASSERT_GT(a, 0.0) << "cell " << c;
      sum += a;
    }
  EXPECT_NEAR(sum, p.width * p.height, 1e-9 * p.width * p.height);
}

TEST_P(RectangleMesh, QuadsAreConvex) {
  const Mesh& m = mesh();
  for (std::size_t c = 0; c < m.num_quad(); ++c)
    for (int j = 0; j < 4; ++j) {
      const int p = m.quad[4 * c + (j + 3) % 4], q = m.quad[4 * c + j],
                r = m.quad[4 * c + (j + 1) % 4];
      const double turn =
          (m.x[q] - m.x[p]) * (m.y[r] - m.y[q]) - (m.y[q] - m.y[p]) * (m.x[r] - m.x[q]);
      ASSERT_GT(turn, 0.0) << "quad " << c << " corner " << j;
    }
}

TEST_P(RectangleMesh, MeanEdgeLengthNearTarget) {
  const Mesh& m = mesh();
  const double size = GetParam().size;
  double sum = 0;
  std::size_t n = 0;
  for (const auto& e : edge_counts(m)) {
    sum += edge_len(m, e.first.first, e.first.second);
    ++n;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, size, 0.25 * size) << "mean edge " << mean;
}

TEST_P(RectangleMesh, NodesOnEachSideMatchTheSize) {
  const Mesh& m = mesh();
  const RectCase& p = GetParam();
  std::size_t left = 0, right = 0, bottom = 0, top = 0;
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    left += m.x[i] == 0.0;
    right += m.x[i] == p.width;
    bottom += m.y[i] == 0.0;
    top += m.y[i] == p.height;
  }
  auto expect = [&](std::size_t got, double length, const char* side) {
    const double want = length / p.size + 1;
    EXPECT_NEAR(static_cast<double>(got), want, std::max(2.0, 0.1 * want)) << side;
  };
  expect(left, p.height, "left");
  expect(right, p.height, "right");
  expect(bottom, p.width, "bottom");
  expect(top, p.width, "top");
}

TEST_P(RectangleMesh, BoundaryEdgesLieExactlyOnTheSidesAndSumToThePerimeter) {
  const Mesh& m = mesh();
  const RectCase& p = GetParam();
  double perimeter = 0;
  for (const auto& e : edge_counts(m)) {
    ASSERT_LE(e.second, 2) << "edge " << e.first.first << "-" << e.first.second;
    if (e.second != 1) continue;
    const int a = e.first.first, b = e.first.second;
    const bool on_side =
        (m.x[a] == 0.0 && m.x[b] == 0.0) || (m.x[a] == p.width && m.x[b] == p.width) ||
        (m.y[a] == 0.0 && m.y[b] == 0.0) || (m.y[a] == p.height && m.y[b] == p.height);
    ASSERT_TRUE(on_side) << "boundary edge (" << m.x[a] << "," << m.y[a] << ")-(" << m.x[b] << ","
                         << m.y[b] << ") is not exactly on a side";
    perimeter += edge_len(m, a, b);
  }
  const double want = 2 * (p.width + p.height);
  EXPECT_NEAR(perimeter, want, 1e-9 * want);
}

TEST_P(RectangleMesh, NodesInsideTheRectangleAndAllUsed) {
  const Mesh& m = mesh();
  const RectCase& p = GetParam();
  std::vector<int> uses(m.num_nodes(), 0);
  for (auto L : lists(m))
    for (int v : *L.cells) {
      ASSERT_GE(v, 0);
      ASSERT_LT(v, static_cast<int>(m.num_nodes()));
      ++uses[v];
    }
  for (std::size_t i = 0; i < m.num_nodes(); ++i) {
    EXPECT_GT(uses[i], 0) << "node " << i;
    EXPECT_GE(m.x[i], 0.0);
    EXPECT_LE(m.x[i], p.width);
    EXPECT_GE(m.y[i], 0.0);
    EXPECT_LE(m.y[i], p.height);
  }
}

TEST_P(RectangleMesh, Deterministic) {
  const RectCase& p = GetParam();
  const Mesh again = mesh_rectangle(p.width, p.height, p.size, p.shape);
  const Mesh& m = mesh();
  EXPECT_EQ(again.x, m.x);
  EXPECT_EQ(again.y, m.y);
  EXPECT_EQ(again.tri, m.tri);
  EXPECT_EQ(again.quad, m.quad);
}

TEST_P(RectangleMesh, ReorderKeepsTheCellsAndImprovesLocality) {
  const Mesh& m = mesh();
  Mesh s = scramble(m, 12345);
  const double gap_scrambled = mean_index_gap(s);
  reorder_for_locality(s);
  EXPECT_EQ(cell_set(s), cell_set(m));
  for (auto L : lists(s))
    for (std::size_t c = 0; c < L.cells->size() / L.n; ++c)
      ASSERT_GT(cell_area(s, *L.cells, L.n, c), 0.0);
  const double gap = mean_index_gap(s);
  EXPECT_LT(gap, 0.1 * gap_scrambled) << gap << " vs random " << gap_scrambled;
  // The order depends only on coordinates, so it undoes any renumbering exactly.
  EXPECT_EQ(s.x, m.x);
  EXPECT_EQ(s.y, m.y);
  EXPECT_EQ(s.tri, m.tri);
  EXPECT_EQ(s.quad, m.quad);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, RectangleMesh,
    ::testing::Values(RectCase{CellShape::triangle, 0.02, 0.01, 0.0005},
                      RectCase{CellShape::quad, 0.02, 0.01, 0.0005},
                      // sides no multiple of the size; (0.0114 / 0.0007) * 0.0007 != 0.0114
                      // in doubles, so the sides are exact only through the snapping
                      RectCase{CellShape::triangle, 0.0213, 0.0114, 0.0007},
                      RectCase{CellShape::quad, 0.0213, 0.0114, 0.0007}));

TEST(MeshRectangle, RejectsBadArguments) {
  EXPECT_THROW(mesh_rectangle(0.0, 0.01, 0.001, CellShape::triangle), std::runtime_error);
  EXPECT_THROW(mesh_rectangle(0.01, -1.0, 0.001, CellShape::quad), std::runtime_error);
  EXPECT_THROW(mesh_rectangle(0.01, 0.01, std::nan(""), CellShape::triangle), std::runtime_error);
  EXPECT_THROW(mesh_rectangle(1.0, 1.0, 1e-6, CellShape::triangle),
               std::runtime_error);  // 2e12 cells
}

// The default (Delaunay) triangle mesh has no preferred bond direction at any size, while
// gmsh's frontal-Delaunay lattice does, with rows that turn with the size: the specimen of
// bench_accuracy (20 × 40 mm) at 1 and 0.5 mm, whose lattices run at 30° and 0°.
TEST(MeshRectangle, DelaunayIsIsotropicFrontalIsALattice) {
  for (const double size : {0.001, 0.0005}) {
    const Mesh d = mesh_rectangle(0.02, 0.04, size, CellShape::triangle);
    const Mesh f = mesh_rectangle(0.02, 0.04, size, CellShape::triangle, MeshAlgorithm::frontal);
    EXPECT_LT(orientation_order(d), 0.1) << "Delaunay at " << size;
    EXPECT_GT(orientation_order(f), 0.7) << "frontal at " << size;
    // Quality of the Delaunay mesh: every angle above 25° (gmsh gives > 30° here).
    EXPECT_GT(min_angle_deg(d), 25.0) << "Delaunay at " << size;
  }
}

TEST(MeshRectangle, MinAngleOfKnownTriangles) {
  Mesh rt;  // a right isosceles triangle: 45°, 45°, 90°
  rt.x = {0, 1, 0};
  rt.y = {0, 0, 1};
  rt.tri = {0, 1, 2};
  EXPECT_NEAR(min_angle_deg(rt), 45.0, 1e-12);
  Mesh thin;  // legs 2 and 0.1 at a right angle: the smallest angle is at (2, 0), atan(0.1 / 2)
  thin.x = {0, 2, 0};
  thin.y = {0, 0, 0.1};
  thin.tri = {0, 1, 2};
  EXPECT_NEAR(min_angle_deg(thin), std::atan2(0.1, 2.0) * 180 / M_PI, 1e-12);
}

TEST(MeshRectangle, OrientationOrderOfKnownLattices) {
  // Two equilateral triangles (edges at 0°, 60°, 120°): a perfect 6-fold lattice.
  Mesh tri;
  tri.x = {0, 1, 0.5, 1.5};
  tri.y = {0, 0, std::sqrt(3.0) / 2, std::sqrt(3.0) / 2};
  tri.tri = {0, 1, 2, 1, 3, 2};
  EXPECT_NEAR(orientation_order(tri), 1.0, 1e-12);
  // A unit square (edges at 0° and 90°): 4-fold order 1.
  Mesh sq;
  sq.x = {0, 1, 1, 0};
  sq.y = {0, 0, 1, 1};
  sq.quad = {0, 1, 2, 3};
  EXPECT_NEAR(orientation_order(sq), 1.0, 1e-12);
  // One right triangle: edges at 0°, 90° and 135°: |1 + e^{i540°} + e^{i810°}|/3 = |1 - 1 + i|/3.
  Mesh rt;
  rt.x = {0, 1, 0};
  rt.y = {0, 0, 1};
  rt.tri = {0, 1, 2};
  EXPECT_NEAR(orientation_order(rt), 1.0 / 3.0, 1e-12);
}

// ---------------------------------------------------------------- hilbert_order

TEST(HilbertOrder, ConsecutiveGridPointsAreNeighbours) {
  // Centres of a 16 x 16 grid over the unit square (two corner points fix the square):
  // a Hilbert curve visits every cell once, always stepping to an adjacent cell.
  std::vector<double> x{0.0, 1.0}, y{0.0, 1.0};
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      x.push_back((i + 0.5) / 16);
      y.push_back((j + 0.5) / 16);
    }
  std::vector<int> order = hilbert_order(x, y);
  ASSERT_EQ(order.size(), x.size());
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], static_cast<int>(k));
  EXPECT_EQ(order.front(), 0);  // the corner (0, 0) starts the curve
  order.erase(std::remove_if(order.begin(), order.end(), [](int i) { return i < 2; }), order.end());
  for (std::size_t k = 1; k < order.size(); ++k) {
    const double step =
        std::fabs(x[order[k]] - x[order[k - 1]]) + std::fabs(y[order[k]] - y[order[k - 1]]);
    ASSERT_NEAR(step, 1.0 / 16, 1e-12) << "step " << k;
  }
}

TEST(HilbertOrder, TiesKeepInputOrder) {
  EXPECT_EQ(hilbert_order({0, 1, 0, 1}, {0, 1, 0, 1}), (std::vector<int>{0, 2, 1, 3}));
  EXPECT_EQ(hilbert_order({}, {}), std::vector<int>{});
  EXPECT_EQ(hilbert_order({3.0}, {4.0}), std::vector<int>{0});
}

// ---------------------------------------------------------------- cell_area

TEST(CellArea, SignedShoelace) {
  Mesh m;
  m.x = {0, 2, 2, 0};
  m.y = {0, 0, 1, 1};
  m.quad = {0, 1, 2, 3, 0, 3, 2, 1};
  m.tri = {0, 1, 2};
  EXPECT_DOUBLE_EQ(cell_area(m, m.quad, 4, 0), 2.0);
  EXPECT_DOUBLE_EQ(cell_area(m, m.quad, 4, 1), -2.0);
  EXPECT_DOUBLE_EQ(cell_area(m, m.tri, 3, 0), 1.0);
}

// ---------------------------------------------------------------- read_msh

// Meshes a 20 x 10 mm rectangle with gmsh directly and writes it; returns (cells, nodes).
std::pair<std::size_t, std::size_t> write_gmsh_rectangle(const std::string& path, bool quads,
                                                         double version) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("r");
  gmsh::model::occ::addRectangle(0, 0, 0, 20, 10);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMin", 1.0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", 1.0);
  gmsh::option::setNumber("Mesh.Algorithm", 6);
  if (quads) gmsh::option::setNumber("Mesh.RecombineAll", 1);  // mixed triangles and quads
  gmsh::model::mesh::generate(2);
  gmsh::option::setNumber("Mesh.MshFileVersion", version);
  gmsh::write(path);
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes, 2, -1);
  std::size_t cells = 0;
  for (const auto& t : tags) cells += t.size();
  std::vector<std::size_t> node_tags;
  std::vector<double> xyz, param;
  gmsh::model::mesh::getNodes(node_tags, xyz, param, -1, -1, false, false);
  gmsh::finalize();
  return {cells, node_tags.size()};
}

TEST(ReadMsh, RoundTripsAGmshWrittenMesh) {
  for (double version : {4.1, 2.2})
    for (bool quads : {false, true}) {
      SCOPED_TRACE("msh " + std::to_string(version) + (quads ? " recombined" : " triangles"));
      const std::string path = temp_path("roundtrip.msh");
      const auto [cells, nodes] = write_gmsh_rectangle(path, quads, version);
      const Mesh m = read_msh(path, 1e-3);
      std::remove(path.c_str());
      EXPECT_EQ(m.num_cells(), cells);
      EXPECT_EQ(m.num_nodes(), nodes);
      if (quads) {
        EXPECT_GT(m.num_quad(), 0u);
      }
      EXPECT_NEAR(total_area(m), 20e-3 * 10e-3, 1e-9 * 20e-3 * 10e-3);
      EXPECT_EQ(*std::max_element(m.x.begin(), m.x.end()), 20e-3);
    }
}

// A unit square of four triangles around node 5, a quad beside it, an unused node 9,
// and a point and a line element (to be ignored). Element lines are passed in.
std::string small_msh(const std::string& cells, const std::string& extra_nodes = "",
                      int extra_count = 0) {
  return "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + std::to_string(8 + extra_count) +
         "\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0.5 0.5 0\n6 2 0 0\n7 2 1 0\n9 5 5 0\n" +
         extra_nodes + "$EndNodes\n$Elements\n" +
         std::to_string(2 + std::count(cells.begin(), cells.end(), '\n')) +
         "\n1 15 2 0 1 1\n2 1 2 0 1 1 2\n" + cells + "$EndElements\n";
}
const char* kCcw =
    "31 2 2 0 1 1 2 5\n32 2 2 0 1 2 3 5\n33 2 2 0 1 3 4 5\n34 2 2 0 1 4 1 5\n"
    "35 3 2 0 1 2 6 7 3\n";

TEST(ReadMsh, ReadsAHandWrittenFileAndDropsUnusedNodes) {
  const std::string path = temp_path("ccw.msh");
  write_text(path, small_msh(kCcw));
  const Mesh m = read_msh(path, 1e-3);
  std::remove(path.c_str());
  EXPECT_EQ(m.num_tri(), 4u);
  EXPECT_EQ(m.num_quad(), 1u);
  EXPECT_EQ(m.num_nodes(), 7u);  // node 9 dropped
  EXPECT_NEAR(total_area(m), 2e-6, 1e-18);
  for (auto L : lists(m))
    for (std::size_t c = 0; c < L.cells->size() / L.n; ++c)
      EXPECT_GT(cell_area(m, *L.cells, L.n, c), 0.0);
}

TEST(ReadMsh, FlipsAnAllClockwiseFile) {
  const std::string path = temp_path("cw.msh");
  write_text(path,
             small_msh("31 2 2 0 1 1 5 2\n32 2 2 0 1 2 5 3\n33 2 2 0 1 3 5 4\n34 2 2 0 1 4 5 1\n"
                       "35 3 2 0 1 2 3 7 6\n"));
  const Mesh m = read_msh(path, 1e-3);
  std::remove(path.c_str());
  EXPECT_EQ(m.num_tri(), 4u);
  EXPECT_EQ(m.num_quad(), 1u);
  EXPECT_NEAR(total_area(m), 2e-6, 1e-18);
  for (auto L : lists(m))
    for (std::size_t c = 0; c < L.cells->size() / L.n; ++c)
      EXPECT_GT(cell_area(m, *L.cells, L.n, c), 0.0);
}

TEST(ReadMsh, RejectsMixedOrientationNamingTheInvertedElement) {
  const std::string path = temp_path("mixed.msh");
  write_text(path,
             small_msh("31 2 2 0 1 1 2 5\n32 2 2 0 1 2 3 5\n33 2 2 0 1 3 5 4\n34 2 2 0 1 4 1 5\n"
                       "35 3 2 0 1 2 6 7 3\n"));
  const std::string e = error_of(path);
  std::remove(path.c_str());
  EXPECT_TRUE(Contains(e, path));
  EXPECT_TRUE(Contains(e, "inverted element 33"));
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(ReadMsh, RejectsADegenerateElement) {
  const std::string path = temp_path("degenerate.msh");
  write_text(path, small_msh(std::string(kCcw) + "41 2 2 0 1 2 6 8\n", "8 3 0 0\n", 1));
  const std::string e = error_of(path);
  std::remove(path.c_str());
  EXPECT_TRUE(Contains(e, path));
  EXPECT_TRUE(Contains(e, "degenerate element 41"));
}

TEST(ReadMsh, RejectsASelfIntersectingQuad) {
  const std::string path = temp_path("bowtie.msh");
  // nodes 2 6 3 8 cross: (1,0) (2,0) (1,1) (3,2)
  write_text(path,
             small_msh("31 2 2 0 1 1 2 5\n32 2 2 0 1 2 3 5\n33 2 2 0 1 3 4 5\n34 2 2 0 1 4 1 5\n"
                       "35 3 2 0 1 2 6 3 8\n",
                       "8 3 2 0\n", 1));
  const std::string e = error_of(path);
  std::remove(path.c_str());
  EXPECT_TRUE(Contains(e, path));
  EXPECT_TRUE(Contains(e, "self-intersecting quadrilateral element 35"));
}

TEST(ReadMsh, RejectsHigherOrderElementsNamingTheType) {
  const std::string path = temp_path("order2.msh");
  write_text(path, small_msh("31 9 2 0 1 1 2 3 5 6 7\n"));
  const std::string e = error_of(path);
  std::remove(path.c_str());
  EXPECT_TRUE(Contains(e, path));
  EXPECT_TRUE(Contains(e, "element type 9"));
}

TEST(ReadMsh, RejectsAFileWithOnlyLines) {
  const std::string path = temp_path("lines.msh");
  write_text(path, small_msh("3 1 2 0 1 2 3\n"));
  const std::string e = error_of(path);
  std::remove(path.c_str());
  EXPECT_TRUE(Contains(e, path));
  EXPECT_TRUE(Contains(e, "no 2D elements"));
}

TEST(ReadMsh, RejectsAMissingFileNamingIt) {
  const std::string path = temp_path("does_not_exist.msh");
  const std::string e = error_of(path);
  EXPECT_TRUE(Contains(e, path));
  EXPECT_TRUE(Contains(e, "cannot open"));
}

TEST(ReadMsh, RejectsFilesGmshCannotParse) {
  // A dangling node reference (gmsh's own error, passed on), and a file that is not a mesh
  // (gmsh would run it as a .geo script).
  const std::string bad = temp_path("dangling.msh");
  write_text(bad, small_msh("31 2 2 0 1 1 2 99\n"));
  const std::string e1 = error_of(bad);
  std::remove(bad.c_str());
  EXPECT_TRUE(Contains(e1, bad));
  EXPECT_EQ(e1.find('\n'), std::string::npos);
  const std::string geo = temp_path("script.msh");
  write_text(geo, "Point(1) = {0, 0, 0};\n");
  const std::string e2 = error_of(geo);
  std::remove(geo.c_str());
  EXPECT_TRUE(Contains(e2, geo));
  EXPECT_TRUE(Contains(e2, "$MeshFormat"));
  // A failed read leaves gmsh usable for the next one.
  const std::string ok = temp_path("after.msh");
  write_text(ok, small_msh(kCcw));
  EXPECT_EQ(read_msh(ok, 1.0).num_cells(), 5u);
  std::remove(ok.c_str());
}

}  // namespace
}  // namespace gbdvib
