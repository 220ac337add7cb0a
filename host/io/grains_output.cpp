#include "host/io/grains_output.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <bitset>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "host/case/atomic_file.hpp"
#include "host/grains/grain_stats.hpp"
#include "host/io/h5_writer.hpp"
#include "host/case/text_file.hpp"
#include "host/io/xdmf_writer.hpp"

namespace gbdvib {
namespace {

bool mixed(const Mesh& mesh) { return mesh.num_tri() > 0 && mesh.num_quad() > 0; }
int nodes_per_row(const Mesh& mesh) { return mesh.num_quad() > 0 ? 4 : 3; }

}  // namespace

GrainCellFields grain_cell_fields(const Mesh& mesh, const GrainModel& gm) {
  const HostModel& m = gm.model;
  const std::size_t ntri = mesh.num_tri(), ncell = mesh.num_cells();
  if (m.num_cells() != ncell || m.node_grain.size() != mesh.num_nodes())
    throw std::invalid_argument("grain_cell_fields: the model is not of this mesh");
  GrainCellFields f;
  f.grain.assign(ncell, -1);
  f.mineral.assign(ncell, 0);
  f.interface.assign(ncell, 0);
  f.interface_bonds.assign(ncell, 0);
  const std::array<const CellBlockHost*, 4> blocks = m.blocks();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const CellBlockHost& b = *blocks[k];
    const bool quad = k == 1 || k == 3, iface = k >= 2;
    if (b.mesh_cell.size() != b.ncell) throw std::invalid_argument("grain_cell_fields: a block without mesh_cell");
    for (std::size_t c = 0; c < b.ncell; ++c) {
      const std::size_t mc = std::size_t(b.mesh_cell[c]);
      const std::size_t cell = quad ? ntri + mc : mc;
      const int first = quad ? mesh.quad.at(4 * mc) : mesh.tri.at(3 * mc);
      const int g = m.node_grain[first];
      f.grain[cell] = g;
      f.mineral[cell] = g >= 0 && std::size_t(g) < m.grain_mineral.size() ? m.grain_mineral[g] : 0;
      f.interface[cell] = iface ? 1 : 0;
      if (iface && c < b.iface.size()) f.interface_bonds[cell] = int(std::bitset<32>(b.iface[c]).count());
    }
  }
  for (int g : f.grain)
    if (g < 0) throw std::invalid_argument("grain_cell_fields: a mesh cell in no block");
  return f;
}

void write_grains_h5(const std::string& path, const Mesh& mesh, const GrainModel& gm, const CaseSpec& cs) {
  AtomicFile file(path, "the grains file");
  const Microstructure& g = gm.grains;
  const std::size_t nn = mesh.num_nodes(), ntri = mesh.num_tri(), nquad = mesh.num_quad();
  const std::size_t ncell = ntri + nquad, ngrain = g.seed_x.size();
  const GrainCellFields f = grain_cell_fields(mesh, gm);
  {
    H5Writer w(file.tmp());
    w.group("/mesh");
    w.group("/cells");
    w.group("/nodes");
    w.group("/grains");
    w.group("/minerals");

    std::vector<double> xy(2 * nn);
    for (std::size_t n = 0; n < nn; ++n) xy[2 * n] = mesh.x[n], xy[2 * n + 1] = mesh.y[n];
    w.dataset("/mesh/nodes", xy, 2, "m");
    const int per = nodes_per_row(mesh);
    std::vector<int> cells, shape;
    cells.reserve(ncell * per);
    shape.reserve(ncell);
    for (std::size_t c = 0; c < ntri; ++c) {
      for (int a = 0; a < 3; ++a) cells.push_back(mesh.tri[3 * c + a]);
      if (per == 4) cells.push_back(-1);
      shape.push_back(3);
    }
    for (std::size_t c = 0; c < nquad; ++c) {
      for (int a = 0; a < 4; ++a) cells.push_back(mesh.quad[4 * c + a]);
      shape.push_back(4);
    }
    w.dataset("/mesh/cells", cells, per,
              per == 3 ? "node ids, 3 per triangle, counter-clockwise"
                       : "node ids, 4 per cell, counter-clockwise (-1 pads a triangle)");
    w.dataset("/mesh/cell_shape", shape, 0, "nodes per cell");
    if (mixed(mesh)) {
      std::vector<int> list;
      list.reserve(4 * ntri + 5 * nquad);
      for (std::size_t c = 0; c < ntri; ++c) {
        list.push_back(4);  // XDMF Triangle
        for (int a = 0; a < 3; ++a) list.push_back(mesh.tri[3 * c + a]);
      }
      for (std::size_t c = 0; c < nquad; ++c) {
        list.push_back(5);  // XDMF Quadrilateral
        for (int a = 0; a < 4; ++a) list.push_back(mesh.quad[4 * c + a]);
      }
      w.dataset("/mesh/mixed", list, 0, "XDMF Mixed topology: cell type (4 triangle, 5 quadrilateral), then its node ids");
    }

    w.dataset("/cells/mineral", f.mineral, 0, "mineral index (interface cells: of the first node's grain)");
    w.dataset("/cells/grain", f.grain, 0, "grain index (interface cells: of the first node)");
    w.dataset("/cells/interface", f.interface, 0, "1: interface cell (nodes in two or more grains), 0: grain cell");
    w.dataset("/cells/interface_bonds", f.interface_bonds, 0, "interface bonds in the cell");
    w.dataset("/nodes/grain", gm.model.node_grain, 0, "grain index");

    std::vector<double> seed(2 * ngrain);
    for (std::size_t i = 0; i < ngrain; ++i) seed[2 * i] = g.seed_x[i], seed[2 * i + 1] = g.seed_y[i];
    w.dataset("/grains/seed", seed, 2, "m");
    w.dataset("/grains/mineral", g.grain_mineral, 0, "mineral index");
    w.dataset("/grains/area", g.grain_area, 0, "m2");
    std::vector<int> offsets{0};
    std::vector<double> verts;
    for (std::size_t i = 0; i < g.poly_x.size(); ++i) {
      for (std::size_t k = 0; k < g.poly_x[i].size(); ++k) {
        verts.push_back(g.poly_x[i][k]);
        verts.push_back(g.poly_y[i][k]);
      }
      offsets.push_back(int(verts.size() / 2));
    }
    w.dataset("/grains/polygon_offsets", offsets, 0, "vertex index: grain g is vertices [offsets[g], offsets[g+1])");
    w.dataset("/grains/polygon_vertices", verts, 2, "m");

    std::vector<std::string> names;
    const std::vector<Material>& mins = cs.has_grains() ? cs.minerals : std::vector<Material>{cs.material};
    for (const Material& m : mins) names.push_back(m.name);
    std::vector<double> target = cs.has_grains() ? cs.mineral_fractions : std::vector<double>{1.0};
    target.resize(names.size(), 0.0);
    std::vector<double> measured(names.size(), 0.0);
    if (ngrain > 0) measured = grain_statistics(g, int(names.size()), cs.thickness, cs.height).fractions;
    else if (!measured.empty()) measured[0] = 1.0;
    w.strings("/minerals/name", names, "1");
    w.dataset("/minerals/fraction_target", target, 0, "1 (area fraction)");
    w.dataset("/minerals/fraction", measured, 0, "1 (area fraction of the grain polygons)");

    const hid_t root = w.file();
    w.string_attribute(root, "case", cs.name);
    w.string_attribute(root, "source_file", cs.source_file);
    w.string_attribute(root, "content", "gbdvib grains: mesh, grains and minerals of the case");
    w.number_attribute(root, "height_m", cs.height);
    w.number_attribute(root, "thickness_m", cs.thickness);
    w.number_attribute(root, "mesh_size_m", cs.mesh_size);
    w.number_attribute(root, "grain_mean_size_target_m", gm.spec.mean_size);
    w.number_attribute(root, "grain_seed", double(gm.spec.seed));
    w.number_attribute(root, "grain_heterogeneity", gm.spec.heterogeneity);
    w.number_attribute(root, "grain_aspect", gm.spec.aspect);
    w.number_attribute(root, "grain_direction_deg", gm.spec.direction_deg);
    if (H5Fflush(root, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error(path + ": HDF5: cannot flush the file");
    w.close();
  }
  file.commit();
}

void write_grains_xdmf(const std::string& path, const std::string& h5_name, const Mesh& mesh,
                       const GrainModel& gm) {
  const std::size_t nn = mesh.num_nodes(), ntri = mesh.num_tri(), nquad = mesh.num_quad();
  const std::size_t ncell = ntri + nquad;
  if (gm.model.num_cells() != ncell) throw std::invalid_argument("write_grains_xdmf: the model is not of this mesh");
  const std::string h5 = xml_escape(h5_name);
  std::ostringstream o;
  auto item = [&](const std::string& dims, const char* type, int precision, const char* dataset) {
    o << "        <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
      << "\" Format=\"HDF\">" << h5 << ":" << dataset << "</DataItem>\n";
  };
  auto attribute = [&](const char* name, const char* center, std::size_t n, const char* type, int precision,
                       const char* dataset) {
    o << "      <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"" << center << "\">\n";
    item(std::to_string(n), type, precision, dataset);
    o << "      </Attribute>\n";
  };
  o << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n"
    << "  <Domain>\n";
  XdmfLegend minerals{"mineral", {}};
  for (const Material& m : gm.model.materials) minerals.names.push_back(m.name);
  o << xdmf_legend(minerals, "    ") << xdmf_legend({"interface", {"grain cell", "interface cell"}}, "    ")
    << "    <Grid Name=\"grains\" GridType=\"Uniform\">\n";
  if (mixed(mesh)) {
    o << "      <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << ncell << "\">\n";
    item(std::to_string(4 * ntri + 5 * nquad), "Int", 4, "/mesh/mixed");
  } else {
    const int per = nodes_per_row(mesh);
    o << "      <Topology TopologyType=\"" << (per == 3 ? "Triangle" : "Quadrilateral") << "\" NumberOfElements=\""
      << ncell << "\" NodesPerElement=\"" << per << "\">\n";
    item(std::to_string(ncell) + " " + std::to_string(per), "Int", 4, "/mesh/cells");
  }
  o << "      </Topology>\n"
    << "      <Geometry GeometryType=\"XY\">\n";
  item(std::to_string(nn) + " 2", "Float", 8, "/mesh/nodes");
  o << "      </Geometry>\n";
  attribute("mineral", "Cell", ncell, "Int", 4, "/cells/mineral");
  attribute("grain", "Cell", ncell, "Int", 4, "/cells/grain");
  attribute("interface", "Cell", ncell, "UChar", 1, "/cells/interface");
  attribute("interface_bonds", "Cell", ncell, "Int", 4, "/cells/interface_bonds");
  attribute("grain", "Node", nn, "Int", 4, "/nodes/grain");
  o << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  write_text_file(path, o.str());
}

}  // namespace gbdvib
