// Tests of the Voronoi microstructure (host/grains/grains.cpp) and its statistics
// (host/grains/grain_stats.cpp), on the paper's 150 × 60 mm specimen.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/grains/grain_stats.hpp"
#include "host/grains/grains.hpp"

namespace gbdvib {
namespace {

constexpr double W = 0.150, H = 0.060;
const unsigned kSeeds[] = {1, 2, 3, 17, 12345};

GrainSpec granite(unsigned seed, double size = 2.23e-3) {
  GrainSpec s;
  s.mean_size = size;
  s.fractions = {0.30, 0.45, 0.25};
  s.seed = seed;
  return s;
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// Within 10° of horizontal (bins 0, 17) or vertical (bins 8, 9).
double axis_share(const GrainStats& st) {
  return st.orientation_hist[0] + st.orientation_hist[17] + st.orientation_hist[8] +
         st.orientation_hist[9];
}

// Strictly inside a convex CCW polygon, at least `margin` from every edge line.
bool inside(const std::vector<double>& px, const std::vector<double>& py, double x, double y,
            double margin) {
  for (std::size_t k = 0; k < px.size(); ++k) {
    const std::size_t l = (k + 1) % px.size();
    const double ex = px[l] - px[k], ey = py[l] - py[k];
    if ((ex * (y - py[k]) - ey * (x - px[k])) / std::hypot(ex, ey) < margin) return false;
  }
  return true;
}

TEST(Grains, AreaFractionsWithinOnePercent) {
  for (unsigned seed : kSeeds) {
    const GrainSpec s = granite(seed);
    const Microstructure g = generate_grains(s, W, H);
    const GrainStats st = grain_statistics(g, 3, W, H);
    for (int m = 0; m < 3; ++m)
      EXPECT_NEAR(st.fractions[m], s.fractions[m], 0.01) << "seed " << seed << " mineral " << m;
  }
}

TEST(Grains, FractionsHoldForFewGrains) {  // ~60 grains: the swaps must do the work
  for (unsigned seed : kSeeds) {
    GrainSpec s = granite(seed, 7e-3);
    const Microstructure g = generate_grains(s, 0.05, 0.05);
    ASSERT_GE(g.grain_area.size(), 50u);
    const GrainStats st = grain_statistics(g, 3, 0.05, 0.05);
    for (int m = 0; m < 3; ++m) EXPECT_NEAR(st.fractions[m], s.fractions[m], 0.01) << seed;
  }
}

TEST(Grains, MeanSizeNearTarget) {
  for (double size : {2.0e-3, 2.23e-3, 3.5e-3})
    for (double het : {0.0, 0.5, 1.0})
      for (unsigned seed : kSeeds) {
        GrainSpec s = granite(seed, size);
        s.heterogeneity = het;
        const GrainStats st = grain_statistics(generate_grains(s, W, H), 3, W, H);
        EXPECT_NEAR(st.mean_size / size, 1.0, 0.05) << size << " het " << het << " seed " << seed;
      }
}

TEST(Grains, PolygonsTileTheSpecimen) {
  for (double aspect : {1.0, 2.0})
    for (unsigned seed : kSeeds) {
      GrainSpec s = granite(seed);
      s.aspect = aspect;
      s.direction_deg = 60;  // oblique: the stretched rectangle is a parallelogram
      const Microstructure g = generate_grains(s, W, H);
      double sum = 0;
      for (std::size_t i = 0; i < g.poly_x.size(); ++i) {
        const auto &px = g.poly_x[i], &py = g.poly_y[i];
        ASSERT_GE(px.size(), 3u);
        double a = 0;
        for (std::size_t k = 0; k < px.size(); ++k) {
          const std::size_t l = (k + 1) % px.size(), m = (k + 2) % px.size();
          a += px[k] * py[l] - px[l] * py[k];
          EXPECT_TRUE(px[k] >= 0 && px[k] <= W && py[k] >= 0 && py[k] <= H) << px[k] << "," << py[k];
          // Convex and CCW: every turn is to the left (collinear allowed).
          const double ux = px[l] - px[k], uy = py[l] - py[k], vx = px[m] - px[l], vy = py[m] - py[l];
          EXPECT_GE(ux * vy - uy * vx, -1e-12 * std::hypot(ux, uy) * std::hypot(vx, vy));
        }
        EXPECT_GT(a, 0.0);
        EXPECT_NEAR(0.5 * a, g.grain_area[i], 1e-9 * g.grain_area[i]);  // this sum cancels more
        sum += g.grain_area[i];
      }
      EXPECT_NEAR(sum, W * H, 1e-9 * W * H) << "aspect " << aspect << " seed " << seed;
    }
}

TEST(Grains, OneRowOfGrainsStillTiles) {  // collinear seeds: a one-dimensional Delaunay
  GrainSpec s = granite(1, 2.23e-3);
  s.heterogeneity = 0;
  const Microstructure g = generate_grains(s, 0.02, 0.0025);
  double sum = 0;
  for (double a : g.grain_area) sum += a;
  EXPECT_GT(g.grain_area.size(), 3u);
  EXPECT_NEAR(sum, 0.02 * 0.0025, 1e-9 * 0.02 * 0.0025);
}

TEST(Grains, RegularGridBoundariesAreVerticalOrHorizontal) {
  for (unsigned seed : kSeeds) {
    GrainSpec s = granite(seed);
    s.heterogeneity = 0;
    const GrainStats st = grain_statistics(generate_grains(s, W, H), 3, W, H);
    EXPECT_GT(axis_share(st), 0.8) << seed;
  }
  GrainSpec s = granite(1);  // also for elongated grains on the grid
  s.heterogeneity = 0, s.aspect = 2;
  EXPECT_GT(axis_share(grain_statistics(generate_grains(s, W, H), 3, W, H)), 0.8);
}

TEST(Grains, RandomSeedsGiveNoPreferredOrientation) {
  for (unsigned seed : kSeeds) {
    const GrainStats st = grain_statistics(generate_grains(granite(seed), W, H), 3, W, H);
    for (int b = 0; b < 18; ++b) EXPECT_LT(st.orientation_hist[b], 2.0 / 18) << seed << " bin " << b;
  }
}

TEST(Grains, HeterogeneityInterpolates) {  // the axis-aligned share falls as it grows
  double last = 2;
  for (double het : {0.0, 0.3, 0.5, 1.0}) {
    GrainSpec s = granite(3);
    s.heterogeneity = het;
    const double share = axis_share(grain_statistics(generate_grains(s, W, H), 3, W, H));
    EXPECT_LT(share, last) << het;
    if (het == 0.5) {
      EXPECT_TRUE(share > 0.35 && share < 0.8) << share;  // measured 0.51: half way
    }
    last = share;
  }
  EXPECT_LT(last, 0.3);  // uniform: 4 of 18 bins = 0.22
}

TEST(Grains, ElongatedGrainsAlongTheirDirection) {
  for (double dir : {90.0, 0.0})
    for (unsigned seed : kSeeds) {
      GrainSpec s = granite(seed);
      s.aspect = 2, s.direction_deg = dir;
      const Microstructure g = generate_grains(s, W, H);
      const GrainStats st = grain_statistics(g, 3, W, H);
      EXPECT_GE(st.mean_aspect, 1.7) << dir << " " << seed;
      double d = st.mean_long_axis_deg - dir;
      d -= 180 * std::round(d / 180);
      EXPECT_LT(std::fabs(d), 15.0) << dir << " " << seed;
      EXPECT_NEAR(st.mean_size / s.mean_size, 1.0, 0.05);
      for (int m = 0; m < 3; ++m) EXPECT_NEAR(st.fractions[m], s.fractions[m], 0.01);
    }
}

TEST(Grains, GrainOfPointsAgreesWithPolygons) {
  for (double aspect : {1.0, 2.0}) {
    GrainSpec s = granite(7);
    s.aspect = aspect, s.direction_deg = 30;
    const Microstructure g = generate_grains(s, W, H);
    std::mt19937_64 rng(99);
    std::vector<double> x(20000), y(20000);
    for (std::size_t p = 0; p < x.size(); ++p)
      x[p] = W * ((rng() >> 11) * 0x1.0p-53), y[p] = H * ((rng() >> 11) * 0x1.0p-53);
    const std::vector<int> of = grain_of_points(g, s, x, y);
    ASSERT_EQ(of.size(), x.size());
    int checked = 0;
    for (std::size_t p = 0; p < x.size(); ++p) {
      ASSERT_GE(of[p], 0);
      ASSERT_LT(of[p], static_cast<int>(g.poly_x.size()));
      // Points within 1 nm of an edge of their grain are a matter of rounding: skip them.
      if (!inside(g.poly_x[of[p]], g.poly_y[of[p]], x[p], y[p], -1e-9)) {
        ADD_FAILURE() << "point " << x[p] << "," << y[p] << " not in grain " << of[p];
        continue;
      }
      ++checked;
    }
    EXPECT_EQ(checked, static_cast<int>(x.size()));
    // The seeds are in their own grains.
    const std::vector<int> own = grain_of_points(g, s, g.seed_x, g.seed_y);
    for (std::size_t i = 0; i < own.size(); ++i) EXPECT_EQ(own[i], static_cast<int>(i));
  }
}

TEST(Grains, TiesGoToTheLowerIndex) {
  // Seeds on a dyadic square grid (exact in floating point): the grid corners are exactly
  // equidistant from four seeds, the edge midpoints from two, whatever the seed order.
  GrainSpec s = granite(1);
  const double c[4][2] = {{0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
  int order[4] = {0, 1, 2, 3};
  do {
    Microstructure g;
    for (int k : order) g.seed_x.push_back(c[k][0]), g.seed_y.push_back(c[k][1]);
    const std::vector<int> of = grain_of_points(g, s, {0.5, 0.5, 0.25, 0.1}, {0.5, 0.25, 0.5, 0.1});
    auto lowest = [&](std::vector<int> seeds) {  // lowest grain index among those seeds
      int lo = 4;
      for (int i = 0; i < 4; ++i)
        for (int k : seeds)
          if (order[i] == k) lo = std::min(lo, i);
      return lo;
    };
    EXPECT_EQ(of[0], lowest({0, 1, 2, 3}));
    EXPECT_EQ(of[1], lowest({0, 1}));
    EXPECT_EQ(of[2], lowest({0, 2}));
    EXPECT_EQ(of[3], lowest({0}));
  } while (std::next_permutation(order, order + 4));
}

// Edges of every `every`-th grain, not on the specimen's sides, with a point just across each.
struct Across {
  std::vector<int> grain;
  std::vector<double> ex, ey, qx, qy;  // edge vector; query point just outside the grain
};
Across edges_across(const Microstructure& g, int every) {
  Across c;
  for (std::size_t a = 0; a < g.poly_x.size(); a += every)
    for (std::size_t k = 0; k < g.poly_x[a].size(); ++k) {
      const std::size_t l = (k + 1) % g.poly_x[a].size();
      const double ex = g.poly_x[a][l] - g.poly_x[a][k], ey = g.poly_y[a][l] - g.poly_y[a][k];
      const double len = std::hypot(ex, ey);
      const double mx = g.poly_x[a][k] + 0.5 * ex, my = g.poly_y[a][k] + 0.5 * ey;
      if (len < 1e-5 || mx <= 1e-9 || my <= 1e-9 || mx >= W - 1e-9 || my >= H - 1e-9) continue;
      // Outward normal of a CCW edge: (ey, −ex)/len.
      c.grain.push_back(static_cast<int>(a)), c.ex.push_back(ex), c.ey.push_back(ey);
      c.qx.push_back(mx + 1e-7 * ey / len), c.qy.push_back(my - 1e-7 * ex / len);
    }
  return c;
}

TEST(Grains, BoundaryNormal) {
  for (double aspect : {1.0, 2.5}) {
    GrainSpec s = granite(5);
    s.aspect = aspect, s.direction_deg = 70;
    const Microstructure g = generate_grains(s, W, H);
    const Across c = edges_across(g, 5);
    const std::vector<int> other = grain_of_points(g, s, c.qx, c.qy);
    int pairs = 0;
    for (std::size_t e = 0; e < other.size(); ++e) {
      const int a = c.grain[e], b = other[e];
      if (b == a) continue;
      double nx, ny;
      boundary_normal(g, s, a, b, nx, ny);
      const double len = std::hypot(c.ex[e], c.ey[e]);
      EXPECT_NEAR(std::hypot(nx, ny), 1.0, 1e-12);
      EXPECT_NEAR((nx * c.ex[e] + ny * c.ey[e]) / len, 0.0, 1e-9);  // across the shared edge
      EXPECT_GT(nx * c.ey[e] - ny * c.ex[e], 0.0);                  // out of a, into b
      const double dx = g.seed_x[b] - g.seed_x[a], dy = g.seed_y[b] - g.seed_y[a];
      EXPECT_GT(nx * dx + ny * dy, 0.0);
      if (aspect == 1.0) {
        EXPECT_NEAR((nx * dy - ny * dx) / std::hypot(dx, dy), 0.0, 1e-12);  // along s_b − s_a
      }
      ++pairs;
    }
    EXPECT_GT(pairs, 1000);
  }
  GrainSpec s = granite(5);
  const Microstructure g = generate_grains(s, W, H);
  double nx, ny;
  EXPECT_THROW(boundary_normal(g, s, 0, 0, nx, ny), std::invalid_argument);
  EXPECT_THROW(boundary_normal(g, s, 0, static_cast<int>(g.seed_x.size()), nx, ny), std::invalid_argument);
}

TEST(Grains, Deterministic) {
  GrainSpec s = granite(11);
  s.heterogeneity = 0.4, s.aspect = 1.5, s.direction_deg = 20;
  const Microstructure a = generate_grains(s, W, H), b = generate_grains(s, W, H);
  EXPECT_EQ(a.seed_x, b.seed_x);  // std::vector<double> ==: bit-for-bit (no NaN here)
  EXPECT_EQ(a.seed_y, b.seed_y);
  EXPECT_EQ(a.grain_mineral, b.grain_mineral);
  EXPECT_EQ(a.poly_x, b.poly_x);
  EXPECT_EQ(a.poly_y, b.poly_y);
  EXPECT_EQ(a.grain_area, b.grain_area);
  s.seed = 12;  // and a different seed is a different pattern
  EXPECT_NE(generate_grains(s, W, H).seed_x, a.seed_x);
}

TEST(Grains, MineralsAreSpatiallyMixed) {
  // The fraction of neighbour pairs (across a shared boundary) of equal mineral is that of a
  // random labelling, Σ p_m² = 0.355, not near 1 (clustered) or 0 (alternating).
  const GrainSpec s = granite(4);
  const Microstructure g = generate_grains(s, W, H);
  const Across c = edges_across(g, 1);
  const std::vector<int> other = grain_of_points(g, s, c.qx, c.qy);
  int same = 0, pairs = 0;
  for (std::size_t e = 0; e < other.size(); ++e) {
    if (other[e] == c.grain[e]) continue;
    ++pairs;
    same += g.grain_mineral[other[e]] == g.grain_mineral[c.grain[e]];
  }
  EXPECT_NEAR(static_cast<double>(same) / pairs, 0.355, 0.05);
}

TEST(GrainStats, HandBuiltShapes) {
  // A 2 × 1 specimen cut at x = 1 into two unit squares, plus (not tiling, for the moments
  // only) an interior 3:1 rectangle rotated by 30°.
  Microstructure g;
  g.poly_x = {{0, 1, 1, 0}, {1, 2, 2, 1}};
  g.poly_y = {{0, 0, 1, 1}, {0, 0, 1, 1}};
  g.grain_mineral = {0, 1};
  GrainStats st = grain_statistics(g, 2, 2, 1);
  EXPECT_EQ(st.grains, 2);
  EXPECT_NEAR(st.boundary_length, 1.0, 1e-12);  // the cut, not the sides
  EXPECT_NEAR(st.orientation_hist[9], 1.0, 1e-12);
  EXPECT_NEAR(st.fractions[0], 0.5, 1e-12);
  EXPECT_NEAR(st.mean_size, std::sqrt(4 / 3.14159265358979323846), 1e-12);
  EXPECT_EQ(st.mean_aspect, 0.0);  // both touch the sides
  const double c = std::cos(3.14159265358979323846 / 6), s = std::sin(3.14159265358979323846 / 6);
  Microstructure r;
  r.poly_x.resize(1), r.poly_y.resize(1), r.grain_mineral = {0};
  const double u[4] = {-1.5, 1.5, 1.5, -1.5}, v[4] = {-0.5, -0.5, 0.5, 0.5};
  for (int k = 0; k < 4; ++k)
    r.poly_x[0].push_back(5 + c * u[k] - s * v[k]), r.poly_y[0].push_back(5 + s * u[k] + c * v[k]);
  st = grain_statistics(r, 1, 10, 10);
  EXPECT_NEAR(st.mean_aspect, 3.0, 1e-9);
  EXPECT_NEAR(st.mean_long_axis_deg, 30.0, 1e-9);
  EXPECT_NEAR(st.long_axis_spread_deg, 0.0, 1e-9);
}

TEST(Grains, BadSpecThrowsNamingFieldAndValue) {
  auto message = [](GrainSpec s, double w = W, double h = H) -> std::string {
    try {
      generate_grains(s, w, h);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  GrainSpec s = granite(1);
  s.fractions = {0.3, 0.45, 0.2};
  EXPECT_TRUE(Contains(message(s), "fractions")) << message(s);
  EXPECT_TRUE(Contains(message(s), "0.95"));
  s.fractions = {0.3, 0.45, 0.25 + 2e-6};
  EXPECT_TRUE(Contains(message(s), "fractions"));
  s.fractions = {0.3, 0.8, -0.1};
  EXPECT_TRUE(Contains(message(s), "fractions[2]"));
  EXPECT_TRUE(Contains(message(s), "-0.1"));
  s = granite(1), s.mean_size = 0;
  EXPECT_TRUE(Contains(message(s), "mean_size = 0"));
  s.mean_size = -1e-3;
  EXPECT_TRUE(Contains(message(s), "mean_size = -0.001"));
  s = granite(1), s.aspect = 0.5;
  EXPECT_TRUE(Contains(message(s), "aspect = 0.5"));
  s = granite(1), s.heterogeneity = 1.5;
  EXPECT_TRUE(Contains(message(s), "heterogeneity = 1.5"));
  s.heterogeneity = -0.1;
  EXPECT_TRUE(Contains(message(s), "heterogeneity = -0.1"));
  s = granite(1), s.mean_size = 0.07;  // larger than the 60 mm side
  EXPECT_TRUE(Contains(message(s), "mean_size = 0.07"));
  EXPECT_TRUE(Contains(message(s), "larger than the specimen"));
  s = granite(1), s.fractions.clear();
  EXPECT_TRUE(Contains(message(s), "fractions"));
  EXPECT_TRUE(Contains(message(granite(1), 0, H), "width"));
  s = granite(1), s.aspect = 0.5;
  EXPECT_THROW(grain_of_points(generate_grains(granite(1), W, H), s, {0.0}, {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace gbdvib
