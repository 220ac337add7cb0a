// The stress–strain inset of the frames: the run's curve, small, with the frame's own moment
// marked on it, so that a frame shows where on the curve it stands.
#pragma once
#include <string>
#include <vector>

#include "host/pictures/picture.hpp"

namespace gbdvib {

struct StressStrainCurve {
  std::vector<double> strain;      // axial strain (1)
  std::vector<double> stress_MPa;  // axial stress (MPa)
  std::string source;              // where it came from, for the progress line
  bool empty() const { return strain.empty(); }
};

// The columns axial_strain and axial_stress_MPa of a run's timeseries.csv. Throws
// std::runtime_error naming the file (and the column) when it cannot be read or lacks them.
StressStrainCurve read_stress_strain(const std::string& csv_path);

// Draws the curve into the box (pixels: left, top, width, height): axes with the ranges in
// the corners, the curve in black, the point (strain, stress) as a red dot. Nothing for an
// empty curve.
void draw_stress_strain_inset(Canvas& cv, double left, double top, double width, double height,
                              const StressStrainCurve& c, double strain, double stress_MPa, double font_px);

}  // namespace gbdvib
