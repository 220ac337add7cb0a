// The failure pattern picture (PNG, on the Cairo core of picture.hpp): the deformed specimen
// with its cells coloured by mineral, damage, displacement, velocity or fragment (or pale, the
// cracks alone), the ruptured bonds and angles drawn by crack class, the ejected fragments
// outlined with their velocity arrows, a title (case, event, strain, stress), a legend with
// the counts and, in frames, a stress–strain inset.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kernels/engine.hpp"
#include "host/analysis/fragments.hpp"
#include "host/model/model.hpp"
#include "host/pictures/picture.hpp"
#include "host/pictures/picture_fields.hpp"
#include "host/pictures/picture_inset.hpp"
#include "host/io/snapshots.hpp"

namespace gbdvib {

struct CrackClassCounts {
  std::array<long long, 4> n{};  // by CrackClass: ruptured bonds (tensile, inter shear), ruptured angles (intra shear)
};
// The crack classes counted from the rupture masks, as the run's samples count them.
CrackClassCounts count_crack_classes(const HostModel& m, const std::vector<std::uint32_t>& masks);
// A saturated colour per crack class, apart from every mineral colour of the first palette.
std::array<double, 3> crack_colour(int crack_class);
// The fill of an interface cell whose first node's grain is of mineral `index`: a darker shade
// of the mineral's colour, a lighter one for a dark mineral (biotite), so grain boundaries show.
std::array<double, 3> interface_colour(int mineral);

// The fills of the fragment colouring: the main body, debris, and the detached fragments by
// their mass rank (0 the heaviest; ten saturated colours, repeated), apart from the greys and
// each other; the cracks-only view fills every cell pale.
constexpr std::array<double, 3> main_body_colour{0.80, 0.80, 0.80};
constexpr std::array<double, 3> debris_colour{0.15, 0.15, 0.15};
constexpr std::array<double, 3> cracks_only_fill{0.93, 0.93, 0.93};
constexpr std::array<double, 3> band_colour{0.0, 0.55, 0.2};  // the failure band's edges: no crack or mineral is green
std::array<double, 3> fragment_colour(int rank);

// The region of the specimen plane a picture shows (m).
struct ViewBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return !(x1 > x0) || !(y1 > y0); }
};

struct FailurePictureOptions {
  int width_px = 1000;
  double magnification = 1.0;  // displacements drawn × this (1: the true deformed shape)
  std::string case_name;       // the title's first word (empty: none)
  // What is shown; empty: failure_view() of the snapshot. A series of frames passes one view.
  ViewBox view;
  ColourBy colour_by = ColourBy::mineral;
  // The cells in one pale grey, only the cracks in colour (and drawn wider); with
  // ColourBy::mineral only (draw_failure_png refuses another mode).
  bool cracks_only = false;
  // The top of the colour scale of a scalar mode, in the value's SI unit; 0: the snapshot's own
  // largest value. A series of frames passes one, so that a colour means one value in all.
  double scale_top = 0;
  // Ejected pieces (mark_fragments): outlined fragments with their velocity arrows, dots for
  // debris. The run's free face and threshold; mark_ejected false draws none.
  FragmentOptions fragments;
  bool mark_ejected = true;
  // The run's stress–strain curve for the inset, this snapshot marked on it; null: no inset.
  const StressStrainCurve* curve = nullptr;
  // > 0: the failure band of this width (m; host/analysis/failure_band.hpp) drawn over the
  // specimen, its two edges dashed, its angle and share in the legend; 0: none.
  double band_width = 0;
};

// The reference specimen and the drawn (magnified) positions, but at most half the specimen's
// size beyond it on each side: fragments flying off do not shrink the specimen to a dot.
ViewBox failure_view(const HostModel& m, const StateSnapshot& st, double magnification);

// The frame of the picture draw_failure_png draws for these arguments: its size in pixels and
// where a specimen point lands (Frame::x_px, y_px; the view's corner need not be the origin).
Frame failure_picture_frame(const HostModel& m, const StateSnapshot& st, const FailurePictureOptions& o);

// The file name of the failure picture of an event: "failure_<event>_<step, 9 digits>.png", the
// event's characters outside [A-Za-z0-9_-] as '_' (the run loop and `gbdvib pictures` agree).
std::string failure_picture_name(const std::string& event, long long step);

// Draws the picture and writes it to path (path.tmp, then renamed). Throws std::runtime_error
// naming the file, std::invalid_argument when the snapshot is not of the model.
void draw_failure_png(const std::string& path, const HostModel& m, const StateSnapshot& st, const SnapshotMeta& meta,
                      const FailurePictureOptions& o);

}  // namespace gbdvib
