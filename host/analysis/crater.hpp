// The crater of a state: the material now past the original free face, its area and depth, and
// its shape (docs/model.md, "Fragments and burst figures"): how far along the face it reaches,
// how full it is against the rectangle of its depth and height, and where along the face its
// deepest part lies. The paper's SFUT leaves a V-shaped crater (section 4.1, Fig. 9; Fig. 13 for
// vertical grains): its deepest point at mid-height and its area half that rectangle.
#pragma once
#include "kernels/engine.hpp"
#include "host/model/model.hpp"

namespace gbdvib {

struct Crater {
  double area = 0;    // m²: the cells all of whose nodes are past the face
  double depth = 0;   // m: face − the smallest reference x·n of a node past the face (any node)
  // Over the crater's cells only (zeros when there is none), in reference positions, with t the
  // coordinate along the face, t̂ = (−n_y, n_x) (upward for the SFUT's face x+):
  double height = 0;      // m: the extent of their nodes along t̂
  double cell_depth = 0;  // m: face − the smallest reference x·n of their nodes (≤ depth)
  // area / (cell_depth × height): 1/2 for a triangle (a V, or a wedge cut by one inclined crack),
  // 1 for a rectangle (a slab gone to its full depth over its full height).
  double fill = 0;
  // Where along t̂ (0 its lowest node, 1 its highest) the deepest part lies: the mean t of their
  // nodes within one mean cell size of their deepest. 1/2 for a V or a slab, near 0 or 1 for a
  // wedge deepest at one end (the slab and the V tell apart by fill).
  double apex_fraction = 0;
};

// nx, ny: the unit outward normal of the face; face: the face as a distance along it (m); tol: a
// node is past the face when its current x·n exceeds face + tol (m); cell_size: the plateau
// around the deepest point (m).
Crater measure_crater(const HostModel& m, const StateSnapshot& st, double nx, double ny, double face, double tol,
                      double cell_size);

}  // namespace gbdvib
