// `gbdvib pictures RUN_DIR [--out DIR] [--colour-by MODE | --cracks-only] [--every K]
// [--no-animation]`: the pictures of a finished (or running) run from RUN_DIR/snapshots.h5 (and
// its timeseries.csv for the frames' stress–strain inset): a failure picture per event
// snapshot, a frame per snapshot and, with ffmpeg on PATH, an animation of the frames.
#pragma once
#include <string>

namespace gbdvib {

struct PicturesOptions {
  int every = 1;               // frames of every K-th snapshot (the last one always)
  bool animation = true;       // OUT_DIR/animation.mp4 from the frames (ffmpeg)
  int width_px = 1000;         // picture width
  double magnification = 1.0;  // displacements drawn × this
  int frames_per_s = 10;       // of the animation
  std::string out;             // where the pictures go; empty: the run's folder
  std::string colour_by = "mineral";  // ColourBy's name (picture_fields.hpp)
  bool cracks_only = false;    // the cells pale, only the cracks coloured
  double ejection_speed = 1.0;  // m/s out of the free face (+x, the SFUT's): ejected pieces are marked
  bool inset = true;           // frames carry the stress–strain inset (from RUN_DIR/timeseries.csv)
};

// Writes OUT/failure_<event>_<step>.png for every snapshot whose event is not "interval",
// OUT/frames/frame_NNNNN.png (earlier frames there are removed first) and OUT/animation.mp4,
// OUT being o.out (created) or the run's folder. Returns 0; 1 when ffmpeg is missing or fails
// (after the PNGs are written, with a message on stderr). Throws std::invalid_argument for an
// unknown colour mode or a colour mode with --cracks-only, std::runtime_error naming the file
// otherwise.
int cmd_pictures(const std::string& run_dir, const PicturesOptions& o);

}  // namespace gbdvib
