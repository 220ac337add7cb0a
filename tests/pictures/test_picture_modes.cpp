// The failure picture's colour modes, cracks-only view, ejected-fragment marks and stress–strain
// inset: the option's values and its error, the values per cell, a wedge cut free and thrown
// (marked, with its arrow) against the same wedge still bonded, a detached node as debris, the
// colours where the cells lie, and the inset's dot beside the specimen.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "host/pictures/failure_picture.hpp"
#include "host/pictures/fragment_marks.hpp"
#include "host/pictures/picture_fields.hpp"
#include "host/pictures/picture_inset.hpp"
#include "common/cell_layout.hpp"
#include "tests/support/png_test_util.hpp"
#include "tests/support/snapshot_fixture.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;
namespace fs = std::filesystem;

namespace {

// The centroid of cell c of block b in the state.
std::array<double, 2> centroid(const CellBlockHost& b, std::size_t c, const StateSnapshot& st) {
  double x = 0, y = 0;
  for (int a = 0; a < b.N; ++a) x += st.x[b.nodes[c * b.N + a]] / b.N, y += st.y[b.nodes[c * b.N + a]] / b.N;
  return {x, y};
}

// The two nodes of bond e of cell c.
std::array<int, 2> bond_ends(const CellBlockHost& b, std::size_t c, int e) {
  const int* nd = &b.nodes[c * b.N];
  return {nd[b.N == 3 ? CellTopology<3>::bi(e) : CellTopology<4>::bi(e)],
          nd[b.N == 3 ? CellTopology<3>::bj(e) : CellTopology<4>::bj(e)]};
}

// Ruptures, in st, every bond for which cut(i, j) holds.
template <class Cut>
void rupture(const HostModel& m, StateSnapshot& st, Cut&& cut) {
  std::size_t cell = 0;
  for (const CellBlockHost* b : m.blocks())
    for (std::size_t c = 0; c < b->ncell; ++c, ++cell)
      for (int e = 0; e < b->bonds_per_cell(); ++e) {
        const auto ij = bond_ends(*b, c, e);
        if (cut(ij[0], ij[1])) st.rupture_mask[cell] |= 1u << e;
      }
}

// The fixture at rest on its reference positions with every bond across x = cut ruptured when
// `cut_free`, and the nodes right of it moving at (vx, 0).
StateSnapshot wedge(double cut, double vx, bool cut_free) {
  const HostModel& m = fixture().model();
  StateSnapshot st = fixture().states[0];
  std::fill(st.vx.begin(), st.vx.end(), 0.0);
  std::fill(st.vy.begin(), st.vy.end(), 0.0);
  st.x = m.x, st.y = m.y;
  std::fill(st.rupture_mask.begin(), st.rupture_mask.end(), 0u);
  for (std::size_t n = 0; n < m.num_nodes(); ++n)
    if (m.x[n] > cut) st.vx[n] = vx;
  if (cut_free) rupture(m, st, [&](int i, int j) { return (m.x[i] > cut) != (m.x[j] > cut); });
  return st;
}

}  // namespace

TEST(PictureModes, OptionValuesAndTheirError) {
  for (ColourBy c : {ColourBy::mineral, ColourBy::damage, ColourBy::displacement, ColourBy::velocity, ColourBy::fragment})
    EXPECT_EQ(parse_colour_by(colour_by_name(c)), c);
  try {
    parse_colour_by("heat");
    FAIL() << "no error for an unknown mode";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--colour-by heat: unknown colour mode; one of mineral, damage, displacement, velocity, fragment");
  }
  EXPECT_TRUE(is_scalar(ColourBy::velocity));
  EXPECT_FALSE(is_scalar(ColourBy::fragment));
}

TEST(PictureModes, ValuesPerCell) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  StateSnapshot st = f.states.back();
  for (std::size_t n = 0; n < m.num_nodes(); ++n) st.x[n] = m.x[n] + 3e-6, st.y[n] = m.y[n] - 4e-6, st.vx[n] = 6, st.vy[n] = 8;
  st.vx[m.quad.nodes[0]] = 6 + 4 * 10;  // one node faster: the mean over the quad's 4 nodes moves by 10 along x
  const std::vector<double> u = cell_values(m, st, ColourBy::displacement), v = cell_values(m, st, ColourBy::velocity);
  ASSERT_EQ(u.size(), m.num_cells());
  for (double x : u) EXPECT_NEAR(x, 5e-6, 1e-15);
  const std::size_t q0 = block_start(m, 1);
  EXPECT_NEAR(v[q0], (std::hypot(46.0, 8.0) + 3 * 10.0) / 4, 1e-12);
  for (std::size_t c = 0; c < m.quad.ncell; ++c) {  // the quads without that node: |(6, 8)|
    const int* nd = &m.quad.nodes[4 * c];
    if (std::find(nd, nd + 4, m.quad.nodes[0]) == nd + 4) {
      EXPECT_NEAR(v[q0 + c], 10.0, 1e-12);
    }
  }
  EXPECT_EQ(cell_values(m, st, ColourBy::damage), cell_damage(m, st.rupture_mask));
  EXPECT_DOUBLE_EQ(scale_top(ColourBy::damage, {0.1}), 1.0);
  EXPECT_DOUBLE_EQ(scale_top(ColourBy::velocity, v), *std::max_element(v.begin(), v.end()));
  EXPECT_THROW(cell_values(m, st, ColourBy::fragment), std::invalid_argument);
  EXPECT_TRUE(near(scale_colour(0), {0.267, 0.005, 0.329}, 1e-9));
  EXPECT_TRUE(near(scale_colour(2.0), {0.993, 0.906, 0.144}, 1e-9));
}

TEST(PictureModes, AWedgeCutFreeAndThrownIsEjectedTheBondedOneIsNot) {
  const HostModel& m = fixture().model();
  FragmentOptions o;  // free face +x, 1 m/s
  const double cut = 8.5e-3;
  const FragmentMarks free = mark_fragments(m, wedge(cut, 5.0, true), o);
  ASSERT_EQ(free.ejected.size(), 1u);
  const EjectedPiece& p = free.ejected[0];
  EXPECT_EQ(p.kind, PieceKind::fragment);
  // the wedge's nodes and centre of mass, counted here over the nodes right of the cut
  int nodes = 0;
  double mass = 0, mx = 0, my = 0;
  for (std::size_t n = 0; n < m.num_nodes(); ++n)
    if (m.x[n] > cut) ++nodes, mass += m.mass[n], mx += m.mass[n] * m.x[n], my += m.mass[n] * m.y[n];
  EXPECT_EQ(p.nodes, nodes);
  EXPECT_NEAR(p.mass, mass, 1e-12 * mass);
  EXPECT_NEAR(p.x, mx / mass, 1e-12);
  EXPECT_NEAR(p.y, my / mass, 1e-12);
  EXPECT_NEAR(p.vx, 5.0, 1e-12);
  EXPECT_NEAR(p.vy, 0.0, 1e-12);
  EXPECT_EQ(free.kind[free.main_body], PieceKind::main_body);
  EXPECT_EQ(free.rank[p.label], 0);
  EXPECT_EQ(free.fragments_ejected(), 1);
  // the same analysis agrees: one ejected fragment
  const FragmentStats fs = analyse_fragments(m, wedge(cut, 5.0, true), o);
  EXPECT_EQ(fs.ejected, 1);
  // still bonded: one body, nothing ejected, whatever its nodes' speeds
  const FragmentMarks bonded = mark_fragments(m, wedge(cut, 5.0, false), o);
  EXPECT_TRUE(bonded.ejected.empty());
  EXPECT_EQ(bonded.kind.size(), 1u);
  // a single node cut free and thrown: debris, ejected, not a fragment
  StateSnapshot one = wedge(9.5e-3, 0.0, false);
  const int corner = int(std::max_element(m.x.begin(), m.x.end()) - m.x.begin());  // a node on the right edge
  rupture(m, one, [&](int i, int j) { return i == corner || j == corner; });
  one.vx[corner] = 20.0;
  const FragmentMarks dot = mark_fragments(m, one, o);
  ASSERT_EQ(dot.ejected.size(), 1u);
  EXPECT_EQ(dot.ejected[0].kind, PieceKind::debris);
  EXPECT_EQ(dot.ejected[0].nodes, 1);
  EXPECT_EQ(dot.fragments_ejected(), 0);
}

TEST(PictureModes, ColoursWhereTheCellsLie) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  const double cut = 8.5e-3;
  const StateSnapshot st = wedge(cut, 5.0, true);
  const std::string dir = temp_name("modes");
  fs::create_directories(dir);
  FailurePictureOptions o;
  o.width_px = 600;
  // a grain quad of the main body and one of the wedge, all of its nodes right of the cut and
  // 2 mm or more from the wedge's centre line, where its arrow runs
  const FragmentMarks mk = mark_fragments(m, st, o.fragments);
  ASSERT_EQ(mk.ejected.size(), 1u);
  std::size_t left = m.quad.ncell, right = m.quad.ncell;
  for (std::size_t c = 0; c < m.quad.ncell; ++c) {
    const int* nd = &m.quad.nodes[4 * c];
    const bool all_right = std::all_of(nd, nd + 4, [&](int n) { return m.x[n] > cut; });
    const auto p = centroid(m.quad, c, st);
    if (p[0] < 4e-3 && left == m.quad.ncell) left = c;
    if (all_right && std::fabs(p[1] - mk.ejected[0].y) > 2e-3 && right == m.quad.ncell) right = c;
  }
  ASSERT_LT(left, m.quad.ncell);
  ASSERT_LT(right, m.quad.ncell);
  const auto pixel = [&](const Png& png, const Frame& fr, std::size_t c) {
    const auto p = centroid(m.quad, c, st);
    return png.at(int(fr.x_px(p[0])), int(fr.y_px(p[1])));
  };

  o.colour_by = ColourBy::fragment;
  draw_failure_png(dir + "/fragment.png", m, st, f.metas[0], o);
  {
    Png png(dir + "/fragment.png");
    ASSERT_TRUE(png.ok());
    const Frame fr = failure_picture_frame(m, st, o);
    EXPECT_TRUE(near(pixel(png, fr, left), main_body_colour, 1.5 / 255));
    EXPECT_TRUE(near(pixel(png, fr, right), fragment_colour(0), 1.5 / 255));
    // the arrow from the wedge's centre of mass along +x, 0.15 of the specimen's width long: it
    // leaves the free face (x = 10 mm), and the view widens to hold it
    const double tip = mk.ejected[0].x + 0.15 * 10e-3;
    EXPECT_NEAR(failure_view(m, st, 1.0).x1, 10e-3, 1e-12);
    const int y0 = int(fr.y_px(mk.ejected[0].y));
    const double xa = 0.5 * (10e-3 + tip);  // beyond the face, before the head
    EXPECT_GT(tip, 10.4e-3);
    EXPECT_TRUE(near(png.at(int(fr.x_px(xa)), y0), {0, 0, 0}, 0.15));
    EXPECT_TRUE(near(png.at(int(fr.x_px(xa)), y0 - 8), {1, 1, 1}, 0.02));  // beside it: the white past the face
  }
  o.mark_ejected = false;
  draw_failure_png(dir + "/nomarks.png", m, st, f.metas[0], o);
  {
    Png png(dir + "/nomarks.png");
    const Frame fr = failure_picture_frame(m, st, o);
    const double xa = 0.5 * (10e-3 + mk.ejected[0].x + 0.15 * 10e-3);
    EXPECT_TRUE(near(png.at(int(fr.x_px(xa)), int(fr.y_px(mk.ejected[0].y))), {1, 1, 1}, 0.02));
  }

  // velocity: the wedge at the top of the scale, the main body at its bottom
  o.mark_ejected = true;
  o.colour_by = ColourBy::velocity;
  draw_failure_png(dir + "/velocity.png", m, st, f.metas[0], o);
  {
    Png png(dir + "/velocity.png");
    const Frame fr = failure_picture_frame(m, st, o);
    EXPECT_TRUE(near(pixel(png, fr, left), scale_colour(0), 0.02));
    EXPECT_TRUE(near(pixel(png, fr, right), scale_colour(1), 0.02));
  }
  // a scale top passed in (as frames do): the wedge at half of it
  o.scale_top = 10.0;
  draw_failure_png(dir + "/velocity_top.png", m, st, f.metas[0], o);
  {
    Png png(dir + "/velocity_top.png");
    EXPECT_TRUE(near(pixel(png, failure_picture_frame(m, st, o), right), scale_colour(0.5), 0.02));
  }

  // cracks only: pale cells, the cut's cracks in the intra-granular tensile colour somewhere on it
  o = FailurePictureOptions{};
  o.width_px = 600;
  o.cracks_only = true;
  draw_failure_png(dir + "/cracks.png", m, st, f.metas[0], o);
  {
    Png png(dir + "/cracks.png");
    const Frame fr = failure_picture_frame(m, st, o);
    EXPECT_TRUE(near(pixel(png, fr, left), cracks_only_fill, 1.5 / 255));
    int red = 0;
    for (int j = int(fr.y_px(18e-3)); j < int(fr.y_px(2e-3)); ++j)
      red += near(png.at(int(fr.x_px(cut)), j), crack_colour(crack_intra_tensile), 0.05) ||
             near(png.at(int(fr.x_px(cut)), j), crack_colour(crack_inter_tensile), 0.05);
    EXPECT_GT(red, 10);
  }
  o.colour_by = ColourBy::damage;
  EXPECT_THROW(draw_failure_png(dir + "/bad.png", m, st, f.metas[0], o), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(PictureModes, InsetReadFromTheTimeSeriesAndDrawnBesideTheSpecimen) {
  const SnapshotFixture& f = fixture();
  const std::string dir = temp_name("inset");
  fs::create_directories(dir);
  {
    std::ofstream out(dir + "/timeseries.csv");
    out << "time_s,axial_strain,axial_stress_MPa,broken_bonds\n";
    for (int i = 0; i <= 40; ++i) out << 1e-6 * i << "," << 1e-4 * i << "," << 100 * (1 - (i / 20.0 - 1) * (i / 20.0 - 1)) << ",0\n";
  }
  const StressStrainCurve c = read_stress_strain(dir + "/timeseries.csv");
  ASSERT_EQ(c.strain.size(), 41u);
  EXPECT_DOUBLE_EQ(c.stress_MPa[20], 100.0);
  {
    std::ofstream out(dir + "/bad.csv");
    out << "time_s,axial_strain\n0,0\n";
  }
  try {
    read_stress_strain(dir + "/bad.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv: no column axial_stress_MPa"), std::string::npos) << e.what();
  }
  const HostModel& m = f.model();
  FailurePictureOptions o;
  o.width_px = 600;
  const auto red_right_of_view = [&](const std::string& path) {
    Png png(path);
    const Frame fr = failure_picture_frame(m, f.states.back(), o);
    const int x0 = int(fr.x_px(failure_view(m, f.states.back(), 1.0).x1)) + 2;
    int n = 0;
    for (int j = 0; j < png.height(); ++j)
      for (int i = x0; i < png.width(); ++i) n += near(png.at(i, j), {0.85, 0.05, 0.05}, 0.03);
    return n;
  };
  draw_failure_png(dir + "/plain.png", m, f.states.back(), f.metas.back(), o);
  EXPECT_EQ(red_right_of_view(dir + "/plain.png"), 0);
  o.curve = &c;
  draw_failure_png(dir + "/inset.png", m, f.states.back(), f.metas.back(), o);
  EXPECT_GT(red_right_of_view(dir + "/inset.png"), 10);  // the dot
  fs::remove_all(dir);
}
