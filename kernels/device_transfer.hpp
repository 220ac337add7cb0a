// Host ↔ device transfers of the engine (kernels/solver.cpp): host arrays into Views and back,
// entry by entry whatever the View's layout, and a cell block uploaded from its host arrays. Used
// at construction, set_state, checkpoints and samples; never inside the time loop.
#pragma once
#include <cstdint>
#include <vector>

#include "common/cell_layout.hpp"
#include "common/model_arrays.hpp"
#include "device_state.hpp"
#include "laws/cell_confinement.hpp"

namespace gbdvib::device_transfer {

// Entry k of a host array as element k of a 1-D View (or its host mirror), or as element (c, b)
// of a block's (cell, entry) View, k = c·n + b: the host's arrays are cell-major
// (common/model_arrays.hpp). The one map between the two, whatever the View's layout
// (kernels/device_state.hpp): f(k, element) for each.
template <class H, class F>
void each_entry(const H& h, F&& f) {
  if constexpr (H::rank == 1) {
    for (std::size_t k = 0; k < h.extent(0); ++k) f(k, h(k));
  } else {
    const std::size_t n = h.extent(1);
    for (std::size_t c = 0; c < h.extent(0); ++c)
      for (std::size_t b = 0; b < n; ++b) f(c * n + b, h(c, b));
  }
}

// v's entries from src[offset …], in each_entry's order.
template <class V, class S>
void copy_in(const V& v, const std::vector<S>& src, std::size_t offset) {
  using T = typename V::non_const_value_type;
  auto h = Kokkos::create_mirror_view(v);
  each_entry(h, [&](std::size_t k, T& e) { e = T(src[offset + k]); });
  Kokkos::deep_copy(v, h);
}

template <class T, class S>
View1<T> upload(const char* label, const std::vector<S>& src) {
  View1<T> v(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), src.size());
  copy_in(v, src, 0);
  return v;
}

// A block's host array of n entries per cell as its (cell, entry) View.
template <class T, class S>
CellView<T> upload_cells(const char* label, const std::vector<S>& src, std::size_t ncell, int n) {
  if (src.size() != ncell * std::size_t(n))
    throw std::invalid_argument(std::string(label) + ": " + std::to_string(src.size()) + " entries for " +
                                std::to_string(ncell) + " cells of " + std::to_string(n));
  CellView<T> v(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), ncell, std::size_t(n));
  copy_in(v, src, 0);
  return v;
}

// v's entries in each_entry's order (a (cell, entry) View's cell-major, as the host's arrays).
template <class V>
std::vector<typename V::non_const_value_type> download(const V& v) {
  using T = typename V::non_const_value_type;
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  std::vector<T> out(v.size());
  each_entry(h, [&](std::size_t k, const T& e) { out[k] = e; });
  return out;
}

template <class V>
V clone(const V& v, const char* label) {
  V c(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), v.layout());
  Kokkos::deep_copy(c, v);
  return c;
}

template <class Real>
CellBlock<Real> upload_block(const CellBlockArrays& h, const ModelArrays& m) {
  CellBlock<Real> b;
  b.N = h.N;
  b.ncell = int(h.ncell);
  b.slot_offset = int(h.slot_offset);
  const int nb = h.bonds_per_cell(), na = h.angles_per_cell();
  b.nodes = upload_cells<int>("cell_nodes", h.nodes, h.ncell, h.N);
  b.l0 = upload_cells<Real>("bond_l0", h.l0, h.ncell, nb);
  b.A = upload_cells<Real>("bond_A", h.A, h.ncell, nb);
  std::vector<double> ex(h.l0.size()), ey(h.l0.size());
  for (std::size_t k = 0; k < h.l0.size(); ++k) {
    const int c = int(k / nb), bl = int(k % nb);
    const int i = h.nodes[c * h.N + bond_end_i(h.N, bl)], j = h.nodes[c * h.N + bond_end_j(h.N, bl)];
    ex[k] = (m.x[j] - m.x[i]) / h.l0[k];
    ey[k] = (m.y[j] - m.y[i]) / h.l0[k];
  }
  b.e0x = upload_cells<Real>("bond_e0x", ex, h.ncell, nb);
  b.e0y = upload_cells<Real>("bond_e0y", ey, h.ncell, nb);
  b.bond_mat = upload_cells<std::uint8_t>("bond_mat", h.bond_mat, h.ncell, nb);
  b.lambda = upload_cells<Real>("angle_lambda", h.lambda, h.ncell, na);
  b.angle_mat = upload_cells<std::uint8_t>("angle_mat", h.angle_mat, h.ncell, na);
  b.Ac = upload_cells<Real>("bond_Ac", h.Ac, h.ncell, nb);
  b.fs = CellView<Real>("bond_fs", h.ncell, nb);
  b.friction = View1<double>("cell_friction", h.ncell);
  // Grain blocks get all-zero interface data, so that the interface kernel can run on them
  // too (skip_interfaces = false) with the same result.
  b.iface = h.iface.empty() ? View1<std::uint32_t>("cell_iface", h.ncell) : upload<std::uint32_t>("cell_iface", h.iface);
  b.c_n = h.c_n.empty() ? CellView<Real>("bond_c_n", h.ncell, nb) : upload_cells<Real>("bond_c_n", h.c_n, h.ncell, nb);
  b.c_s = h.c_s.empty() ? CellView<Real>("bond_c_s", h.ncell, nb) : upload_cells<Real>("bond_c_s", h.c_s, h.ncell, nb);
  b.rupture_mask = View1<std::uint32_t>("cell_rupture_mask", h.ncell);
  b.rupture_energy = View1<double>("cell_rupture_energy", h.ncell);
  b.energy = View1<double>("cell_energy", h.ncell);
  return b;
}

// The rupture thresholds by material index (MaterialTable): ε_r, ε_θ, the angle friction and
// confinement, and the confinement's trace weight μ/(1 − 2μ); confined when any β_c > 0.
template <class Real>
MaterialTable<Real> upload_materials(const std::vector<RuptureStrains>& rupture) {
  MaterialTable<Real> t;
  std::vector<double> er, et, af, ac, cw;
  for (const RuptureStrains& r : rupture) {
    er.push_back(r.eps_r);
    et.push_back(r.eps_theta);
    af.push_back(r.angle_friction);
    ac.push_back(r.angle_confinement);
    cw.push_back(confinement_trace_weight(r.mu));
    t.confined = t.confined || r.angle_confinement > 0;
  }
  t.eps_r = upload<Real>("eps_r", er);
  t.eps_theta = upload<Real>("eps_theta", et);
  t.angle_friction = upload<Real>("angle_friction", af);
  t.angle_confinement = upload<Real>("angle_confinement", ac);
  t.confinement_weight = upload<Real>("confinement_weight", cw);
  return t;
}

}  // namespace gbdvib::device_transfer
