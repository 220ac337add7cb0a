// Builds the SW-DVIB model arrays from a mesh and materials (MODEL.md, "Bond cells, bonds and
// angles", "Grains and grain boundaries"): every pair of a cell's nodes is one of its bonds,
// every pair of bonds meeting at a node one of its angles; A and λ from the cell volume and the
// material; in interface cells, bonds across grains take the grain boundary's E_gb, μ_gb and
// its frame and contact area.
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
  for (const CellBlockHost* b : blocks())
    for (double l : b->lambda)
      if (l != 0.0) return true;
  return false;
}

namespace {

struct Builder {
  const Mesh& mesh;
  const std::vector<Material>& minerals;
  const std::vector<int>& node_grain;
  const std::vector<int>& grain_mineral;
  const GrainBoundary* gb;
  const InterfaceGeometry* geo;
  HostModel& m;

  const Material& mineral_of_node(int n) const { return minerals.at(grain_mineral.at(node_grain[n])); }
  int mineral_index(int n) const { return grain_mineral.at(node_grain[n]); }

  template <int N>
  void add(CellBlockHost& b, const int* nd, int mesh_index, bool interface) {
    using Topo = CellTopology<N>;
    b.N = N;
    const std::size_t c = b.ncell++;
    for (int a = 0; a < N; ++a) b.nodes.push_back(nd[a]);
    b.mesh_cell.push_back(mesh_index);
    double area2 = 0.0;  // shoelace, twice the signed area
    for (int a = 0; a < N; ++a) {
      const int p = nd[a], q = nd[(a + 1) % N];
      area2 += mesh.x[p] * mesh.y[q] - mesh.x[q] * mesh.y[p];
    }
    const double V = 0.5 * std::abs(area2) * 1.0;  // plane strain, unit thickness t = 1 m
    b.volume.push_back(V);
    for (int a = 0; a < N; ++a) m.mass[nd[a]] += mineral_of_node(nd[a]).rho * V / N;

    int n_cra = 0;  // interface bonds in this cell
    for (int k = 0; k < Topo::NB; ++k)
      if (node_grain[nd[Topo::bi(k)]] != node_grain[nd[Topo::bj(k)]]) ++n_cra;
    const double A_sec = interface ? geo->boundary_length(mesh, nd, N) * 1.0 : 0.0;
    if (interface) {
      b.iface.push_back(0u);
      if (!(A_sec > 0.0))
        throw std::runtime_error("grains: interface cell " + std::to_string(mesh_index) +
                                 " holds no grain boundary length (mesh too coarse for the grains?)");
    }
    for (int k = 0; k < Topo::NB; ++k) {
      const int i = nd[Topo::bi(k)], j = nd[Topo::bj(k)];
      const double ex = mesh.x[j] - mesh.x[i], ey = mesh.y[j] - mesh.y[i];
      const double l0 = std::hypot(ex, ey);
      if (!(l0 > 0.0))
        throw std::runtime_error("mesh: cell " + std::to_string(mesh_index) + " has two nodes at one place");
      const int ga = node_grain[i], gbn = node_grain[j];
      b.l0.push_back(l0);
      b.bond_mat.push_back(std::uint8_t(mineral_index(i)));
      if (ga == gbn) {
        b.A.push_back(bond_A(mineral_of_node(i), V, N, l0));
        b.Ac.push_back(V / (Topo::NB * l0));  // the bond as a bar of length l0: Σ A_c l0 = V
        if (interface) {
          b.c_n.push_back(0.0);
          b.c_s.push_back(0.0);
        }
        continue;
      }
      Material boundary;
      boundary.E = gb->E;
      boundary.mu = gb->mu >= 0.0 ? gb->mu : 0.5 * (mineral_of_node(i).mu + mineral_of_node(j).mu);
      b.A.push_back(bond_A(boundary, V, N, l0));
      const double Ac = A_sec / n_cra;
      b.Ac.push_back(Ac);
      double nx, ny;
      geo->normal(ga, gbn, nx, ny);
      b.c_n.push_back(std::abs(ex * nx + ey * ny) / l0 / Ac);
      b.c_s.push_back(std::abs(-ex * ny + ey * nx) / l0 / Ac);
      b.iface[c] |= 1u << k;
    }
    for (int k = 0; k < Topo::NA; ++k) {
      const int ce = nd[Topo::ac(k)], i = nd[Topo::ai(k)], kk = nd[Topo::ak(k)];
      const double ux = mesh.x[i] - mesh.x[ce], uy = mesh.y[i] - mesh.y[ce];
      const double wx = mesh.x[kk] - mesh.x[ce], wy = mesh.y[kk] - mesh.y[ce];
      b.theta0.push_back(std::atan2(ux * wy - uy * wx, ux * wx + uy * wy));
      b.lambda.push_back(angle_lambda(mineral_of_node(ce), V, N));  // the centre node's mineral
      b.angle_mat.push_back(std::uint8_t(mineral_index(ce)));
    }
  }

  template <int N>
  void add_all(const std::vector<int>& cells, CellBlockHost& grain_block, CellBlockHost& iface_block) {
    grain_block.N = iface_block.N = N;
    for (std::size_t c = 0; c < cells.size() / N; ++c) {
      const int* nd = &cells[c * N];
      bool interface = false;
      for (int a = 1; a < N; ++a) interface |= node_grain[nd[a]] != node_grain[nd[0]];
      if (interface) add<N>(iface_block, nd, int(c), true);
      else add<N>(grain_block, nd, int(c), false);
    }
  }
};

void build_slots(HostModel& m) {
  std::size_t offset = 0;
  for (CellBlockHost* b : {&m.tri, &m.quad, &m.tri_if, &m.quad_if}) {
    b->slot_offset = offset;
    offset += b->ncell * b->N;
  }
  // CSR node → slots, ascending slot order: the fixed order in which forces are summed.
  const std::size_t nn = m.num_nodes();
  m.slot_ptr.assign(nn + 1, 0);
  auto each_slot = [&](auto&& f) {
    for (const CellBlockHost* b : m.blocks())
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
}

HostModel build(const Mesh& mesh, const std::vector<Material>& minerals, const std::vector<int>& node_grain,
                const std::vector<int>& grain_mineral, const GrainBoundary* gb, const InterfaceGeometry* geo) {
  if (minerals.empty() || minerals.size() > 255) throw std::invalid_argument("build_model: 1 to 255 materials");
  if (node_grain.size() != mesh.num_nodes()) throw std::invalid_argument("build_model: one grain per node expected");
  HostModel m;
  m.x = mesh.x;
  m.y = mesh.y;
  m.materials = minerals;
  m.node_grain = node_grain;
  m.grain_mineral = grain_mineral;
  m.mass.assign(mesh.num_nodes(), 0.0);
  Builder b{mesh, minerals, node_grain, grain_mineral, gb, geo, m};
  b.add_all<3>(mesh.tri, m.tri, m.tri_if);
  b.add_all<4>(mesh.quad, m.quad, m.quad_if);
  if (m.num_interface_cells() > 0 && (!gb || !geo))
    throw std::invalid_argument("build_model: interface cells need the grain boundary and its geometry");
  build_slots(m);
  return m;
}

}  // namespace

HostModel build_model(const Mesh& mesh, const std::vector<Material>& materials,
                      const std::vector<std::uint8_t>& cell_material) {
  if (cell_material.size() != mesh.num_cells())
    throw std::invalid_argument("build_model: one material index per cell expected");
  // One "grain" per material; a cell of one material has all its nodes in that grain. Cells of
  // different materials meeting at a node are not supported by this form (use grains).
  std::vector<int> node_grain(mesh.num_nodes(), -1);
  auto assign = [&](const std::vector<int>& cells, int N, std::size_t offset) {
    for (std::size_t c = 0; c < cells.size() / N; ++c)
      for (int a = 0; a < N; ++a) {
        int& g = node_grain[cells[c * N + a]];
        const int want = cell_material[offset + c];
        if (g >= 0 && g != want)
          throw std::invalid_argument("build_model: a node lies in cells of two materials; build a grain model");
        g = want;
      }
  };
  assign(mesh.tri, 3, 0);
  assign(mesh.quad, 4, mesh.num_tri());
  for (int& g : node_grain)
    if (g < 0) g = 0;
  std::vector<int> grain_mineral(materials.size());
  for (std::size_t i = 0; i < materials.size(); ++i) grain_mineral[i] = int(i);
  return build(mesh, materials, node_grain, grain_mineral, nullptr, nullptr);
}

HostModel build_model(const Mesh& mesh, const std::vector<Material>& minerals, const std::vector<int>& node_grain,
                      const std::vector<int>& grain_mineral, const GrainBoundary& gb,
                      const InterfaceGeometry* geometry) {
  return build(mesh, minerals, node_grain, grain_mineral, &gb, geometry);
}

}  // namespace gbdvib
