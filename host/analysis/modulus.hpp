// Young's modulus from the linear part of a stress–strain curve.
#pragma once
#include <string>
#include <vector>

namespace gbdvib {

struct ModulusFit {
  double E = 0;          // Pa
  double intercept = 0;  // Pa
  int points = 0;
  double r2 = 0;         // coefficient of determination of the fit
  std::string method;
};

// Least-squares slope of stress against strain over the pre-peak points whose stress lies
// between lo·peak and hi·peak (defaults 10 % and 50 %). Stress in Pa, strain dimensionless.
ModulusFit fit_modulus(const std::vector<double>& strain, const std::vector<double>& stress,
                       double lo = 0.1, double hi = 0.5);

}  // namespace gbdvib
