// The grains as drawn (the Voronoi polygons) against the grains as meshed (the cells the run
// gives each grain's material): per grain both areas and the cells, and the distribution of
// their sizes, for `gbdvib grains`' grain_sizes.csv and grains_statistics.txt. At 1 mm a grain
// of the paper's granite is about two cells, so the two can differ much.
#pragma once
#include <string>
#include <vector>

#include "host/model/grain_model.hpp"
#include "host/mesh/mesh.hpp"

namespace gbdvib {

struct GrainSize {
  int grain = 0, mineral = 0;
  double ideal_area = 0;   // m²: the clipped Voronoi polygon
  double meshed_area = 0;  // m²: the cells whose first node is in the grain (the run's assignment)
  int cells = 0;           // those cells
  bool at_side = false;    // the polygon touches the specimen's sides (its size is clipped)
};
// Equivalent-circle diameter of an area, √(4A/π) (m).
double equivalent_diameter(double area);

// Per grain, in grain order. Throws std::invalid_argument when the model is not the mesh's.
std::vector<GrainSize> grain_sizes(const Mesh& mesh, const GrainModel& gm, double width, double height);

// Counts of the equivalent diameters, ideal and meshed, in bins of bin_width from 0; the last
// bin holds everything from its lower edge up (a grain with no cell: meshed diameter 0).
struct SizeHistogram {
  double bin_width = 0;  // m
  std::vector<int> ideal, meshed;
};
SizeHistogram size_histogram(const std::vector<GrainSize>& g, double bin_width, int bins);

// The CSV: grain, mineral (its name), ideal_area_mm2, ideal_diameter_mm, cells, meshed_area_mm2,
// meshed_diameter_mm, at_side (0/1); a header line, a row per grain.
std::string grain_sizes_csv(const std::vector<GrainSize>& g, const std::vector<std::string>& mineral_names);

}  // namespace gbdvib
