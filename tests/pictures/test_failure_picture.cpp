// The failure picture: size, not blank, a grain cell in its mineral's colour where it lies,
// each crack class's colour at its crack, the counts, and a magnified displacement moving it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "host/analysis/failure_band.hpp"
#include "host/pictures/failure_picture.hpp"
#include "common/cell_layout.hpp"
#include "tests/support/png_test_util.hpp"
#include "tests/support/snapshot_fixture.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;
namespace fs = std::filesystem;

TEST(FailurePicture, SizeColoursAndCracksWhereExpected) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  const StateSnapshot& st = f.states.back();
  FailurePictureOptions o;
  o.width_px = 700;
  o.case_name = f.cs.name;
  const std::string path = temp_png("failure");
  draw_failure_png(path, m, st, f.metas.back(), o);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const Frame fr = failure_picture_frame(m, st, o);
  Png p(path);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.width(), 700);
  EXPECT_EQ(p.height(), fr.height_px);
  EXPECT_GT(p.height(), 700);  // a specimen twice as high as wide
  std::set<std::uint32_t> colours;
  for (int j = 0; j < p.height(); j += 7)
    for (int i = 0; i < p.width(); i += 7) {
      const auto c = p.at(i, j);
      colours.insert(std::uint32_t(c[0] * 255) << 16 | std::uint32_t(c[1] * 255) << 8 | std::uint32_t(c[2] * 255));
    }
  EXPECT_GT(colours.size(), 4u);

  // a grain quad in the middle of its block: its mineral's colour at its deformed centroid
  const std::vector<int> minerals = cell_minerals(m);
  const std::size_t q = m.quad.ncell / 2, qg = block_start(m, 1) + q;
  double cx = 0, cy = 0;
  for (int a = 0; a < 4; ++a) cx += 0.25 * st.x[m.quad.nodes[4 * q + a]], cy += 0.25 * st.y[m.quad.nodes[4 * q + a]];
  EXPECT_TRUE(near(p.at(int(fr.x_px(cx)), int(fr.y_px(cy))), mineral_colour(minerals[qg]), 1.5 / 255))
      << "mineral " << minerals[qg];
  // an interface quad: the interface shade of its first node's mineral
  const std::size_t qi = m.quad_if.ncell / 3, qig = block_start(m, 3) + qi;
  ASSERT_EQ(st.rupture_mask[qig], 0u);
  {
    cx = cy = 0;
    for (int a = 0; a < 4; ++a)
      cx += 0.25 * st.x[m.quad_if.nodes[4 * qi + a]], cy += 0.25 * st.y[m.quad_if.nodes[4 * qi + a]];
    EXPECT_TRUE(near(p.at(int(fr.x_px(cx)), int(fr.y_px(cy))), interface_colour(minerals[qig]), 1.5 / 255));
    EXPECT_FALSE(near(interface_colour(minerals[qig]), mineral_colour(minerals[qig]), 0.05));
  }

  // each ruptured bond's class colour at its midpoint
  for (int k : {crack_intra_tensile, crack_inter_tensile, crack_inter_shear}) {
    const PlacedCrack& c = f.crack[k];
    const CellBlockHost& b = *m.blocks()[c.block];
    const int* nd = &b.nodes[c.cell * b.N];
    const int i = nd[b.N == 3 ? CellTopology<3>::bi(c.bond) : CellTopology<4>::bi(c.bond)];
    const int j = nd[b.N == 3 ? CellTopology<3>::bj(c.bond) : CellTopology<4>::bj(c.bond)];
    const double mx = 0.5 * (st.x[i] + st.x[j]), my = 0.5 * (st.y[i] + st.y[j]);
    EXPECT_TRUE(colour_near(p, fr.x_px(mx), fr.y_px(my), crack_colour(k))) << crack_class_name(k);
  }
  // the ruptured angle: its colour between the midpoints of its two bonds
  {
    const PlacedCrack& c = f.crack[crack_intra_shear];
    const int* nd = &m.tri.nodes[3 * c.cell];
    const int ac = nd[CellTopology<3>::ac(c.angle)], ai = nd[CellTopology<3>::ai(c.angle)],
              ak = nd[CellTopology<3>::ak(c.angle)];
    const double mx = 0.25 * (2 * st.x[ac] + st.x[ai] + st.x[ak]), my = 0.25 * (2 * st.y[ac] + st.y[ai] + st.y[ak]);
    EXPECT_TRUE(colour_near(p, fr.x_px(mx), fr.y_px(my), crack_colour(crack_intra_shear)));
  }
  std::remove(path.c_str());
}

TEST(FailurePicture, CountsMatchTheSampleCounting) {
  const SnapshotFixture& f = fixture();
  const CrackClassCounts k = count_crack_classes(f.model(), f.states.back().rupture_mask);
  EXPECT_EQ(k.n, (std::array<long long, 4>{1, 1, 1, 1}));
  const CrackClassCounts k1 = count_crack_classes(f.model(), f.states[1].rupture_mask);
  EXPECT_EQ(k1.n, (std::array<long long, 4>{1, 0, 1, 0}));
}

TEST(FailurePicture, MagnificationMovesTheSpecimenAndTheViewFollows) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  const StateSnapshot& st = f.states.back();
  // the lateral bulge (0.1 % of the width at each side) × 100: the view widens by about 20 %
  const ViewBox v1 = failure_view(m, st, 1.0), v100 = failure_view(m, st, 100.0);
  EXPECT_NEAR(v1.x1 - v1.x0, f.cs.thickness * 1.001, 1e-9);
  EXPECT_NEAR(v100.x1 - v100.x0, f.cs.thickness * 1.1, 1e-9);
  // a far-flung node does not widen it beyond half the specimen at each side
  StateSnapshot far = st;
  far.x[0] = 10.0;
  const ViewBox vf = failure_view(m, far, 1.0);
  EXPECT_NEAR(vf.x1, f.cs.thickness * 1.5, 1e-9);
  FailurePictureOptions o;
  o.width_px = 400;
  o.magnification = 100.0;
  const std::string path = temp_png("failure_mag");
  draw_failure_png(path, m, st, f.metas.back(), o);
  Png p(path);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.width(), 400);
  std::remove(path.c_str());
}

TEST(FailurePicture, FileNamesOfEvents) {
  EXPECT_EQ(failure_picture_name("end", 12345), "failure_end_000012345.png");
  EXPECT_EQ(failure_picture_name("post peak/2", 7), "failure_post_peak_2_000000007.png");
}

TEST(FailurePicture, SnapshotOfAnotherModelIsRefused) {
  const SnapshotFixture& f = fixture();
  StateSnapshot st = f.states[0];
  st.x.pop_back();
  EXPECT_THROW(draw_failure_png(temp_png("bad"), f.model(), st, f.metas[0], FailurePictureOptions{}),
               std::invalid_argument);
}

// The failure band (host/analysis/failure_band.hpp) drawn dashed along its two edges when asked,
// in a colour that no mineral or crack has; none without band_width.
TEST(FailurePicture, FailureBandEdgesAreDrawnWhenAsked) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  const StateSnapshot& st = f.states.back();
  const Box box = specimen_box(m);
  const double w = 0.2 * (box.x1 - box.x0);
  const FailureBand band = find_failure_band(crack_points(m, st.rupture_mask), box, w);
  ASSERT_GT(band.cracks, 0u);
  const auto green_share = [&](double band_width) {
    FailurePictureOptions o;
    o.width_px = 700;
    o.band_width = band_width;
    o.mark_ejected = false;
    const std::string path = temp_png("failure_band");
    draw_failure_png(path, m, st, f.metas.back(), o);
    const Frame fr = failure_picture_frame(m, st, o);
    Png p(path);
    EXPECT_TRUE(p.ok());
    const double th = band.angle_deg * M_PI / 180.0, nx = -std::sin(th), ny = std::cos(th);
    int on = 0, n = 0;
    for (double side : {-0.5, 0.5}) {
      double ax, ay, bx, by;
      if (!chord(box, nx, ny, band.offset + side * w, ax, ay, bx, by)) continue;
      for (int k = 1; k < 40; ++k, ++n) {
        const double s = k / 40.0;
        on += colour_near(p, fr.x_px(ax + s * (bx - ax)), fr.y_px(ay + s * (by - ay)), band_colour, 1, 0.08);
      }
    }
    std::remove(path.c_str());
    return n ? double(on) / n : 0.0;
  };
  EXPECT_GT(green_share(w), 0.3);  // dashes of 1.2 font sizes, gaps of 0.6: about two thirds drawn
  EXPECT_EQ(green_share(0.0), 0.0);
}
