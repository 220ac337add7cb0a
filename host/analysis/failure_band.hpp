// The failure pattern as numbers (ours; docs/model.md, "Failure band"): the straight band of a
// given width through the specimen that holds the most cracks. The paper judges its failure
// patterns by eye (section 3.2: "a horizontal crack through the middle" in tension; Fig. 6b, a
// through-going shear band in compression); these figures let a run, and a spread of seeds, say
// the same in numbers: the band's angle, the share of all cracks inside it against the share of
// the specimen it covers, how much of its length holds cracks, and where it crosses the middle.
#pragma once
#include <cstdint>
#include <vector>

#include "host/model/model.hpp"

namespace gbdvib {

struct CrackPoint {
  double x = 0, y = 0;  // m, reference configuration
};

// One point per crack: a ruptured bond at its reference midpoint, an angle ruptured by ε_θ at
// its cell's reference centroid. `masks` holds one rupture mask per cell in HostModel::blocks()
// order (StateSnapshot::rupture_mask).
std::vector<CrackPoint> crack_points(const HostModel& m, const std::vector<std::uint32_t>& masks);

struct FailureBand {
  double angle_deg = 0;      // the band's direction from the x axis, in [0, 180)
  double offset = 0;         // m: its centre line n·q = offset, n = (−sin θ, cos θ)
  std::size_t cracks = 0;    // cracks inside it
  double share = 0;          // of all cracks (0 when there are none)
  double area_fraction = 0;  // of the box's area that the band covers: the share uniform damage would give
  double coverage = 0;       // of its centre line's chord through the box: the share of bins of one
                             // band width along it that hold a crack of the band
  double height_fraction = 0;  // the midpoint of its centre line's chord through the box: its
                               // height over the box's, from the bottom (a horizontal band: its height)
};

struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // m
};

// The band of width `width` (m) that holds the most points beyond what evenly spread damage
// would put in it (the count less n times its share of the box's area), scanned over directions
// every `step_deg` degrees from 0 (ties: the smaller angle) and centred on the midpoint of its
// outermost points; then its direction refined to the principal axis of its points, kept when
// that band holds at least as many points. Why the excess and not the count: of evenly spread damage
// the count alone picks the longest chord (the diagonal), as if it were a band.
FailureBand find_failure_band(const std::vector<CrackPoint>& points, const Box& box, double width,
                              double step_deg = 1.0);

// The band width of a model: two mean grain diameters (√(4A/π), A the box's area over the
// grains), because an inter-granular crack follows the boundaries and strays from its line by
// about a grain either side; a model without grains (one grain): a tenth of the box's shorter side.
double failure_band_width(const HostModel& m, const Box& box);

// The chord of the line {q : n·q = d} (n a unit normal) through the box: its two ends (false
// when the line misses the box). A band's edges are its lines at d = offset ± width / 2.
bool chord(const Box& box, double nx, double ny, double d, double& ax, double& ay, double& bx, double& by);

// The box of the model's reference node positions.
Box specimen_box(const HostModel& m);

}  // namespace gbdvib
