// Builds the SW-DVIB model arrays from a mesh and materials (MODEL.md, "Bond cells, bonds and
// angles"): every pair of a cell's nodes is one of its bonds, every pair of bonds meeting at a
// node one of its angles; A and λ from the cell volume and the material.
#include <cmath>
#include <stdexcept>
#include <string>

#include "kernels/cell_topology.hpp"
#include "model.hpp"

namespace gbdvib {

double bond_A(const Material& m, double V, int N, double l0) {
  return 2.0 * V / (N * (N - 1) * l0 * l0) * 3.0 * m.E / (1.0 - 2.0 * m.mu);
}

double angle_lambda(const Material& m, double V, int N) {
  return V / (N * (N - 1) * (N - 2)) * 9.0 * m.E * (1.0 - 4.0 * m.mu) /
         (2.0 * (1.0 + m.mu) * (1.0 - 2.0 * m.mu));
}

bool HostModel::any_angle_stiffness() const {
  for (double l : tri.lambda)
    if (l != 0.0) return true;
  for (double l : quad.lambda)
    if (l != 0.0) return true;
  return false;
}

namespace {

template <int N>
void fill_block(const Mesh& mesh, const std::vector<int>& cells, const std::vector<Material>& mats,
                const std::vector<std::uint8_t>& cell_mat, std::size_t mat_offset,
                CellBlockHost& b, std::vector<double>& mass) {
  using Topo = CellTopology<N>;
  b.N = N;
  b.ncell = cells.size() / N;
  b.nodes = cells;
  b.l0.resize(b.ncell * Topo::NB);
  b.A.resize(b.ncell * Topo::NB);
  b.bond_mat.resize(b.ncell * Topo::NB);
  b.theta0.resize(b.ncell * Topo::NA);
  b.lambda.resize(b.ncell * Topo::NA);
  b.angle_mat.resize(b.ncell * Topo::NA);
  b.volume.resize(b.ncell);
  for (std::size_t c = 0; c < b.ncell; ++c) {
    const std::uint8_t mi = cell_mat[mat_offset + c];
    const Material& m = mats.at(mi);
    const double area = std::abs(cell_area(mesh, cells, N, c));
    const double V = area * 1.0;  // plane strain, unit thickness t = 1 m
    b.volume[c] = V;
    const int* nd = &cells[c * N];
    for (int a = 0; a < N; ++a) mass[nd[a]] += m.rho * V / N;
    for (int k = 0; k < Topo::NB; ++k) {
      const int i = nd[Topo::bi(k)], j = nd[Topo::bj(k)];
      const double l0 = std::hypot(mesh.x[j] - mesh.x[i], mesh.y[j] - mesh.y[i]);
      if (!(l0 > 0.0)) throw std::runtime_error("mesh: cell " + std::to_string(c) + " has two nodes at one place");
      b.l0[c * Topo::NB + k] = l0;
      b.A[c * Topo::NB + k] = bond_A(m, V, N, l0);
      b.bond_mat[c * Topo::NB + k] = mi;
    }
    const double lam = angle_lambda(m, V, N);
    for (int k = 0; k < Topo::NA; ++k) {
      const int ce = nd[Topo::ac(k)], i = nd[Topo::ai(k)], kk = nd[Topo::ak(k)];
      const double ux = mesh.x[i] - mesh.x[ce], uy = mesh.y[i] - mesh.y[ce];
      const double wx = mesh.x[kk] - mesh.x[ce], wy = mesh.y[kk] - mesh.y[ce];
      b.theta0[c * Topo::NA + k] = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy);
      b.lambda[c * Topo::NA + k] = lam;
      b.angle_mat[c * Topo::NA + k] = mi;
    }
  }
}

}  // namespace

HostModel build_model(const Mesh& mesh, const std::vector<Material>& materials,
                      const std::vector<std::uint8_t>& cell_material) {
  if (cell_material.size() != mesh.num_cells())
    throw std::invalid_argument("build_model: one material index per cell expected");
  if (materials.empty() || materials.size() > 255)
    throw std::invalid_argument("build_model: 1 to 255 materials");
  HostModel m;
  m.x = mesh.x;
  m.y = mesh.y;
  m.materials = materials;
  m.mass.assign(mesh.num_nodes(), 0.0);
  fill_block<3>(mesh, mesh.tri, materials, cell_material, 0, m.tri, m.mass);
  fill_block<4>(mesh, mesh.quad, materials, cell_material, mesh.num_tri(), m.quad, m.mass);
  m.tri.slot_offset = 0;
  m.quad.slot_offset = m.tri.ncell * 3;

  // CSR node → slots, ascending slot order: the fixed order in which forces are summed.
  const std::size_t nn = mesh.num_nodes();
  m.slot_ptr.assign(nn + 1, 0);
  auto each_slot = [&](auto&& f) {
    for (const CellBlockHost* b : {&m.tri, &m.quad})
      for (std::size_t c = 0; c < b->ncell; ++c)
        for (int a = 0; a < b->N; ++a) f(b->nodes[c * b->N + a], int(b->slot_offset + c * b->N + a));
  };
  each_slot([&](int n, int) { ++m.slot_ptr[n + 1]; });
  for (std::size_t n = 0; n < nn; ++n) m.slot_ptr[n + 1] += m.slot_ptr[n];
  m.slot_idx.resize(m.slot_ptr[nn]);
  std::vector<int> fill(m.slot_ptr.begin(), m.slot_ptr.end() - 1);
  each_slot([&](int n, int s) { m.slot_idx[fill[n]++] = s; });
  for (std::size_t n = 0; n < nn; ++n)
    if (m.slot_ptr[n + 1] == m.slot_ptr[n])
      throw std::runtime_error("mesh: node " + std::to_string(n) + " belongs to no cell");
  return m;
}

}  // namespace gbdvib
