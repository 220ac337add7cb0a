#include "host/pictures/picture.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "host/case/atomic_file.hpp"
#include "host/grains/grain_stats.hpp"

namespace gbdvib {

std::array<double, 3> mineral_colour(int index) {
  static const std::array<double, 3> palette[] = {
      {0.86, 0.86, 0.84},  // quartz-like light grey
      {0.94, 0.68, 0.68},  // feldspar pink
      {0.36, 0.22, 0.12},  // biotite dark brown
      {0.52, 0.68, 0.36},  // green
      {0.36, 0.54, 0.80},  // blue
      {0.93, 0.78, 0.30},  // gold
      {0.58, 0.42, 0.72},  // purple
      {0.30, 0.68, 0.66},  // teal
      {0.90, 0.52, 0.22},  // orange
      {0.32, 0.36, 0.44},  // slate
  };
  constexpr int n = int(sizeof palette / sizeof palette[0]);
  if (index < 0) return {0.5, 0.5, 0.5};
  if (index < n) return palette[index];
  // golden-angle hues at two lightness levels (HSV with s 0.55, v 0.85 or 0.65)
  const double h = std::fmod(0.11 + 0.618033988749895 * (index - n), 1.0) * 6.0;
  const double v = (index - n) % 2 ? 0.65 : 0.85, s = 0.55;
  const double c = v * s, x = c * (1 - std::fabs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (int(h)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  return {r + m, g + m, b + m};
}

Frame fit_frame(double width_m, double height_m, int width_px, const Margins& mg) {
  if (!(width_m > 0) || !(height_m > 0)) throw std::invalid_argument("fit_frame: the specimen has no area");
  const double inner = width_px - mg.left - mg.right;
  if (inner < 8) throw std::invalid_argument("fit_frame: " + std::to_string(width_px) +
                                             " px leave no room for the specimen within the margins");
  Frame f;
  f.spec_width_m = width_m;
  f.spec_height_m = height_m;
  f.px_per_m = inner / width_m;
  f.width_px = width_px;
  const double spec_h_px = f.px_per_m * height_m;
  f.height_px = int(std::ceil(mg.top + spec_h_px + mg.bottom));
  f.origin_x_px = mg.left;
  f.origin_y_px = mg.top + spec_h_px;
  return f;
}

Canvas::Canvas(const Frame& frame) : frame_(frame) {
  if (frame.width_px < 1 || frame.height_px < 1 || frame.width_px > 32767 || frame.height_px > 32767)
    throw std::invalid_argument("Canvas: a picture of " + std::to_string(frame.width_px) + " × " +
                                std::to_string(frame.height_px) + " px");
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, frame.width_px, frame.height_px);
  cr_ = cairo_create(surface_);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS || cairo_status(cr_) != CAIRO_STATUS_SUCCESS) {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
    throw std::runtime_error("Canvas: cannot create a picture of " + std::to_string(frame.width_px) + " × " +
                             std::to_string(frame.height_px) + " px");
  }
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

void Canvas::colour(const std::array<double, 3>& rgb, double alpha) {
  cairo_set_source_rgba(cr_, rgb[0], rgb[1], rgb[2], alpha);
}
void Canvas::move_to(double x, double y) { cairo_move_to(cr_, frame_.x_px(x), frame_.y_px(y)); }
void Canvas::line_to(double x, double y) { cairo_line_to(cr_, frame_.x_px(x), frame_.y_px(y)); }
void Canvas::polygon(const double* x, const double* y, std::size_t n) {
  if (n < 2) return;
  move_to(x[0], y[0]);
  for (std::size_t k = 1; k < n; ++k) line_to(x[k], y[k]);
  cairo_close_path(cr_);
}
void Canvas::polygon(const std::vector<double>& x, const std::vector<double>& y) {
  polygon(x.data(), y.data(), std::min(x.size(), y.size()));
}
void Canvas::rectangle(double x0, double y0, double x1, double y1) {
  const double a = frame_.x_px(x0), b = frame_.x_px(x1), c = frame_.y_px(y0), d = frame_.y_px(y1);
  cairo_rectangle(cr_, std::min(a, b), std::min(c, d), std::fabs(b - a), std::fabs(d - c));
}
void Canvas::rectangle_px(double x, double y, double w, double h) { cairo_rectangle(cr_, x, y, w, h); }
void Canvas::fill() { cairo_fill(cr_); }
void Canvas::stroke(double width_px) {
  cairo_set_line_width(cr_, width_px);
  cairo_stroke(cr_);
}
void Canvas::clip_to_specimen() {
  cairo_new_path(cr_);
  specimen_outline();
  cairo_clip(cr_);
}
void Canvas::reset_clip() { cairo_reset_clip(cr_); }

void Canvas::text(double x_px, double y_px, const std::string& s, double size_px, double align) {
  cairo_set_font_size(cr_, size_px);
  double dx = 0;
  if (align != 0.0) {
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    dx = -align * e.x_advance;
  }
  cairo_move_to(cr_, x_px + dx, y_px);
  cairo_show_text(cr_, s.c_str());
  cairo_new_path(cr_);
}

double Canvas::text_width(const std::string& s, double size_px) const {
  cairo_save(cr_);
  cairo_set_font_size(cr_, size_px);
  cairo_text_extents_t e;
  cairo_text_extents(cr_, s.c_str(), &e);
  cairo_restore(cr_);
  return e.x_advance;
}

double Canvas::scale_bar(double x_px, double y_px, double max_len_px, double font_px) {
  const double max_mm = max_len_px / (frame_.px_per_m * 1e-3);
  if (!(max_mm > 0)) return 0;
  double len = std::pow(10.0, std::floor(std::log10(max_mm)));
  for (double f : {5.0, 2.0})
    if (len * f <= max_mm) {
      len *= f;
      break;
    }
  const double w = len * 1e-3 * frame_.px_per_m, h = std::max(2.0, 0.35 * font_px);
  colour({0, 0, 0});
  rectangle_px(x_px, y_px, w, h);
  fill();
  char label[32];
  std::snprintf(label, sizeof label, "%g mm", len);
  text(x_px + w + 0.5 * font_px, y_px + h * 0.5 + 0.36 * font_px, label, font_px);
  return len;
}

void Canvas::write_png(const std::string& path) const {
  cairo_surface_flush(surface_);
  AtomicFile file(path, "the picture");
  const cairo_status_t st = cairo_surface_write_to_png(surface_, file.tmp().c_str());
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot write the picture: " + cairo_status_to_string(st));
  file.commit();
}

namespace {

// The grains picture's measures, all from the font size, which follows the width.
struct GrainsLayout {
  double font = 12, margin = 12, swatch = 12, row = 18, legend_x = 0, legend_y = 0;
  Frame frame;
};

std::vector<std::string> mineral_names(const CaseSpec& cs) {
  std::vector<std::string> names;
  if (cs.has_grains())
    for (const Material& m : cs.minerals) names.push_back(m.name);
  else
    names.push_back(cs.material.name);
  return names;
}

std::string legend_line(const std::string& name, double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "  %.1f %%", 100 * fraction);
  return name + buf;
}

GrainsLayout grains_layout(const CaseSpec& cs, int width_px) {
  GrainsLayout L;
  L.font = std::clamp(width_px / 50.0, 10.0, 22.0);
  L.margin = std::round(L.font);
  L.swatch = L.font;
  L.row = 1.6 * L.font;
  // measure the legend's widest line with a scratch context
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
  cairo_t* cr = cairo_create(s);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, L.font);
  double text_w = 0;
  std::vector<std::string> lines = mineral_names(cs);
  for (std::string& l : lines) l = legend_line(l, 1.0);  // "100.0 %": the widest fraction
  lines.push_back("area fraction");
  for (const std::string& l : lines) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, l.c_str(), &e);
    text_w = std::max(text_w, e.x_advance);
  }
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  Margins mg;
  mg.left = L.margin;
  mg.right = L.margin + L.swatch + 0.5 * L.font + text_w + L.margin;
  mg.top = L.margin + 1.8 * L.font;         // the title
  mg.bottom = L.margin + 2.2 * L.font;      // the scale bar
  L.frame = fit_frame(cs.thickness, cs.height, width_px, mg);
  L.legend_x = L.frame.right_px() + L.margin;
  L.legend_y = L.frame.top_px();
  const std::size_t nlines = mineral_names(cs).size() + 1;
  const double legend_bottom = L.legend_y + nlines * L.row + L.margin;
  L.frame.height_px = std::max(L.frame.height_px, int(std::ceil(legend_bottom)));
  return L;
}

}  // namespace

Frame grains_picture_frame(const CaseSpec& cs, int width_px) { return grains_layout(cs, width_px).frame; }

void draw_grains_png(const std::string& path, const Mesh& mesh, const GrainModel& gm, const CaseSpec& cs,
                     int width_px) {
  const GrainsLayout L = grains_layout(cs, width_px);
  const Frame& f = L.frame;
  Canvas cv(f);
  const Microstructure& g = gm.grains;
  const std::vector<std::string> names = mineral_names(cs);
  const std::size_t nm = names.size();

  // grains, each in its mineral's colour; a homogeneous case is one grain of its material
  cv.clip_to_specimen();
  if (g.poly_x.empty()) {
    cv.colour(mineral_colour(0));
    cv.specimen_outline();
    cv.fill();
  }
  for (std::size_t i = 0; i < g.poly_x.size(); ++i) {
    cv.colour(mineral_colour(i < g.grain_mineral.size() ? g.grain_mineral[i] : -1));
    cv.polygon(g.poly_x[i], g.poly_y[i]);
    cv.fill();
  }
  // boundaries: one path of every polygon (each internal edge twice, on the same line)
  const double grain_px = gm.spec.mean_size * f.px_per_m;
  const double line_w = std::clamp(grain_px / 25.0, 0.6, 1.5);
  for (std::size_t i = 0; i < g.poly_x.size(); ++i) cv.polygon(g.poly_x[i], g.poly_y[i]);
  cv.colour({0.12, 0.12, 0.12});
  cv.stroke(line_w);
  cv.reset_clip();
  cv.specimen_outline();
  cv.colour({0, 0, 0});
  cv.stroke(std::max(1.0, 1.5 * line_w));

  // title
  const GrainStats st = g.poly_x.empty() ? GrainStats{} : grain_statistics(g, int(nm), cs.thickness, cs.height);
  char title[256];
  if (g.poly_x.empty())
    std::snprintf(title, sizeof title, "%s: homogeneous, %zu cells", cs.name.c_str(), mesh.num_cells());
  else
    std::snprintf(title, sizeof title, "%s: %d grains, mean D_g %.2f mm, %zu cells", cs.name.c_str(), st.grains,
                  st.mean_size * 1e3, mesh.num_cells());
  cv.colour({0, 0, 0});
  cv.text(L.margin, L.margin + L.font, title, L.font);

  // legend
  double y = L.legend_y;
  cv.colour({0, 0, 0});
  cv.text(L.legend_x, y + L.font, "area fraction", L.font);
  y += L.row;
  for (std::size_t m = 0; m < nm; ++m, y += L.row) {
    cv.rectangle_px(L.legend_x + 0.5, y + 0.5, L.swatch, L.swatch);
    cv.colour(mineral_colour(int(m)));
    cairo_fill_preserve(cv.cr());
    cv.colour({0.12, 0.12, 0.12});
    cv.stroke(1.0);
    const double frac = st.fractions.size() > m ? st.fractions[m] : (g.poly_x.empty() && m == 0 ? 1.0 : 0.0);
    cv.colour({0, 0, 0});
    cv.text(L.legend_x + L.swatch + 0.5 * L.font, y + 0.5 + 0.5 * L.swatch + 0.36 * L.font, legend_line(names[m], frac),
            L.font);
  }

  // scale bar under the specimen's left corner, at most 0.3 of its width
  cv.scale_bar(f.left_px(), f.bottom_px() + 0.8 * L.font, 0.3 * (f.right_px() - f.left_px()), L.font);
  cv.write_png(path);
}

}  // namespace gbdvib
