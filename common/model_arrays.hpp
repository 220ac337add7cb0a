// What the host hands to the kernels, as plain arrays and numbers: the bond cells with their
// bonds and angles, the nodes, the force-slot incidence, the held nodes and loads of a test,
// and the contact law's parameters. The host builds them (host/model/model_build.cpp,
// host/run/protocol.cpp); the engine (kernels/engine.hpp) copies them to the device once. No host
// types, no Kokkos: either side includes this without the other's headers.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/cell_layout.hpp"

namespace gbdvib {

// Cell arithmetic in double or float (the node state is double always).
enum class Precision { f64, f32 };

// Cells of one shape (N nodes each): N(N−1)/2 bonds and N(N−1)(N−2)/2 angles per cell, in the
// local order of common/cell_layout.hpp.
struct CellBlockArrays {
  int N = 3;
  std::size_t ncell = 0;
  std::vector<int> nodes;              // ncell·N
  std::vector<double> l0, A;           // ncell·NB: undeformed length (m), A (N/m² per m)
  std::vector<std::uint8_t> bond_mat;  // ncell·NB: material of each bond (its ε_r)
  std::vector<double> theta0, lambda;  // ncell·NA: θ0 (rad), λ (N·m/rad per m)
  std::vector<std::uint8_t> angle_mat; // ncell·NA: material of each angle (its ε_θ)
  std::vector<double> volume;          // ncell: V = area · t (m³ per m)
  std::vector<double> Ac;              // ncell·NB: contact area of the bond's crack face (m per m)
  std::vector<int> mesh_cell;          // ncell: index of the cell in the mesh's list of its shape
  // Interface cells only (empty otherwise): bit b of iface[c] marks an interface bond;
  // c_n = |e0·n|/A_c and c_s = |e0·s|/A_c per bond, for σ_n = f_n c_n and τ = f_n c_s (the
  // force reading; the traction reading has one more |e0·n| in both); in the cell reading
  // (ContactLaw::cell_stress) (c_n, c_s) = (n_x, n_y)/√V, the boundary normal for the cell's
  // stress (kernels/laws/grain_boundary.hpp).
  std::vector<std::uint32_t> iface;
  std::vector<double> c_n, c_s;
  std::size_t slot_offset = 0;         // first force slot (cell c, local node a: cell_slot(), common/cell_layout.hpp)
  int bonds_per_cell() const { return N * (N - 1) / 2; }
  int angles_per_cell() const { return N * (N - 1) * (N - 2) / 2; }
};

// Rupture thresholds of one material index.
struct RuptureStrains {
  double eps_r = 0;      // critical bond strain ε_r
  double eps_theta = 0;  // critical bond-angle strain ε_θ (rad)
  double angle_friction = 0;  // growth of ε_θ per unit compressive bond strain (ours; 0: the paper's)
  double angle_confinement = 0;  // growth of ε_θ per unit of the cell's confinement −σ_III/(2G) (ours)
  double mu = 0;                 // the material's Poisson ratio (the confinement's σ from ε)
};

struct ModelArrays {
  std::vector<double> x, y;    // reference node positions (m)
  std::vector<double> mass;    // lumped node mass, Σ ρV/N (kg per m)
  std::vector<RuptureStrains> rupture;  // per material index (bond_mat, angle_mat)
  CellBlockArrays tri, quad;         // grain cells (every cell of a homogeneous case)
  CellBlockArrays tri_if, quad_if;   // interface cells: nodes in two or more grains
  // The blocks in their fixed order (slots, rupture masks and states follow it).
  std::array<const CellBlockArrays*, 4> blocks() const { return {&tri, &quad, &tri_if, &quad_if}; }
  // nnode+1: CSR of force slots per node, in (block, cell, node) order: the order in which the
  // node's forces are summed, the same whatever the slots' order (the same bits in either)
  std::vector<int> slot_ptr;
  std::vector<int> slot_idx;
  CellOrder cell_order = CellOrder::cell_major;  // the slots' order: the kernels' (kernel_cell_order())
  std::size_t num_nodes() const { return x.size(); }
  std::size_t num_cells() const { return tri.ncell + quad.ncell + tri_if.ncell + quad_if.ncell; }
  std::size_t num_slots() const { return (tri.ncell + tri_if.ncell) * 3 + (quad.ncell + quad_if.ncell) * 4; }
  bool any_angle_stiffness() const {  // false when every λ is zero (μ = 0.25): no angle kernel
    for (const CellBlockArrays* b : blocks())
      for (double l : b->lambda)
        if (l != 0.0) return true;
    return false;
  }
};

// The held nodes and loads of a test, as the node kernels need them.
struct BoundaryArrays {
  std::vector<int> held;            // nodes with at least one held component
  std::vector<std::uint8_t> mask;   // per held node: held_bits (bit 0 x held, bit 1 y held, bit 2 x a wall)
  std::vector<double> vx, vy;       // per held node: prescribed velocity (m/s) at full rate
  std::vector<int> top, bottom;     // platen nodes (node ids): their reaction forces
  // Confining loads at the full pressure (N per m), pointing into the specimen; empty unless
  // the test has them.
  std::vector<int> load_nodes;
  std::vector<double> load_fx, load_fy;
};

// The grain-boundary contact criterion and the crack-face law (docs/model.md), SI units; by
// default the paper's granite boundary (the defaults of host/case/case_spec.hpp's GrainBoundary).
struct ContactLaw {
  double tensile_strength = 39.75e6;  // σ̄_n (Pa)
  double cohesion = 45e6;             // c (Pa)
  double friction_deg = 28.0;         // φ (degrees)
  double k_n = 10e6 / 1e-3;           // joint normal stiffness (Pa per m of closure)
  double k_s = 1e3 / 1e-3;            // joint shear stiffness (Pa per m of sliding)
  bool joint_normal = false;          // crack-face normal stiffness k_n·A_c (true) or the bond's own A
  bool cell_stress = false;           // interface σ_n, τ from the cell's stress (c_n, c_s = n/√V)
  // > 0 with cell_stress: the stress an interface bond reads is the volume average over the
  // interface cells whose centroids lie within this distance of its cell's (m; 0: its own cell's)
  double nonlocal_length = 0;
  // with nonlocal_length > 0: only the tensile criterion reads the average, the shear criterion
  // the cell's own stress (grain_boundary.nonlocal_criteria = "tensile")
  bool nonlocal_tensile_only = false;
  // with nonlocal_tensile_only: the shear envelope's tensile branch ends at σ̄_n (Mohr-Coulomb
  // with a tension cut-off; grain_boundary.shear_tension_cutoff = true)
  bool shear_tension_cutoff = false;
  // with nonlocal_length > 0: the average leaves out the neighbours with a ruptured bond
  // (grain_boundary.nonlocal_average = "intact")
  bool nonlocal_intact = false;
};

}  // namespace gbdvib
