// Voronoi grains with CGAL: seeds in the stretched space, each cell as the specimen rectangle
// clipped by the bisectors of its Delaunay neighbours, the grain count tuned to the target
// mean size, minerals assigned to hit the target area fractions.
//
// The stretch T maps a physical point to the space where the grains are ordinary Voronoi
// cells: the long axis (direction_deg) shrunk by sqrt(aspect), the short one stretched by it
// (det T = 1). A bisector in that space is a straight line in the physical one too, so the
// cells are clipped in physical coordinates: the rectangle's sides stay exact (a vertex on
// x = width has x == width bit for bit) and nothing needs mapping back.
#include "host/grains/grains.hpp"
#include "host/grains/stretch.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gbdvib {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;

constexpr double kPi = 3.14159265358979323846;

template <class T>
std::string str(const T& v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument(what); }

// Uniform in [0,1) from the top 53 bits: the same numbers with every standard library
// (std::uniform_real_distribution's algorithm is implementation-defined).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }


void check_geometry(const GrainSpec& s) {
  if (!(s.aspect >= 1.0) || !std::isfinite(s.aspect))
    bad("GrainSpec.aspect = " + str(s.aspect) + " must be >= 1");
  if (!std::isfinite(s.direction_deg))
    bad("GrainSpec.direction_deg = " + str(s.direction_deg) + " must be finite");
}

void check_spec(const GrainSpec& s, double width, double height) {
  if (!(width > 0) || !(height > 0) || !std::isfinite(width) || !std::isfinite(height))
    bad("specimen width × height = " + str(width) + " × " + str(height) + " m must be positive");
  if (!(s.mean_size > 0) || !std::isfinite(s.mean_size))
    bad("GrainSpec.mean_size = " + str(s.mean_size) + " m must be > 0");
  if (s.mean_size > std::min(width, height))
    bad("GrainSpec.mean_size = " + str(s.mean_size) + " m is larger than the specimen (" +
        str(width) + " × " + str(height) + " m)");
  // Memory guard: a mean size in mm given as m would otherwise ask for ~1e12 grains.
  if (width * height / (s.mean_size * s.mean_size) > 2e7)
    bad("GrainSpec.mean_size = " + str(s.mean_size) + " m gives too many grains for the specimen");
  if (!(s.heterogeneity >= 0.0 && s.heterogeneity <= 1.0))
    bad("GrainSpec.heterogeneity = " + str(s.heterogeneity) + " must be in [0, 1]");
  check_geometry(s);
  if (s.fractions.empty()) bad("GrainSpec.fractions is empty (need one per mineral)");
  double sum = 0;
  for (std::size_t m = 0; m < s.fractions.size(); ++m) {
    if (!(s.fractions[m] >= 0) || !std::isfinite(s.fractions[m]))
      bad("GrainSpec.fractions[" + str(m) + "] = " + str(s.fractions[m]) + " must be >= 0");
    sum += s.fractions[m];
  }
  if (!(std::fabs(sum - 1.0) <= 1e-6))
    bad("GrainSpec.fractions sum to " + str(sum) + ", not 1 (within 1e-6)");
}

// The seeds in stretched coordinates, from the stored physical ones, so generate_grains and
// grain_of_points measure distances from the very same numbers.
void stretched_seeds(const Microstructure& g, const Stretch& T, std::vector<double>& X,
                     std::vector<double>& Y) {
  const std::size_t n = g.seed_x.size();
  X.resize(n), Y.resize(n);
  for (std::size_t i = 0; i < n; ++i) T.map(g.seed_x[i], g.seed_y[i], X[i], Y[i]);
}

// Delaunay neighbours of every seed, sorted (the clipping order then does not depend on
// CGAL's internal order). Edges rather than vertex circulators: they also work when all
// seeds are collinear (a one-row grid, dimension 1).
std::vector<std::vector<int>> neighbours(const Delaunay& dt, std::size_t n) {
  std::vector<std::vector<int>> nb(n);
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const int a = e->first->vertex(Delaunay::cw(e->second))->info();
    const int b = e->first->vertex(Delaunay::ccw(e->second))->info();
    nb[a].push_back(b), nb[b].push_back(a);
  }
  for (auto& v : nb) std::sort(v.begin(), v.end()), v.erase(std::unique(v.begin(), v.end()), v.end());
  return nb;
}

Delaunay triangulate(const std::vector<double>& X, const std::vector<double>& Y) {
  std::vector<std::pair<K::Point_2, int>> pts(X.size());
  for (std::size_t i = 0; i < X.size(); ++i) pts[i] = {K::Point_2(X[i], Y[i]), static_cast<int>(i)};
  return Delaunay(pts.begin(), pts.end());
}

double polygon_area(const std::vector<double>& x, const std::vector<double>& y) {
  double a = 0;
  for (std::size_t i = 0, n = x.size(); i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    a += (x[i] - x[0]) * (y[j] - y[0]) - (x[j] - x[0]) * (y[i] - y[0]);
  }
  return 0.5 * a;
}

// Cell i: the rectangle clipped (Sutherland–Hodgman) by {p : n·p <= c} for each neighbour,
// n = Tᵀ(S_j − S_i), c = ((S_i + S_j)/2)·(S_j − S_i). Swapping i and j negates n and c
// exactly, so neighbouring cells see the same line.
void clip_cell(int i, const std::vector<int>& nb, const std::vector<double>& X,
               const std::vector<double>& Y, const Stretch& T, double w, double h,
               std::vector<double>& px, std::vector<double>& py) {
  px = {0, w, w, 0}, py = {0, 0, h, h};
  std::vector<double> qx, qy;
  const double tol = 1e-12 * std::max(w, h);
  for (int j : nb) {
    const double dX = X[j] - X[i], dY = Y[j] - Y[i];
    const double c = 0.5 * ((X[i] + X[j]) * dX + (Y[i] + Y[j]) * dY);
    double nx, ny;
    T.transpose(dX, dY, nx, ny);
    qx.clear(), qy.clear();
    const std::size_t m = px.size();
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t l = (k + 1) % m;
      const double fk = nx * px[k] + ny * py[k] - c, fl = nx * px[l] + ny * py[l] - c;
      if (fk <= 0) qx.push_back(px[k]), qy.push_back(py[k]);
      if ((fk < 0 && fl > 0) || (fk > 0 && fl < 0)) {
        const double t = fk / (fk - fl);
        qx.push_back(px[k] + t * (px[l] - px[k])), qy.push_back(py[k] + t * (py[l] - py[k]));
      }
    }
    // Near-degenerate bisectors (four co-circular seeds of a grid) cut slivers of ~1e-16 m:
    // merge vertices closer than tol so no edge is a rounding artefact.
    px.clear(), py.clear();
    for (std::size_t k = 0; k < qx.size(); ++k) {
      if (!px.empty() && std::fabs(qx[k] - px.back()) <= tol && std::fabs(qy[k] - py.back()) <= tol)
        continue;
      px.push_back(qx[k]), py.push_back(qy[k]);
    }
    while (px.size() > 1 && std::fabs(px.back() - px[0]) <= tol && std::fabs(py.back() - py[0]) <= tol)
      px.pop_back(), py.pop_back();
  }
}

// Seeds for a target stretched-space cell size h: a grid over the bounding box of the
// stretched rectangle, jittered periodically (see GrainSpec::heterogeneity), mapped back and
// kept where inside the specimen. Drawn from a fresh generator so the result is a function
// of (spec, h) alone.
void place_seeds(const GrainSpec& s, const Stretch& T, double w, double h, double cell,
                 Microstructure& g) {
  double bx0 = 0, by0 = 0, bx1 = 0, by1 = 0;
  const double cx[4] = {0, w, 0, w}, cy[4] = {0, 0, h, h};
  for (int k = 0; k < 4; ++k) {
    double X, Y;
    T.map(cx[k], cy[k], X, Y);
    bx0 = std::min(bx0, X), bx1 = std::max(bx1, X), by0 = std::min(by0, Y), by1 = std::max(by1, Y);
  }
  const double Bx = bx1 - bx0, By = by1 - by0;
  // The count across the box's short side first, then the count along its long side that
  // makes the cell area closest to cell²: the grid's cell size then follows the target in
  // steps of ~1/(cells along the long side), not of ~1/(cells across).
  const bool wide = Bx >= By;
  const double Bs = wide ? By : Bx, Bl = wide ? Bx : By;
  const long ns = std::max(1L, std::lround(Bs / cell));
  const long nl = std::max(1L, std::lround(Bl * (Bs / ns) / (cell * cell)));
  const long nx = wide ? nl : ns, ny = wide ? ns : nl;
  const double hx = Bx / nx, hy = By / ny;
  const double het = s.heterogeneity;
  const double cells = het >= 1 ? std::numeric_limits<double>::infinity() : 0.5 * het / (1 - het);
  const double ax = std::min(Bx, cells * hx), ay = std::min(By, cells * hy);
  std::mt19937_64 rng(s.seed);
  const double tol = 1e-12 * std::max(w, h);
  g.seed_x.clear(), g.seed_y.clear();
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i) {
      const double u = uniform(rng), v = uniform(rng);
      // With the width capped at the box, the periodic wrap makes a uniform point exactly.
      double X = (i + 0.5) * hx + (u - 0.5) * ax, Y = (j + 0.5) * hy + (v - 0.5) * ay;
      X = std::fmod(X, Bx), Y = std::fmod(Y, By);
      if (X < 0) X += Bx;
      if (Y < 0) Y += By;
      double x, y;
      T.unmap(bx0 + X, by0 + Y, x, y);
      if (x < -tol || x > w + tol || y < -tol || y > h + tol) continue;
      g.seed_x.push_back(std::min(std::max(x, 0.0), w)), g.seed_y.push_back(std::min(std::max(y, 0.0), h));
    }
  // Coincident seeds (probability ~1e-30) would share one cell: keep the first.
  std::vector<std::size_t> order(g.seed_x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_pair(g.seed_x[a], g.seed_y[a]) < std::make_pair(g.seed_x[b], g.seed_y[b]);
  });
  std::vector<char> drop(order.size(), 0);
  for (std::size_t k = 1; k < order.size(); ++k)
    if (g.seed_x[order[k]] == g.seed_x[order[k - 1]] && g.seed_y[order[k]] == g.seed_y[order[k - 1]])
      drop[std::max(order[k], order[k - 1])] = 1;
  std::size_t k = 0;
  for (std::size_t i = 0; i < drop.size(); ++i)
    if (!drop[i]) g.seed_x[k] = g.seed_x[i], g.seed_y[k] = g.seed_y[i], ++k;
  g.seed_x.resize(k), g.seed_y.resize(k);
}

void build_cells(const Stretch& T, double w, double h, Microstructure& g) {
  const std::size_t n = g.seed_x.size();
  std::vector<double> X, Y;
  stretched_seeds(g, T, X, Y);
  std::vector<std::vector<int>> nb(n);
  if (n > 1) nb = neighbours(triangulate(X, Y), n);
  g.poly_x.assign(n, {}), g.poly_y.assign(n, {}), g.grain_area.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    clip_cell(static_cast<int>(i), nb[i], X, Y, T, w, h, g.poly_x[i], g.poly_y[i]);
    g.grain_area[i] = polygon_area(g.poly_x[i], g.poly_y[i]);
  }
}

double mean_ecd(const Microstructure& g) {
  double s = 0;
  for (double a : g.grain_area) s += std::sqrt(4 * std::max(a, 0.0) / kPi);
  return s / g.grain_area.size();
}

// Random order, each grain to the mineral with the largest remaining area deficit, then
// moves and swaps between the most over- and under-filled minerals while the worst error
// falls. The random order keeps the minerals spatially random.
void assign_minerals(const GrainSpec& s, Microstructure& g) {
  const std::size_t n = g.grain_area.size(), nm = s.fractions.size();
  const double total = std::accumulate(g.grain_area.begin(), g.grain_area.end(), 0.0);
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937_64 rng(static_cast<std::uint64_t>(s.seed) ^ 0x9E3779B97F4A7C15ULL);
  for (std::size_t i = n; i > 1; --i)  // Fisher–Yates with our own portable draw
    std::swap(perm[i - 1], perm[std::min(i - 1, static_cast<std::size_t>(uniform(rng) * i))]);
  std::vector<double> err(nm);  // assigned − target area
  for (std::size_t m = 0; m < nm; ++m) err[m] = -s.fractions[m] * total;
  g.grain_mineral.assign(n, 0);
  for (std::size_t i : perm) {
    const std::size_t m = std::min_element(err.begin(), err.end()) - err.begin();
    g.grain_mineral[i] = static_cast<int>(m);
    err[m] += g.grain_area[i];
  }
  auto worst = [&](const std::vector<double>& e) {
    double w = 0;
    for (double v : e) w = std::max(w, std::fabs(v));
    return w;
  };
  for (int iter = 0; iter < 1000 && nm > 1; ++iter) {
    const double now = worst(err);
    if (now <= 1e-4 * total) break;
    const int p = std::max_element(err.begin(), err.end()) - err.begin();
    const int q = std::min_element(err.begin(), err.end()) - err.begin();
    std::vector<std::size_t> in_p, in_q;
    for (std::size_t i = 0; i < n; ++i) {
      if (g.grain_mineral[i] == p) in_p.push_back(i);
      if (g.grain_mineral[i] == q) in_q.push_back(i);
    }
    std::sort(in_q.begin(), in_q.end(), [&](std::size_t a, std::size_t b) {
      return g.grain_area[a] < g.grain_area[b] || (g.grain_area[a] == g.grain_area[b] && a < b);
    });
    // Moving area d from p to q: the best d is half the gap; others' errors stay.
    double others = 0;
    for (std::size_t m = 0; m < nm; ++m)
      if (static_cast<int>(m) != p && static_cast<int>(m) != q) others = std::max(others, std::fabs(err[m]));
    auto score = [&](double d) {
      return std::max({others, std::fabs(err[p] - d), std::fabs(err[q] + d)});
    };
    double best = now;
    std::size_t bg = n, bh = n;  // bh == n: a move, else a swap
    const double half = 0.5 * (err[p] - err[q]);
    for (std::size_t gi : in_p) {
      const double ag = g.grain_area[gi];
      if (score(ag) < best) best = score(ag), bg = gi, bh = n;
      const double want = ag - half;  // area of q's grain that makes d = half
      auto it = std::lower_bound(in_q.begin(), in_q.end(), want,
                                 [&](std::size_t a, double v) { return g.grain_area[a] < v; });
      for (auto c = it == in_q.begin() ? it : it - 1; c != in_q.end() && c <= it; ++c) {
        const double d = ag - g.grain_area[*c];
        if (score(d) < best) best = score(d), bg = gi, bh = *c;
      }
    }
    if (bg == n || best >= now * (1 - 1e-12)) break;
    const double d = g.grain_area[bg] - (bh == n ? 0.0 : g.grain_area[bh]);
    g.grain_mineral[bg] = q;
    if (bh != n) g.grain_mineral[bh] = p;
    err[p] -= d, err[q] += d;
  }
}

}  // namespace

Microstructure generate_grains(const GrainSpec& spec, double width, double height) {
  check_spec(spec, width, height);
  const Stretch T(spec);
  // A grid cell of size h has ECD sqrt(4/π)·h; random Voronoi cells and clipped boundary
  // cells come out smaller on average, so measure and rescale h (the ECD scales with it).
  double cell = spec.mean_size * std::sqrt(kPi / 4);
  Microstructure best, g;
  double best_err = std::numeric_limits<double>::infinity();
  for (int iter = 0; iter < 12; ++iter) {
    place_seeds(spec, T, width, height, cell, g);
    build_cells(T, width, height, g);
    const double d = mean_ecd(g), err = std::fabs(d / spec.mean_size - 1);
    if (err < best_err) best_err = err, best = g;
    if (err <= 0.01) break;  // the grid's own steps are ~0.7 %: half of the allowed ±2 %
    // From iteration 4 on, a damped step: a different grain count also redraws the pattern,
    // whose own scatter (~1/sqrt(N)) would otherwise make the full step oscillate.
    cell *= std::pow(spec.mean_size / d, iter < 4 ? 1.0 : 0.5);
  }
  assign_minerals(spec, best);
  return best;
}

std::vector<int> grain_of_points(const Microstructure& g, const GrainSpec& spec,
                                 const std::vector<double>& x, const std::vector<double>& y) {
  check_geometry(spec);
  if (x.size() != y.size())
    bad("grain_of_points: x has " + str(x.size()) + " points, y " + str(y.size()));
  const std::size_t n = g.seed_x.size();
  if (n == 0 || g.seed_y.size() != n) bad("grain_of_points: the microstructure has no seeds");
  std::vector<int> out(x.size(), 0);
  if (n == 1) return out;
  const Stretch T(spec);
  std::vector<double> X, Y;
  stretched_seeds(g, T, X, Y);
  const Delaunay dt = triangulate(X, Y);
  const std::vector<std::vector<int>> nb = neighbours(dt, n);
  Delaunay::Face_handle hint;
  std::vector<int> ties;
  for (std::size_t p = 0; p < x.size(); ++p) {
    double PX, PY;
    T.map(x[p], y[p], PX, PY);
    auto d2 = [&](int i) { return (X[i] - PX) * (X[i] - PX) + (Y[i] - PY) * (Y[i] - PY); };
    const auto v = dt.nearest_vertex(K::Point_2(PX, PY), hint);
    hint = v->face();
    // CGAL decides with exact predicates; descend on our rounded distances so near-ties
    // resolve the same way every caller computes them (a non-nearest Delaunay vertex
    // always has a nearer neighbour), then take the lowest index among exact ties: tied
    // seeds share a Voronoi vertex and are connected through each other.
    int best = v->info();
    for (bool moved = true; moved;) {
      moved = false;
      for (int j : nb[best])
        if (d2(j) < d2(best)) best = j, moved = true;
    }
    const double dmin = d2(best);
    ties.assign(1, best);
    for (std::size_t k = 0; k < ties.size(); ++k)
      for (int j : nb[ties[k]])
        if (d2(j) == dmin && std::find(ties.begin(), ties.end(), j) == ties.end()) ties.push_back(j);
    out[p] = *std::min_element(ties.begin(), ties.end());
  }
  return out;
}

void boundary_normal(const Microstructure& g, const GrainSpec& spec, int a, int b, double& nx,
                     double& ny) {
  check_geometry(spec);
  const int n = static_cast<int>(g.seed_x.size());
  if (a < 0 || a >= n || b < 0 || b >= n || a == b)
    bad("boundary_normal: grains " + str(a) + ", " + str(b) + " (of " + str(n) + ") are not a pair");
  const Stretch T(spec);
  double ax, ay, bx, by;
  T.map(g.seed_x[a], g.seed_y[a], ax, ay);
  T.map(g.seed_x[b], g.seed_y[b], bx, by);
  T.transpose(bx - ax, by - ay, nx, ny);
  const double l = std::hypot(nx, ny);
  nx /= l, ny /= l;
}

}  // namespace gbdvib
