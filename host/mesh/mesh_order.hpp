// Node and cell reordering for cache locality. The solver walks cells and gathers their
// nodes; numbering both along one space-filling curve keeps the nodes of consecutive cells
// close together in memory.
#pragma once
#include <vector>

#include "host/mesh/mesh.hpp"

namespace gbdvib {

// Indices 0..n-1 of the points (x[i], y[i]) in the order of a Hilbert curve over their
// bounding square: result[k] is the point visited k-th. Deterministic; points that fall on
// the same curve position keep their input order.
std::vector<int> hilbert_order(const std::vector<double>& x, const std::vector<double>& y);

// Renumbers the nodes of `m` along a Hilbert curve of their coordinates and sorts each cell
// list (triangles, quads) by the curve position of the cell centroids, on the same curve.
// Every cell keeps its nodes in the same cyclic (counter-clockwise) order and starting node.
void reorder_for_locality(Mesh& m);

}  // namespace gbdvib
