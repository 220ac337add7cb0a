// The mesh of bond cells: node coordinates and cells (triangles and/or quadrilaterals),
// made with the gmsh C++ API for a rectangle, or read from a gmsh .msh file.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace gbdvib {

enum class CellShape { triangle, quad };

struct Mesh {
  std::vector<double> x, y;     // node coordinates (m)
  std::vector<int> tri;         // 3 node indices per triangle, counter-clockwise
  std::vector<int> quad;        // 4 node indices per quadrilateral, counter-clockwise, in cyclic order
  std::size_t num_nodes() const { return x.size(); }
  std::size_t num_tri() const { return tri.size() / 3; }
  std::size_t num_quad() const { return quad.size() / 4; }
  std::size_t num_cells() const { return num_tri() + num_quad(); }
};

// A width × height rectangle with its lower left corner at the origin, meshed by gmsh
// (algorithm 6) at the target element size; quads by full-quad recombination or transfinite
// meshing. Throws std::runtime_error on failure. Sizes in m.
Mesh mesh_rectangle(double width, double height, double size, CellShape shape);

// Reads the 2D elements (3-node triangles, 4-node quadrilaterals) of a gmsh .msh file.
// Coordinates are taken in the file's unit times `unit_to_m` (1e-3 for a mesh drawn in mm).
// Unused nodes are dropped and nodes renumbered 0..n-1. Cells of clockwise orientation are
// flipped when all cells are; a mesh with mixed orientation (inverted elements) or a degenerate
// cell (zero area) is rejected with an error naming the file and the element.
Mesh read_msh(const std::string& path, double unit_to_m);

// Signed area of cell `c` of a list with `n` nodes per cell (m², positive when counter-clockwise).
double cell_area(const Mesh& m, const std::vector<int>& cells, int n, std::size_t c);

}  // namespace gbdvib
