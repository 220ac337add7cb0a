// The colour modes of the failure picture and the per-cell values behind the scalar ones.
#include "host/pictures/picture_fields.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "host/io/snapshots.hpp"  // cell_damage: the damage the snapshot file holds, computed once

namespace gbdvib {
namespace {

constexpr ColourBy all_modes[] = {ColourBy::mineral, ColourBy::damage, ColourBy::displacement, ColourBy::velocity,
                                  ColourBy::fragment};

// Per cell the mean over its nodes of g(node).
template <class G>
std::vector<double> node_mean(const HostModel& m, G&& g) {
  std::vector<double> v;
  v.reserve(m.num_cells());
  for (const CellBlockHost* b : m.blocks())
    for (std::size_t c = 0; c < b->ncell; ++c) {
      double s = 0;
      for (int a = 0; a < b->N; ++a) s += g(b->nodes[c * b->N + a]);
      v.push_back(s / b->N);
    }
  return v;
}

}  // namespace

const char* colour_by_name(ColourBy c) {
  switch (c) {
    case ColourBy::mineral: return "mineral";
    case ColourBy::damage: return "damage";
    case ColourBy::displacement: return "displacement";
    case ColourBy::velocity: return "velocity";
    default: return "fragment";
  }
}

ColourBy parse_colour_by(const std::string& value, const std::string& option) {
  std::string allowed;
  for (ColourBy c : all_modes) {
    if (value == colour_by_name(c)) return c;
    allowed += std::string(allowed.empty() ? "" : ", ") + colour_by_name(c);
  }
  throw std::invalid_argument(option + " " + value + ": unknown colour mode; one of " + allowed);
}

std::string scalar_title(ColourBy c) {
  switch (c) {
    case ColourBy::damage: return "damage (ruptured fraction)";
    case ColourBy::displacement: return "displacement (mm)";
    case ColourBy::velocity: return "speed (m/s)";
    default: throw std::invalid_argument(std::string("scalar_title: ") + colour_by_name(c) + " is not a scale");
  }
}

double scalar_display_factor(ColourBy c) { return c == ColourBy::displacement ? 1e3 : 1.0; }

std::vector<double> cell_values(const HostModel& m, const StateSnapshot& st, ColourBy c) {
  const std::size_t nn = m.num_nodes();
  if (st.x.size() != nn || st.y.size() != nn)
    throw std::invalid_argument("cell_values: a state of " + std::to_string(st.x.size()) + " nodes for a model of " +
                                std::to_string(nn));
  switch (c) {
    case ColourBy::damage: return cell_damage(m, st.rupture_mask);
    case ColourBy::displacement:
      return node_mean(m, [&](int n) { return std::hypot(st.x[n] - m.x[n], st.y[n] - m.y[n]); });
    case ColourBy::velocity:
      if (st.vx.size() != nn || st.vy.size() != nn)
        throw std::invalid_argument("cell_values: the state holds no velocities for the model's " +
                                    std::to_string(nn) + " nodes");
      return node_mean(m, [&](int n) { return std::hypot(st.vx[n], st.vy[n]); });
    default:
      throw std::invalid_argument(std::string("cell_values: ") + colour_by_name(c) + " is not a value per cell");
  }
}

double scale_top(ColourBy c, const std::vector<double>& values) {
  if (c == ColourBy::damage) return 1.0;
  double top = 0;
  for (double v : values)
    if (std::isfinite(v)) top = std::max(top, v);
  return top > 0 ? top : 1e-30;
}

std::array<double, 3> scale_colour(double t) {
  // viridis at five stops, linearly between them: ordered in lightness, readable in grey
  static const std::array<double, 3> stop[] = {
      {0.267, 0.005, 0.329}, {0.231, 0.322, 0.545}, {0.129, 0.569, 0.549}, {0.369, 0.788, 0.384}, {0.993, 0.906, 0.144}};
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  const double s = 4 * t;
  const int i = std::min(3, int(s));
  const double f = s - i;
  return {stop[i][0] + f * (stop[i + 1][0] - stop[i][0]), stop[i][1] + f * (stop[i + 1][1] - stop[i][1]),
          stop[i][2] + f * (stop[i + 1][2] - stop[i][2])};
}

}  // namespace gbdvib
