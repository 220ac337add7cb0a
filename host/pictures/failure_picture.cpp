// The failure pattern picture: layout (title above, legend right, scale bar below), the cells
// filled by mineral, the cracks drawn over them by class.
#include "host/pictures/failure_picture.hpp"

#include "host/pictures/fragment_marks.hpp"
#include "host/analysis/fragments.hpp"
#include "host/pictures/failure_scene.hpp"
#include "host/pictures/picture_legend.hpp"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/cell_layout.hpp"

namespace gbdvib {
namespace {

void check_snapshot(const HostModel& m, const StateSnapshot& st) {
  const std::size_t nn = m.num_nodes();
  if (st.x.size() != nn || st.y.size() != nn || st.rupture_mask.size() != m.num_cells())
    throw std::invalid_argument("failure picture: a snapshot of " + std::to_string(st.x.size()) + " nodes and " +
                                std::to_string(st.rupture_mask.size()) + " cells for a model of " + std::to_string(nn) +
                                " nodes and " + std::to_string(m.num_cells()) + " cells");
}

// The drawn position of node n: reference + magnification × displacement.
struct Drawn {
  const HostModel& m;
  const StateSnapshot& st;
  double mag;
  double x(int n) const { return m.x[n] + mag * (st.x[n] - m.x[n]); }
  double y(int n) const { return m.y[n] + mag * (st.y[n] - m.y[n]); }
};

ViewBox reference_box(const HostModel& m) {
  const Box b = specimen_box(m);
  return {b.x0, b.y0, b.x1, b.y1};
}

// Every measure from the font size, which follows the width.
struct Layout {
  double font = 12, margin = 12, row = 18, legend_x = 0, legend_y = 0, inset_w = 0, inset_h = 0;
  Frame frame;
  ViewBox view;
};


// The legend to the right of the view; under it the inset, as wide as the legend and at least
// 12 font sizes, 0.7 as high.
Layout layout(const ViewBox& view, int width_px, const Legend& legend, bool inset) {
  if (view.empty()) throw std::invalid_argument("failure picture: nothing to show (an empty view)");
  Layout L;
  L.view = view;
  L.font = failure_font(width_px);
  L.margin = std::round(L.font);
  L.row = 1.6 * L.font;
  const double legend_w = std::max(legend.width(L.font), inset ? 12 * L.font : 0.0);
  if (inset) L.inset_w = legend_w, L.inset_h = 0.7 * legend_w;
  Margins mg;
  mg.left = L.margin;
  mg.right = L.margin + legend_w + L.margin;
  mg.top = L.margin + 1.8 * L.font;
  mg.bottom = L.margin + 2.2 * L.font;
  L.frame = fit_frame(view.x1 - view.x0, view.y1 - view.y0, width_px, mg);
  // the view's lower left corner, not the origin, at the frame's lower left
  L.frame.origin_x_px -= L.frame.px_per_m * view.x0;
  L.frame.origin_y_px += L.frame.px_per_m * view.y0;
  L.legend_x = L.frame.x_px(view.x1) + L.margin;
  L.legend_y = L.frame.y_px(view.y1);
  const double below = legend.height(L.font) + (inset ? 0.5 * L.row + L.inset_h : 0.0);
  L.frame.height_px = std::max(L.frame.height_px, int(std::ceil(L.legend_y + below + L.margin)));
  return L;
}

// Nodes i and j more than 3 times their reference distance apart: torn, a gap.
bool torn_pair(const HostModel& m, const StateSnapshot& st, int i, int j) {
  const double l0 = std::hypot(m.x[j] - m.x[i], m.y[j] - m.y[i]);
  return std::hypot(st.x[j] - st.x[i], st.y[j] - st.y[i]) > 3.0 * l0;
}

bool torn(const HostModel& m, const StateSnapshot& st, const int* nd, int N) {
  for (int a = 0; a < N; ++a)
    if (torn_pair(m, st, nd[a], nd[(a + 1) % N])) return true;
  return false;
}



// The arrows' scale (m drawn per m/s): the fastest ejected piece's arrow 0.15 of the specimen's
// width long; 0 when nothing is ejected.
double arrow_scale(const HostModel& m, const Scene& sc) {
  double vmax = 0;
  for (const EjectedPiece& p : sc.marks.ejected) vmax = std::max(vmax, std::hypot(p.vx, p.vy));
  const ViewBox ref = reference_box(m);
  return vmax > 0 ? 0.15 * (ref.x1 - ref.x0) / vmax : 0.0;
}

// o.view, or failure_view() widened to the arrows' tips (within the same bounds), so that the
// arrow of a piece leaving the free face is not cut off there.
ViewBox view_of(const HostModel& m, const StateSnapshot& st, const FailurePictureOptions& o, const Scene& sc) {
  if (!o.view.empty()) return o.view;
  ViewBox v = failure_view(m, st, o.magnification);
  if (!o.mark_ejected) return v;
  const ViewBox ref = reference_box(m);
  const double s = arrow_scale(m, sc), w = ref.x1 - ref.x0, h = ref.y1 - ref.y0;
  for (const EjectedPiece& p : sc.marks.ejected) {
    const double x = p.x + s * p.vx, y = p.y + s * p.vy;
    v.x0 = std::max(std::min(v.x0, x), ref.x0 - 0.5 * w), v.x1 = std::min(std::max(v.x1, x), ref.x1 + 0.5 * w);
    v.y0 = std::max(std::min(v.y0, y), ref.y0 - 0.5 * h), v.y1 = std::min(std::max(v.y1, y), ref.y1 + 0.5 * h);
  }
  return v;
}

// An arrow in pixels from (x0, y0) to (x1, y1), the head h long.
void arrow_px(Canvas& cv, double x0, double y0, double x1, double y1, double width, double h) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  if (!(len > 0)) return;
  const double ux = (x1 - x0) / len, uy = (y1 - y0) / len;
  h = std::min(h, 0.6 * len);
  cairo_move_to(cv.cr(), x0, y0);
  cairo_line_to(cv.cr(), x1 - h * ux, y1 - h * uy);
  cv.stroke(width);
  cairo_move_to(cv.cr(), x1, y1);
  cairo_line_to(cv.cr(), x1 - h * ux - 0.5 * h * uy, y1 - h * uy + 0.5 * h * ux);
  cairo_line_to(cv.cr(), x1 - h * ux + 0.5 * h * uy, y1 - h * uy - 0.5 * h * ux);
  cairo_close_path(cv.cr());
  cv.fill();
}

}  // namespace

std::array<double, 3> fragment_colour(int rank) {
  static const std::array<double, 3> c[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                                            {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                            {0.89, 0.47, 0.76}, {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81},
                                            {0.40, 0.20, 0.60}};
  return c[((rank % 10) + 10) % 10];
}

// The counting of host/analysis/fragments.cpp (one implementation), in the legend's order.
CrackClassCounts count_crack_classes(const HostModel& m, const std::vector<std::uint32_t>& masks) {
  const CrackCounts c = count_cracks(m, masks);
  CrackClassCounts k;
  k.n[crack_intra_tensile] = c.intra_tensile;
  k.n[crack_intra_shear] = c.intra_shear;
  k.n[crack_inter_tensile] = c.inter_tensile;
  k.n[crack_inter_shear] = c.inter_shear;
  return k;
}

std::array<double, 3> crack_colour(int k) {
  switch (k) {
    case crack_intra_tensile: return {0.89, 0.10, 0.11};  // red
    case crack_intra_shear: return {1.00, 0.50, 0.00};    // orange
    case crack_inter_tensile: return {0.10, 0.30, 0.95};  // blue
    default: return {0.75, 0.00, 0.75};                   // magenta
  }
}

std::array<double, 3> interface_colour(int mineral) {
  const std::array<double, 3> c = mineral_colour(mineral);
  const double luminance = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  if (luminance >= 0.3) return {0.8 * c[0], 0.8 * c[1], 0.8 * c[2]};
  return {0.7 * c[0] + 0.3, 0.7 * c[1] + 0.3, 0.7 * c[2] + 0.3};
}

std::string failure_picture_name(const std::string& event, long long step) {
  std::string e;
  for (char c : event) e += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  char buf[64];
  std::snprintf(buf, sizeof buf, "_%09lld.png", step);
  return "failure_" + (e.empty() ? std::string("event") : e) + buf;
}

ViewBox failure_view(const HostModel& m, const StateSnapshot& st, double mag) {
  check_snapshot(m, st);
  const ViewBox ref = reference_box(m);
  ViewBox v = ref;
  const Drawn d{m, st, mag};
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    const double x = d.x(int(n)), y = d.y(int(n));
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    v.x0 = std::min(v.x0, x), v.x1 = std::max(v.x1, x);
    v.y0 = std::min(v.y0, y), v.y1 = std::max(v.y1, y);
  }
  const double w = ref.x1 - ref.x0, h = ref.y1 - ref.y0;
  v.x0 = std::max(v.x0, ref.x0 - 0.5 * w), v.x1 = std::min(v.x1, ref.x1 + 0.5 * w);
  v.y0 = std::max(v.y0, ref.y0 - 0.5 * h), v.y1 = std::min(v.y1, ref.y1 + 0.5 * h);
  return v;
}

Frame failure_picture_frame(const HostModel& m, const StateSnapshot& st, const FailurePictureOptions& o) {
  check_snapshot(m, st);
  const Scene sc = scene_of(m, st, o);
  return layout(view_of(m, st, o, sc), o.width_px, sc.legend, o.curve && !o.curve->empty()).frame;
}

void draw_failure_png(const std::string& path, const HostModel& m, const StateSnapshot& st, const SnapshotMeta& meta,
                      const FailurePictureOptions& o) {
  check_snapshot(m, st);
  const Scene sc = scene_of(m, st, o);
  const bool inset = o.curve && !o.curve->empty();
  const Layout L = layout(view_of(m, st, o, sc), o.width_px, sc.legend, inset);
  const Frame& f = L.frame;
  const ViewBox& v = L.view;
  Canvas cv(f);
  const Drawn d{m, st, o.magnification};
  const ViewBox ref = reference_box(m);

  // the view, clipped; the reference outline under the deformed specimen
  cairo_save(cv.cr());
  cairo_new_path(cv.cr());
  cv.rectangle(v.x0, v.y0, v.x1, v.y1);
  cairo_clip(cv.cr());
  cv.rectangle(ref.x0, ref.y0, ref.x1, ref.y1);
  cv.colour({0.55, 0.55, 0.55});
  const double dash = std::max(2.0, 0.4 * L.font);
  cairo_set_dash(cv.cr(), &dash, 1, 0);
  cv.stroke(1.0);
  cairo_set_dash(cv.cr(), nullptr, 0, 0);

  // cells: one path per colour key, so cells of one colour show no anti-aliasing seams between them
  const CellColours cc = cell_colours(m, sc, o);
  std::vector<char> used(cc.colour.size(), 0);
  for (int k : cc.key) used[k] = 1;
  double px[4], py[4];
  const auto cell_path = [&](const CellBlockHost& b, std::size_t c) {
    for (int a = 0; a < b.N; ++a) px[a] = d.x(b.nodes[c * b.N + a]), py[a] = d.y(b.nodes[c * b.N + a]);
    cv.polygon(px, py, std::size_t(b.N));
  };
  for (std::size_t k = 0; k < cc.colour.size(); ++k) {
    if (!used[k]) continue;
    std::size_t cell = 0;
    for (const CellBlockHost* b : m.blocks())
      for (std::size_t c = 0; c < b->ncell; ++c, ++cell) {
        // A cell torn apart (an edge more than 3 times its reference length) is a gap between
        // fragments, not material: drawn, it would stretch across the picture.
        if (cc.key[cell] != int(k) || torn(m, st, &b->nodes[c * b->N], b->N)) continue;
        cell_path(*b, c);
      }
    // a hairline of the fill's own colour over its edges: cells of different colours meet
    // without the light anti-aliasing seam between them
    cv.colour(cc.colour[k]);
    cairo_fill_preserve(cv.cr());
    cv.stroke(0.6);
  }

  // cracks: ruptured bonds as the bond's segment (up to 3 l0 long), ruptured angles (intra-granular shear) as the
  // segment joining the midpoints of the angle's two bonds, one path per class. The angles go
  // first and thinner: a cell holds up to 12 of them, and they would hide the bonds' cracks.
  double len = 0;
  std::size_t nlen = 0;
  for (const CellBlockHost* b : m.blocks())
    for (std::size_t c = 0; c < b->ncell; c += std::max<std::size_t>(1, b->ncell / 1000), ++nlen) {
      const int i = b->nodes[c * b->N], j = b->nodes[c * b->N + 1];
      len += std::hypot(m.x[j] - m.x[i], m.y[j] - m.y[i]);
    }
  const double bond_px = nlen ? f.px_per_m * len / nlen : 10.0;
  const double line_w = std::clamp(0.2 * bond_px, 1.0, 3.0) * (o.cracks_only ? 1.5 : 1.0);
  for (int k : {crack_intra_shear, crack_intra_tensile, crack_inter_tensile, crack_inter_shear}) {
    if (!sc.cracks || sc.counts.n[k] == 0) continue;
    std::size_t cell = 0;
    for (const CellBlockHost* b : m.blocks()) {
      const int nb = b->bonds_per_cell(), na = b->angles_per_cell();
      for (std::size_t c = 0; c < b->ncell; ++c, ++cell) {
        const std::uint32_t mask = st.rupture_mask[cell], iface = b->iface.empty() ? 0u : b->iface[c];
        if (!mask) continue;
        const int* nd = &b->nodes[c * b->N];
        if (k == crack_intra_shear) {
          for (int a = 0; a < na; ++a) {
            if (!(mask >> (nb + a) & 1u)) continue;
            int ac, ai, ak;
            angle_nodes(b->N, a, ac, ai, ak);
            if (torn_pair(m, st, nd[ac], nd[ai]) || torn_pair(m, st, nd[ac], nd[ak])) continue;
            cv.move_to(0.5 * (d.x(nd[ac]) + d.x(nd[ai])), 0.5 * (d.y(nd[ac]) + d.y(nd[ai])));
            cv.line_to(0.5 * (d.x(nd[ac]) + d.x(nd[ak])), 0.5 * (d.y(nd[ac]) + d.y(nd[ak])));
          }
          continue;
        }
        for (int e = 0; e < nb; ++e) {
          const BondCrack bc = bond_crack(mask, iface, e);
          if (bc == BondCrack::intact) continue;
          const int cls = bc == BondCrack::intra_tensile ? crack_intra_tensile
                          : bc == BondCrack::inter_shear ? crack_inter_shear
                                                         : crack_inter_tensile;
          if (cls != k) continue;
          const int i = nd[bond_end_i(b->N, e)], j = nd[bond_end_j(b->N, e)];
          // Faces torn more than 3 l0 apart are a gap, not a crack trace: a line to a fragment
          // flying off would cross the picture.
          if (torn_pair(m, st, i, j)) continue;
          cv.move_to(d.x(i), d.y(i));
          cv.line_to(d.x(j), d.y(j));
        }
      }
    }
    cv.colour(crack_colour(k));
    cv.stroke(k == crack_intra_shear ? std::max(0.8, 0.5 * line_w) : line_w);
  }

  // the failure band's two edges, dashed, over the reference specimen
  if (sc.band) {
    const Box box = specimen_box(m);
    const double th = sc.band->angle_deg * M_PI / 180.0, nx = -std::sin(th), ny = std::cos(th);
    for (double side : {-0.5, 0.5}) {
      double ax, ay, bx, by;
      if (!chord(box, nx, ny, sc.band->offset + side * o.band_width, ax, ay, bx, by)) continue;
      cv.move_to(ax, ay);
      cv.line_to(bx, by);
    }
    const double dashes[2] = {1.2 * L.font, 0.6 * L.font};
    cairo_set_dash(cv.cr(), dashes, 2, 0);
    cv.colour(band_colour);
    cv.stroke(std::max(1.5, 0.15 * L.font));
    cairo_set_dash(cv.cr(), nullptr, 0, 0);
  }

  // ejected pieces: the fragments' cells outlined, debris as dots, an arrow per piece from its
  // centre of mass along its velocity, the fastest 0.15 of the specimen's width long
  if (o.mark_ejected && !sc.marks.ejected.empty()) {
    std::vector<char> out(sc.marks.kind.size(), 0);
    for (const EjectedPiece& p : sc.marks.ejected) out[p.label] = p.kind == PieceKind::fragment;
    for (const CellBlockHost* b : m.blocks())
      for (std::size_t c = 0; c < b->ncell; ++c)
        if (out[sc.marks.label[b->nodes[c * b->N]]] && !torn(m, st, &b->nodes[c * b->N], b->N)) cell_path(*b, c);
    cv.colour({0, 0, 0});
    cv.stroke(std::max(1.0, 0.5 * line_w));
    const double scale = arrow_scale(m, sc) * f.px_per_m;  // px per m/s
    for (const EjectedPiece& p : sc.marks.ejected) {
      // drawn where the magnified picture has it: reference + magnification × displacement of
      // the centre of mass, which for a rigid piece is its mean node position
      double cx = 0, cy = 0, mass = 0;
      if (o.magnification != 1.0) {
        for (std::size_t n = 0; n < m.num_nodes(); ++n)
          if (sc.marks.label[n] == p.label) cx += m.mass[n] * d.x(int(n)), cy += m.mass[n] * d.y(int(n)), mass += m.mass[n];
        cx /= mass, cy /= mass;
      } else {
        cx = p.x, cy = p.y;
      }
      const double x0 = f.x_px(cx), y0 = f.y_px(cy);
      cv.colour({0, 0, 0});
      if (p.kind == PieceKind::debris) {
        cairo_arc(cv.cr(), x0, y0, std::max(1.5, 0.2 * L.font), 0, 2 * M_PI);
        cv.fill();
      }
      arrow_px(cv, x0, y0, x0 + scale * p.vx, y0 - scale * p.vy, std::max(1.5, 0.15 * L.font), 0.6 * L.font);
    }
  }
  cairo_restore(cv.cr());

  // title
  char title[512];
  char mag[48] = "";
  if (o.magnification != 1.0) std::snprintf(mag, sizeof mag, ", displacements x %g", o.magnification);
  const std::string mode = o.cracks_only ? ", cracks only" : o.colour_by == ColourBy::mineral ? "" : std::string(", by ") + colour_by_name(o.colour_by);
  std::snprintf(title, sizeof title, "%s%s%s, strain %.4f %%, stress %.2f MPa, t %.4g ms, step %lld%s%s",
                o.case_name.c_str(), o.case_name.empty() ? "" : ": ", meta.event.c_str(), 100 * meta.strain,
                meta.stress * 1e-6, st.time * 1e3, st.step, mag, mode.c_str());
  const double avail = f.width_px - 2 * L.margin, tw = cv.text_width(title, L.font);
  cv.colour({0, 0, 0});
  cv.text(L.margin, L.margin + L.font, title, tw > avail ? L.font * avail / tw : L.font);

  const double below = sc.legend.draw(cv, L.legend_x, L.legend_y, L.font);
  if (inset)
    draw_stress_strain_inset(cv, L.legend_x, below + 0.5 * L.row, L.inset_w, L.inset_h, *o.curve, meta.strain,
                             meta.stress * 1e-6, L.font);

  // scale bar under the view's left corner, at most 0.3 of its width
  cv.scale_bar(f.x_px(v.x0), f.y_px(v.y0) + 0.8 * L.font, 0.3 * f.px_per_m * (v.x1 - v.x0), L.font);
  cv.write_png(path);
}

}  // namespace gbdvib
