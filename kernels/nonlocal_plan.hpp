// The neighbourhoods of the nonlocal reading (kernels/nonlocal_stress.hpp), made once on the host
// from the model's arrays: for each interface cell, the interface cells whose centroids (in the
// reference configuration) lie within ℓ of its own, and its volume over theirs. Plain C++.
#pragma once
#include <vector>

#include "common/model_arrays.hpp"

namespace gbdvib {

struct NonlocalPlan {
  std::vector<int> ptr, idx;  // CSR over the interface cells (tri_if's, then quad_if's), ascending
  std::vector<double> scale;  // V(g) / Σ V(g') over g's neighbours
  std::vector<double> volume;  // V(g)
  int max_neighbours = 0;      // the longest row of the CSR
  // The screen's bins (only those holding an interface cell, in the order of their first cell):
  std::vector<int> bin_of;                 // per interface cell, its bin
  std::vector<int> bin_ptr, bin_cells;     // CSR: the cells of each bin, ascending
  std::vector<int> near_ptr, near_bins;    // CSR: the bins holding a neighbour of a cell of the bin, ascending
};

// Throws std::invalid_argument unless length > 0.
NonlocalPlan plan_nonlocal(const ModelArrays& m, double length);

}  // namespace gbdvib
