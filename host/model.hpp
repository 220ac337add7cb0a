// The model arrays built on the host from mesh + materials (host/model_build.cpp): bond cells
// with their bonds and angles, lumped masses, and the node→force-slot incidence (CSR) that
// makes force assembly deterministic. The device state (kernels/) is a copy of these.
#pragma once
#include <cstddef>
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
  std::size_t slot_offset = 0;         // force slot of (cell c, local node a) = offset + c·N + a
  int bonds_per_cell() const { return N * (N - 1) / 2; }
  int angles_per_cell() const { return N * (N - 1) * (N - 2) / 2; }
};

struct HostModel {
  std::vector<double> x, y;    // reference node positions (m)
  std::vector<double> mass;    // lumped node mass, Σ ρV/N (kg per m)
  std::vector<Material> materials;
  CellBlockHost tri, quad;
  std::vector<int> slot_ptr;   // nnode+1: CSR of force slots per node, ascending slot order
  std::vector<int> slot_idx;
  std::size_t num_nodes() const { return x.size(); }
  std::size_t num_cells() const { return tri.ncell + quad.ncell; }
  std::size_t num_slots() const { return tri.ncell * 3 + quad.ncell * 4; }
  bool any_angle_stiffness() const;  // false when every λ is zero (μ = 0.25): no angle kernel
};

// Per-cell material index: triangles first, then quads. One material: all zeros.
HostModel build_model(const Mesh& mesh, const std::vector<Material>& materials,
                      const std::vector<std::uint8_t>& cell_material);

// The SW-DVIB parameters of MODEL.md for a cell of N nodes and volume V (per unit thickness).
double bond_A(const Material& m, double V, int N, double l0);
double angle_lambda(const Material& m, double V, int N);

}  // namespace gbdvib
