#include "host/analysis/modulus.hpp"

#include <cstdio>

namespace gbdvib {

ModulusFit fit_modulus(const std::vector<double>& strain, const std::vector<double>& stress,
                       double lo, double hi) {
  ModulusFit fit;
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "least-squares slope of axial stress vs strain over pre-peak samples at %g-%g %% of peak stress",
                100 * lo, 100 * hi);
  fit.method = buf;
  std::size_t ipeak = 0;
  for (std::size_t i = 0; i < stress.size(); ++i)
    if (stress[i] > stress[ipeak]) ipeak = i;
  if (stress.empty() || stress[ipeak] <= 0.0) return fit;
  const double peak = stress[ipeak];
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  int n = 0;
  for (std::size_t i = 0; i <= ipeak; ++i) {
    if (stress[i] < lo * peak || stress[i] > hi * peak) continue;
    const double x = strain[i], y = stress[i];
    sx += x; sy += y; sxx += x * x; sxy += x * y; syy += y * y;
    ++n;
  }
  fit.points = n;
  if (n < 2) return fit;
  const double den = n * sxx - sx * sx;
  if (den <= 0.0) return fit;
  fit.E = (n * sxy - sx * sy) / den;
  fit.intercept = (sy - fit.E * sx) / n;
  const double ss_tot = syy - sy * sy / n;
  double ss_res = 0.0;
  for (std::size_t i = 0; i <= ipeak; ++i) {
    if (stress[i] < lo * peak || stress[i] > hi * peak) continue;
    const double r = stress[i] - (fit.E * strain[i] + fit.intercept);
    ss_res += r * r;
  }
  fit.r2 = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 1.0;
  return fit;
}

}  // namespace gbdvib
