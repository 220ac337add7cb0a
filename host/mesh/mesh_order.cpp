// Hilbert-curve renumbering of a mesh. Nodes and cell centroids are placed on one curve over
// the nodes' bounding square, so cell k's nodes get numbers near each other and near those
// of cells k-1 and k+1: gathers in the force loops then hit the same cache lines.
#include "host/mesh/mesh_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace gbdvib {
namespace {

constexpr int kBits = 32;  // curve resolution per axis: 2^-32 of the extent, ties are rare

// Position along the Hilbert curve of cell (qx, qy) of a 2^kBits square grid
// (the classic xy2d walk: one quadrant per level, rotating the frame as the curve does).
std::uint64_t hilbert_d(std::uint64_t qx, std::uint64_t qy) {
  const std::uint64_t n = std::uint64_t{1} << kBits;
  std::uint64_t d = 0;
  for (std::uint64_t s = n >> 1; s > 0; s >>= 1) {
    const std::uint64_t rx = (qx & s) ? 1 : 0;
    const std::uint64_t ry = (qy & s) ? 1 : 0;
    d += s * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        qx = n - 1 - qx;
        qy = n - 1 - qy;
      }
      std::swap(qx, qy);
    }
  }
  return d;
}

struct Square {
  double x0 = 0, y0 = 0, scale = 0;  // grid cell = (v - v0) * scale
};

// Bounding square of the points: one scale for both axes, so the curve is not stretched.
Square bounding_square(const std::vector<double>& x, const std::vector<double>& y) {
  Square sq;
  if (x.empty()) return sq;
  const auto [xlo, xhi] = std::minmax_element(x.begin(), x.end());
  const auto [ylo, yhi] = std::minmax_element(y.begin(), y.end());
  sq.x0 = *xlo;
  sq.y0 = *ylo;
  const double extent = std::max(*xhi - *xlo, *yhi - *ylo);
  const double cells = static_cast<double>((std::uint64_t{1} << kBits) - 1);
  sq.scale = extent > 0 ? cells / extent : 0.0;
  return sq;
}

std::uint64_t quantize(double v, double v0, double scale) {
  const double q = (v - v0) * scale;
  const double top = static_cast<double>((std::uint64_t{1} << kBits) - 1);
  if (!(q > 0)) return 0;  // also NaN
  return q >= top ? (std::uint64_t{1} << kBits) - 1 : static_cast<std::uint64_t>(q);
}

// Indices sorted by curve position; ties by index, so the order is fully determined.
std::vector<int> order_in(const Square& sq, const std::vector<double>& x,
                          const std::vector<double>& y) {
  std::vector<std::pair<std::uint64_t, int>> key(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    key[i] = {hilbert_d(quantize(x[i], sq.x0, sq.scale), quantize(y[i], sq.y0, sq.scale)),
              static_cast<int>(i)};
  std::sort(key.begin(), key.end());
  std::vector<int> order(key.size());
  for (std::size_t k = 0; k < key.size(); ++k) order[k] = key[k].second;
  return order;
}

// Sorts a list of n-node cells by the curve position of their centroids.
void sort_cells(std::vector<int>& cells, int n, const Mesh& m, const Square& sq) {
  const std::size_t nc = cells.size() / static_cast<std::size_t>(n);
  std::vector<double> cx(nc), cy(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    double sx = 0, sy = 0;
    for (int j = 0; j < n; ++j) {
      sx += m.x[cells[c * n + j]];
      sy += m.y[cells[c * n + j]];
    }
    cx[c] = sx / n;
    cy[c] = sy / n;
  }
  const std::vector<int> order = order_in(sq, cx, cy);
  std::vector<int> sorted(cells.size());
  for (std::size_t k = 0; k < nc; ++k)
    std::copy_n(cells.begin() + static_cast<std::ptrdiff_t>(order[k]) * n, n,
                sorted.begin() + static_cast<std::ptrdiff_t>(k) * n);
  cells.swap(sorted);
}

}  // namespace

std::vector<int> hilbert_order(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("hilbert_order: x and y differ in length");
  return order_in(bounding_square(x, y), x, y);
}

void reorder_for_locality(Mesh& m) {
  const Square sq = bounding_square(m.x, m.y);
  const std::vector<int> order = order_in(sq, m.x, m.y);
  std::vector<int> new_id(order.size());
  std::vector<double> x(order.size()), y(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    new_id[order[k]] = static_cast<int>(k);
    x[k] = m.x[order[k]];
    y[k] = m.y[order[k]];
  }
  m.x.swap(x);
  m.y.swap(y);
  for (int& v : m.tri) v = new_id[v];
  for (int& v : m.quad) v = new_id[v];
  // Centroids on the nodes' square: cells and nodes follow the same curve.
  sort_cells(m.tri, 3, m, sq);
  sort_cells(m.quad, 4, m, sq);
}

}  // namespace gbdvib
