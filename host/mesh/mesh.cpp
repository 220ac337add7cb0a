// Meshes from gmsh: a rectangle meshed through the gmsh API, or a .msh file read with it.
//
// Both paths run in two phases. Phase 1 holds a gmsh session only long enough to copy the raw
// nodes and elements out (gmsh throws std::string on errors and is left unusable after one,
// so every call gets a fresh session, always finalized). Phase 2 is plain C++: it checks the
// elements, renumbers, orients, and throws our own one-line std::runtime_error messages.
#include "host/mesh/mesh.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "host/mesh/mesh_order.hpp"

namespace gbdvib {
namespace {

// gmsh is one process-wide state: two of our calls must not share it. (Code that holds its
// own gmsh session open must not call these functions: finalize would close it.)
std::mutex gmsh_mutex;

// gmsh 4.8 gmsh::initialize(0, nullptr, false) does not read gmshrc/gmsh-options, so a
// user's configuration cannot change the mesh; the guard finalizes on every exit path.
class GmshSession {
 public:
  GmshSession() : lock_(gmsh_mutex) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
  }
  ~GmshSession() {
    try {
      gmsh::finalize();
    } catch (...) {  // a destructor must not throw; the session is gone either way
    }
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
};

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

// Everything phase 2 needs, copied out of gmsh.
struct ElementBlock {
  int type = 0;
  std::string name;
  int dim = 0;
  std::vector<std::size_t> tags;
  std::vector<std::size_t> nodes;  // node tags, numNodes per element
};
struct RawMesh {
  std::vector<std::size_t> node_tags;
  std::vector<double> xyz;
  std::vector<ElementBlock> blocks;
};

// Copies the current gmsh model's mesh (all entities) out.
RawMesh copy_out_of_gmsh() {
  RawMesh raw;
  std::vector<double> param;
  gmsh::model::mesh::getNodes(raw.node_tags, raw.xyz, param, -1, -1, false, false);
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> tags, nodes;
  gmsh::model::mesh::getElements(types, tags, nodes, -1, -1);
  for (std::size_t k = 0; k < types.size(); ++k) {
    ElementBlock b;
    b.type = types[k];
    int order = 0, num_nodes = 0, num_primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(b.type, b.name, b.dim, order, num_nodes, local,
                                            num_primary);
    b.tags = std::move(tags[k]);
    b.nodes = std::move(nodes[k]);
    raw.blocks.push_back(std::move(b));
  }
  return raw;
}

// Runs `f` (gmsh work) in a fresh session and turns gmsh's exceptions into ours.
template <class F>
RawMesh with_gmsh(const std::string& what, F f) {
  try {
    GmshSession session;
    f();
    return copy_out_of_gmsh();
  } catch (const std::string& e) {
    throw std::runtime_error(one_line(what + ": gmsh: " + e));
  } catch (const std::exception& e) {
    throw std::runtime_error(one_line(what + ": gmsh: " + e.what()));
  } catch (...) {
    throw std::runtime_error(what + ": gmsh failed");
  }
}

double shoelace(const std::vector<double>& x, const std::vector<double>& y, const int* v, int n) {
  double a = 0.0;
  for (int j = 0; j < n; ++j) {
    const int p = v[j], q = v[(j + 1) % n];
    a += x[p] * y[q] - x[q] * y[p];
  }
  return 0.5 * a;
}

// Cell list of one shape during phase 2, with the gmsh tag of each cell for messages.
struct CellList {
  int n;  // nodes per cell
  std::vector<int>* cells;
  std::vector<std::size_t> tags;
};

// Phase 2: turns raw gmsh data into a Mesh. `where` names the source in messages; `to_m`
// maps a raw (x, y) to metres.
template <class ToM>
Mesh build_mesh(const RawMesh& raw, const std::string& where, ToM to_m) {
  Mesh m;
  CellList tri{3, &m.tri, {}}, quad{4, &m.quad, {}};

  std::unordered_map<std::size_t, int> raw_index;  // node tag -> position in raw arrays
  raw_index.reserve(raw.node_tags.size());
  for (std::size_t i = 0; i < raw.node_tags.size(); ++i)
    raw_index.emplace(raw.node_tags[i], static_cast<int>(i));

  // New node numbers in order of first use: nodes no cell uses are dropped.
  std::unordered_map<std::size_t, int> new_index;
  std::vector<int> used_raw;  // raw position of each new node
  for (const ElementBlock& b : raw.blocks) {
    if (b.dim < 2) continue;  // points and lines (boundary, physical groups) carry no bonds
    if (b.dim > 2)
      throw std::runtime_error(where + ": 3D elements (" + b.name + ", type " +
                               std::to_string(b.type) + "); only 2D meshes are supported");
    if (b.type != 2 && b.type != 3)
      throw std::runtime_error(where + ": unsupported 2D element type " +
                               std::to_string(b.type) + " (" + b.name +
                               "); only 3-node triangles and 4-node quadrilaterals");
    CellList& list = b.type == 2 ? tri : quad;
    const std::size_t count = b.tags.size();
    for (std::size_t e = 0; e < count; ++e) {
      for (int j = 0; j < list.n; ++j) {
        const std::size_t tag = b.nodes[e * list.n + j];
        auto it = new_index.find(tag);
        if (it == new_index.end()) {
          auto r = raw_index.find(tag);
          if (r == raw_index.end())
            throw std::runtime_error(where + ": element " + std::to_string(b.tags[e]) +
                                     " uses undefined node " + std::to_string(tag));
          it = new_index.emplace(tag, static_cast<int>(used_raw.size())).first;
          used_raw.push_back(r->second);
        }
        list.cells->push_back(it->second);
      }
      list.tags.push_back(b.tags[e]);
    }
  }
  if (m.tri.empty() && m.quad.empty())
    throw std::runtime_error(where +
                             ": no 2D elements (3-node triangles or 4-node quadrilaterals)");

  // The model is 2D in x-y: a mesh drawn in another plane would give zero-area cells.
  const std::size_t nn = used_raw.size();
  m.x.resize(nn);
  m.y.resize(nn);
  double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
  double zmin = HUGE_VAL, zmax = -HUGE_VAL;
  for (std::size_t i = 0; i < nn; ++i) {
    const double* p = &raw.xyz[3 * static_cast<std::size_t>(used_raw[i])];
    xmin = std::min(xmin, p[0]), xmax = std::max(xmax, p[0]);
    ymin = std::min(ymin, p[1]), ymax = std::max(ymax, p[1]);
    zmin = std::min(zmin, p[2]), zmax = std::max(zmax, p[2]);
    const auto xy = to_m(p[0], p[1]);
    m.x[i] = xy.first;
    m.y[i] = xy.second;
  }
  if (zmax - zmin > 1e-9 * std::max(xmax - xmin, ymax - ymin))
    throw std::runtime_error(where + ": nodes are not in one plane z = const (z from " +
                             std::to_string(zmin) + " to " + std::to_string(zmax) +
                             "); the mesh must lie in the x-y plane");

  // Areas, then checks in order: degenerate, self-intersecting quad, orientation.
  std::vector<double> area[2];
  CellList* lists[2] = {&tri, &quad};
  double sum_abs = 0.0;
  std::size_t ncell = 0;
  for (int l = 0; l < 2; ++l) {
    const CellList& L = *lists[l];
    const std::size_t nc = L.tags.size();
    area[l].resize(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      area[l][c] = shoelace(m.x, m.y, &(*L.cells)[c * L.n], L.n);
      sum_abs += std::fabs(area[l][c]);
    }
    ncell += nc;
  }
  const double degenerate = 1e-12 * sum_abs / static_cast<double>(ncell);
  std::size_t pos = 0, neg = 0;
  for (int l = 0; l < 2; ++l) {
    const CellList& L = *lists[l];
    for (std::size_t c = 0; c < L.tags.size(); ++c) {
      const double a = area[l][c];
      if (!(std::fabs(a) > degenerate))  // also catches NaN coordinates
        throw std::runtime_error(where + ": degenerate element " + std::to_string(L.tags[c]) +
                                 " (zero area)");
      if (L.n == 4) {
        // A simple quadrilateral turns against its orientation at one corner at most
        // (a dart); two such corners mean its nodes are not in cyclic order (a bow-tie).
        const int* v = &(*L.cells)[c * 4];
        int against = 0;
        for (int j = 0; j < 4; ++j) {
          const int p = v[(j + 3) % 4], q = v[j], r = v[(j + 1) % 4];
          const double turn =
              (m.x[q] - m.x[p]) * (m.y[r] - m.y[q]) - (m.y[q] - m.y[p]) * (m.x[r] - m.x[q]);
          if (turn * a < 0.0) ++against;
        }
        if (against >= 2)
          throw std::runtime_error(where + ": self-intersecting quadrilateral element " +
                                   std::to_string(L.tags[c]) + " (nodes not in cyclic order)");
      }
      (a > 0.0 ? pos : neg) += 1;
    }
  }
  if (pos > 0 && neg > 0) {
    // The minority orientation is the inverted one (clockwise on a tie).
    const bool cw_inverted = neg <= pos;
    for (int l = 0; l < 2; ++l) {
      const CellList& L = *lists[l];
      for (std::size_t c = 0; c < L.tags.size(); ++c)
        if ((area[l][c] < 0.0) == cw_inverted)
          throw std::runtime_error(
              where + ": inverted elements (mixed orientation: " +
              std::to_string(cw_inverted ? neg : pos) + " of " + std::to_string(ncell) + " are " +
              (cw_inverted ? "clockwise" : "counter-clockwise") + "), first inverted element " +
              std::to_string(L.tags[c]));
    }
  }
  if (neg > 0) {
    // All clockwise (a surface whose normal points to -z): reverse every cell, keeping its
    // first node, so (a, b, c, d) becomes (a, d, c, b), still a cyclic order.
    for (CellList* L : lists)
      for (std::size_t c = 0; c < L->tags.size(); ++c)
        std::reverse(L->cells->begin() + static_cast<std::ptrdiff_t>(c * L->n + 1),
                     L->cells->begin() + static_cast<std::ptrdiff_t>((c + 1) * L->n));
  }

  reorder_for_locality(m);
  return m;
}

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Mesh mesh_rectangle(double width, double height, double size, CellShape shape, MeshAlgorithm algorithm) {
  if (!positive_finite(width) || !positive_finite(height) || !positive_finite(size))
    throw std::runtime_error("mesh_rectangle: width, height and size must be positive, got " +
                             std::to_string(width) + ", " + std::to_string(height) + ", " +
                             std::to_string(size));
  // About 2.3 triangles per size² (equilateral); gmsh makes ~25k/s, so refuse runaways.
  const double estimate = 2.31 * (width / size) * (height / size);
  if (estimate > 5e7)
    throw std::runtime_error("mesh_rectangle: about " + std::to_string(estimate / 1e6) +
                             " million cells at size " + std::to_string(size) +
                             " m; refusing more than 50 million");
  const bool quads = shape == CellShape::quad;
  const std::string where = quads ? "mesh_rectangle (quad)" : "mesh_rectangle (triangle)";

  // Mesh in units of the element size, so gmsh's absolute tolerances (1e-8) mean the same
  // at any scale, then map back to metres.
  const double w = width / size, h = height / size;
  // Quads: recombine a triangle mesh (simple algorithm) and subdivide every cell into quads
  // (Mesh.SubdivisionAlgorithm 1), which halves the edge length: mesh at twice the target.
  // The result is all quads with the target number of boundary segments; mean edge length
  // comes out about 0.92 of the target.
  const double lc = quads ? 2.0 : 1.0;
  const RawMesh raw = with_gmsh(where, [&] {
    gmsh::model::add("rectangle");
    const int p1 = gmsh::model::geo::addPoint(0, 0, 0, lc);
    const int p2 = gmsh::model::geo::addPoint(w, 0, 0, lc);
    const int p3 = gmsh::model::geo::addPoint(w, h, 0, lc);
    const int p4 = gmsh::model::geo::addPoint(0, h, 0, lc);
    const int l1 = gmsh::model::geo::addLine(p1, p2);
    const int l2 = gmsh::model::geo::addLine(p2, p3);
    const int l3 = gmsh::model::geo::addLine(p3, p4);
    const int l4 = gmsh::model::geo::addLine(p4, p1);
    const int loop = gmsh::model::geo::addCurveLoop({l1, l2, l3, l4});
    gmsh::model::geo::addPlaneSurface({loop});
    gmsh::model::geo::synchronize();
    // Delaunay (5) or frontal-Delaunay (6); 8 crashes in 4.8. See MeshAlgorithm for why
    // Delaunay is the default.
    gmsh::option::setNumber("Mesh.Algorithm", algorithm == MeshAlgorithm::delaunay ? 5 : 6);
    gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);  // one thread: same mesh every run
    if (quads) {
      gmsh::option::setNumber("Mesh.RecombineAll", 1);
      gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 0);  // simple (Blossom is slow)
      gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 1);    // all quadrangles
    }
    gmsh::model::mesh::generate(2);
  });

  // Nodes on the sides are put exactly on them: platen and face node sets are found by
  // coordinate, and gmsh leaves rounding noise of ~1e-15 there.
  const double tol = 1e-9;  // in units of size
  auto snap = [&](double v, double side, double side_m) {
    if (std::fabs(v) <= tol) return 0.0;
    if (std::fabs(v - side) <= tol) return side_m;
    return v * size;
  };
  Mesh m = build_mesh(raw, where, [&](double x, double y) {
    return std::make_pair(snap(x, w, width), snap(y, h, height));
  });
  if (quads && m.num_tri() > 0)
    throw std::runtime_error(where + ": gmsh left " + std::to_string(m.num_tri()) +
                             " triangles in a quad mesh");
  if (!quads && m.num_quad() > 0)
    throw std::runtime_error(where + ": gmsh made quadrilaterals in a triangle mesh");
  return m;
}

double min_angle_deg(const Mesh& m) {
  double amin = 180;
  for (std::size_t c = 0; c < m.num_tri(); ++c)
    for (int k = 0; k < 3; ++k) {
      const int p = m.tri[3 * c + k], q = m.tri[3 * c + (k + 1) % 3], r = m.tri[3 * c + (k + 2) % 3];
      const double ux = m.x[q] - m.x[p], uy = m.y[q] - m.y[p], wx = m.x[r] - m.x[p], wy = m.y[r] - m.y[p];
      amin = std::min(amin, std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy) * 180 / M_PI);
    }
  return amin;
}

double orientation_order(const Mesh& m) {
  std::set<std::pair<int, int>> edges;
  auto collect = [&](const std::vector<int>& cells, int n) {
    for (std::size_t c = 0; c < cells.size() / n; ++c)
      for (int a = 0; a < n; ++a) {
        const int i = cells[c * n + a], j = cells[c * n + (a + 1) % n];
        edges.insert({std::min(i, j), std::max(i, j)});
      }
  };
  collect(m.tri, 3);
  collect(m.quad, 4);
  const double k = m.num_quad() > m.num_tri() ? 4.0 : 6.0;
  double re = 0, im = 0;
  for (const auto& e : edges) {
    const double t = std::atan2(m.y[e.second] - m.y[e.first], m.x[e.second] - m.x[e.first]);
    re += std::cos(k * t);
    im += std::sin(k * t);
  }
  return edges.empty() ? 0.0 : std::hypot(re, im) / double(edges.size());
}

Mesh read_msh(const std::string& path, double unit_to_m) {
  if (!positive_finite(unit_to_m))
    throw std::runtime_error(path + ": unit_to_m must be positive, got " +
                             std::to_string(unit_to_m));
  // gmsh says nothing for a missing file, and parses anything that is not a mesh as a .geo
  // script (which may run commands): require the .msh header ourselves.
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open mesh file");
    std::string first;
    in >> first;
    if (first != "$MeshFormat")
      throw std::runtime_error(path + ": not a gmsh .msh file (no $MeshFormat header)");
  }
  const RawMesh raw = with_gmsh(path, [&] { gmsh::open(path); });
  return build_mesh(raw, path, [&](double x, double y) {
    return std::make_pair(x * unit_to_m, y * unit_to_m);
  });
}

MeshExtent mesh_extent(const Mesh& m) {
  MeshExtent e;
  if (m.x.empty()) return e;
  const auto [x0, x1] = std::minmax_element(m.x.begin(), m.x.end());
  const auto [y0, y1] = std::minmax_element(m.y.begin(), m.y.end());
  e.x_min = *x0, e.x_max = *x1, e.y_min = *y0, e.y_max = *y1;
  return e;
}

double cell_area(const Mesh& m, const std::vector<int>& cells, int n, std::size_t c) {
  return shoelace(m.x, m.y, &cells[c * static_cast<std::size_t>(n)], n);
}

}  // namespace gbdvib
