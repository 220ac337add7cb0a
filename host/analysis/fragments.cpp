// Fragments over intact bonds (union-find, O(cells)), the main body and the ejected fragments,
// the failure area and the crack classes of one state (host/analysis/fragments.hpp).
#include "host/analysis/fragments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/cell_layout.hpp"
#include "host/analysis/crater.hpp"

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

void check_masks(const HostModel& m, const std::vector<std::uint32_t>& masks) {
  if (masks.size() != m.num_cells())
    throw std::invalid_argument("fragments: " + std::to_string(masks.size()) + " rupture masks for a model of " +
                                std::to_string(m.num_cells()) + " cells");
}

}  // namespace

std::vector<int> fragment_labels(const HostModel& m, const std::vector<std::uint32_t>& masks) {
  check_masks(m, masks);
  DisjointSets ds(m.num_nodes());
  std::size_t offset = 0;
  for (const CellBlockHost* b : m.blocks()) {
    if (b->ncell > 0) {
      if (b->N == 3) unite_intact<3>(*b, masks.data() + offset, ds);
      else if (b->N == 4) unite_intact<4>(*b, masks.data() + offset, ds);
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

const char* crack_class_name(int k) {
  switch (k) {
    case crack_intra_tensile: return "intra-granular tensile";
    case crack_intra_shear: return "intra-granular shear";
    case crack_inter_tensile: return "inter-granular tensile";
    default: return "inter-granular shear";
  }
}

CrackCounts cell_crack_counts(std::uint32_t mask, std::uint32_t iface, int nb) {
  const CellCracks cc = cell_cracks(mask, iface, nb);
  CrackCounts k;
  k.intra_tensile = popcount(cc.intra_tensile);
  k.intra_shear = popcount(cc.intra_shear);
  k.inter_tensile = popcount(cc.inter_tensile);
  k.inter_shear = popcount(cc.inter_shear);
  return k;
}

CrackCounts count_cracks(const HostModel& m, const std::vector<std::uint32_t>& masks) {
  check_masks(m, masks);
  CrackCounts k;
  std::size_t offset = 0;
  for (const CellBlockHost* b : m.blocks()) {
    for (std::size_t c = 0; c < b->ncell; ++c) {
      const std::uint32_t iface = b->iface.empty() ? 0u : b->iface[c];  // grain blocks carry none
      const CrackCounts n = cell_crack_counts(masks[offset + c], iface, b->bonds_per_cell());
      k.intra_tensile += n.intra_tensile;
      k.intra_shear += n.intra_shear;
      k.inter_tensile += n.inter_tensile;
      k.inter_shear += n.inter_shear;
    }
    offset += b->ncell;
  }
  return k;
}

namespace {

// Calls f(block, cell, mask, nodes) for every cell, blocks in HostModel::blocks() order.
template <class F>
void for_each_cell(const HostModel& m, const std::vector<std::uint32_t>& masks, F&& f) {
  std::size_t offset = 0;
  for (const CellBlockHost* b : m.blocks()) {
    for (std::size_t c = 0; c < b->ncell; ++c) f(*b, c, masks[offset + c], &b->nodes[c * b->N]);
    offset += b->ncell;
  }
}

}  // namespace

Components find_components(const HostModel& m, const StateSnapshot& st) {
  const std::size_t nn = m.num_nodes();
  if (st.vx.size() != nn || st.vy.size() != nn || m.mass.size() != nn)
    throw std::invalid_argument("fragments: the state's velocities do not match the model's " + std::to_string(nn) +
                                " nodes");
  if (st.x.size() != nn || st.y.size() != nn)
    throw std::invalid_argument("fragments: the state's positions do not match the model's " + std::to_string(nn) +
                                " nodes");
  Components k;
  k.label = fragment_labels(m, st.rupture_mask);
  int nc = 0;
  for (int l : k.label) nc = std::max(nc, l + 1);
  k.pieces.assign(nc, Component{});

  // Per node its lumped area (Σ V/N over its cells); per component whether it holds an intact
  // cell (no ruptured bond: all its nodes are then in the component).
  k.node_area.assign(nn, 0.0);
  for_each_cell(m, st.rupture_mask, [&](const CellBlockHost& b, std::size_t c, std::uint32_t mask, const int* nd) {
    // a model read back from snapshots.h5 carries no cell volumes: its areas read 0
    const double v = b.volume.empty() ? 0.0 : b.volume[c];
    k.total_area += v;
    if (!(mask & ((1u << b.bonds_per_cell()) - 1u))) k.pieces[k.label[nd[0]]].intact = true;
    for (int a = 0; a < b.N; ++a) k.node_area[nd[a]] += v / b.N;
  });
  // Per component: node count, mass and momentum (kg per m, kg·m/s per m), kinetic energy, area.
  for (std::size_t n = 0; n < nn; ++n) {
    Component& f = k.pieces[k.label[n]];
    const double mn = m.mass[n], vx = st.vx[n], vy = st.vy[n];
    ++f.nodes;
    f.mass += mn;
    f.px += mn * vx;
    f.py += mn * vy;
    f.kinetic += 0.5 * mn * (vx * vx + vy * vy);
    f.area += k.node_area[n];
  }
  for (int f = 0; f < nc; ++f)  // ties keep the lowest label
    if (k.main_body < 0 || k.pieces[f].mass > k.pieces[k.main_body].mass) k.main_body = f;
  return k;
}

bool is_debris(const Component& c, const FragmentOptions& o) { return c.nodes < o.min_fragment_nodes || !c.intact; }

double Component::speed_along(double nx, double ny) const { return mass > 0 ? (px * nx + py * ny) / mass : 0.0; }

FragmentStats analyse_fragments(const HostModel& m, const StateSnapshot& st, const FragmentOptions& o) {
  return analyse_fragments(m, st, find_components(m, st), o);
}

FragmentStats analyse_fragments(const HostModel& m, const StateSnapshot& st, const Components& k,
                                const FragmentOptions& o) {
  const std::size_t nn = m.num_nodes();
  const double nlen = std::hypot(o.normal_x, o.normal_y);
  if (!(nlen > 0)) throw std::invalid_argument("fragments: the free face's normal is zero");
  const double nx = o.normal_x / nlen, ny = o.normal_y / nlen;

  FragmentStats s;
  s.components = int(k.pieces.size());
  const int nc = s.components;
  const double total = k.total_area;
  // The failure area: cells with any ruptured bond or angle (a shear bit never stands alone).
  for_each_cell(m, st.rupture_mask, [&](const CellBlockHost& b, std::size_t c, std::uint32_t mask, const int*) {
    if (mask & rupture_mask::rupture_bits) s.failure_area += b.volume[c];
  });
  if (total > 0) s.failure_area_fraction = s.failure_area / total;
  const std::size_t ncell = m.num_cells();
  const std::size_t grains = std::max<std::size_t>(1, m.grain_mineral.size());
  s.grain_area = o.grain_area > 0 ? o.grain_area : total / double(grains);

  // Per node: flying when it moves out of the face faster than the threshold.
  for (std::size_t n = 0; n < nn; ++n) {
    const double mn = m.mass[n], vx = st.vx[n], vy = st.vy[n];
    if (mn > 0 && vx * nx + vy * ny > o.speed_threshold) {
      ++s.flying_nodes;
      s.flying_mass += mn;
      s.flying_kinetic_energy += 0.5 * mn * (vx * vx + vy * vy);
    }
  }
  const int main_body = k.main_body;
  if (main_body >= 0) {
    s.main_body_nodes = k.pieces[main_body].nodes;
    s.main_body_mass = k.pieces[main_body].mass;
    s.fragments = 1;
  }

  // Σ m v_n over ejected fragments (all, small, large) and ejected debris, for the means.
  double speed_mass = 0.0, speed_small = 0.0, mass_small = 0.0, speed_large = 0.0, mass_large = 0.0;
  double speed_debris = 0.0;
  for (int f = 0; f < nc; ++f) {
    if (f == main_body) continue;
    const Component& p = k.pieces[f];
    const bool debris = is_debris(p, o);
    // A massless node (in no cell) moves nothing: debris at rest.
    const double vn = p.speed_along(nx, ny);  // centre of mass
    const bool out = p.mass > 0 && vn > o.speed_threshold;
    if (debris) {
      ++s.debris;
      s.debris_nodes += p.nodes;
      s.debris_mass += p.mass;
      s.debris_kinetic_energy += p.kinetic;
      if (out) {
        ++s.ejected_debris;
        s.ejected_debris_mass += p.mass;
        speed_debris += p.mass * vn;
      }
      continue;
    }
    ++s.detached;
    ++s.fragments;
    if (p.mass > 0) s.max_ejection_speed = std::max(s.max_ejection_speed, vn);
    if (!out) continue;
    ++s.ejected;
    s.ejected_mass += p.mass;
    s.ejected_kinetic_energy += p.kinetic;
    speed_mass += p.mass * vn;
    if (p.area < s.grain_area) {
      ++s.ejected_small;
      speed_small += p.mass * vn;
      mass_small += p.mass;
    } else {
      ++s.ejected_large;
      speed_large += p.mass * vn;
      mass_large += p.mass;
    }
    if (p.mass > s.largest_ejected_mass) {  // ties keep the lowest label
      s.largest_ejected_mass = p.mass;
      s.largest_ejected_nodes = p.nodes;
      s.largest_ejected_area = p.area;
      s.largest_ejected_speed = vn;
    }
  }
  if (s.ejected_mass > 0) s.mean_ejection_speed = speed_mass / s.ejected_mass;
  if (mass_small > 0) s.mean_speed_small = speed_small / mass_small;
  if (mass_large > 0) s.mean_speed_large = speed_large / mass_large;
  if (s.ejected_debris_mass > 0) s.mean_speed_debris = speed_debris / s.ejected_debris_mass;

  // Crater: material now past the original face (host/analysis/crater.hpp).
  double face = o.face;
  if (std::isnan(face)) {
    face = -std::numeric_limits<double>::infinity();
    for (std::size_t n = 0; n < nn; ++n) face = std::max(face, m.x[n] * nx + m.y[n] * ny);
  }
  const double cell_size = ncell > 0 ? std::sqrt(total / double(ncell)) : 0.0;
  const double tol = !std::isnan(o.face_tolerance) ? o.face_tolerance : 0.5 * cell_size;
  const Crater crater = measure_crater(m, st, nx, ny, face, tol, cell_size);
  s.crater_area = crater.area;
  s.crater_depth = crater.depth;
  s.crater_height = crater.height;
  s.crater_cell_depth = crater.cell_depth;
  s.crater_fill = crater.fill;
  s.crater_apex_fraction = crater.apex_fraction;

  s.cracks = count_cracks(m, st.rupture_mask);
  s.tensile_cracks = s.cracks.intra_tensile + s.cracks.inter_tensile;
  s.shear_cracks = s.cracks.intra_shear + s.cracks.inter_shear;
  s.tensile_shear_ratio = s.shear_cracks > 0 ? double(s.tensile_cracks) / double(s.shear_cracks) : 0.0;
  return s;
}

}  // namespace gbdvib
