// Fragments and burst metrics from a state: connected components over intact bonds, the main
// body, the fragments ejected out of the free face, and the failure area (MODEL.md; issue 4).
#pragma once
#include <cstdint>
#include <vector>

#include "kernels/engine.hpp"
#include "model.hpp"

namespace gbdvib {

struct FragmentOptions {
  double normal_x = 1.0, normal_y = 0.0;  // outward normal of the free (unloaded) face
  double speed_threshold = 1.0;           // m/s: an ejected fragment moves out faster than this
};

// Crack classes (MODEL.md) counted from rupture masks: intra-granular tensile (a ruptured grain
// bond), intra-granular shear (a ruptured angle), inter-granular tensile / shear (a ruptured
// interface bond without / with its shear bit).
struct CrackCounts {
  long long intra_tensile = 0, intra_shear = 0, inter_tensile = 0, inter_shear = 0;
};

struct FragmentStats {
  int fragments = 0;               // connected components over intact bonds (isolated nodes count)
  int main_body_nodes = 0;         // nodes of the heaviest component (the main body)
  double main_body_mass = 0;       // kg per m
  int detached = 0;                // components other than the main body
  int ejected = 0;                 // detached, centre-of-mass speed out of the face > threshold
  double ejected_mass = 0;         // kg per m
  double max_ejection_speed = 0;   // m/s: largest centre-of-mass speed along the normal
  double mean_ejection_speed = 0;  // m/s: mass-weighted mean of the same over ejected fragments
  double ejected_kinetic_energy = 0;  // J per m: Σ ½ m v² over the nodes of ejected fragments
  double failure_area = 0;         // m² (plane area): area of cells with a ruptured bond or angle
  double failure_area_fraction = 0;  // of the specimen's area
  long long tensile_cracks = 0;    // intra-granular tensile + inter-granular tensile
  long long shear_cracks = 0;      // intra-granular shear + inter-granular shear
  double tensile_shear_ratio = 0;  // tensile / shear (0 when no shear crack)
  CrackCounts cracks;              // the four classes behind tensile_cracks and shear_cracks
};

// Per node: the component it belongs to (0 … fragments−1, ordered by the lowest node id).
// `broken` holds one rupture mask per cell in HostModel::blocks() order. O(cells).
std::vector<int> fragment_labels(const HostModel& m, const std::vector<std::uint32_t>& broken);

CrackCounts count_cracks(const HostModel& m, const std::vector<std::uint32_t>& broken);

// Everything above for one state (positions are not needed: fragments follow the bonds).
// The main body is the heaviest fragment (ties: the lowest label); max_ejection_speed is the
// largest centre-of-mass speed along the normal over the detached fragments (0 when none
// moves out). Throws std::invalid_argument when the state does not match the model.
FragmentStats analyse_fragments(const HostModel& m, const StateSnapshot& st, const FragmentOptions& o);

}  // namespace gbdvib
