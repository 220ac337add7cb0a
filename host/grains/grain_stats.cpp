// Grain statistics from the clipped polygons alone (no seeds, no spec), so they measure what
// the mesh will actually see.
#include "host/grains/grain_stats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace gbdvib {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Axial angle (degrees) folded into [0,180).
double axial(double deg) {
  deg = std::fmod(deg, 180.0);
  if (deg < 0) deg += 180.0;
  return deg >= 180.0 ? 0.0 : deg;
}

// Area and central second moments ∫x'², ∫y'², ∫x'y' of a simple polygon, computed about its
// first vertex (not the origin) to keep the cancellation small for mm grains at 0.1 m.
void moments(const std::vector<double>& px, const std::vector<double>& py, double& area,
             double& cxx, double& cyy, double& cxy) {
  const std::size_t n = px.size();
  double a = 0, sx = 0, sy = 0, ixx = 0, iyy = 0, ixy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double x0 = px[i] - px[0], y0 = py[i] - py[0], x1 = px[j] - px[0], y1 = py[j] - py[0];
    const double cr = x0 * y1 - x1 * y0;
    a += cr;
    sx += (x0 + x1) * cr, sy += (y0 + y1) * cr;
    ixx += (x0 * x0 + x0 * x1 + x1 * x1) * cr;
    iyy += (y0 * y0 + y0 * y1 + y1 * y1) * cr;
    ixy += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cr;
  }
  area = 0.5 * a;
  const double cx = sx / (3 * a), cy = sy / (3 * a);  // centroid relative to vertex 0
  cxx = ixx / 12 - area * cx * cx;
  cyy = iyy / 12 - area * cy * cy;
  cxy = ixy / 24 - area * cx * cy;
}

}  // namespace

GrainStats grain_statistics(const Microstructure& g, int num_minerals, double width, double height) {
  if (num_minerals < 1) throw std::invalid_argument("grain_statistics: num_minerals = " +
                                                    std::to_string(num_minerals) + " must be >= 1");
  GrainStats s;
  const std::size_t n = g.poly_x.size();
  s.grains = static_cast<int>(n);
  s.fractions.assign(num_minerals, 0.0);
  s.orientation_hist.assign(18, 0.0);
  const double tol = 1e-9 * std::max(width, height);
  auto on_side = [&](double x, double y) {
    return x <= tol || x >= width - tol || y <= tol || y >= height - tol;
  };
  double total = 0, ecd = 0, aspect = 0, c2 = 0, s2 = 0;
  std::vector<double> axes;
  for (std::size_t i = 0; i < n; ++i) {
    const auto &px = g.poly_x[i], &py = g.poly_y[i];
    double area, cxx, cyy, cxy;
    moments(px, py, area, cxx, cyy, cxy);
    total += area;
    ecd += std::sqrt(4 * std::max(area, 0.0) / kPi);
    const int m = i < g.grain_mineral.size() ? g.grain_mineral[i] : -1;
    if (m >= 0 && m < num_minerals) s.fractions[m] += area;
    bool touches = false;
    for (std::size_t k = 0; k < px.size(); ++k) {
      const std::size_t l = (k + 1) % px.size();
      touches = touches || on_side(px[k], py[k]);
      // An edge lies on a side when both ends are on that same side.
      const bool side = (px[k] <= tol && px[l] <= tol) || (py[k] <= tol && py[l] <= tol) ||
                        (px[k] >= width - tol && px[l] >= width - tol) ||
                        (py[k] >= height - tol && py[l] >= height - tol);
      if (side) continue;
      // Each internal edge belongs to two grains: half its length from each.
      const double len = 0.5 * std::hypot(px[l] - px[k], py[l] - py[k]);
      const double ang = axial(std::atan2(py[l] - py[k], px[l] - px[k]) * 180 / kPi);
      s.orientation_hist[std::min(17, static_cast<int>(ang / 10))] += len;
      s.boundary_length += len;
    }
    if (touches || !(area > 0)) continue;
    const double mid = 0.5 * (cxx + cyy), r = std::hypot(0.5 * (cxx - cyy), cxy);
    aspect += std::sqrt((mid + r) / std::max(mid - r, 1e-300));
    const double th = 0.5 * std::atan2(2 * cxy, cxx - cyy);  // long axis (radians)
    axes.push_back(axial(th * 180 / kPi));
    c2 += std::cos(2 * th), s2 += std::sin(2 * th);
  }
  s.mean_size = n ? ecd / n : 0;
  if (total > 0)
    for (double& f : s.fractions) f /= total;
  if (s.boundary_length > 0)
    for (double& h : s.orientation_hist) h /= s.boundary_length;
  if (!axes.empty()) {
    s.mean_aspect = aspect / axes.size();
    // Axial mean: average the doubled angles as unit vectors, halve the result.
    s.mean_long_axis_deg = axial(0.5 * std::atan2(s2, c2) * 180 / kPi);
    double sq = 0;
    for (double a : axes) {
      double d = a - s.mean_long_axis_deg;
      d -= 180.0 * std::round(d / 180.0);  // axial difference in [-90, 90]
      sq += d * d;
    }
    s.long_axis_spread_deg = std::sqrt(sq / axes.size());
  }
  return s;
}

}  // namespace gbdvib
