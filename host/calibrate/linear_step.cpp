// The linear stage's step rule: proportional from one point, a secant from two (linear_step.hpp).
#include "host/calibrate/linear_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gbdvib {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.5g", v);
  return b;
}

// The variance of a seed mean; 0 where one seed gives no spread.
double mean_variance(const LinearPoint& p) {
  return p.n > 1 && std::isfinite(p.sd) ? p.sd * p.sd / double(p.n) : 0.0;
}

}  // namespace

LinearStep linear_step(const std::vector<LinearPoint>& history, double want, double lower, double upper) {
  const LinearPoint& b = history.back();
  if (!(b.f * want > 0))
    return {std::nullopt, "the figure is " + num(b.f) + ", of another sign than " + num(want) +
                              ": no factor scales one into the other"};
  if (b.x == 0 && history.size() == 1)
    return {std::nullopt, "the parameter is 0: no factor scales it (start it off 0, or use bobyqa)"};
  double nx = b.x * want / b.f;
  // The latest point at another parameter value than this one: the secant's other end.
  const LinearPoint* a = nullptr;
  for (auto it = history.rbegin() + 1; it != history.rend() && history.size() > 1; ++it)
    if (it->x != b.x) {
      a = &*it;
      break;
    }
  if (a) {
    const double df = b.f - a->f, dx = b.x - a->x;
    const double se = std::sqrt(mean_variance(*a) + mean_variance(b));
    const std::string moved = "from " + num(a->x) + " to " + num(b.x) + " the figure moved " + num(a->f) + " -> " +
                              num(b.f);
    if (std::abs(df) <= 2 * se || df == 0)
      return {std::nullopt, moved + ", within twice the standard error of the difference of its seed means (" +
                                num(2 * se) + "): it does not follow the parameter here"};
    const double slope = df / dx;
    if (slope * (b.f / b.x) < 0)
      return {std::nullopt, moved + ": against the parameter, where the first step took it as proportional"};
    nx = b.x + (want - b.f) / slope;
  }
  nx = std::clamp(nx, lower, upper);
  if (nx == b.x) return {std::nullopt, "the parameter would leave its bounds [" + num(lower) + ", " + num(upper) + "]"};
  return {nx, ""};
}

}  // namespace gbdvib
