// Pictures of the specimen (PNG, drawn with Cairo): a small core, Frame + Canvas, that maps
// specimen coordinates (m, y up) to pixels (y down) and draws on an opaque white picture, and
// the grains picture of `gbdvib grains` on it. Later pictures (failure patterns) reuse the core.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "host/case/case_spec.hpp"
#include "host/model/grain_model.hpp"
#include "host/mesh/mesh.hpp"

typedef struct _cairo cairo_t;                  // <cairo.h>; only host/pictures/picture.cpp needs it
typedef struct _cairo_surface cairo_surface_t;

namespace gbdvib {

// The colour (r, g, b in [0,1]) of mineral `index`: a fixed palette, so the same index looks
// the same in every picture. 0 light grey (quartz-like), 1 pink (feldspar), 2 dark brown
// (biotite), then green, blue, gold, purple, teal, orange, slate, then golden-angle hues.
// A negative index (no mineral) is mid grey.
std::array<double, 3> mineral_colour(int index);

// Where the specimen lands in a picture: pixel = origin + px_per_m · (x, −y). Pixel (i, j)
// covers [i, i+1) × [j, j+1), j counted from the top.
struct Frame {
  int width_px = 0, height_px = 0;       // the whole picture
  double origin_x_px = 0, origin_y_px = 0;  // pixel position of the specimen point (0, 0)
  double px_per_m = 1;
  double spec_width_m = 0, spec_height_m = 0;  // the specimen [0,w] × [0,h] (m)
  double x_px(double x) const { return origin_x_px + px_per_m * x; }
  double y_px(double y) const { return origin_y_px - px_per_m * y; }
  // The specimen rectangle in pixels.
  double left_px() const { return x_px(0); }
  double right_px() const { return x_px(spec_width_m); }
  double top_px() const { return y_px(spec_height_m); }
  double bottom_px() const { return y_px(0); }
};

struct Margins {
  double left = 0, right = 0, top = 0, bottom = 0;  // px
};

// A width_m × height_m specimen in a picture width_px wide, inside the margins, aspect kept:
// the height follows. Throws std::invalid_argument when nothing of the specimen would show.
Frame fit_frame(double width_m, double height_m, int width_px, const Margins& margins);

// An opaque picture to draw on, white to begin with. Paths are built in specimen coordinates
// (m) or in pixels, then filled or stroked; cr() gives the raw Cairo context for the rest.
class Canvas {
 public:
  explicit Canvas(const Frame& frame);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  const Frame& frame() const { return frame_; }
  cairo_t* cr() const { return cr_; }

  void colour(const std::array<double, 3>& rgb, double alpha = 1.0);
  // paths in specimen coordinates (m)
  void move_to(double x, double y);
  void line_to(double x, double y);
  void polygon(const std::vector<double>& x, const std::vector<double>& y);  // closed
  void polygon(const double* x, const double* y, std::size_t n);
  void rectangle(double x0, double y0, double x1, double y1);
  void specimen_outline() { rectangle(0, 0, frame_.spec_width_m, frame_.spec_height_m); }
  // a path in pixels
  void rectangle_px(double x, double y, double w, double h);
  void fill();                    // fills and clears the path
  void stroke(double width_px);   // strokes and clears the path
  void clip_to_specimen();        // later drawing only inside the specimen
  void reset_clip();

  // Text (Cairo's toy API, sans-serif) with its baseline at y_px; align 0 left, 0.5 centred,
  // 1 right of x_px.
  void text(double x_px, double y_px, const std::string& s, double size_px, double align = 0.0);
  double text_width(const std::string& s, double size_px) const;
  // A scale bar of a round length in mm (1, 2, 5 × 10^k), at most max_len_px long, its left
  // end at (x_px, y_px) (its top edge), labelled on its right. Returns its length (mm).
  double scale_bar(double x_px, double y_px, double max_len_px, double font_px);

  // The picture as a PNG, written to path.tmp then renamed. Throws std::runtime_error.
  void write_png(const std::string& path) const;

 private:
  Frame frame_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

// The layout of the grains picture of a case width_px wide: the specimen with a margin, a title
// above, the scale bar below and the legend to the right.
Frame grains_picture_frame(const CaseSpec& cs, int width_px);

// The specimen with each grain filled in its mineral's colour, the grain boundaries as thin
// dark lines (the Microstructure's polygons), a title, a legend of the minerals with their
// measured area fractions and a scale bar in mm; width_px wide, the height from the specimen's
// aspect (grains_picture_frame). Written to path.tmp then renamed.
void draw_grains_png(const std::string& path, const Mesh& mesh, const GrainModel& gm, const CaseSpec& cs,
                     int width_px);

}  // namespace gbdvib
