#include "host/analysis/failure_band.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/cell_layout.hpp"

namespace gbdvib {

std::vector<CrackPoint> crack_points(const HostModel& m, const std::vector<std::uint32_t>& masks) {
  if (masks.size() != m.num_cells())
    throw std::invalid_argument("failure band: " + std::to_string(masks.size()) + " rupture masks for " +
                                std::to_string(m.num_cells()) + " cells");
  std::vector<CrackPoint> p;
  std::size_t offset = 0;
  for (const CellBlockHost* b : m.blocks()) {
    const int N = b->N, nb = b->bonds_per_cell();
    for (std::size_t c = 0; c < b->ncell; ++c) {
      const std::uint32_t mask = masks[offset + c];
      if (!(mask & rupture_mask::rupture_bits)) continue;
      const int* nd = &b->nodes[c * std::size_t(N)];
      for (int k = 0; k < nb; ++k)
        if (mask & rupture_mask::bond_bit(k)) {
          const auto i = std::size_t(nd[bond_end_i(N, k)]), j = std::size_t(nd[bond_end_j(N, k)]);
          p.push_back({0.5 * (m.x[i] + m.x[j]), 0.5 * (m.y[i] + m.y[j])});
        }
      const int angles = popcount(cell_cracks(mask, 0u, nb).intra_shear);  // angles ruptured by ε_θ
      if (angles == 0) continue;
      double cx = 0, cy = 0;
      for (int a = 0; a < N; ++a) {
        cx += m.x[std::size_t(nd[a])];
        cy += m.y[std::size_t(nd[a])];
      }
      for (int a = 0; a < angles; ++a) p.push_back({cx / N, cy / N});
    }
    offset += b->ncell;
  }
  return p;
}

bool chord(const Box& box, double nx, double ny, double d, double& ax, double& ay, double& bx, double& by) {
  // the line q = d n + s t, t = (−n_y, n_x), clipped to the box by s
  const double tx = -ny, ty = nx;
  const double px = d * nx, py = d * ny;
  double lo = -1e300, hi = 1e300;
  const auto clip = [&](double p0, double t, double a, double b) {
    if (std::abs(t) < 1e-15) return p0 >= a && p0 <= b;
    double s0 = (a - p0) / t, s1 = (b - p0) / t;
    if (s0 > s1) std::swap(s0, s1);
    lo = std::max(lo, s0);
    hi = std::min(hi, s1);
    return true;
  };
  if (!clip(px, tx, box.x0, box.x1) || !clip(py, ty, box.y0, box.y1) || !(hi > lo)) return false;
  ax = px + lo * tx;
  ay = py + lo * ty;
  bx = px + hi * tx;
  by = py + hi * ty;
  return true;
}

namespace {

// The share of the box's area with n·q ≤ d: the distribution function of n·q for q uniform in
// the box, the sum of two uniform variables n_x x and n_y y (lengths p ≥ q): a ramp t²/2pq,
// a straight part (t − q/2)/p and the mirrored ramp. Exact, so the band's area share is too.
double area_below(const Box& box, double nx, double ny, double d) {
  const double a = std::min(nx * box.x0, nx * box.x1) + std::min(ny * box.y0, ny * box.y1);
  double p = std::abs(nx) * (box.x1 - box.x0), q = std::abs(ny) * (box.y1 - box.y0);
  if (p < q) std::swap(p, q);
  const double t = d - a;
  if (t <= 0) return 0.0;
  if (t >= p + q) return 1.0;
  if (q <= 0) return t / p;
  if (t <= q) return t * t / (2 * p * q);
  if (t <= p) return (t - 0.5 * q) / p;
  return 1.0 - (p + q - t) * (p + q - t) / (2 * p * q);
}

double area_between(const Box& box, double nx, double ny, double d0, double d1) {
  return area_below(box, nx, ny, d1) - area_below(box, nx, ny, d0);
}

struct Candidate {
  double deg = 0, centre = 0, excess = -1e300;
  std::size_t count = 0;
};

// The band at `deg` whose window [d_i, d_i + width] holds the most points beyond the number
// evenly spread damage would put there (n times its area share), centred on the midpoint of its
// first and last points (a line of points: on the line). d: scratch of n values.
Candidate best_at(const std::vector<CrackPoint>& points, const Box& box, double width, double deg, std::vector<double>& d) {
  const std::size_t n = points.size();
  const double th = deg * M_PI / 180.0, nx = -std::sin(th), ny = std::cos(th);
  for (std::size_t i = 0; i < n; ++i) d[i] = nx * points[i].x + ny * points[i].y;
  std::sort(d.begin(), d.end());
  Candidate c;
  c.deg = deg;
  for (std::size_t i = 0, j = 0; i < n; ++i) {
    if (j < i) j = i;
    while (j < n && d[j] <= d[i] + width) ++j;
    const double mid = 0.5 * (d[i] + d[j - 1]);
    const double excess = double(j - i) - double(n) * area_between(box, nx, ny, mid - 0.5 * width, mid + 0.5 * width);
    if (excess > c.excess) {
      c.excess = excess;
      c.count = j - i;
      c.centre = mid;
    }
  }
  return c;
}

}  // namespace

FailureBand find_failure_band(const std::vector<CrackPoint>& points, const Box& box, double width, double step_deg) {
  if (!(width > 0) || !std::isfinite(width))
    throw std::invalid_argument("failure band: the band width must be a positive number of metres");
  if (!(step_deg > 0) || !(step_deg <= 90))
    throw std::invalid_argument("failure band: the angle step must be in (0, 90] degrees");
  if (!(box.x1 > box.x0) || !(box.y1 > box.y0)) throw std::invalid_argument("failure band: the box is empty");
  FailureBand best;
  const std::size_t n = points.size();
  if (n == 0) return best;
  std::vector<double> d(n);
  const int steps = int(std::ceil(180.0 / step_deg - 1e-9));
  Candidate top;
  for (int k = 0; k < steps; ++k) {
    const Candidate c = best_at(points, box, width, k * step_deg, d);
    if (c.excess > top.excess) top = c;  // ties: the smaller angle
  }
  // The direction refined by the principal axis of the band's points (the scan finds a crack only
  // within about atan(width / its length), and leans to the shorter chord, whose area is less):
  // kept when the band along it holds at least as many points.
  {
    const double th = top.deg * M_PI / 180.0, nx = -std::sin(th), ny = std::cos(th);
    std::vector<CrackPoint> in;
    for (const CrackPoint& p : points)
      if (std::abs(nx * p.x + ny * p.y - top.centre) <= 0.5 * width) in.push_back(p);
    if (in.size() >= 3) {
      double cx = 0, cy = 0;
      for (const CrackPoint& p : in) cx += p.x, cy += p.y;
      cx /= double(in.size()), cy /= double(in.size());
      double xx = 0, xy = 0, yy = 0;
      for (const CrackPoint& p : in)
        xx += (p.x - cx) * (p.x - cx), xy += (p.x - cx) * (p.y - cy), yy += (p.y - cy) * (p.y - cy);
      double deg = 0.5 * std::atan2(2 * xy, xx - yy) * 180.0 / M_PI;  // the major axis
      if (deg < 0) deg += 180.0;
      if (deg >= 180.0) deg -= 180.0;
      const Candidate r = best_at(points, box, width, deg, d);
      if (r.count >= top.count) top = r;
    }
  }
  best.angle_deg = top.deg;
  best.offset = top.centre;
  best.cracks = top.count;
  best.share = double(best.cracks) / double(n);
  const double th = best.angle_deg * M_PI / 180.0, nx = -std::sin(th), ny = std::cos(th);
  const double mid = best.offset, lo = mid - 0.5 * width, hi = mid + 0.5 * width;
  best.area_fraction = area_between(box, nx, ny, lo, hi);
  // coverage: bins of one band width along the centre line's chord holding a point of the band
  double ax, ay, bx, by;
  if (chord(box, nx, ny, mid, ax, ay, bx, by)) {
    const double L = std::hypot(bx - ax, by - ay);
    const int bins = std::max(1, int(std::ceil(L / width)));
    std::vector<char> hit(std::size_t(bins), 0);
    const double tx = (bx - ax) / std::max(L, 1e-300), ty = (by - ay) / std::max(L, 1e-300);
    for (const CrackPoint& p : points) {
      const double dn = nx * p.x + ny * p.y;
      if (dn < lo || dn > hi) continue;
      const double s = (p.x - ax) * tx + (p.y - ay) * ty;
      const int b = std::clamp(int(std::floor(s / L * bins)), 0, bins - 1);
      hit[std::size_t(b)] = 1;
    }
    best.coverage = double(std::count(hit.begin(), hit.end(), 1)) / bins;
    // the height of its centre line's chord midpoint (a horizontal band: its height)
    best.height_fraction = (0.5 * (ay + by) - box.y0) / (box.y1 - box.y0);
  }
  return best;
}

Box specimen_box(const HostModel& m) {
  Box b;
  if (m.x.empty()) return b;
  b.x0 = *std::min_element(m.x.begin(), m.x.end());
  b.x1 = *std::max_element(m.x.begin(), m.x.end());
  b.y0 = *std::min_element(m.y.begin(), m.y.end());
  b.y1 = *std::max_element(m.y.begin(), m.y.end());
  return b;
}

double failure_band_width(const HostModel& m, const Box& box) {
  const double area = (box.x1 - box.x0) * (box.y1 - box.y0);
  const std::size_t grains = m.grain_mineral.size();
  if (grains > 1) return 2.0 * std::sqrt(4.0 * area / double(grains) / M_PI);
  return 0.1 * std::min(box.x1 - box.x0, box.y1 - box.y0);
}

}  // namespace gbdvib
