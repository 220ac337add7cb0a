// What a failure picture shows, decided before its layout (the legend's size depends on it):
// the crack counts, the values of a scalar mode and their scale, the fragment marks, the
// legend's items, and each cell's fill. Internal to failure_picture.cpp, apart so that the
// drawing stays one job.
#pragma once
#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include "host/analysis/failure_band.hpp"

#include "host/pictures/failure_picture.hpp"
#include "host/pictures/fragment_marks.hpp"
#include "host/pictures/picture_legend.hpp"

namespace gbdvib {

// The font size (px) of a picture width_px wide: every other measure follows it.
inline double failure_font(int width_px) { return std::clamp(width_px / 55.0, 10.0, 22.0); }

// What one picture shows.
struct Scene {
  CrackClassCounts counts;
  bool cracks = false;         // the crack lines are drawn (not over a scale of values)
  std::vector<double> values;  // scalar modes: per cell, SI unit
  double top = 1;              // scalar modes: the scale's top, SI unit
  bool marks_on = false;
  FragmentMarks marks;
  std::optional<FailureBand> band;  // with FailurePictureOptions::band_width > 0 and a crack
  Legend legend;
};

// The scene of one snapshot. Throws std::invalid_argument for --cracks-only with a colour mode.
Scene scene_of(const HostModel& m, const StateSnapshot& st, const FailurePictureOptions& o);

// Per cell a colour key and the colour of each key: cells of one key are filled as one path.
struct CellColours {
  std::vector<int> key;
  std::vector<std::array<double, 3>> colour;
};

CellColours cell_colours(const HostModel& m, const Scene& sc, const FailurePictureOptions& o);

}  // namespace gbdvib
