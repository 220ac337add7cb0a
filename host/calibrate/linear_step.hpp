// The step of a calibration's linear stage (docs/calibration.md, `stages.method = "linear"`):
// from the stage's evaluations so far, the parameter value to evaluate next, or why to stop.
// The first step takes the figure as proportional to the parameter (value / figure, the only
// reading one point allows). From the second on, the two latest points give a secant, so that a
// figure with an offset (a UCS with a frictional part beside the cohesion's) is not overshot;
// when the two points say the figure does not follow the parameter (it moved less than twice the
// standard error of the difference of the seed means, or against the parameter, where
// proportionality says it moves with it), the stage stops: another step would be a guess.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace gbdvib {

struct LinearPoint {
  double x = 0;         // the parameter's value
  double f = 0, sd = 0; // the target figure's seed mean and sample standard deviation (NaN or 0 with one seed)
  std::size_t n = 1;    // seeds
};

struct LinearStep {
  std::optional<double> x;  // the next value; empty: stop
  std::string why;          // why it stops (empty when it goes on)
};

// `history`: the stage's completed evaluations in order (at least one); `want` the target value;
// the next value is clamped to [lower, upper] and the stage stops when it would not move.
LinearStep linear_step(const std::vector<LinearPoint>& history, double want, double lower, double upper);

}  // namespace gbdvib
