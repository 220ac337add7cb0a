// Fragments over intact bonds (union-find, O(cells)), the main body and the ejected fragments,
// the failure area and the crack classes of one state (host/fragments.hpp).
#include "fragments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "kernels/cell_forces.hpp"  // shear_bit0
#include "kernels/cell_topology.hpp"

namespace gbdvib {
namespace {

// Union-find whose root is always the lowest node id of its set: labels in order of the lowest
// node id then fall out of one ascending scan. Path halving keeps the trees flat; linking by
// the lower id instead of by rank still gives near-linear time on meshes, whose bonds join
// nodes of nearby ids.
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(std::size_t n) : parent(n) {
    for (std::size_t i = 0; i < n; ++i) parent[i] = int(i);
  }
  int find(int i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) parent[b] = a;
    else parent[a] = b;
  }
};

template <int N>
void unite_intact(const CellBlockHost& b, const std::uint32_t* mask, DisjointSets& ds) {
  using Topo = CellTopology<N>;
  for (std::size_t c = 0; c < b.ncell; ++c) {
    const int* nd = &b.nodes[c * N];
    for (int k = 0; k < Topo::NB; ++k)
      if (!(mask[c] & (1u << k))) ds.unite(nd[Topo::bi(k)], nd[Topo::bj(k)]);
  }
}

void check_masks(const HostModel& m, const std::vector<std::uint32_t>& broken) {
  if (broken.size() != m.num_cells())
    throw std::invalid_argument("fragments: " + std::to_string(broken.size()) + " rupture masks for a model of " +
                                std::to_string(m.num_cells()) + " cells");
}

}  // namespace

std::vector<int> fragment_labels(const HostModel& m, const std::vector<std::uint32_t>& broken) {
  check_masks(m, broken);
  DisjointSets ds(m.num_nodes());
  std::size_t offset = 0;
  for (const CellBlockHost* b : m.blocks()) {
    if (b->ncell > 0) {
      if (b->N == 3) unite_intact<3>(*b, broken.data() + offset, ds);
      else if (b->N == 4) unite_intact<4>(*b, broken.data() + offset, ds);
      else throw std::invalid_argument("fragments: a cell block of " + std::to_string(b->N) + " nodes per cell");
    }
    offset += b->ncell;
  }
  // Every root is its set's lowest id, so it is met before the set's other nodes.
  std::vector<int> label(m.num_nodes());
  int next = 0;
  for (std::size_t n = 0; n < label.size(); ++n) {
    const int r = ds.find(int(n));
    label[n] = r == int(n) ? next++ : label[r];
  }
  return label;
}

CrackCounts count_cracks(const HostModel& m, const std::vector<std::uint32_t>& broken) {
  check_masks(m, broken);
  CrackCounts k;
  std::size_t offset = 0;
  for (const CellBlockHost* b : m.blocks()) {
    const int nb = b->bonds_per_cell();
    const std::uint32_t bond_bits = (1u << nb) - 1u;
    const std::uint32_t angle_bits = ((1u << (shear_bit0 - nb)) - 1u) << nb;
    for (std::size_t c = 0; c < b->ncell; ++c) {
      const std::uint32_t mask = broken[offset + c];
      const std::uint32_t iface = b->iface.empty() ? 0u : b->iface[c];  // grain blocks carry none
      const std::uint32_t inter = mask & iface & bond_bits;
      const std::uint32_t shear = (mask >> shear_bit0) & inter;
      k.intra_tensile += __builtin_popcount(mask & bond_bits & ~iface);
      k.intra_shear += __builtin_popcount(mask & angle_bits);
      k.inter_tensile += __builtin_popcount(inter & ~shear);
      k.inter_shear += __builtin_popcount(shear);
    }
    offset += b->ncell;
  }
  return k;
}

FragmentStats analyse_fragments(const HostModel& m, const StateSnapshot& st, const FragmentOptions& o) {
  const std::size_t nn = m.num_nodes();
  if (st.vx.size() != nn || st.vy.size() != nn || m.mass.size() != nn)
    throw std::invalid_argument("fragments: the state's velocities do not match the model's " + std::to_string(nn) +
                                " nodes");
  const double nlen = std::hypot(o.normal_x, o.normal_y);
  if (!(nlen > 0)) throw std::invalid_argument("fragments: the free face's normal is zero");
  const double nx = o.normal_x / nlen, ny = o.normal_y / nlen;

  FragmentStats s;
  const std::vector<int> label = fragment_labels(m, st.broken);
  for (int l : label) s.fragments = std::max(s.fragments, l + 1);

  // Per fragment: node count, mass and momentum (kg per m, kg·m/s per m), kinetic energy.
  std::vector<int> count(s.fragments, 0);
  std::vector<double> mass(s.fragments, 0.0), px(s.fragments, 0.0), py(s.fragments, 0.0), ke(s.fragments, 0.0);
  for (std::size_t n = 0; n < nn; ++n) {
    const int f = label[n];
    const double mn = m.mass[n], vx = st.vx[n], vy = st.vy[n];
    ++count[f];
    mass[f] += mn;
    px[f] += mn * vx;
    py[f] += mn * vy;
    ke[f] += 0.5 * mn * (vx * vx + vy * vy);
  }
  int main_body = -1;
  for (int f = 0; f < s.fragments; ++f)
    if (main_body < 0 || mass[f] > mass[main_body]) main_body = f;  // ties keep the lowest label
  if (main_body >= 0) {
    s.main_body_nodes = count[main_body];
    s.main_body_mass = mass[main_body];
    s.detached = s.fragments - 1;
  }

  double speed_mass = 0.0;  // Σ m v_n over ejected fragments, for the mass-weighted mean
  for (int f = 0; f < s.fragments; ++f) {
    if (f == main_body || !(mass[f] > 0)) continue;  // a massless node (in no cell) moves nothing
    const double vn = (px[f] * nx + py[f] * ny) / mass[f];  // centre-of-mass speed out of the face
    s.max_ejection_speed = std::max(s.max_ejection_speed, vn);
    if (vn > o.speed_threshold) {
      ++s.ejected;
      s.ejected_mass += mass[f];
      s.ejected_kinetic_energy += ke[f];
      speed_mass += mass[f] * vn;
    }
  }
  if (s.ejected_mass > 0) s.mean_ejection_speed = speed_mass / s.ejected_mass;

  // Failure area: cells with any ruptured bond or angle (a shear bit never stands alone).
  const std::uint32_t rupture_bits = (1u << shear_bit0) - 1u;
  double total = 0.0;
  std::size_t offset = 0;
  for (const CellBlockHost* b : m.blocks()) {
    for (std::size_t c = 0; c < b->ncell; ++c) {
      total += b->volume[c];
      if (st.broken[offset + c] & rupture_bits) s.failure_area += b->volume[c];
    }
    offset += b->ncell;
  }
  if (total > 0) s.failure_area_fraction = s.failure_area / total;

  s.cracks = count_cracks(m, st.broken);
  s.tensile_cracks = s.cracks.intra_tensile + s.cracks.inter_tensile;
  s.shear_cracks = s.cracks.intra_shear + s.cracks.inter_shear;
  s.tensile_shear_ratio = s.shear_cracks > 0 ? double(s.tensile_cracks) / double(s.shear_cracks) : 0.0;
  return s;
}

}  // namespace gbdvib
