// Builds the SW-DVIB model arrays from a mesh and materials (docs/model.md, "Bond cells, bonds and
// angles", "Grains and grain boundaries"): every pair of a cell's nodes is one of its bonds,
// every pair of bonds meeting at a node one of its angles; A and λ from the cell volume and the
// material; in interface cells, bonds across grains take the grain boundary's E_gb, μ_gb and
// its frame and contact area.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/cell_layout.hpp"
#include "host/model/model.hpp"
#include "kernels/engine.hpp"

namespace gbdvib {

double bond_A(const Material& m, double V, int N, double l0) {
  return 2.0 * V / (N * (N - 1) * l0 * l0) * 3.0 * m.E / (1.0 - 2.0 * m.mu);
}

double angle_lambda(const Material& m, double V, int N) {
  return V / (N * (N - 1) * (N - 2)) * 9.0 * m.E * (1.0 - 4.0 * m.mu) /
         (2.0 * (1.0 + m.mu) * (1.0 - 2.0 * m.mu));
}

// The continuum reading (docs/model.md, "Elasticity"). Under a uniform strain ε, averaged over
// the cell's orientations, bonds of Σ A l0² = S give the 2D bulk modulus K = S/(4V) and shear
// modulus S/(8V) (Cauchy: ν' = 1/3), and angles add only shear, Σ λ sin²θ0/(2V) (a bond turns
// by e⊥·ε·e, nothing under a dilation). Matching the plane-strain continuum's K = E/(2(1+μ)(1−2μ))
// and G = E/(2(1+μ)), with A l0² equal for the cell's N_b bonds and λ equal for its angles:
//   A = 4 V K / (N_b l0²),   λ = 2 V (G − K/2) / Σ sin²θ0 = V E (1−4μ) / (2(1+μ)(1−2μ) Σ sin²θ0).
// Like the paper's, λ changes sign at μ = 0.25 (the two-body term alone has ν' = 1/3).
double continuum_bond_A(const Material& m, double V, int n_bonds, double l0) {
  const double K = m.E / (2.0 * (1.0 + m.mu) * (1.0 - 2.0 * m.mu));
  return 4.0 * V * K / (n_bonds * l0 * l0);
}

double continuum_angle_lambda(const Material& m, double V, double sum_sin2_theta0) {
  return V * m.E * (1.0 - 4.0 * m.mu) / (2.0 * (1.0 + m.mu) * (1.0 - 2.0 * m.mu) * sum_sin2_theta0);
}

// The layer reading of an interface bond's modulus: a boundary layer of width w and modulus
// E_gb in series with the two minerals (harmonic mean E_m), spread over the cell's thickness
// across its boundary V/L_b: 1/E = 1/E_m + (w L_b/V)(1/E_gb − 1/E_m). The added compliance per
// length of boundary, w (1/E_gb − 1/E_m), is independent of the cell size. A layer stiffer than
// the minerals is capped at E_gb (w L_b/V ≤ 1), where the formula would turn negative.
double layer_modulus(double E_a, double E_b, double E_gb, double w, double boundary_length, double V) {
  const double E_m = 2.0 / (1.0 / E_a + 1.0 / E_b);
  double f = w * boundary_length / V;
  if (E_gb > E_m) f = std::min(f, 1.0);
  return 1.0 / (1.0 / E_m + f * (1.0 / E_gb - 1.0 / E_m));
}

namespace {

struct Builder {
  const Mesh& mesh;
  const std::vector<Material>& minerals;
  const std::vector<int>& node_grain;
  const std::vector<int>& grain_mineral;
  const GrainBoundary* gb;
  const InterfaceGeometry* geo;
  Elasticity elasticity;
  HostModel& m;

  double A_of(const Material& mat, double V, int N, double l0) const {
    return elasticity == Elasticity::continuum ? continuum_bond_A(mat, V, N * (N - 1) / 2, l0) : bond_A(mat, V, N, l0);
  }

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
    const double L_b = interface ? geo->boundary_length(mesh, nd, N) : 0.0;  // grain boundary in the cell (m)
    const double A_sec = L_b * 1.0;  // × t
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
        b.A.push_back(A_of(mineral_of_node(i), V, N, l0));
        b.Ac.push_back(V / (Topo::NB * l0));  // the bond as a bar of length l0: Σ A_c l0 = V
        if (interface) {
          b.c_n.push_back(0.0);
          b.c_s.push_back(0.0);
        }
        continue;
      }
      Material boundary;
      boundary.E = gb->stiffness == BoundaryStiffness::layer
                       ? layer_modulus(mineral_of_node(i).E, mineral_of_node(j).E, gb->E, gb->width, L_b, V)
                       : gb->E;
      boundary.mu = gb->mu >= 0.0 ? gb->mu : 0.5 * (mineral_of_node(i).mu + mineral_of_node(j).mu);
      b.A.push_back(A_of(boundary, V, N, l0));
      // tributary: the bond's own section, as for its crack face; boundary: the paper's A/N_cra
      // with A the length of boundary in the cell, which grazing corners make tiny
      const double Ac = gb->contact_area == ContactArea::tributary ? V / (Topo::NB * l0) : A_sec / n_cra;
      b.Ac.push_back(Ac);
      double nx, ny;
      geo->normal(ga, gbn, nx, ny);
      const double cos_n = std::abs(ex * nx + ey * ny) / l0, cos_s = std::abs(-ex * ny + ey * nx) / l0;
      if (gb->contact_stress == ContactStress::cell) {
        // the cell's stress resolved on the boundary: n/√V per bond (kernels/laws/grain_boundary.hpp)
        b.c_n.push_back(nx / std::sqrt(V));
        b.c_s.push_back(ny / std::sqrt(V));
      } else {
        // the traction reading resolves the bar's stress on the oblique cut: one more |e0·n|
        const double cut = gb->contact_stress == ContactStress::traction ? cos_n : 1.0;
        b.c_n.push_back(cos_n * cut / Ac);
        b.c_s.push_back(cos_s * cut / Ac);
      }
      b.iface[c] |= 1u << k;
    }
    double theta0[Topo::NA], sum_sin2 = 0.0;
    for (int k = 0; k < Topo::NA; ++k) {
      const int ce = nd[Topo::ac(k)], i = nd[Topo::ai(k)], kk = nd[Topo::ak(k)];
      const double ux = mesh.x[i] - mesh.x[ce], uy = mesh.y[i] - mesh.y[ce];
      const double wx = mesh.x[kk] - mesh.x[ce], wy = mesh.y[kk] - mesh.y[ce];
      theta0[k] = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy);
      sum_sin2 += std::sin(theta0[k]) * std::sin(theta0[k]);
    }
    for (int k = 0; k < Topo::NA; ++k) {
      const int ce = nd[Topo::ac(k)];
      const Material& mat = mineral_of_node(ce);  // the centre node's mineral
      b.theta0.push_back(theta0[k]);
      b.lambda.push_back(elasticity == Elasticity::continuum ? continuum_angle_lambda(mat, V, sum_sin2)
                                                             : angle_lambda(mat, V, N));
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
  // CSR node → slots in (block, cell, node) order: the fixed order in which forces are summed.
  // The slots in the kernels' order (cell-major on a host backend, where this order is the
  // ascending one; entry-major on CUDA): the sums and their bits are the same in either.
  m.cell_order = kernel_cell_order();
  const std::size_t nn = m.num_nodes();
  m.slot_ptr.assign(nn + 1, 0);
  auto each_slot = [&](auto&& f) {
    for (const CellBlockHost* b : m.blocks())
      for (std::size_t c = 0; c < b->ncell; ++c)
        for (int a = 0; a < b->N; ++a)
          f(b->nodes[c * b->N + a], cell_slot(m.cell_order, int(b->slot_offset), int(b->ncell), b->N, int(c), a));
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
                const std::vector<int>& grain_mineral, const GrainBoundary* gb, const InterfaceGeometry* geo,
                Elasticity elasticity) {
  if (minerals.empty() || minerals.size() > 255) throw std::invalid_argument("build_model: 1 to 255 materials");
  if (node_grain.size() != mesh.num_nodes()) throw std::invalid_argument("build_model: one grain per node expected");
  HostModel m;
  m.x = mesh.x;
  m.y = mesh.y;
  m.materials = minerals;
  for (const Material& mat : minerals) m.rupture.push_back({mat.eps_r, mat.eps_theta, mat.angle_friction, mat.angle_confinement, mat.mu});
  m.node_grain = node_grain;
  m.grain_mineral = grain_mineral;
  m.mass.assign(mesh.num_nodes(), 0.0);
  Builder b{mesh, minerals, node_grain, grain_mineral, gb, geo, elasticity, m};
  b.add_all<3>(mesh.tri, m.tri, m.tri_if);
  b.add_all<4>(mesh.quad, m.quad, m.quad_if);
  if (m.num_interface_cells() > 0 && (!gb || !geo))
    throw std::invalid_argument("build_model: interface cells need the grain boundary and its geometry");
  build_slots(m);
  return m;
}

}  // namespace

HostModel build_model(const Mesh& mesh, const std::vector<Material>& materials,
                      const std::vector<std::uint8_t>& cell_material, Elasticity elasticity) {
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
  return build(mesh, materials, node_grain, grain_mineral, nullptr, nullptr, elasticity);
}

HostModel build_model(const Mesh& mesh, const std::vector<Material>& minerals, const std::vector<int>& node_grain,
                      const std::vector<int>& grain_mineral, const GrainBoundary& gb,
                      const InterfaceGeometry* geometry, Elasticity elasticity) {
  return build(mesh, minerals, node_grain, grain_mineral, &gb, geometry, elasticity);
}

}  // namespace gbdvib
