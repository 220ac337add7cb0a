// Loading protocols: which nodes the platens and lateral faces hold, how the platens move, and
// the confining loads, for the four tests (uniaxial and confined compression, direct tension,
// the single face unloading test).
#pragma once
#include <cstdint>
#include <vector>

#include "host/case/case_spec.hpp"
#include "common/model_arrays.hpp"
#include "host/mesh/mesh.hpp"

namespace gbdvib {

// The engine's held nodes and loads (common/model_arrays.hpp) with what the protocol and the
// run loop need besides.
struct Constraints : BoundaryArrays {
  std::vector<int> left, right;     // lateral face nodes (x = x_min, x = x_max), ascending y
  double loaded_width = 0.0;        // m: the axial stress is the platen force over width · t
  double top_velocity = 0.0;        // m/s, signed: the top platen's y velocity at full rate
  int stress_sign = 1;              // +1: compression reported positive; −1: tension positive
  // Per held node: what the platens alone hold. The SFUT's release sets the right face's
  // nodes to this (a corner node of a rough platen stays held in x by the platen).
  std::vector<std::uint8_t> platen_mask;
  // Confined compression with loading.confining_stage = "hydrostatic": the held masks during the
  // confining stage, the top face free in y under the pressure (empty otherwise: bc.mask).
  std::vector<std::uint8_t> confining_mask;
};

Constraints make_platens(const Mesh& mesh, const CaseSpec& cs);

// The held-node masks after the SFUT's release of the right face (same order as bc.held).
std::vector<std::uint8_t> held_masks_after_release(const Constraints& bc);
// The same with the released face as a retreating wall (sfut.release_speed_m_s): the nodes the
// sudden release frees keep their x hold, with the wall bit (common/held_bits.hpp).
std::vector<std::uint8_t> held_masks_with_retreating_wall(const Constraints& bc);

// Loading ramp: the factor on the platen velocity at time t after the platens start.
double ramp_scale(const CaseSpec& cs, double t);

}  // namespace gbdvib
