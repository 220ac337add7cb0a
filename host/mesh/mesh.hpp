// The mesh of bond cells: node coordinates and cells (triangles and/or quadrilaterals),
// made with the gmsh C++ API for a rectangle, or read from a gmsh .msh file.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace gbdvib {

enum class CellShape { triangle, quad };

// gmsh's 2D algorithm for a meshed rectangle. Frontal-Delaunay (6) grows a near-perfect
// equilateral lattice from the sides (bond-orientation order |<exp 6iθ>| 0.8-0.99), whose rows
// turn between horizontal and vertical as the size changes: bonds then run along or across the
// load, and the UCS of the same granite came out 46 MPa at 0.5 mm against 92-128 at 1 and
// 0.25 mm (docs/performance.md). Delaunay (5) gives an unstructured mesh without a preferred
// direction (order < 0.05), minimum angles above 30°, for about 14 % more cells at a size.
enum class MeshAlgorithm { delaunay, frontal };

struct Mesh {
  std::vector<double> x, y;     // node coordinates (m)
  std::vector<int> tri;         // 3 node indices per triangle, counter-clockwise
  std::vector<int> quad;        // 4 node indices per quadrilateral, counter-clockwise, in cyclic order
  std::size_t num_nodes() const { return x.size(); }
  std::size_t num_tri() const { return tri.size() / 3; }
  std::size_t num_quad() const { return quad.size() / 4; }
  std::size_t num_cells() const { return num_tri() + num_quad(); }
};

// A width × height rectangle with its lower left corner at the origin, meshed by gmsh at the
// target element size (Delaunay unless told otherwise); quads by full-quad recombination.
// Throws std::runtime_error on failure. Sizes in m.
Mesh mesh_rectangle(double width, double height, double size, CellShape shape,
                    MeshAlgorithm algorithm = MeshAlgorithm::delaunay);

// The smallest interior angle of the mesh's triangles (degrees; 180 when it has none).
double min_angle_deg(const Mesh& m);

// Bond-orientation order of a mesh: |mean of exp(i·k·θ)| over its distinct edges, with k = 6
// for triangles (a triangular lattice gives 1) and 4 for quads; near 0 for an isotropic mesh.
double orientation_order(const Mesh& m);

// Reads the 2D elements (3-node triangles, 4-node quadrilaterals) of a gmsh .msh file.
// Coordinates are taken in the file's unit times `unit_to_m` (1e-3 for a mesh drawn in mm).
// Unused nodes are dropped and nodes renumbered 0..n-1. Cells of clockwise orientation are
// flipped when all cells are; a mesh with mixed orientation (inverted elements) or a degenerate
// cell (zero area) is rejected with an error naming the file and the element.
Mesh read_msh(const std::string& path, double unit_to_m);

// The bounding box of a mesh's nodes (m).
struct MeshExtent {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};
MeshExtent mesh_extent(const Mesh& m);

// Signed area of cell `c` of a list with `n` nodes per cell (m², positive when counter-clockwise).
double cell_area(const Mesh& m, const std::vector<int>& cells, int n, std::size_t c);

}  // namespace gbdvib
