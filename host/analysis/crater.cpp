// The crater's area, depth and shape (host/analysis/crater.hpp).
#include "host/analysis/crater.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace gbdvib {

Crater measure_crater(const HostModel& m, const StateSnapshot& st, double nx, double ny, double face, double tol,
                      double cell_size) {
  Crater k;
  const std::size_t nn = m.num_nodes();
  std::vector<char> past(nn, 0);
  for (std::size_t n = 0; n < nn; ++n) {
    if (!(m.mass[n] > 0) || !(st.x[n] * nx + st.y[n] * ny > face + tol)) continue;
    past[n] = 1;
    k.depth = std::max(k.depth, face - (m.x[n] * nx + m.y[n] * ny));
  }
  // The crater's cells, and their nodes (each once) for the shape.
  std::vector<char> in_crater(nn, 0);
  for (const CellBlockHost* b : m.blocks())
    for (std::size_t c = 0; c < b->ncell; ++c) {
      const int* nd = &b->nodes[c * b->N];
      bool all = true;
      for (int a = 0; a < b->N && all; ++a) all = past[nd[a]] != 0;
      if (!all) continue;
      k.area += b->volume.empty() ? 0.0 : b->volume[c];
      for (int a = 0; a < b->N; ++a) in_crater[nd[a]] = 1;
    }
  if (!(k.area > 0)) return k;
  const double tx = -ny, ty = nx;
  double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo, deepest = 0.0;
  for (std::size_t n = 0; n < nn; ++n) {
    if (!in_crater[n]) continue;
    const double t = m.x[n] * tx + m.y[n] * ty;
    t_lo = std::min(t_lo, t);
    t_hi = std::max(t_hi, t);
    deepest = std::max(deepest, face - (m.x[n] * nx + m.y[n] * ny));
  }
  k.height = t_hi - t_lo;
  k.cell_depth = deepest;
  if (k.height > 0 && deepest > 0) k.fill = k.area / (deepest * k.height);
  double t_sum = 0.0;
  int count = 0;
  for (std::size_t n = 0; n < nn; ++n) {
    if (!in_crater[n] || face - (m.x[n] * nx + m.y[n] * ny) < deepest - cell_size) continue;
    t_sum += m.x[n] * tx + m.y[n] * ty;
    ++count;
  }
  if (k.height > 0 && count > 0) k.apex_fraction = (t_sum / count - t_lo) / k.height;
  return k;
}

}  // namespace gbdvib
