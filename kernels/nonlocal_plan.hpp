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
};

// Throws std::invalid_argument unless length > 0.
NonlocalPlan plan_nonlocal(const ModelArrays& m, double length);

}  // namespace gbdvib
