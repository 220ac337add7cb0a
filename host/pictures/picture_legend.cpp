// Drawing and measuring the legend items; every measure follows the font size.
#include "host/pictures/picture_legend.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "host/pictures/picture_fields.hpp"  // scale_colour

namespace gbdvib {
namespace {

double row_of(double font) { return 1.6 * font; }
// rows an item takes: the scale a bar of four rows and its labels
double rows(const LegendItem& it) { return it.kind == LegendItem::scale ? 5.0 : 1.0; }
// the space before the item's text: a swatch of two font widths and a gap
double indent(const LegendItem& it, double font) {
  if (it.kind == LegendItem::header || it.kind == LegendItem::note) return 0;
  if (it.kind == LegendItem::arrow) return it.arrow_px + 0.5 * font;
  return 2 * font + 0.5 * font;
}

std::string scale_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

double Legend::width(double font) const {
  Frame scratch_frame;
  scratch_frame.width_px = scratch_frame.height_px = 1;
  const Canvas scratch(scratch_frame);
  double w = 0;
  for (const LegendItem& it : items_) {
    double t = scratch.text_width(it.text, font);
    if (it.kind == LegendItem::scale)
      t = std::max({t, 2 * font + 0.5 * font + scratch.text_width(scale_label(it.high), font)});
    w = std::max(w, indent(it, font) + (it.kind == LegendItem::scale ? 0 : t));
    if (it.kind == LegendItem::scale) w = std::max(w, t);
  }
  return w;
}

double Legend::height(double font) const {
  double h = 0;
  for (const LegendItem& it : items_) h += rows(it) * row_of(font);
  return h;
}

double Legend::draw(Canvas& cv, double x, double y, double font) const {
  const double row = row_of(font), sw = font;
  for (const LegendItem& it : items_) {
    const double ym = y + 0.5 + 0.5 * sw, tx = x + indent(it, font), base = ym + 0.36 * font;
    switch (it.kind) {
      case LegendItem::header:
      case LegendItem::note:
        cv.colour({0, 0, 0});
        cv.text(x, y + font, it.text, font);
        break;
      case LegendItem::line:
        cairo_move_to(cv.cr(), x, ym);
        cairo_line_to(cv.cr(), x + 2 * sw, ym);
        cv.colour(it.colour);
        cv.stroke(it.line_px);
        cv.colour({0, 0, 0});
        cv.text(tx, base, it.text, font);
        break;
      case LegendItem::swatch:
      case LegendItem::swatch_pair:
        cv.rectangle_px(x + 0.5, y + 0.5, it.kind == LegendItem::swatch ? 2 * sw : sw, sw);
        cv.colour(it.colour);
        cv.fill();
        if (it.kind == LegendItem::swatch_pair) {
          cv.rectangle_px(x + 0.5 + sw, y + 0.5, sw, sw);
          cv.colour(it.colour2);
          cv.fill();
        }
        cv.rectangle_px(x + 0.5, y + 0.5, 2 * sw, sw);
        cv.colour({0.12, 0.12, 0.12});
        cv.stroke(1.0);
        cv.colour({0, 0, 0});
        cv.text(tx, y + 0.5 + 0.5 * sw + 0.36 * font, it.text, font);
        break;
      case LegendItem::arrow: {
        const double x1 = x + it.arrow_px, h = std::max(3.0, 0.4 * font);
        cairo_move_to(cv.cr(), x, ym);
        cairo_line_to(cv.cr(), x1 - h, ym);
        cv.colour({0, 0, 0});
        cv.stroke(std::max(1.5, 0.15 * font));
        cairo_move_to(cv.cr(), x1, ym);
        cairo_line_to(cv.cr(), x1 - 1.6 * h, ym - 0.8 * h);
        cairo_line_to(cv.cr(), x1 - 1.6 * h, ym + 0.8 * h);
        cairo_close_path(cv.cr());
        cv.fill();
        cv.text(tx, base, it.text, font);
        break;
      }
      case LegendItem::scale: {
        cv.colour({0, 0, 0});
        cv.text(x, y + font, it.text, font);
        // the bar from the top (high) down to low, 3.5 rows, in thin bands
        const double top = y + row, height = 3.5 * row;
        const int bands = 64;
        for (int k = 0; k < bands; ++k) {
          cv.rectangle_px(x + 0.5, top + height * k / bands, 2 * sw, height / bands + 0.6);
          cv.colour(scale_colour(1.0 - (k + 0.5) / bands));
          cv.fill();
        }
        cv.rectangle_px(x + 0.5, top, 2 * sw, height);
        cv.colour({0.12, 0.12, 0.12});
        cv.stroke(1.0);
        cv.colour({0, 0, 0});
        cv.text(x + 2.5 * sw, top + 0.8 * font, scale_label(it.high), font);
        cv.text(x + 2.5 * sw, top + height, scale_label(it.low), font);
        break;
      }
    }
    y += rows(it) * row;
  }
  return y;
}

}  // namespace gbdvib
