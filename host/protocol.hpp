// Loading protocols: which nodes the platens hold and how they move, for uniaxial compression
// and direct tension between displacement-controlled platens.
#pragma once
#include <cstdint>
#include <vector>

#include "case_spec.hpp"
#include "mesh.hpp"

namespace gbdvib {

struct Constraints {
  std::vector<int> held;            // nodes with at least one held component
  std::vector<std::uint8_t> mask;   // per held node: bit 0 x held, bit 1 y held
  std::vector<double> vx, vy;       // per held node: prescribed velocity (m/s) at full rate
  std::vector<int> top, bottom;     // platen nodes (node ids)
  double loaded_width = 0.0;        // m: the axial stress is the platen force over width · t
  double top_velocity = 0.0;        // m/s, signed: the top platen's y velocity at full rate
  int stress_sign = 1;              // +1: compression reported positive; −1: tension positive
};

Constraints make_platens(const Mesh& mesh, const CaseSpec& cs);

// Loading ramp: the factor on the platen velocity at time t.
double ramp_scale(const CaseSpec& cs, double t);

}  // namespace gbdvib
