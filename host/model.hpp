// The model arrays built on the host from mesh + materials (host/model_build.cpp): bond cells
// with their bonds and angles, lumped masses, and the node→force-slot incidence (CSR) that
// makes force assembly deterministic. The device state (kernels/) is a copy of these.
#pragma once
#include <cstddef>
#include <array>
#include <cstdint>
#include <vector>

#include "case_spec.hpp"
#include "mesh.hpp"

namespace gbdvib {

// Cells of one shape (N nodes each): N(N−1)/2 bonds and N(N−1)(N−2)/2 angles per cell, in the
// local order of kernels/cell_topology.hpp.
struct CellBlockHost {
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
  // c_n = |e0·n|/A_c and c_s = |e0·s|/A_c per bond, for σ_n = f_n c_n and τ = f_n c_s.
  std::vector<std::uint32_t> iface;
  std::vector<double> c_n, c_s;
  std::size_t slot_offset = 0;         // force slot of (cell c, local node a) = offset + c·N + a
  int bonds_per_cell() const { return N * (N - 1) / 2; }
  int angles_per_cell() const { return N * (N - 1) * (N - 2) / 2; }
};

struct HostModel {
  std::vector<double> x, y;    // reference node positions (m)
  std::vector<double> mass;    // lumped node mass, Σ ρV/N (kg per m)
  std::vector<Material> materials;
  CellBlockHost tri, quad;         // grain cells (every cell of a homogeneous case)
  CellBlockHost tri_if, quad_if;   // interface cells: nodes in two or more grains
  std::vector<int> node_grain;     // per node (all 0 for a homogeneous case)
  std::vector<int> grain_mineral;  // per grain: index into materials
  // The blocks in their fixed order (slots, rupture masks and states follow it).
  std::array<const CellBlockHost*, 4> blocks() const { return {&tri, &quad, &tri_if, &quad_if}; }
  std::size_t num_interface_cells() const { return tri_if.ncell + quad_if.ncell; }
  std::vector<int> slot_ptr;   // nnode+1: CSR of force slots per node, ascending slot order
  std::vector<int> slot_idx;
  std::size_t num_nodes() const { return x.size(); }
  std::size_t num_cells() const { return tri.ncell + quad.ncell + tri_if.ncell + quad_if.ncell; }
  std::size_t num_slots() const { return (tri.ncell + tri_if.ncell) * 3 + (quad.ncell + quad_if.ncell) * 4; }
  bool any_angle_stiffness() const;  // false when every λ is zero (μ = 0.25): no angle kernel
};

// Per-cell material index: triangles first, then quads. One material: all zeros. Every cell
// is a grain cell.
HostModel build_model(const Mesh& mesh, const std::vector<Material>& materials,
                      const std::vector<std::uint8_t>& cell_material, Elasticity elasticity = Elasticity::paper);

// What the builder needs to know of the grain boundaries (host/grain_model.cpp supplies it).
class InterfaceGeometry {
 public:
  virtual ~InterfaceGeometry() = default;
  // Unit normal of the boundary between grains a and b (pointing from a to b).
  virtual void normal(int a, int b, double& nx, double& ny) const = 0;
  // Length of grain boundary inside the cell whose nodes are `nodes` (m).
  virtual double boundary_length(const Mesh& mesh, const int* nodes, int N) const = 0;
};

// A grain model: node_grain per node, grain_mineral per grain; a cell whose nodes lie in two or
// more grains is an interface cell, whose bonds across grains are interface bonds with the
// grain boundary's E_gb, μ_gb (MODEL.md).
HostModel build_model(const Mesh& mesh, const std::vector<Material>& minerals,
                      const std::vector<int>& node_grain, const std::vector<int>& grain_mineral,
                      const GrainBoundary& gb, const InterfaceGeometry* geometry,
                      Elasticity elasticity = Elasticity::paper);

// The SW-DVIB parameters of MODEL.md for a cell of N nodes and volume V (per unit thickness).
double bond_A(const Material& m, double V, int N, double l0);
double angle_lambda(const Material& m, double V, int N);
// The continuum reading's (docs/model.md, "Elasticity"): A for a cell of n_bonds bonds, λ for
// a cell whose angles' Σ sin²θ0 is given.
double continuum_bond_A(const Material& m, double V, int n_bonds, double l0);
double continuum_angle_lambda(const Material& m, double V, double sum_sin2_theta0);
// The layer reading's modulus of an interface bond between minerals of moduli E_a, E_b, in a
// cell of volume V holding boundary_length of grain boundary (host/model_build.cpp).
double layer_modulus(double E_a, double E_b, double E_gb, double w, double boundary_length, double V);

}  // namespace gbdvib
