// A grain model from a case: the Voronoi microstructure (host/grains/grains.hpp) laid over the mesh,
// nodes to grains, and the interface geometry the model builder needs (boundary normals and
// the length of grain boundary inside each interface cell).
#pragma once
#include "host/case/case_spec.hpp"
#include "host/grains/grains.hpp"
#include "host/model/model.hpp"

namespace gbdvib {

GrainSpec grain_spec_of(const CaseSpec& cs);

// The exact boundary length inside a cell: the Voronoi diagram of the grains of the cell's
// nodes, restricted to the cell, in the stretched space where the grains are ordinary
// Voronoi cells, measured back in physical space.
class VoronoiInterfaces final : public InterfaceGeometry {
 public:
  VoronoiInterfaces(const Microstructure& g, const GrainSpec& spec) : g_(g), spec_(spec) {}
  void normal(int a, int b, double& nx, double& ny) const override;
  double boundary_length(const Mesh& mesh, const int* nodes, int N) const override;
  void set_node_grains(const std::vector<int>* node_grain) { node_grain_ = node_grain; }

 private:
  int grain_of_node(int n) const { return (*node_grain_)[n]; }
  const Microstructure& g_;
  const GrainSpec& spec_;
  const std::vector<int>* node_grain_ = nullptr;
};

struct GrainModel {
  Microstructure grains;
  GrainSpec spec;
  HostModel model;
};

// Grains for the case's specimen, the model on the mesh (a homogeneous case gets one grain).
GrainModel build_case_model(const CaseSpec& cs, const Mesh& mesh);

}  // namespace gbdvib
