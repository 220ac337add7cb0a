// The failure band (host/analysis/failure_band.hpp) on hand-placed points whose band is known:
// a line of cracks gives its own angle, all of the share and full coverage; half a line half the
// coverage; evenly spread points a share no larger than the area the band covers; and crack
// points from hand-set rupture masks at the bonds' midpoints and the cells' centroids.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "common/cell_layout.hpp"
#include "host/analysis/failure_band.hpp"

using namespace gbdvib;

namespace {

const Box kBox{0.0, 0.0, 0.05, 0.1};  // the paper's 50 × 100 mm specimen

// n points evenly along the segment from (ax, ay) to (bx, by)
std::vector<CrackPoint> segment(double ax, double ay, double bx, double by, int n) {
  std::vector<CrackPoint> p;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) / n;
    p.push_back({ax + s * (bx - ax), ay + s * (by - ay)});
  }
  return p;
}

// The radical inverse in base b: a low-discrepancy (Halton) sequence, evenly spread points.
double halton(int i, int b) {
  double f = 1.0, r = 0.0;
  for (; i > 0; i /= b) {
    f /= b;
    r += f * (i % b);
  }
  return r;
}

}  // namespace

TEST(FailureBand, AHorizontalCrackIsFoundWithItsHeight) {
  const double w = 0.004;
  const auto p = segment(0.0, 0.03, 0.05, 0.03, 200);  // across the box at 30 % of H
  const FailureBand b = find_failure_band(p, kBox, w);
  EXPECT_NEAR(b.angle_deg, 0.0, 1e-9);  // the principal axis of points on a line: the line
  EXPECT_EQ(b.cracks, 200u);
  EXPECT_EQ(b.share, 1.0);
  EXPECT_NEAR(b.offset, 0.03, 1e-15);
  EXPECT_NEAR(b.height_fraction, 0.3, 1e-12);
  EXPECT_NEAR(b.area_fraction, w / 0.1, 1e-9);  // a horizontal band: w × W over W × H
  EXPECT_EQ(b.coverage, 1.0);
}

TEST(FailureBand, AnInclinedBandThroughTheMiddleAndItsArea) {
  // a line at 60° through the box's centre, with a spread of ±1 mm across it
  const double w = 0.006, th = 60.0 * M_PI / 180.0, c = std::cos(th), s = std::sin(th);
  const double L = 0.025 / c;  // half the chord to the side walls, inside the 100 mm height
  std::vector<CrackPoint> p;
  for (int i = 0; i < 400; ++i) {
    const double t = -L + (i + 0.5) * 2 * L / 400, across = 1e-3 * ((i % 3) - 1);
    p.push_back({0.025 + t * c - across * s, 0.05 + t * s + across * c});
  }
  const FailureBand b = find_failure_band(p, kBox, w);
  // the scan leans to 58° (every band from about 57° to 63° holds all the points, the steeper ones
  // on more area); the principal axis brings it back to the line's 60°, up to the ±1 mm pattern
  EXPECT_NEAR(b.angle_deg, 60.0, 0.3);
  EXPECT_EQ(b.share, 1.0);
  EXPECT_NEAR(b.height_fraction, 0.5, 1e-3);
  EXPECT_EQ(b.coverage, 1.0);
  // the band's area: w times the chord length W / cos θ, the chord meeting both side walls
  EXPECT_NEAR(b.area_fraction, w * 0.05 / std::cos(b.angle_deg * M_PI / 180) / (0.05 * 0.1), 1e-12);
  EXPECT_NEAR(b.area_fraction, w * 2 * L / (0.05 * 0.1), 1e-3);
  // coarser scans end on the same line
  EXPECT_NEAR(find_failure_band(p, kBox, w, 2.0).angle_deg, 60.0, 0.3);
  EXPECT_NEAR(find_failure_band(p, kBox, w, 7.0).angle_deg, 60.0, 0.3);
}

TEST(FailureBand, HalfACrackCoversHalfTheBand) {
  const double w = 0.005;  // the chord of 50 mm in 10 bins of 5 mm
  const auto p = segment(0.0, 0.05, 0.025, 0.05, 100);
  const FailureBand b = find_failure_band(p, kBox, w);
  EXPECT_NEAR(b.angle_deg, 0.0, 1e-9);
  EXPECT_NEAR(b.coverage, 0.5, 1e-12);
}

TEST(FailureBand, EvenlySpreadDamageHasNoBandBeyondItsArea) {
  // 5,000 points spread evenly over the box: the best band's share is the area it covers (the
  // maximum over directions and offsets adds only the sequence's discrepancy)
  std::vector<CrackPoint> p;
  for (int i = 1; i <= 5000; ++i) p.push_back({0.05 * halton(i, 2), 0.1 * halton(i, 3)});
  const FailureBand b = find_failure_band(p, kBox, 0.0045);
  EXPECT_GT(b.share / b.area_fraction, 0.95);
  EXPECT_LT(b.share / b.area_fraction, 1.25);
  // a crack of as many points again across the middle: found, and it holds over half the points
  const auto crack = segment(0.0, 0.05, 0.05, 0.05, 5000);
  p.insert(p.end(), crack.begin(), crack.end());
  const FailureBand c = find_failure_band(p, kBox, 0.0045);
  // within atan(w / W) of the crack's direction: every band that close holds the whole crack
  const double tol = std::atan(0.0045 / 0.05) * 180.0 / M_PI;
  EXPECT_TRUE(c.angle_deg <= tol || c.angle_deg >= 180.0 - tol) << c.angle_deg;
  EXPECT_NEAR(c.height_fraction, 0.5, 0.0045 / 2 / 0.1);
  EXPECT_GT(c.share, 0.5);
}

TEST(FailureBand, NoPointsNoBandAndBadInput) {
  const FailureBand b = find_failure_band({}, kBox, 0.004);
  EXPECT_EQ(b.cracks, 0u);
  EXPECT_EQ(b.share, 0.0);
  EXPECT_THROW(find_failure_band({}, kBox, 0.0), std::invalid_argument);
  EXPECT_THROW(find_failure_band({}, kBox, 0.004, 0.0), std::invalid_argument);
  EXPECT_THROW(find_failure_band({}, Box{0, 0, 0, 1}, 0.004), std::invalid_argument);
}

TEST(FailureBand, CrackPointsAtBondMidpointsAndCellCentroids) {
  // one triangle (0,1,2) and one quad (1,3,4,2), reference positions in mm
  HostModel m;
  m.x = {0, 2e-3, 0, 4e-3, 4e-3};
  m.y = {0, 0, 2e-3, 0, 2e-3};
  m.tri.N = 3;
  m.tri.ncell = 1;
  m.tri.nodes = {0, 1, 2};
  m.quad.N = 4;
  m.quad.ncell = 1;
  m.quad.nodes = {1, 3, 4, 2};
  m.tri_if.N = 3;
  m.quad_if.N = 4;
  // the triangle's bond 0 (nodes 0-1) and one of its angles; the quad's bond between its local
  // nodes bond_end_i/j(4, 5), with a shear bit that adds no point of its own
  const std::uint32_t tri = rupture_mask::bond_bit(0) | rupture_mask::angle_bit(3, 1);
  const std::uint32_t quad = rupture_mask::bond_bit(5) | rupture_mask::shear_bit(5);
  const auto p = crack_points(m, {tri, quad});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[0].x, 1e-3);  // midpoint of nodes 0 and 1
  EXPECT_DOUBLE_EQ(p[0].y, 0.0);
  EXPECT_DOUBLE_EQ(p[1].x, 2e-3 / 3);  // the triangle's centroid
  EXPECT_DOUBLE_EQ(p[1].y, 2e-3 / 3);
  const int qi = m.quad.nodes[std::size_t(bond_end_i(4, 5))], qj = m.quad.nodes[std::size_t(bond_end_j(4, 5))];
  EXPECT_DOUBLE_EQ(p[2].x, 0.5 * (m.x[std::size_t(qi)] + m.x[std::size_t(qj)]));
  EXPECT_DOUBLE_EQ(p[2].y, 0.5 * (m.y[std::size_t(qi)] + m.y[std::size_t(qj)]));
  EXPECT_THROW(crack_points(m, {tri}), std::invalid_argument);
}

TEST(FailureBand, WidthIsTwoGrainDiametersOrATenthOfTheShorterSide) {
  HostModel m;
  m.x = {0, 0.05};
  m.y = {0, 0.1};
  const Box box = specimen_box(m);
  EXPECT_EQ(box.x1, 0.05);
  EXPECT_EQ(box.y1, 0.1);
  EXPECT_DOUBLE_EQ(failure_band_width(m, box), 0.005);  // no grains
  m.grain_mineral.assign(1000, 0);                      // 1,000 grains of 5 mm² each
  EXPECT_DOUBLE_EQ(failure_band_width(m, box), 2.0 * std::sqrt(4.0 * 5e-6 / M_PI));
}
