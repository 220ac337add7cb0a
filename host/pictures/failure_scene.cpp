// The scene of a failure picture: counts, values, marks, the legend and the cells' fills.
#include "host/pictures/failure_scene.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gbdvib {
namespace {

std::string count_line(int k, long long n) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s  %lld", crack_class_name(k), n);
  return buf;
}

std::string fmt(const char* f, double a, double b = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

Scene scene_of(const HostModel& m, const StateSnapshot& st, const FailurePictureOptions& o) {
  if (o.cracks_only && o.colour_by != ColourBy::mineral)
    throw std::invalid_argument(std::string("failure picture: the cracks-only view colours no cells, so it takes no "
                                            "colour mode (asked for ") + colour_by_name(o.colour_by) + ")");
  Scene sc;
  sc.counts = count_crack_classes(m, st.rupture_mask);
  sc.cracks = !is_scalar(o.colour_by);
  const double font = failure_font(o.width_px);
  const double crack_w = o.cracks_only ? 3.0 : 2.0;
  if (is_scalar(o.colour_by)) {
    sc.values = cell_values(m, st, o.colour_by);
    sc.top = o.scale_top > 0 ? o.scale_top : scale_top(o.colour_by, sc.values);
  }
  sc.marks_on = o.mark_ejected || o.colour_by == ColourBy::fragment;
  if (sc.marks_on) sc.marks = mark_fragments(m, st, o.fragments);

  Legend& lg = sc.legend;
  lg.add({LegendItem::header, sc.cracks ? "cracks (count)" : "cracks (count; not drawn)"});
  for (int k = 0; k < 4; ++k) {
    LegendItem it{sc.cracks ? LegendItem::line : LegendItem::note, count_line(k, sc.counts.n[k])};
    it.colour = crack_colour(k);
    it.line_px = crack_w;
    lg.add(it);
  }
  const LegendItem gap{LegendItem::note, ""};  // half a section apart
  if (o.band_width > 0) {
    const std::vector<CrackPoint> points = crack_points(m, st.rupture_mask);
    if (!points.empty()) {
      sc.band = find_failure_band(points, specimen_box(m), o.band_width);
      lg.add(gap);
      LegendItem it{LegendItem::line, fmt("failure band, %.3g mm wide", o.band_width * 1e3)};
      it.colour = band_colour;
      it.line_px = 1.5;
      lg.add(it);
      lg.add({LegendItem::note, fmt("%.0f deg: %.0f %% of the cracks", sc.band->angle_deg, 100 * sc.band->share)});
      lg.add({LegendItem::note, fmt("on %.0f %% of the area", 100 * sc.band->area_fraction)});
    }
  }
  if (is_scalar(o.colour_by)) {
    lg.add(gap);
    LegendItem it{LegendItem::scale, scalar_title(o.colour_by)};
    it.high = sc.top * scalar_display_factor(o.colour_by);
    lg.add(it);
  } else if (o.colour_by == ColourBy::fragment) {
    int detached = 0, debris = 0;
    for (std::size_t f = 0; f < sc.marks.kind.size(); ++f)
      detached += sc.marks.kind[f] == PieceKind::fragment, debris += sc.marks.kind[f] == PieceKind::debris;
    lg.add(gap);
    lg.add({LegendItem::header, "fragments (over intact bonds)"});
    LegendItem it{LegendItem::swatch, "main body (heaviest)"};
    it.colour = main_body_colour;
    lg.add(it);
    it.text = fmt("detached fragments  %.0f", detached);
    it.kind = LegendItem::swatch_pair;
    it.colour = fragment_colour(0), it.colour2 = fragment_colour(1);
    lg.add(it);
    it.kind = LegendItem::swatch;
    it.text = fmt("debris  %.0f", debris);
    it.colour = debris_colour;
    lg.add(it);
  } else if (!o.cracks_only && !m.materials.empty()) {
    lg.add(gap);
    lg.add({LegendItem::header, "minerals"});
    for (std::size_t i = 0; i < m.materials.size(); ++i) {
      LegendItem it{LegendItem::swatch_pair, m.materials[i].name};
      it.colour = mineral_colour(int(i)), it.colour2 = interface_colour(int(i));
      lg.add(it);
    }
    lg.add({LegendItem::note, "(right: interface cells)"});
  }
  if (o.mark_ejected) {
    const int frag = sc.marks.fragments_ejected(), deb = int(sc.marks.ejected.size()) - frag;
    lg.add(gap);
    lg.add({LegendItem::header, fmt("ejected (> %.3g m/s out)", o.fragments.speed_threshold)});
    lg.add({LegendItem::note, fmt("fragments %.0f, debris %.0f", frag, deb)});
    if (!sc.marks.ejected.empty()) {
      double vmax = 0;
      for (const EjectedPiece& p : sc.marks.ejected) vmax = std::max(vmax, std::hypot(p.vx, p.vy));
      LegendItem it{LegendItem::arrow, fmt("velocity, up to %.3g m/s", vmax)};
      it.arrow_px = 2.5 * font;
      lg.add(it);
    }
  }
  return sc;
}



CellColours cell_colours(const HostModel& m, const Scene& sc, const FailurePictureOptions& o) {
  CellColours cc;
  cc.key.resize(m.num_cells());
  if (o.cracks_only) {
    cc.colour = {cracks_only_fill};
    return cc;
  }
  if (is_scalar(o.colour_by)) {
    constexpr int levels = 128;
    for (int k = 0; k < levels; ++k) cc.colour.push_back(scale_colour((k + 0.5) / levels));
    for (std::size_t c = 0; c < cc.key.size(); ++c)
      cc.key[c] = std::clamp(int(levels * sc.values[c] / sc.top), 0, levels - 1);
    return cc;
  }
  std::size_t cell = 0;
  if (o.colour_by == ColourBy::fragment) {
    cc.colour = {main_body_colour, debris_colour};
    for (int r = 0; r < 10; ++r) cc.colour.push_back(fragment_colour(r));
    for (const CellBlockHost* b : m.blocks())
      for (std::size_t c = 0; c < b->ncell; ++c, ++cell) {
        const int f = sc.marks.label[b->nodes[c * b->N]];
        const PieceKind k = sc.marks.kind[f];
        cc.key[cell] = k == PieceKind::main_body ? 0 : k == PieceKind::debris ? 1 : 2 + sc.marks.rank[f] % 10;
      }
    return cc;
  }
  // minerals: 2 × mineral, + 1 for an interface cell
  const std::vector<int> mineral = cell_minerals(m);
  int max_key = 0;
  for (int b = 0; b < 4; ++b)
    for (std::size_t c = 0; c < m.blocks()[b]->ncell; ++c, ++cell) {
      cc.key[cell] = 2 * std::max(mineral[cell], 0) + (b >= 2 ? 1 : 0);
      max_key = std::max(max_key, cc.key[cell]);
    }
  for (int k = 0; k <= max_key; ++k) cc.colour.push_back(k % 2 ? interface_colour(k / 2) : mineral_colour(k / 2));
  return cc;
}

}  // namespace gbdvib
