// `gbdvib grains`: mesh, grains and model of a case, their files, pictures and statistics.
#include "host/cli/cmd_grains.hpp"

#include <algorithm>
#include <cstdarg>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/case/case_file.hpp"
#include "host/model/grain_model.hpp"
#include "host/io/grain_sizes.hpp"
#include "host/grains/grain_stats.hpp"
#include "host/io/grains_output.hpp"
#include "host/pictures/grains_picture.hpp"
#include "host/mesh/mesh.hpp"
#include "host/pictures/picture.hpp"
#include "host/case/text_file.hpp"

namespace gbdvib {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The picture's width: about 1400 px tall for a tall specimen, 1600 px wide at most.
int picture_width(const CaseSpec& cs) {
  return std::clamp(int(std::lround(1400.0 * cs.thickness / cs.height)) + 240, 600, 1600);
}

// printf into a string: the statistics go to the terminal and to grains_statistics.txt alike.
void appendf(std::string& out, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void appendf(std::string& out, const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (n > 0) out.append(buf, std::min<std::size_t>(std::size_t(n), sizeof buf - 1));
}

std::string statistics_text(const CaseSpec& cs, const Mesh& mesh, const GrainModel& gm,
                            const std::vector<GrainSize>& sizes) {
  std::string out;
  const HostModel& m = gm.model;
  const std::size_t nm = cs.minerals.size();
  const GrainStats st = grain_statistics(gm.grains, int(nm), cs.thickness, cs.height);
  const GrainCellFields f = grain_cell_fields(mesh, gm);

  appendf(out, "%s: %d grains on T %.4g mm x H %.4g mm; mesh %.4g mm %s, %zu nodes\n", cs.name.c_str(), st.grains,
              cs.thickness * 1e3, cs.height * 1e3, cs.mesh_size * 1e3,
              !cs.mesh_file.empty() ? cs.mesh_file.c_str() : cs.shape == CellShape::quad ? "quads" : "triangles",
              mesh.num_nodes());
  const double target = gm.spec.mean_size;
  appendf(out, "  mean grain size D_g  %.3f mm measured, %.3f mm target (%+.1f %%)\n", st.mean_size * 1e3,
              target * 1e3, target > 0 ? 100 * (st.mean_size / target - 1) : 0.0);

  // area per mineral: of the grain polygons, and of the mesh cells by their (first node's) mineral
  std::vector<double> cell_area_of(nm, 0.0);
  double total_area = 0;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    const bool tri = c < mesh.num_tri();
    const double a = std::fabs(tri ? cell_area(mesh, mesh.tri, 3, c) : cell_area(mesh, mesh.quad, 4, c - mesh.num_tri()));
    total_area += a;
    if (f.mineral[c] >= 0 && std::size_t(f.mineral[c]) < nm) cell_area_of[f.mineral[c]] += a;
  }
  std::size_t wname = 7;
  for (const Material& mat : cs.minerals) wname = std::max(wname, mat.name.size());
  appendf(out, "  %-*s  measured    target   (cells)\n", int(wname), "mineral");
  for (std::size_t k = 0; k < nm; ++k)
    appendf(out, "  %-*s  %6.2f %%  %6.2f %%  (%6.2f %%)\n", int(wname), cs.minerals[k].name.c_str(),
                100 * st.fractions[k], 100 * cs.mineral_fractions[k],
                total_area > 0 ? 100 * cell_area_of[k] / total_area : 0.0);

  const std::size_t cells = m.num_cells(), grain_cells = m.tri.ncell + m.quad.ncell;
  const std::size_t iface_cells = m.num_interface_cells();
  long long iface_bonds = 0;
  for (int b : f.interface_bonds) iface_bonds += b;
  appendf(out, "  cells                %zu: %zu grain cells, %zu interface cells (%.2f %%)\n", cells, grain_cells,
              iface_cells, cells ? 100.0 * double(iface_cells) / double(cells) : 0.0);
  appendf(out, "  interface bonds      %lld\n", iface_bonds);
  appendf(out, "  grain boundaries     %.1f mm internal length (%.3f mm per mm^2)\n", st.boundary_length * 1e3,
              st.boundary_length * 1e3 / (cs.thickness * cs.height * 1e6));

  appendf(out, "  boundary orientation (share of the internal boundary length; degrees from x, 90 = vertical):\n");
  const double hmax = st.orientation_hist.empty()
                          ? 0.0
                          : *std::max_element(st.orientation_hist.begin(), st.orientation_hist.end());
  for (std::size_t b = 0; b < st.orientation_hist.size(); ++b) {
    const double h = st.orientation_hist[b];
    const int bar = hmax > 0 ? int(std::lround(40.0 * h / hmax)) : 0;
    appendf(out, "    %3zu-%3zu  %5.1f %%  %s\n", 10 * b, 10 * b + 10, 100 * h, std::string(bar, '#').c_str());
  }
  appendf(out, "  grain shape          mean aspect %.2f; mean long axis %.1f deg from x (90 = vertical), "
              "spread %.1f deg RMS (grains clear of the sides; asked: aspect %.2f, %.1f deg)\n",
              st.mean_aspect, st.mean_long_axis_deg, st.long_axis_spread_deg, gm.spec.aspect, gm.spec.direction_deg);

  // the grain-size distribution: equivalent-circle diameters, the polygons' and the meshed
  // grains', in bins of a quarter of the target size up to twice it, then the rest
  const double bin = 0.25 * target;
  const SizeHistogram h = size_histogram(sizes, bin, 9);
  int empty = 0, side = 0;
  for (const GrainSize& g : sizes) empty += g.cells == 0, side += g.at_side;
  appendf(out, "  grain-size distribution (equivalent-circle diameter; %d grains touch the sides, %d have no cell):\n",
          side, empty);
  appendf(out, "    %-15s  %7s  %7s\n", "D (mm)", "ideal", "meshed");
  for (std::size_t k = 0; k < h.ideal.size(); ++k) {
    char range[48];
    if (k + 1 < h.ideal.size())
      std::snprintf(range, sizeof range, "%.2f-%.2f", k * bin * 1e3, (k + 1) * bin * 1e3);
    else
      std::snprintf(range, sizeof range, "%.2f and up", k * bin * 1e3);
    appendf(out, "    %-15s  %7d  %7d\n", range, h.ideal[k], h.meshed[k]);
  }
  return out;
}

}  // namespace

int cmd_grains(const std::string& case_path, const std::vector<std::string>& sets, std::string out_dir) {
  const CaseSpec cs = load_case(case_path, sets);  // CaseError: the caller prints it
  if (!cs.has_grains())
    throw std::runtime_error(case_path + ": `gbdvib grains` needs a grain case: [[minerals]] entries with their "
                             "fractions (and [grains]); this case is homogeneous");
  if (out_dir.empty()) out_dir = "out/" + cs.name;

  auto t = Clock::now();
  const Mesh mesh = cs.mesh_file.empty()
                        ? mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape, cs.mesh_algorithm)
                                         : read_msh(cs.mesh_file, cs.mesh_file_unit);
  const double t_mesh = seconds_since(t);
  t = Clock::now();
  const GrainModel gm = build_case_model(cs, mesh);
  const double t_model = seconds_since(t);

  std::filesystem::create_directories(out_dir);
  const std::string h5 = out_dir + "/grains.h5", xdmf = out_dir + "/grains.xdmf", png = out_dir + "/grains.png";
  t = Clock::now();
  write_grains_h5(h5, mesh, gm, cs);
  write_grains_xdmf(xdmf, "grains.h5", mesh, gm);
  const double t_h5 = seconds_since(t);
  t = Clock::now();
  draw_grains_png(png, mesh, gm, cs, picture_width(cs));
  const std::string beside = out_dir + "/grains_mesh.png";
  draw_grains_beside_mesh_png(beside, mesh, gm, cs, std::clamp(2 * picture_width(cs), 900, 2000));
  const double t_png = seconds_since(t);

  const std::vector<GrainSize> sizes = grain_sizes(mesh, gm, cs.thickness, cs.height);
  const std::string text = statistics_text(cs, mesh, gm, sizes);
  const std::string stats = out_dir + "/grains_statistics.txt", csv = out_dir + "/grain_sizes.csv";
  write_text_file(stats, text);
  std::vector<std::string> names;
  for (const Material& mat : cs.minerals) names.push_back(mat.name);
  write_text_file(csv, grain_sizes_csv(sizes, names));
  std::fputs(text.c_str(), stdout);
  std::printf("  wrote %s, %s (ParaView), %s, %s (ideal beside meshed), %s, %s\n", h5.c_str(), xdmf.c_str(), png.c_str(),
              beside.c_str(), stats.c_str(), csv.c_str());
  std::printf("  wall: mesh %.2f s, grains + model %.2f s, h5 + xdmf %.2f s, png %.2f s\n", t_mesh, t_model, t_h5,
              t_png);
  return 0;
}

}  // namespace gbdvib
