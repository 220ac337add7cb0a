// Grain sizes ideal and meshed, their histogram and their CSV.
#include "host/io/grain_sizes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "host/io/grains_output.hpp"  // grain_cell_fields: the grain of each cell, as grains.h5 has it
#include "host/case/text_file.hpp"

namespace gbdvib {

double equivalent_diameter(double area) { return area > 0 ? std::sqrt(4 * area / M_PI) : 0.0; }

std::vector<GrainSize> grain_sizes(const Mesh& mesh, const GrainModel& gm, double width, double height) {
  const Microstructure& g = gm.grains;
  const std::size_t n = g.poly_x.size();
  std::vector<GrainSize> out(n);
  // a vertex on a side (within a millionth of the specimen's size): the polygon was clipped there
  const double eps = 1e-6 * std::max(width, height);
  for (std::size_t i = 0; i < n; ++i) {
    GrainSize& s = out[i];
    s.grain = int(i);
    s.mineral = i < g.grain_mineral.size() ? g.grain_mineral[i] : -1;
    s.ideal_area = i < g.grain_area.size() ? g.grain_area[i] : 0.0;
    for (std::size_t k = 0; k < g.poly_x[i].size(); ++k) {
      const double x = g.poly_x[i][k], y = g.poly_y[i][k];
      s.at_side = s.at_side || x < eps || x > width - eps || y < eps || y > height - eps;
    }
  }
  const GrainCellFields f = grain_cell_fields(mesh, gm);  // throws for a model of another mesh
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const int k = f.grain[c];
    if (k < 0 || std::size_t(k) >= n) continue;
    const bool tri = c < mesh.num_tri();
    out[k].meshed_area += std::fabs(tri ? cell_area(mesh, mesh.tri, 3, c) : cell_area(mesh, mesh.quad, 4, c - mesh.num_tri()));
    ++out[k].cells;
  }
  return out;
}

SizeHistogram size_histogram(const std::vector<GrainSize>& g, double bin_width, int bins) {
  if (!(bin_width > 0) || bins < 1)
    throw std::invalid_argument("size_histogram: a bin width of " + std::to_string(bin_width) + " m and " +
                                std::to_string(bins) + " bins");
  SizeHistogram h;
  h.bin_width = bin_width;
  h.ideal.assign(bins, 0);
  h.meshed.assign(bins, 0);
  const auto bin = [&](double d) { return std::min(bins - 1, int(d / bin_width)); };
  for (const GrainSize& s : g) {
    ++h.ideal[bin(equivalent_diameter(s.ideal_area))];
    ++h.meshed[bin(equivalent_diameter(s.meshed_area))];
  }
  return h;
}

std::string grain_sizes_csv(const std::vector<GrainSize>& g, const std::vector<std::string>& names) {
  std::string s = "grain,mineral,ideal_area_mm2,ideal_diameter_mm,cells,meshed_area_mm2,meshed_diameter_mm,at_side\n";
  for (const GrainSize& r : g) {
    const std::string name = r.mineral >= 0 && std::size_t(r.mineral) < names.size() ? names[r.mineral] : "";
    s += std::to_string(r.grain) + "," + csv_field(name) + "," + shortest(r.ideal_area * 1e6) + "," +
         shortest(equivalent_diameter(r.ideal_area) * 1e3) + "," + std::to_string(r.cells) + "," +
         shortest(r.meshed_area * 1e6) + "," + shortest(equivalent_diameter(r.meshed_area) * 1e3) + "," +
         (r.at_side ? "1" : "0") + "\n";
  }
  return s;
}

}  // namespace gbdvib
