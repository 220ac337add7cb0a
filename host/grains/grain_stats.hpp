// Measured statistics of a Microstructure (host/grains/grains.hpp): what the tests and the run
// report compare with the GrainSpec that asked for it.
#pragma once
#include <vector>

#include "host/grains/grains.hpp"

namespace gbdvib {

struct GrainStats {
  int grains = 0;
  double mean_size = 0;                  // measured mean equivalent-circle diameter sqrt(4A/π) (m)
  std::vector<double> fractions;         // measured area fraction per mineral
  // Internal grain-boundary length per orientation bin: 18 bins of 10° over [0,180) (bin 0:
  // within 10° above horizontal, bin 9: [90°,100°)), normalised to sum 1; specimen sides excluded.
  std::vector<double> orientation_hist;
  double boundary_length = 0;            // internal grain-boundary length (m)
  // Over the grains not touching the specimen's sides (clipping would bias the shape):
  double mean_aspect = 0;                // mean sqrt(λ_max/λ_min) of each grain's second-moment tensor
  double mean_long_axis_deg = 0;         // axial mean long-axis direction, degrees from x, in [0,180)
  double long_axis_spread_deg = 0;       // RMS axial deviation of the long axes from that mean
};

GrainStats grain_statistics(const Microstructure& g, int num_minerals, double width, double height);

}  // namespace gbdvib
