// Boundary conditions of the lab tests. The bottom face is held in y and the top face moves in
// y at the platen velocity (down for compression, up for tension). Rough platens also hold both
// faces in x (end friction); smooth ones let them slide, with one bottom node held in x so that
// the specimen cannot drift sideways. Confined compression adds a pressure on the left and
// right faces; the SFUT holds both lateral faces in x until the right one is released.
#include "host/run/protocol.hpp"

#include "common/held_bits.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace gbdvib {
namespace {

// Tributary length of each node of a straight face (nodes sorted along it, `along` their
// coordinate along the face): half of each neighbouring boundary edge. The face's lengths sum to
// its length exactly.
std::vector<double> tributary(const std::vector<double>& along, const std::vector<int>& face) {
  std::vector<double> w(face.size(), 0.0);
  for (std::size_t k = 0; k + 1 < face.size(); ++k) {
    const double d = std::abs(along[face[k + 1]] - along[face[k]]);
    w[k] += 0.5 * d;
    w[k + 1] += 0.5 * d;
  }
  return w;
}

}  // namespace

Constraints make_platens(const Mesh& mesh, const CaseSpec& cs) {
  Constraints bc;
  double ymin = mesh.y.empty() ? 0.0 : mesh.y[0], ymax = ymin, xmin = mesh.x.empty() ? 0.0 : mesh.x[0], xmax = xmin;
  for (std::size_t n = 0; n < mesh.num_nodes(); ++n) {
    ymin = std::min(ymin, mesh.y[n]);
    ymax = std::max(ymax, mesh.y[n]);
    xmin = std::min(xmin, mesh.x[n]);
    xmax = std::max(xmax, mesh.x[n]);
  }
  const double tol = 1e-6 * std::max(ymax - ymin, xmax - xmin);
  const bool tension = cs.test == TestKind::direct_tension;
  bc.top_velocity = tension ? cs.platen_velocity : -cs.platen_velocity;
  bc.stress_sign = tension ? -1 : 1;
  bc.loaded_width = xmax - xmin;
  const bool rough = cs.platens == Platens::rough;
  const bool sfut = cs.test == TestKind::sfut;
  int anchor = -1;  // smooth platens: the bottom node nearest the middle, held in x
  double best = 0.0;
  for (std::size_t n = 0; n < mesh.num_nodes(); ++n) {
    const bool top = mesh.y[n] >= ymax - tol, bottom = mesh.y[n] <= ymin + tol;
    if (top) bc.top.push_back(int(n));
    if (bottom) {
      bc.bottom.push_back(int(n));
      const double d = std::abs(mesh.x[n] - 0.5 * (xmin + xmax));
      if (anchor < 0 || d < best) {
        anchor = int(n);
        best = d;
      }
    }
    if (mesh.x[n] <= xmin + tol) bc.left.push_back(int(n));
    if (mesh.x[n] >= xmax - tol) bc.right.push_back(int(n));
  }
  if (bc.top.empty() || bc.bottom.empty())
    throw std::runtime_error("platens: the mesh has no nodes on its top or bottom face");
  if ((sfut || cs.test == TestKind::confined_compression) && (bc.left.size() < 2 || bc.right.size() < 2))
    throw std::runtime_error("lateral faces: the mesh has fewer than 2 nodes on its left or right face");
  const auto by_y = [&](int a, int b) { return mesh.y[a] < mesh.y[b] || (mesh.y[a] == mesh.y[b] && a < b); };
  std::sort(bc.left.begin(), bc.left.end(), by_y);
  std::sort(bc.right.begin(), bc.right.end(), by_y);

  // Held components per node, in ascending node order: platens first, the SFUT's lateral faces
  // on top of them.
  std::map<int, std::uint8_t> platen, held;
  std::map<int, double> vy;
  for (int n : bc.bottom) platen[n] |= rough || n == anchor ? 3 : 2;
  for (int n : bc.top) {
    platen[n] |= rough ? 3 : 2;
    vy[n] = bc.top_velocity;
  }
  held = platen;
  if (sfut) {
    // The lateral faces hold x; smooth platens need no anchor then.
    for (int n : bc.left) held[n] |= 1;
    for (int n : bc.right) held[n] |= 1;
  }
  for (const auto& [n, m] : held) {
    bc.held.push_back(n);
    bc.mask.push_back(m);
    bc.platen_mask.push_back(platen.count(n) ? platen.at(n) : 0);
    bc.vx.push_back(0.0);
    bc.vy.push_back(vy.count(n) ? vy.at(n) : 0.0);
  }

  if (cs.test == TestKind::confined_compression && cs.confining_pressure > 0.0) {
    const std::vector<double> wl = tributary(mesh.y, bc.left), wr = tributary(mesh.y, bc.right);
    for (std::size_t k = 0; k < bc.left.size(); ++k) {
      bc.load_nodes.push_back(bc.left[k]);
      bc.load_fx.push_back(cs.confining_pressure * wl[k]);
      bc.load_fy.push_back(0.0);
    }
    for (std::size_t k = 0; k < bc.right.size(); ++k) {
      bc.load_nodes.push_back(bc.right[k]);
      bc.load_fx.push_back(-cs.confining_pressure * wr[k]);
      bc.load_fy.push_back(0.0);
    }
    if (cs.confining_stage == ConfiningStage::hydrostatic) {
      // The top face under the same pressure, pointing down, and free of the platen in y while
      // the pressure is ramped and held; the bottom platen's reaction carries it. Once the platen
      // starts it holds the top face where the pressure left it (the load is then the platen's).
      std::vector<int> top = bc.top;
      std::sort(top.begin(), top.end(), [&](int a, int b) { return mesh.x[a] < mesh.x[b] || (mesh.x[a] == mesh.x[b] && a < b); });
      const std::vector<double> wt = tributary(mesh.x, top);
      for (std::size_t k = 0; k < top.size(); ++k) {
        bc.load_nodes.push_back(top[k]);
        bc.load_fx.push_back(0.0);
        bc.load_fy.push_back(-cs.confining_pressure * wt[k]);
      }
      const std::set<int> on_top(top.begin(), top.end());
      bc.confining_mask = bc.mask;
      for (std::size_t k = 0; k < bc.held.size(); ++k)
        if (on_top.count(bc.held[k])) bc.confining_mask[k] = std::uint8_t(bc.mask[k] & ~held_bits::y);
    }
  }
  return bc;
}

std::vector<std::uint8_t> held_masks_after_release(const Constraints& bc) {
  std::vector<std::uint8_t> m = bc.mask;
  const std::set<int> right(bc.right.begin(), bc.right.end());
  for (std::size_t k = 0; k < bc.held.size(); ++k)
    if (right.count(bc.held[k])) m[k] = bc.platen_mask[k];
  return m;
}

std::vector<std::uint8_t> held_masks_with_retreating_wall(const Constraints& bc) {
  std::vector<std::uint8_t> m = held_masks_after_release(bc);
  for (std::size_t k = 0; k < bc.held.size(); ++k)
    if ((bc.mask[k] & held_bits::x) && !(m[k] & held_bits::x)) m[k] = std::uint8_t(m[k] | held_bits::x | held_bits::x_wall);
  return m;
}

double ramp_scale(const CaseSpec& cs, double t) {
  if (cs.ramp_time <= 0.0 || t >= cs.ramp_time) return 1.0;
  return std::max(0.0, t / cs.ramp_time);
}

}  // namespace gbdvib
