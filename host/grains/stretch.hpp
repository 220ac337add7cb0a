// The stretched space of elongated grains: T maps physical coordinates to the space where the
// grains are ordinary Voronoi cells (the long axis, direction_deg, shrunk by sqrt(aspect), the
// short one stretched by it; det T = 1). Shared by the generator and the interface geometry,
// which must agree to the bit.
#pragma once
#include <cmath>

#include "host/grains/grains.hpp"

namespace gbdvib {

struct Stretch {
  double t00, t01, t10, t11;  // T, physical -> stretched
  explicit Stretch(const GrainSpec& s) {
    // Exact cos/sin for multiples of 90°, so axis-aligned grids give exactly axis-aligned
    // boundaries (cos(π/2) is 6e-17 in floating point).
    double d = std::fmod(s.direction_deg, 360.0);
    if (d < 0) d += 360.0;
    double c, sn;
    if (d == 0.0) c = 1, sn = 0;
    else if (d == 90.0) c = 0, sn = 1;
    else if (d == 180.0) c = -1, sn = 0;
    else if (d == 270.0) c = 0, sn = -1;
    else c = std::cos(d * M_PI / 180.0), sn = std::sin(d * M_PI / 180.0);
    const double r = std::sqrt(s.aspect);
    t00 = c / r, t01 = sn / r, t10 = -sn * r, t11 = c * r;  // rows: long axis/r, short axis·r
  }
  void map(double x, double y, double& X, double& Y) const {
    X = t00 * x + t01 * y;
    Y = t10 * x + t11 * y;
  }
  void unmap(double X, double Y, double& x, double& y) const {  // T⁻¹ (det T = 1)
    x = t11 * X - t01 * Y;
    y = -t10 * X + t00 * Y;
  }
  void transpose(double X, double Y, double& x, double& y) const {  // Tᵀ: normals back
    x = t00 * X + t10 * Y;
    y = t01 * X + t11 * Y;
  }
};

}  // namespace gbdvib
