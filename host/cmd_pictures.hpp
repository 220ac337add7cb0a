// `gbdvib pictures OUT_DIR [--every K] [--no-animation]`: the pictures of a finished (or
// running) run from OUT_DIR/snapshots.h5 alone: a failure picture per event snapshot, a frame
// per snapshot and, with ffmpeg on PATH, an animation of the frames.
#pragma once
#include <string>

namespace gbdvib {

struct PicturesOptions {
  int every = 1;               // frames of every K-th snapshot (the last one always)
  bool animation = true;       // OUT_DIR/animation.mp4 from the frames (ffmpeg)
  int width_px = 1000;         // picture width
  double magnification = 1.0;  // displacements drawn × this
  int frames_per_s = 10;       // of the animation
};

// Writes OUT_DIR/failure_<event>_<step>.png for every snapshot whose event is not "interval",
// OUT_DIR/frames/frame_NNNNN.png (earlier frames there are removed first) and
// OUT_DIR/animation.mp4. Returns 0; 1 when ffmpeg is missing or fails (after the PNGs are
// written, with a message on stderr). Throws std::runtime_error naming the file otherwise.
int cmd_pictures(const std::string& out_dir, const PicturesOptions& o);

}  // namespace gbdvib
