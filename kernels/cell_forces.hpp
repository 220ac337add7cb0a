// The bond-cell kernel: two-body bond forces f_n = A (r − l0), SW angle moments m = λ (θ − θ0),
// and their rupture checks (ε_r, ε_θ; irreversible), one cell per work item. Angles are
// evaluated through the rotation of their two bonds, so a quad's 12 angles cost 6 rotations. Each cell writes
// the force on each of its N nodes into its own slots, so no two items write the same memory
// and the node gather (node_update.hpp) sums them in a fixed order: bitwise deterministic.
// EnergyOnly evaluates Φ2 + Φ3 of the intact bonds and angles instead (sampling steps).
#pragma once
#include "cell_topology.hpp"
#include "compat.hpp"
#include "device_state.hpp"

namespace gbdvib {

// The rotation Δφ of a bond from its reference direction e0 (unit), given its current vector
// v and 1/|v|: atan2(e0 × v, e0 · v)/… with sin and cos of Δφ formed directly. Bonds of intact
// angles rotate little against each other, but a bond can rotate far with its cell (rigid
// motion): the series of asin, exact to double round-off for |sin Δφ| ≤ 1/16, replaces the
// library atan2 only where it is valid.
template <class Real>
KOKKOS_INLINE_FUNCTION Real bond_rotation(Real vx, Real vy, Real inv_r, Real e0x, Real e0y) {
  const Real S = (e0x * vy - e0y * vx) * inv_r, C = (e0x * vx + e0y * vy) * inv_r;
  if (C > Real(0) && km::abs(S) <= Real(0.0625)) {
    const Real x2 = S * S;
    // asin x = x + x³/6 + 3x⁵/40 + …; the first omitted term is below 1e-18 relative
    return S * (Real(1) + x2 * (Real(1) / 6 + x2 * (Real(3) / 40 + x2 * (Real(5) / 112 +
               x2 * (Real(35) / 1152 + x2 * (Real(63) / 2816 + x2 * (Real(231) / 13312)))))));
  }
  return km::atan2(S, C);
}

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

    // Pass 1, bonds: length, stretch, rupture by ε_r, the central force f_n/r, and the bond's
    // rotation Δφ from its reference direction (for the angles).
    Real vx[NB], vy[NB], inv_r[NB], f_over_r[NB], dphi[NB], G[NB];
    for (int b = 0; b < NB; ++b) {
      const int i = Topo::bi(b), j = Topo::bj(b);
      // Differences of nearby positions are formed in double, then rounded once to Real.
      vx[b] = Real(px[j] - px[i]);
      vy[b] = Real(py[j] - py[i]);
      const Real r2 = vx[b] * vx[b] + vy[b] * vy[b];
      inv_r[b] = Real(1) / km::sqrt(r2);
      f_over_r[b] = Real(0);
      G[b] = Real(0);
      const int k = c * NB + b;
      if (WithAngles) dphi[b] = bond_rotation(vx[b], vy[b], inv_r[b], cb.e0x(k), cb.e0y(k));
      if (old_mask & (1u << b)) continue;
      const Real r = r2 * inv_r[b], L0 = cb.l0(k), A = cb.A(k);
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
      f_over_r[b] = A * stretch * inv_r[b];
    }

    // Pass 2, angles: θ − θ0 = Δφ(c–k) − Δφ(c–i) (the signed angle from bond c–i to bond c–k),
    // rupture by ε_θ, and the moment m = λ (θ − θ0). Since ∂θ/∂x = ∂φ(c–k)/∂x − ∂φ(c–i)/∂x,
    // the moments gather per bond into G_b = Σ ±m, applied once per bond in pass 3.
    if (WithAngles) {
      constexpr Real pi = Real(3.14159265358979323846);
      const std::uint32_t bond_mask = old_mask | newly_bonds;
      for (int a = 0; a < NA; ++a) {
        const std::uint32_t abit = 1u << (NB + a);
        if (old_mask & abit) continue;  // ruptured by ε_θ earlier
        const int c0 = Topo::ac(a);
        const int b1 = Topo::bond_of(c0, Topo::ai(a)), b2 = Topo::bond_of(c0, Topo::ak(a));
        const std::uint32_t bbits = (1u << b1) | (1u << b2);
        if (old_mask & bbits) continue;  // inactive since one of its bonds ruptured
        Real d = dphi[b2] - dphi[b1];
        if (d > pi) d -= 2 * pi;
        if (d < -pi) d += 2 * pi;
        const int k = c * NA + a;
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
        G[b2] += m;
        G[b1] -= m;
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
    // Pass 3: per bond, the central force along v plus the angle force G_b perp(v)/|v|²
    // (∂φ/∂x_j = perp(v)/|v|² at the bond's end j, the opposite at its end i).
    for (int b = 0; b < NB; ++b) {
      const int i = Topo::bi(b), j = Topo::bj(b);
      const Real g = WithAngles ? G[b] * inv_r[b] * inv_r[b] : Real(0);
      const Real qx = f_over_r[b] * vx[b] - g * vy[b], qy = f_over_r[b] * vy[b] + g * vx[b];
      fx[i] += qx;
      fy[i] += qy;
      fx[j] -= qx;
      fy[j] -= qy;
    }
    const int s0 = cb.slot_offset + c * N;
    for (int a = 0; a < N; ++a) {
      fx_slot(s0 + a) = fx[a];
      fy_slot(s0 + a) = fy[a];
    }
  }
};

}  // namespace gbdvib
