// Structure-of-arrays state on the Kokkos execution space: one View per field. Node state is
// double always (quasi-static displacement increments are far below float resolution of
// positions); Real is the precision of the cell parameters, the force arithmetic and the slots.
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include <type_traits>

#include "common/cell_layout.hpp"

namespace gbdvib {

using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;
template <class T>
using View1 = Kokkos::View<T*, MemSpace>;

// A block's per-cell arrays of several entries (its cells' nodes, bonds, angles) are (cell,
// entry) Views in the execution space's natural layout, and its force slots follow the same
// order (common/cell_layout.hpp, cell_slot). On a host backend LayoutRight: a cell's entries
// side by side (c·NB + b, the host arrays' order), so a core's run of consecutive cells is one
// contiguous stretch of each array. On CUDA LayoutLeft: entry b of neighbouring cells side by
// side (b·ncell + c), so the neighbouring cells of neighbouring threads make a warp's loads and
// slot stores adjacent words (coalesced; cell-major they would be NB words apart). The kernels
// index them by (c, b) only and the node → slot CSR keeps its (block, cell, node) order, so the
// layout changes no operation and no sum: the same bits in either.
// GBDVIB_CELL_LAYOUT_LEFT forces LayoutLeft on a host backend, for a second build of the kernels
// that only a test links (tests/run/test_cell_layout.cpp): an index right in one layout alone
// then fails a test on a machine without a GPU.
#ifdef GBDVIB_CELL_LAYOUT_LEFT
using CellLayout = Kokkos::LayoutLeft;
#else
using CellLayout = ExecSpace::array_layout;
#endif
static_assert(std::is_same<CellLayout, Kokkos::LayoutLeft>::value || std::is_same<CellLayout, Kokkos::LayoutRight>::value,
              "the cell arrays' order is LayoutLeft or LayoutRight (common/cell_layout.hpp, CellOrder)");
constexpr CellOrder kCellOrder =
    std::is_same<CellLayout, Kokkos::LayoutLeft>::value ? CellOrder::entry_major : CellOrder::cell_major;
template <class T>
using CellView = Kokkos::View<T**, CellLayout, MemSpace>;

// Bond cells of one shape N, with their per-bond and per-angle parameters and state.
template <class Real>
struct CellBlock {
  int N = 0;
  int ncell = 0;
  int slot_offset = 0;            // cell c's node a writes slot cell_slot(kCellOrder, slot_offset, ncell, N, c, a)
  CellView<int> nodes;               // (ncell, N)
  CellView<Real> l0, A;              // (ncell, NB)
  CellView<Real> e0x, e0y;           // (ncell, NB): the bond's reference direction (unit)
  CellView<std::uint8_t> bond_mat;   // (ncell, NB)
  CellView<Real> lambda;             // (ncell, NA)
  CellView<std::uint8_t> angle_mat;  // (ncell, NA)
  // Rupture state per cell: bit b (< NB) = bond b ruptured by ε_r; bit NB+a = angle a
  // ruptured by ε_θ. An angle whose bond ruptured is inactive without its own bit set.
  View1<std::uint32_t> rupture_mask;
  View1<double> rupture_energy;      // energy released by this cell's ruptures so far (J per m)
  View1<double> energy;           // scratch: strain energy per cell at sampling steps (J per m)
  // Interface cells only: bit b set for an interface bond; c_n = (e0·n)/A_c, c_s = (e0·s)/A_c
  // per bond (n, s the boundary's normal and tangent, A_c its contact area), or (n_x, n_y)/√V in
  // the cell reading (common/model_arrays.hpp).
  View1<std::uint32_t> iface;
  CellView<Real> c_n, c_s;           // (ncell, NB)
  // Crack faces: contact area per bond (m per m), shear-spring force per bond (N per m),
  // friction dissipation per cell (J per m).
  CellView<Real> Ac, fs;             // (ncell, NB)
  View1<double> friction;
};

// Rupture thresholds by material index.
template <class Real>
struct MaterialTable {
  View1<Real> eps_r, eps_theta;
  View1<Real> angle_friction;  // β of angle_rupture_strain (0: the paper's fixed ε_θ)
  // β_c of angle_rupture_strain_confined and w = μ/(1 − 2μ) of cell_confinement, per material;
  // confined: whether any β_c > 0 (only then is a cell's strain fitted; the Views may be empty)
  View1<Real> angle_confinement, confinement_weight;
  bool confined = false;
};

struct NodeState {
  int nnode = 0;
  View1<double> x, y;            // current positions (m)
  View1<double> vx, vy;          // velocities at the half step (m/s)
  View1<double> mass;            // lumped mass (kg per m)
  View1<int> slot_ptr, slot_idx; // CSR node → force slots
  // Boundary: nodes with any held component, their mask (bit 0 x, bit 1 y) and the
  // prescribed velocity per held component (m/s, scaled by the loading ramp).
  View1<int> free_nodes, held_nodes;
  View1<std::uint8_t> held_mask;   // per held node
  View1<double> held_vx, held_vy;  // per held node
  View1<double> work_ext;          // per held node: work done on the body by its constraint
  View1<double> damp_diss;         // per node: energy dissipated by local damping (J per m)
  // Confining loads (only when the case has them): force per node at the full pressure
  // (N per m). work_load: the work done on the body through each node by its confining load
  // and by the damping's reference motion (damping against the platens' stretch) (J per m);
  // allocated when either acts.
  View1<double> load_fx, load_fy, work_load;
  View1<double> ke, ke_half;       // scratch at sampling steps: ½ m v(n−½)·v(n+½), ½ m v(n+½)²
};

}  // namespace gbdvib
