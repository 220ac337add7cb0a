// grains_mesh.png of `gbdvib grains`: the ideal grains (the Voronoi polygons) beside the grains
// as meshed (each cell in the mineral of its first node's grain, interface cells in the darker
// shade, as the run and the failure pictures have them), one scale, one legend.
#pragma once
#include <string>

#include "host/case/case_spec.hpp"
#include "host/model/grain_model.hpp"
#include "host/mesh/mesh.hpp"
#include "host/pictures/picture.hpp"

namespace gbdvib {

// Where the two panels land: the left one's frame; the right one is the same shifted by
// right_dx_px to the right.
struct GrainsBesideLayout {
  Frame left;
  double right_dx_px = 0;
};
GrainsBesideLayout grains_beside_layout(const CaseSpec& cs, int width_px);

// Draws it, width_px wide (the height from the specimen's aspect), to path (path.tmp, renamed).
void draw_grains_beside_mesh_png(const std::string& path, const Mesh& mesh, const GrainModel& gm, const CaseSpec& cs,
                                 int width_px);

}  // namespace gbdvib
