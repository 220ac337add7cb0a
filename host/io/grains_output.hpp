// The microstructure on its own, for viewing and for later tools: an HDF5 file with the mesh,
// the grain, mineral and interface flag of every cell, the grain of every node and the grains
// themselves (seeds, minerals, areas, polygons), and an XDMF file that lets ParaView open it.
// `gbdvib grains` (host/cli/cmd_grains.cpp) writes both.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "host/case/case_spec.hpp"
#include "host/model/grain_model.hpp"
#include "host/mesh/mesh.hpp"

namespace gbdvib {

// Per mesh cell, in the mesh's order (its triangles, then its quads).
struct GrainCellFields {
  std::vector<int> grain;          // the grain of the cell's first node
  std::vector<int> mineral;        // that grain's mineral
  std::vector<std::uint8_t> interface;  // 1: an interface cell (nodes in two or more grains)
  std::vector<int> interface_bonds;     // interface bonds of the cell (0 for a grain cell)
};
GrainCellFields grain_cell_fields(const Mesh& mesh, const GrainModel& gm);

// The HDF5 file (all lengths in m, areas in m², every dataset with a "unit" attribute):
//   /mesh/nodes        n × 2 (x, y)
//   /mesh/cells        ncell × 3 (triangles only), × 4 (quads only), or × 4 with −1 padding
//                      the triangles (mixed); triangles first, then quads, counter-clockwise
//   /mesh/cell_shape   ncell: nodes per cell (3 or 4)
//   /mesh/mixed        mixed meshes only: the XDMF Mixed topology list (4 a b c | 5 a b c d …)
//   /cells/mineral, /cells/grain, /cells/interface (0/1), /cells/interface_bonds   ncell
//   /nodes/grain       n
//   /grains/seed       ngrain × 2;  /grains/mineral, /grains/area   ngrain
//   /grains/polygon_offsets  ngrain+1 and /grains/polygon_vertices  nv × 2: grain g's clipped
//                      polygon (CCW) is vertices[offsets[g] .. offsets[g+1])
//   /minerals/name (strings), /minerals/fraction_target, /minerals/fraction   nmineral
// and root attributes with the case name and the grain settings. Large arrays are chunked and
// deflate-compressed; no time stamps, so the same microstructure gives the same bytes. Written
// to path.tmp and renamed into place. Throws std::runtime_error naming the path on failure.
void write_grains_h5(const std::string& path, const Mesh& mesh, const GrainModel& gm, const CaseSpec& cs);

// An XDMF 3 file for ParaView: one uniform grid, Triangle, Quadrilateral or Mixed topology,
// XY geometry, cell attributes mineral, grain, interface, interface_bonds and node attribute
// grain, each a DataItem "h5_name:/path" (h5_name relative to the XDMF file's folder); the
// names of the mineral and interface codes in Information "legend:mineral", "legend:interface".
void write_grains_xdmf(const std::string& path, const std::string& h5_name, const Mesh& mesh,
                       const GrainModel& gm);

}  // namespace gbdvib
