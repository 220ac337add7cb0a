// The bond-cell kernel: two-body bond forces f_n = A (r − l0), SW angle moments m = λ (θ − θ0),
// and their rupture checks (ε_r, ε_θ; irreversible), one cell per work item. Each cell writes
// the force on each of its N nodes into its own slots, so no two items write the same memory
// and the node gather (node_update.hpp) sums them in a fixed order: bitwise deterministic.
// EnergyOnly evaluates Φ2 + Φ3 of the intact bonds and angles instead (sampling steps).
#pragma once
#include "cell_topology.hpp"
#include "compat.hpp"
#include "device_state.hpp"

namespace gbdvib {

template <class Real, int N, bool WithAngles, bool EnergyOnly>
struct CellForces {
  using Topo = CellTopology<N>;
  static constexpr int NB = Topo::NB, NA = Topo::NA;

  CellBlock<Real> cb;
  MaterialTable<Real> mat;
  View1<double> x, y;
  View1<Real> fx_slot, fy_slot;

  KOKKOS_INLINE_FUNCTION void operator()(const int c) const {
    double px[N], py[N];
    for (int a = 0; a < N; ++a) {
      const int n = cb.nodes(c * N + a);
      px[a] = x(n);
      py[a] = y(n);
    }
    Real fx[N], fy[N];
    for (int a = 0; a < N; ++a) fx[a] = fy[a] = Real(0);
    const std::uint32_t old_mask = cb.broken(c);
    std::uint32_t newly_bonds = 0, newly_angles = 0;
    double released = 0.0, energy = 0.0;
    Real r2b[NB];

    for (int b = 0; b < NB; ++b) {
      const int i = Topo::bi(b), j = Topo::bj(b);
      // Differences of nearby positions are formed in double, then rounded once to Real.
      const Real dx = Real(px[j] - px[i]), dy = Real(py[j] - py[i]);
      const Real r2 = dx * dx + dy * dy;
      r2b[b] = r2;
      if (old_mask & (1u << b)) continue;
      const int k = c * NB + b;
      const Real r = km::sqrt(r2), L0 = cb.l0(k), A = cb.A(k);
      const Real stretch = r - L0;
      const Real half_A_s2 = Real(0.5) * A * stretch * stretch;
      if (EnergyOnly) {
        energy += half_A_s2;
        continue;
      }
      if (stretch > mat.eps_r(cb.bond_mat(k)) * L0) {  // r/l0 − 1 > ε_r
        newly_bonds |= 1u << b;
        released += half_A_s2;
        continue;
      }
      const Real f_over_r = A * stretch / r;  // tension pulls i towards j
      fx[i] += f_over_r * dx;
      fy[i] += f_over_r * dy;
      fx[j] -= f_over_r * dx;
      fy[j] -= f_over_r * dy;
    }

    if (WithAngles) {
      const std::uint32_t bond_mask = old_mask | newly_bonds;
      constexpr Real pi = Real(3.14159265358979323846);
      for (int a = 0; a < NA; ++a) {
        const std::uint32_t abit = 1u << (NB + a);
        if (old_mask & abit) continue;  // ruptured by ε_θ earlier
        const int c0 = Topo::ac(a), i = Topo::ai(a), kk = Topo::ak(a);
        const int b1 = Topo::bond_of(c0, i), b2 = Topo::bond_of(c0, kk);
        const std::uint32_t bbits = (1u << b1) | (1u << b2);
        if (old_mask & bbits) continue;  // inactive since one of its bonds ruptured
        const Real ux = Real(px[i] - px[c0]), uy = Real(py[i] - py[c0]);
        const Real wx = Real(px[kk] - px[c0]), wy = Real(py[kk] - py[c0]);
        const int k = c * NA + a;
        // signed angle θ = atan2(u × w, u · w): smooth through large rotations
        Real d = km::atan2(ux * wy - uy * wx, ux * wx + uy * wy) - cb.theta0(k);
        if (d > pi) d -= 2 * pi;
        if (d < -pi) d += 2 * pi;
        const Real lam = cb.lambda(k);
        const Real half_l_d2 = Real(0.5) * lam * d * d;
        if (EnergyOnly) {
          energy += half_l_d2;
          continue;
        }
        if ((bond_mask & bbits) || km::abs(d) > mat.eps_theta(cb.angle_mat(k))) {
          // dies with a bond ruptured this step, or ruptures itself: its energy is released
          if (!(bond_mask & bbits)) newly_angles |= abit;
          released += half_l_d2;
          continue;
        }
        const Real m = lam * d;
        // F_i = m perp(u)/|u|², F_k = −m perp(w)/|w|², F_c = −(F_i + F_k); perp(a) = (−a_y, a_x)
        const Real gi = m / r2b[b1], gk = m / r2b[b2];
        const Real Fix = -uy * gi, Fiy = ux * gi;
        const Real Fkx = wy * gk, Fky = -wx * gk;
        fx[i] += Fix;
        fy[i] += Fiy;
        fx[kk] += Fkx;
        fy[kk] += Fky;
        fx[c0] -= Fix + Fkx;
        fy[c0] -= Fiy + Fky;
      }
    }

    if (EnergyOnly) {
      cb.energy(c) = energy;
      return;
    }
    if (newly_bonds | newly_angles) {
      cb.broken(c) = old_mask | newly_bonds | newly_angles;
      cb.released(c) += released;
    }
    const int s0 = cb.slot_offset + c * N;
    for (int a = 0; a < N; ++a) {
      fx_slot(s0 + a) = fx[a];
      fy_slot(s0 + a) = fy[a];
    }
  }
};

}  // namespace gbdvib
