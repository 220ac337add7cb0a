// The failure pattern picture: layout (title above, legend right, scale bar below), the cells
// filled by mineral, the cracks drawn over them by class.
#include "failure_picture.hpp"

#include "fragments.hpp"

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
  if (st.x.size() != nn || st.y.size() != nn || st.broken.size() != m.num_cells())
    throw std::invalid_argument("failure picture: a snapshot of " + std::to_string(st.x.size()) + " nodes and " +
                                std::to_string(st.broken.size()) + " cells for a model of " + std::to_string(nn) +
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
  ViewBox b;
  if (m.x.empty()) return b;
  b.x0 = *std::min_element(m.x.begin(), m.x.end());
  b.x1 = *std::max_element(m.x.begin(), m.x.end());
  b.y0 = *std::min_element(m.y.begin(), m.y.end());
  b.y1 = *std::max_element(m.y.begin(), m.y.end());
  return b;
}

// Every measure from the font size, which follows the width.
struct Layout {
  double font = 12, margin = 12, row = 18, swatch = 12, legend_x = 0, legend_y = 0;
  Frame frame;
  ViewBox view;
};

std::string count_line(int k, long long n) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s  %lld", crack_class_name(k), n);
  return buf;
}

Layout layout(const HostModel& m, const ViewBox& view, int width_px) {
  if (view.empty()) throw std::invalid_argument("failure picture: nothing to show (an empty view)");
  Layout L;
  L.view = view;
  L.font = std::clamp(width_px / 55.0, 10.0, 22.0);
  L.margin = std::round(L.font);
  L.row = 1.6 * L.font;
  L.swatch = L.font;
  Frame scratch_frame;
  scratch_frame.width_px = scratch_frame.height_px = 1;
  const Canvas scratch(scratch_frame);  // measures the legend's text
  double text_w = scratch.text_width("cracks (count)", L.font);
  for (int k = 0; k < 4; ++k) text_w = std::max(text_w, scratch.text_width(count_line(k, 99999999), L.font));
  for (const Material& mat : m.materials) text_w = std::max(text_w, scratch.text_width(mat.name, L.font));
  text_w = std::max(text_w, scratch.text_width("(right: interface cells)", L.font));
  Margins mg;
  mg.left = L.margin;
  mg.right = L.margin + L.swatch * 2 + 0.5 * L.font + text_w + L.margin;
  mg.top = L.margin + 1.8 * L.font;
  mg.bottom = L.margin + 2.2 * L.font;
  L.frame = fit_frame(view.x1 - view.x0, view.y1 - view.y0, width_px, mg);
  // the view's lower left corner, not the origin, at the frame's lower left
  L.frame.origin_x_px -= L.frame.px_per_m * view.x0;
  L.frame.origin_y_px += L.frame.px_per_m * view.y0;
  L.legend_x = L.frame.x_px(view.x1) + L.margin;
  L.legend_y = L.frame.y_px(view.y1);
  // header + 4 classes, then half a row, header, one row per mineral and the note
  const double rows = 5 + (m.materials.empty() ? 0.0 : m.materials.size() + 2.5);
  L.frame.height_px = std::max(L.frame.height_px, int(std::ceil(L.legend_y + rows * L.row + L.margin)));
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

ViewBox view_of(const HostModel& m, const StateSnapshot& st, const FailurePictureOptions& o) {
  return o.view.empty() ? failure_view(m, st, o.magnification) : o.view;
}

}  // namespace

// The counting of host/fragments.cpp (one implementation), in the legend's order.
CrackClassCounts count_crack_classes(const HostModel& m, const std::vector<std::uint32_t>& broken) {
  const CrackCounts c = count_cracks(m, broken);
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

const char* crack_class_name(int k) {
  switch (k) {
    case crack_intra_tensile: return "intra-granular tensile";
    case crack_intra_shear: return "intra-granular shear";
    case crack_inter_tensile: return "inter-granular tensile";
    default: return "inter-granular shear";
  }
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
  return layout(m, view_of(m, st, o), o.width_px).frame;
}

void draw_failure_png(const std::string& path, const HostModel& m, const StateSnapshot& st, const SnapshotMeta& meta,
                      const FailurePictureOptions& o) {
  check_snapshot(m, st);
  const Layout L = layout(m, view_of(m, st, o), o.width_px);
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

  // cells: one path per colour (mineral, grain or interface cell), so cells of one colour
  // show no anti-aliasing seams between them
  const std::vector<int> mineral = cell_minerals(m);
  std::vector<int> key(mineral.size());
  int max_key = 0;
  {
    std::size_t cell = 0;
    for (int b = 0; b < 4; ++b)
      for (std::size_t c = 0; c < m.blocks()[b]->ncell; ++c, ++cell) {
        key[cell] = 2 * std::max(mineral[cell], 0) + (b >= 2 ? 1 : 0);
        max_key = std::max(max_key, key[cell]);
      }
  }
  std::vector<char> used(max_key + 1, 0);
  for (int k : key) used[k] = 1;
  double px[4], py[4];
  for (int k = 0; k <= max_key; ++k) {
    if (!used[k]) continue;
    std::size_t cell = 0;
    for (const CellBlockHost* b : m.blocks())
      for (std::size_t c = 0; c < b->ncell; ++c, ++cell) {
        if (key[cell] != k) continue;
        // A cell torn apart (an edge more than 3 times its reference length) is a gap between
        // fragments, not material: drawn, it would stretch across the picture.
        if (torn(m, st, &b->nodes[c * b->N], b->N)) continue;
        for (int a = 0; a < b->N; ++a) px[a] = d.x(b->nodes[c * b->N + a]), py[a] = d.y(b->nodes[c * b->N + a]);
        cv.polygon(px, py, std::size_t(b->N));
      }
    cv.colour(k % 2 ? interface_colour(k / 2) : mineral_colour(k / 2));
    cv.fill();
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
  const double line_w = std::clamp(0.2 * bond_px, 1.0, 3.0);
  const CrackClassCounts counts = count_crack_classes(m, st.broken);
  for (int k : {crack_intra_shear, crack_intra_tensile, crack_inter_tensile, crack_inter_shear}) {
    if (counts.n[k] == 0) continue;
    std::size_t cell = 0;
    for (const CellBlockHost* b : m.blocks()) {
      const int nb = b->bonds_per_cell(), na = b->angles_per_cell();
      for (std::size_t c = 0; c < b->ncell; ++c, ++cell) {
        const std::uint32_t mask = st.broken[cell], iface = b->iface.empty() ? 0u : b->iface[c];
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
  cairo_restore(cv.cr());

  // title
  char title[512];
  char mag[48] = "";
  if (o.magnification != 1.0) std::snprintf(mag, sizeof mag, ", displacements x %g", o.magnification);
  std::snprintf(title, sizeof title, "%s%s%s, strain %.4f %%, stress %.2f MPa, t %.4g ms, step %lld%s",
                o.case_name.c_str(), o.case_name.empty() ? "" : ": ", meta.event.c_str(), 100 * meta.strain,
                meta.stress * 1e-6, st.time * 1e3, st.step, mag);
  const double avail = f.width_px - 2 * L.margin, tw = cv.text_width(title, L.font);
  cv.colour({0, 0, 0});
  cv.text(L.margin, L.margin + L.font, title, tw > avail ? L.font * avail / tw : L.font);

  // legend: the crack classes with their counts, then the minerals
  double y = L.legend_y;
  cv.text(L.legend_x, y + L.font, "cracks (count)", L.font);
  y += L.row;
  for (int k = 0; k < 4; ++k, y += L.row) {
    const double ym = y + 0.5 + 0.5 * L.swatch;
    cairo_move_to(cv.cr(), L.legend_x, ym);
    cairo_line_to(cv.cr(), L.legend_x + 2 * L.swatch, ym);
    cv.colour(crack_colour(k));
    cv.stroke(std::max(2.0, line_w));
    cv.colour({0, 0, 0});
    cv.text(L.legend_x + 2 * L.swatch + 0.5 * L.font, ym + 0.36 * L.font, count_line(k, counts.n[k]), L.font);
  }
  if (!m.materials.empty()) {
    y += 0.5 * L.row;
    cv.text(L.legend_x, y + L.font, "minerals", L.font);
    y += L.row;
    for (std::size_t i = 0; i < m.materials.size(); ++i, y += L.row) {
      const double x0 = L.legend_x + 0.5, y0 = y + 0.5;
      cv.rectangle_px(x0, y0, L.swatch, L.swatch);
      cv.colour(mineral_colour(int(i)));
      cv.fill();
      cv.rectangle_px(x0 + L.swatch, y0, L.swatch, L.swatch);
      cv.colour(interface_colour(int(i)));
      cv.fill();
      cv.rectangle_px(x0, y0, 2 * L.swatch, L.swatch);
      cv.colour({0.12, 0.12, 0.12});
      cv.stroke(1.0);
      cv.colour({0, 0, 0});
      cv.text(L.legend_x + 2 * L.swatch + 0.5 * L.font, y0 + 0.5 * L.swatch + 0.36 * L.font, m.materials[i].name,
              L.font);
    }
    cv.text(L.legend_x, y + L.font, "(right: interface cells)", L.font);
  }

  // scale bar under the view's left corner, at most 0.3 of its width
  cv.scale_bar(f.x_px(v.x0), f.y_px(v.y0) + 0.8 * L.font, 0.3 * f.px_per_m * (v.x1 - v.x0), L.font);
  cv.write_png(path);
}

}  // namespace gbdvib
