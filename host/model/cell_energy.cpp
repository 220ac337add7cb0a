#include "host/model/cell_energy.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/cell_layout.hpp"

namespace gbdvib {
namespace {

constexpr double pi = 3.14159265358979323846;

// The signed angle from u to w (rad, in (−π, π]).
double signed_angle(double ux, double uy, double wx, double wy) { return std::atan2(ux * wy - uy * wx, ux * wx + uy * wy); }

template <int N>
void block_energy(const CellBlockHost& b, const StateSnapshot& st, const GrainBoundary& gb,
                  bool crack_faces, std::size_t cell0, std::size_t bond0, std::vector<double>& out) {
  using Topo = CellTopology<N>;
  constexpr int NB = Topo::NB, NA = Topo::NA;
  constexpr std::uint32_t all_bonds = (1u << NB) - 1u;
  for (std::size_t c = 0; c < b.ncell; ++c) {
    const int* nd = &b.nodes[c * N];
    const std::uint32_t mask = st.rupture_mask[cell0 + c];
    double e = 0.0;
    for (int bb = 0; bb < NB; ++bb) {
      const int i = nd[Topo::bi(bb)], j = nd[Topo::bj(bb)];
      const std::size_t k = c * NB + bb;
      const double s = std::hypot(st.x[j] - st.x[i], st.y[j] - st.y[i]) - b.l0[k];
      if (!(mask & (1u << bb))) {
        e += 0.5 * b.A[k] * s * s;
      } else if (crack_faces && s < 0.0) {  // a closed crack face (an open one carries nothing)
        const double kn = gb.normal_contact == NormalContact::joint ? gb.k_n * b.Ac[k] : b.A[k];
        const double fs = st.shear_force.empty() ? 0.0 : st.shear_force[bond0 + k];
        e += 0.5 * kn * s * s + 0.5 * fs * fs / (gb.k_s * b.Ac[k]);
      }
    }
    for (int a = 0; a < NA; ++a) {
      const std::size_t k = c * NA + a;
      const double lam = b.lambda[k];
      if (lam == 0.0 || (mask & (1u << (NB + a)))) continue;  // no angle term, or ruptured by ε_θ
      const int p = Topo::ac(a), q = Topo::ai(a), r = Topo::ak(a);
      // active while its two bonds hold (all the cell's bonds for λ < 0: docs/model.md)
      const std::uint32_t lifeline = lam < 0.0 ? all_bonds : (1u << Topo::bond_of(p, q)) | (1u << Topo::bond_of(p, r));
      if (mask & lifeline) continue;
      const int ic = nd[p], ii = nd[q], ik = nd[r];
      double d = signed_angle(st.x[ii] - st.x[ic], st.y[ii] - st.y[ic], st.x[ik] - st.x[ic], st.y[ik] - st.y[ic]) -
                 b.theta0[k];
      if (d > pi) d -= 2 * pi;
      if (d < -pi) d += 2 * pi;
      e += 0.5 * lam * d * d;
    }
    out[cell0 + c] = e;
  }
}

}  // namespace

std::vector<double> cell_strain_energy(const HostModel& m, const StateSnapshot& st, const GrainBoundary& contact,
                                       bool crack_faces) {
  if (st.x.size() != m.num_nodes() || st.y.size() != m.num_nodes() || st.rupture_mask.size() != m.num_cells())
    throw std::invalid_argument("cell_strain_energy: the state (" + std::to_string(st.x.size()) + " nodes, " +
                                std::to_string(st.rupture_mask.size()) + " cells) is not of the model (" +
                                std::to_string(m.num_nodes()) + " nodes, " + std::to_string(m.num_cells()) + " cells)");
  std::vector<double> out(m.num_cells(), 0.0);
  std::size_t cell0 = 0, bond0 = 0;
  for (const CellBlockHost* b : m.blocks()) {
    if (b->N == 3)
      block_energy<3>(*b, st, contact, crack_faces, cell0, bond0, out);
    else
      block_energy<4>(*b, st, contact, crack_faces, cell0, bond0, out);
    cell0 += b->ncell;
    bond0 += b->ncell * std::size_t(b->bonds_per_cell());
  }
  return out;
}

}  // namespace gbdvib
