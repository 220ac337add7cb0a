// The Voronoi microstructure: grain seeds, their cells clipped to a width × height specimen
// [0,width]×[0,height] (m), and a mineral per grain (docs/model.md, "Grains and grain boundaries";
// paper section 2.1). Elongated grains are ordinary Voronoi cells in a stretched space.
#pragma once
#include <vector>

namespace gbdvib {

struct GrainSpec {
  double mean_size = 2.23e-3;     // D_g (m): target mean equivalent-circle diameter sqrt(4A/π)
  std::vector<double> fractions;  // target area fraction per mineral index (sum 1, each >= 0)
  unsigned seed = 1;
  // 0: seeds on a square grid (of the stretched space: boundaries along and across the long
  // axis); 1: independent uniform (Poisson) seeds; in between the grid points are jittered by
  // a uniform displacement het/(2(1−het)) cells wide (periodic), capped at the specimen side,
  // where it is exactly uniform. Measured on 150 × 60 mm: the boundary length within 10° of
  // the axes falls from 1 (het 0) to the random 0.22 by het ≈ 0.7; grain shapes keep
  // randomising up to het ≈ 0.9.
  double heterogeneity = 1.0;
  double aspect = 1.0;         // grain elongation, long/short axis >= 1
  double direction_deg = 90.0; // long-axis direction, degrees from the x axis (90 = vertical)
};

struct Microstructure {
  std::vector<double> seed_x, seed_y;               // grain seeds (m)
  std::vector<int> grain_mineral;                   // mineral index per grain
  std::vector<std::vector<double>> poly_x, poly_y;  // each grain's polygon clipped to the specimen (CCW, m)
  std::vector<double> grain_area;                   // m² (of the clipped polygon)
};

// Grains for a width × height specimen. Deterministic for a given spec (same bits on every
// call). The grain count is tuned so the measured mean equivalent-circle diameter is within
// about ±2 % of mean_size; mineral area fractions are within ±1 % (absolute) of their targets
// from about 50 grains on. Throws std::invalid_argument naming the field for a bad spec.
Microstructure generate_grains(const GrainSpec& spec, double width, double height);

// The grain of each point: the nearest seed in the stretched metric (the metric in which the
// elongated grains are ordinary Voronoi cells), ties to the lower grain index. Typical use:
// the nodes of a Mesh (host/mesh/mesh.hpp), grain_of_points(g, spec, mesh.x, mesh.y).
std::vector<int> grain_of_points(const Microstructure& g, const GrainSpec& spec,
                                 const std::vector<double>& x, const std::vector<double>& y);

// The unit normal of the boundary between grains a and b, pointing from a to b: along
// s_b − s_a for aspect 1; for stretched grains the physical normal of the bisector (the
// stretched-space normal mapped back with the inverse-transpose of the map back).
void boundary_normal(const Microstructure& g, const GrainSpec& spec, int a, int b, double& nx,
                     double& ny);

}  // namespace gbdvib
