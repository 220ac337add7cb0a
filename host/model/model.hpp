// The model arrays built on the host from mesh + materials (host/model/model_build.cpp): bond cells
// with their bonds and angles, lumped masses, and the node→force-slot incidence (CSR) that
// makes force assembly deterministic. The device state (kernels/) is a copy of their
// ModelArrays part.
#pragma once
#include <cstddef>
#include <array>
#include <cstdint>
#include <vector>

#include "host/case/case_spec.hpp"
#include "common/model_arrays.hpp"
#include "host/mesh/mesh.hpp"

namespace gbdvib {

using CellBlockHost = CellBlockArrays;

// The model arrays (common/model_arrays.hpp: what the engine copies) with what only the host
// needs: the materials by name and modulus, and the grains.
struct HostModel : ModelArrays {
  std::vector<Material> materials;  // by material index; ModelArrays::rupture holds their ε_r, ε_θ
  std::vector<int> node_grain;     // per node (all 0 for a homogeneous case)
  std::vector<int> grain_mineral;  // per grain: index into materials
  std::size_t num_interface_cells() const { return tri_if.ncell + quad_if.ncell; }
};

// Per-cell material index: triangles first, then quads. One material: all zeros. Every cell
// is a grain cell.
HostModel build_model(const Mesh& mesh, const std::vector<Material>& materials,
                      const std::vector<std::uint8_t>& cell_material, Elasticity elasticity = Elasticity::paper);

// What the builder needs to know of the grain boundaries (host/model/grain_model.cpp supplies it).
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
// grain boundary's E_gb, μ_gb (docs/model.md, "Grains and grain boundaries").
HostModel build_model(const Mesh& mesh, const std::vector<Material>& minerals,
                      const std::vector<int>& node_grain, const std::vector<int>& grain_mineral,
                      const GrainBoundary& gb, const InterfaceGeometry* geometry,
                      Elasticity elasticity = Elasticity::paper);

// The SW-DVIB parameters (docs/model.md, "Bond cells") for a cell of N nodes and volume V (per
// unit thickness).
double bond_A(const Material& m, double V, int N, double l0);
double angle_lambda(const Material& m, double V, int N);
// The continuum reading's (docs/model.md, "Elasticity"): A for a cell of n_bonds bonds, λ for
// a cell whose angles' Σ sin²θ0 is given.
double continuum_bond_A(const Material& m, double V, int n_bonds, double l0);
double continuum_angle_lambda(const Material& m, double V, double sum_sin2_theta0);
// The layer reading's modulus of an interface bond between minerals of moduli E_a, E_b, in a
// cell of volume V holding boundary_length of grain boundary (host/model/model_build.cpp).
double layer_modulus(double E_a, double E_b, double E_gb, double w, double boundary_length, double V);

}  // namespace gbdvib
