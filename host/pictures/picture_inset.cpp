// The stress–strain inset: the curve read from timeseries.csv, drawn in a small box.
#include "host/pictures/picture_inset.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gbdvib {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> v;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) v.push_back(cell);
  return v;
}

int column(const std::vector<std::string>& header, const std::string& name, const std::string& path) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error(path + ": no column " + name + " (a run's timeseries.csv has it)");
  return int(it - header.begin());
}

}  // namespace

StressStrainCurve read_stress_strain(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty (no header line)");
  const std::vector<std::string> header = split(line);
  const int ce = column(header, "axial_strain", path), cs = column(header, "axial_stress_MPa", path);
  StressStrainCurve c;
  c.source = path;
  for (long long row = 2; std::getline(in, line); ++row) {
    const std::vector<std::string> v = split(line);
    if (int(v.size()) <= std::max(ce, cs)) continue;  // a row being written while we read
    try {
      c.strain.push_back(std::stod(v[ce]));
      c.stress_MPa.push_back(std::stod(v[cs]));
    } catch (const std::exception&) {
      throw std::runtime_error(path + ": line " + std::to_string(row) + ": not a number in axial_strain or axial_stress_MPa");
    }
  }
  return c;
}

void draw_stress_strain_inset(Canvas& cv, double left, double top, double width, double height,
                              const StressStrainCurve& c, double strain, double stress_MPa, double font) {
  if (c.empty()) return;
  double e0 = std::min(0.0, strain), e1 = std::max(0.0, strain), s0 = std::min(0.0, stress_MPa),
         s1 = std::max(0.0, stress_MPa);
  for (std::size_t i = 0; i < c.strain.size(); ++i) {
    if (!std::isfinite(c.strain[i]) || !std::isfinite(c.stress_MPa[i])) continue;
    e0 = std::min(e0, c.strain[i]), e1 = std::max(e1, c.strain[i]);
    s0 = std::min(s0, c.stress_MPa[i]), s1 = std::max(s1, c.stress_MPa[i]);
  }
  if (!(e1 > e0)) e1 = e0 + 1e-6;
  if (!(s1 > s0)) s1 = s0 + 1.0;
  const double pad = 0.3 * font, small = 0.8 * font;
  // the plot area inside the box: room for the labels left and below
  const double px0 = left + pad, px1 = left + width - pad, py0 = top + pad + small, py1 = top + height - pad - small;
  const auto X = [&](double e) { return px0 + (px1 - px0) * (e - e0) / (e1 - e0); };
  const auto Y = [&](double s) { return py1 - (py1 - py0) * (s - s0) / (s1 - s0); };
  cairo_t* cr = cv.cr();
  cv.rectangle_px(left, top, width, height);
  cv.colour({1, 1, 1});
  cairo_fill_preserve(cr);
  cv.colour({0.3, 0.3, 0.3});
  cv.stroke(1.0);
  cairo_move_to(cr, px0, py0);
  cairo_line_to(cr, px0, py1);
  cairo_line_to(cr, px1, py1);
  cv.colour({0.5, 0.5, 0.5});
  cv.stroke(1.0);
  bool pen = false;
  for (std::size_t i = 0; i < c.strain.size(); ++i) {
    if (!std::isfinite(c.strain[i]) || !std::isfinite(c.stress_MPa[i])) {
      pen = false;
      continue;
    }
    if (pen) cairo_line_to(cr, X(c.strain[i]), Y(c.stress_MPa[i]));
    else cairo_move_to(cr, X(c.strain[i]), Y(c.stress_MPa[i]));
    pen = true;
  }
  cv.colour({0, 0, 0});
  cv.stroke(1.2);
  cairo_arc(cr, X(strain), Y(stress_MPa), std::max(2.5, 0.3 * font), 0, 2 * M_PI);
  cv.colour({0.85, 0.05, 0.05});
  cv.fill();
  char buf[64];
  cv.colour({0, 0, 0});
  std::snprintf(buf, sizeof buf, "%.3g MPa", s1);
  cv.text(px0 + pad, top + pad + small * 0.9, buf, small);
  std::snprintf(buf, sizeof buf, "strain %.3g %%", 100 * e1);
  cv.text(px1, top + height - pad * 0.5, buf, small, 1.0);
}

}  // namespace gbdvib
