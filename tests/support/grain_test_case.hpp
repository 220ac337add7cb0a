// The small grain case the grain tests share: 10 × 20 mm of quartz, feldspar and biotite,
// grains of 2 mm; and a case meshed with its grain model built.
#pragma once
#include "host/case/case_spec.hpp"
#include "host/model/grain_model.hpp"
#include "host/mesh/mesh.hpp"

namespace gbdvib::testing {

inline CaseSpec small_case(CellShape shape = CellShape::triangle) {
  CaseSpec cs;
  cs.name = "small_grains";
  cs.source_file = "small_grains.toml";
  cs.height = 0.020;
  cs.thickness = 0.010;
  cs.mesh_size = 0.5e-3;
  cs.shape = shape;
  Material q{"quartz", 20.26e9, 0.15, 2650, 2.4e-3, 1.92e-3}, f{"feldspar", 8.45e9, 0.2, 2600, 3.6e-3, 3.06e-3},
      b{"biotite", 7.11e9, 0.3, 2600, 4.1e-3, 3.28e-3};
  cs.minerals = {q, f, b};
  cs.mineral_fractions = {0.30, 0.45, 0.25};
  cs.grains.mean_size = 2e-3;
  cs.grains.seed = 5;
  return cs;
}

struct Built {
  CaseSpec cs;
  Mesh mesh;
  GrainModel gm;
};

// The case meshed (gmsh's rectangle of its cells) and its grain model.
inline Built build_grains(const CaseSpec& cs) {
  Built r;
  r.cs = cs;
  r.mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape);
  r.gm = build_case_model(cs, r.mesh);
  return r;
}

}  // namespace gbdvib::testing
