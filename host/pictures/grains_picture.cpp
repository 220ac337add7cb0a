// The ideal and the meshed grains side by side: two panels of one Frame, the right one drawn
// through a translated Cairo context, so both use the specimen's own coordinates.
#include "host/pictures/grains_picture.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "host/pictures/failure_picture.hpp"  // interface_colour: the shade the failure pictures give interface cells
#include "host/io/grains_output.hpp"

namespace gbdvib {
namespace {

double font_of(int width_px) { return std::clamp(width_px / 60.0, 10.0, 22.0); }

std::vector<std::string> names_of(const CaseSpec& cs) {
  std::vector<std::string> v;
  for (const Material& m : cs.minerals) v.push_back(m.name);
  if (v.empty()) v.push_back(cs.material.name);
  return v;
}

}  // namespace

GrainsBesideLayout grains_beside_layout(const CaseSpec& cs, int width_px) {
  const double font = font_of(width_px), margin = std::round(font);
  Frame scratch_frame;
  scratch_frame.width_px = scratch_frame.height_px = 1;
  const Canvas scratch(scratch_frame);
  double text_w = scratch.text_width("(right: interface cells)", font);
  for (const std::string& n : names_of(cs)) text_w = std::max(text_w, scratch.text_width(n, font));
  const double legend_w = 2.5 * font + text_w;
  // two panels of equal width with a gap of two margins between them, the legend to the right
  const double panel_w = (width_px - 4 * margin - legend_w - 2 * margin) / 2;
  Margins mg;
  mg.left = margin;
  mg.right = width_px - margin - panel_w;
  mg.top = margin + 3.2 * font;  // the title, then each panel's caption
  mg.bottom = margin + 2.2 * font;
  GrainsBesideLayout L;
  L.left = fit_frame(cs.thickness, cs.height, width_px, mg);
  L.right_dx_px = panel_w + 2 * margin;
  const std::size_t rows = names_of(cs).size() + 2;
  L.left.height_px = std::max(L.left.height_px, int(std::ceil(L.left.top_px() + rows * 1.6 * font + margin)));
  return L;
}

void draw_grains_beside_mesh_png(const std::string& path, const Mesh& mesh, const GrainModel& gm, const CaseSpec& cs,
                                 int width_px) {
  const GrainsBesideLayout L = grains_beside_layout(cs, width_px);
  const Frame& f = L.left;
  const double font = font_of(width_px), margin = std::round(font);
  Canvas cv(f);
  const Microstructure& g = gm.grains;
  const double grain_px = gm.spec.mean_size * f.px_per_m;
  const double line_w = std::clamp(grain_px / 25.0, 0.6, 1.5);

  // left: the polygons, each in its mineral's colour, their boundaries dark
  cv.clip_to_specimen();
  for (std::size_t i = 0; i < g.poly_x.size(); ++i) {
    cv.colour(mineral_colour(i < g.grain_mineral.size() ? g.grain_mineral[i] : -1));
    cv.polygon(g.poly_x[i], g.poly_y[i]);
    cv.fill();
  }
  for (std::size_t i = 0; i < g.poly_x.size(); ++i) cv.polygon(g.poly_x[i], g.poly_y[i]);
  cv.colour({0.12, 0.12, 0.12});
  cv.stroke(line_w);
  cv.reset_clip();

  // right: the cells by their first node's grain's mineral, interface cells shaded, the
  // ideal boundaries over them thin, so that where the mesh departs from them shows
  cairo_save(cv.cr());
  cairo_translate(cv.cr(), L.right_dx_px, 0);
  cv.clip_to_specimen();
  const GrainCellFields cf = grain_cell_fields(mesh, gm);
  double px[4], py[4];
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const bool tri = c < mesh.num_tri();
    const int n = tri ? 3 : 4;
    const int* nd = tri ? &mesh.tri[3 * c] : &mesh.quad[4 * (c - mesh.num_tri())];
    for (int a = 0; a < n; ++a) px[a] = mesh.x[nd[a]], py[a] = mesh.y[nd[a]];
    cv.polygon(px, py, std::size_t(n));
    cv.colour(cf.interface[c] ? interface_colour(cf.mineral[c]) : mineral_colour(cf.mineral[c]));
    cairo_fill_preserve(cv.cr());
    cv.stroke(0.6);  // no seams between cells
  }
  for (std::size_t i = 0; i < g.poly_x.size(); ++i) cv.polygon(g.poly_x[i], g.poly_y[i]);
  cv.colour({0.05, 0.05, 0.05});
  cv.stroke(std::max(0.6, 0.5 * line_w));
  cv.reset_clip();
  cairo_restore(cv.cr());
  for (double dx : {0.0, L.right_dx_px}) {
    cairo_save(cv.cr());
    cairo_translate(cv.cr(), dx, 0);
    cv.specimen_outline();
    cv.colour({0, 0, 0});
    cv.stroke(std::max(1.0, 1.5 * line_w));
    cairo_restore(cv.cr());
  }

  // title and captions
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %zu grains (D_g %.2f mm) on a %.3g mm mesh, %zu cells", cs.name.c_str(),
                g.poly_x.size(), gm.spec.mean_size * 1e3, cs.mesh_size * 1e3, mesh.num_cells());
  cv.colour({0, 0, 0});
  cv.text(margin, margin + font, buf, font);
  cv.text(f.left_px(), f.top_px() - 0.5 * font, "ideal grains (Voronoi)", 0.9 * font);
  cv.text(f.left_px() + L.right_dx_px, f.top_px() - 0.5 * font, "meshed: cells by grain mineral", 0.9 * font);

  // legend right of the second panel
  const double lx = f.right_px() + L.right_dx_px + 2 * margin, row = 1.6 * font;
  double y = f.top_px();
  cv.text(lx, y + font, "minerals", font);
  y += row;
  const std::vector<std::string> names = names_of(cs);
  for (std::size_t i = 0; i < names.size(); ++i, y += row) {
    cv.rectangle_px(lx + 0.5, y + 0.5, font, font);
    cv.colour(mineral_colour(int(i)));
    cv.fill();
    cv.rectangle_px(lx + 0.5 + font, y + 0.5, font, font);
    cv.colour(interface_colour(int(i)));
    cv.fill();
    cv.rectangle_px(lx + 0.5, y + 0.5, 2 * font, font);
    cv.colour({0.12, 0.12, 0.12});
    cv.stroke(1.0);
    cv.colour({0, 0, 0});
    cv.text(lx + 2.5 * font, y + 0.5 + 0.86 * font, names[i], font);
  }
  cv.text(lx, y + font, "(right: interface cells)", font);

  cv.scale_bar(f.left_px(), f.bottom_px() + 0.8 * font, 0.3 * (f.right_px() - f.left_px()), font);
  cv.write_png(path);
}

}  // namespace gbdvib
