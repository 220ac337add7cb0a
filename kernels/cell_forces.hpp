// The bond-cell kernel, one cell per work item: two-body bond forces f_n = A (r − l0), SW angle
// moments m = λ (θ − θ0) and their rupture checks (ε_r, ε_θ; irreversible); in interface cells
// the grain-boundary contact criterion of interface bonds; once anything has ruptured, the crack
// faces of ruptured bonds. Angles are evaluated through the rotation of their two bonds, so a
// quad's 12 angles cost 6 rotations. Each cell writes the force on each of its N nodes into its
// own slots, so no two items write the same memory and the node gather (node_update.hpp) sums
// them in a fixed order: bitwise deterministic. EnergyOnly evaluates the stored energy instead
// (sampling steps). What a scene lacks is compiled out: WithAngles (λ ≠ 0), WithInterfaces
// (interface cells), WithCrackFaces (after the first rupture).
#pragma once
#include "cell_topology.hpp"
#include "compat.hpp"
#include "contact.hpp"
#include "device_state.hpp"

namespace gbdvib {

// The rotation Δφ of a bond from its reference direction e0 (unit), given its current vector
// v and 1/|v|: atan2(e0 × v, e0 · v)/… with sin and cos of Δφ formed directly. Bonds of intact
// angles rotate little against each other, but a bond can rotate far with its cell (rigid
// motion): the series of asin, exact to double round-off for |sin Δφ| ≤ 1/16, replaces the
// library atan2 only where it is valid.
template <class Real>
KOKKOS_INLINE_FUNCTION Real bond_rotation(Real vx, Real vy, Real inv_r, Real e0x, Real e0y) {
  const Real S = km::fma(e0x, vy, -e0y * vx) * inv_r, C = km::fma(e0x, vx, e0y * vy) * inv_r;
  if (C > Real(0) && km::abs(S) <= Real(0.0625)) {
    const Real x2 = S * S;
    // asin x = x + x³/6 + 3x⁵/40 + …; the first omitted term is below 1e-18 relative
    Real p = Real(231) / 13312;
    p = km::fma(p, x2, Real(63) / 2816);
    p = km::fma(p, x2, Real(35) / 1152);
    p = km::fma(p, x2, Real(5) / 112);
    p = km::fma(p, x2, Real(3) / 40);
    p = km::fma(p, x2, Real(1) / 6);
    return km::fma(S * x2, p, S);
  }
  return km::atan2(S, C);
}

// Rupture-mask bits above bonds and angles: an interface bond that failed in shear.
constexpr int shear_bit0 = 26;

template <class Real, int N, bool WithAngles, bool EnergyOnly, bool WithInterfaces = false,
          bool WithCrackFaces = false>
struct CellForces {
  using Topo = CellTopology<N>;
  static constexpr int NB = Topo::NB, NA = Topo::NA;

  CellBlock<Real> cb;
  MaterialTable<Real> mat;
  View1<double> x, y;
  View1<Real> fx_slot, fy_slot;
  ContactParams<Real> cp = {};
  View1<double> vx, vy;    // crack faces: node velocities v(n−½) for the sliding increments
  double dt = 0;
  View1<int> ruptured_flag;  // set to 1 by any rupture (the host then enables crack faces)

  KOKKOS_INLINE_FUNCTION void operator()(const int c) const {
    int nd[N];
    double px[N], py[N];
    for (int a = 0; a < N; ++a) {
      nd[a] = cb.nodes(c * N + a);
      px[a] = x(nd[a]);
      py[a] = y(nd[a]);
    }
    Real fx[N], fy[N];
    for (int a = 0; a < N; ++a) fx[a] = fy[a] = Real(0);
    const std::uint32_t old_mask = cb.broken(c);
    const std::uint32_t iface = WithInterfaces ? cb.iface(c) : 0u;
    std::uint32_t newly_bonds = 0, newly_angles = 0, newly_shear = 0;
    double released = 0.0, energy = 0.0, friction = 0.0;

    // Pass 1, bonds: length, stretch, rupture (ε_r, or the contact criterion for an interface
    // bond), the central force f_n/r, and the bond's rotation Δφ from its reference direction
    // (for the angles). A ruptured bond may carry a crack-face force instead.
    //
    // The geometric primitives, the stretch s = r − l0 and the rotations Δφ (and so the angle
    // changes θ − θ0 formed from them), are evaluated in double from the double positions and
    // rounded to Real only as results: both are small differences of large quantities (r ≈ l0;
    // Δφ of a bond of a rotating cell is the cell's rotation), and rounding the bond vector to
    // float first would give them an absolute error of u·l0 (u = 2^−24), re-randomized every
    // step as the nodes move: force kicks that random-walk energy into an undamped body
    // (bench_stability (b), (d)). So rounded, their error is relative to the deformation. The
    // forces, moments and their sums, proportional to the deformation, stay in Real. With
    // Real = double this is the same arithmetic as before, bit for bit.
    Real vxb[NB], vyb[NB], inv_r[NB], f_over_r[NB], ft[NB], G[NB];
    double dphi[NB];
    for (int b = 0; b < NB; ++b) {
      const int i = Topo::bi(b), j = Topo::bj(b);
      const double dx = px[j] - px[i], dy = py[j] - py[i];
      vxb[b] = Real(dx);
      vyb[b] = Real(dy);
      const double r2 = km::fma(dx, dx, dy * dy);
      const double inv_rd = 1.0 / km::sqrt(r2);
      inv_r[b] = Real(inv_rd);
      f_over_r[b] = Real(0);
      ft[b] = Real(0);
      G[b] = Real(0);
      const int k = c * NB + b;
      if (WithAngles) dphi[b] = bond_rotation(dx, dy, inv_rd, double(cb.e0x(k)), double(cb.e0y(k)));
      const Real L0 = cb.l0(k), A = cb.A(k);
      const Real stretch = Real(r2 * inv_rd - double(L0));
      if (old_mask & (1u << b)) {
        if (WithCrackFaces) crack_face(k, b, stretch, A, nd, f_over_r[b], ft[b], energy, friction, vxb[b], vyb[b], inv_r[b]);
        continue;
      }
      const Real half_A_s2 = Real(0.5) * A * stretch * stretch;
      if (EnergyOnly) {
        energy += half_A_s2;
        continue;
      }
      const Real fn = A * stretch;
      bool rupture;
      if (WithInterfaces && (iface & (1u << b))) {
        // σ_n = (f·n)/A_c, τ = (f·s)/A_c: the bond's force in the boundary's frame, which turns
        // with the bond (c_n = e0·n/A_c, c_s = e0·s/A_c are fixed per bond)
        const int failure = contact_failure(fn * cb.c_n(k), fn * cb.c_s(k), cp);
        rupture = failure != contact_intact;
        if (failure == contact_shear) newly_shear |= 1u << (shear_bit0 + b);
      } else {
        rupture = stretch > mat.eps_r(cb.bond_mat(k)) * L0;  // r/l0 − 1 > ε_r
      }
      if (rupture) {
        newly_bonds |= 1u << b;
        // A bond that ruptures compressed (a shear failure) goes on as a closed crack face,
        // which keeps ½ k s² of its energy (all of it with the bond's own A, k = A): only the
        // rest is released, or the balance would count that energy twice.
        const Real k_face = cp.joint_normal ? cp.k_n * cb.Ac(k) : A;
        released += stretch < Real(0) ? half_A_s2 - Real(0.5) * k_face * stretch * stretch : half_A_s2;
        continue;
      }
      f_over_r[b] = fn * inv_r[b];
    }

    // Pass 2, angles: θ − θ0 = Δφ(c–k) − Δφ(c–i) (the signed angle from bond c–i to bond c–k),
    // rupture by ε_θ, and the moment m = λ (θ − θ0). Since ∂θ/∂x = ∂φ(c–k)/∂x − ∂φ(c–i)/∂x,
    // the moments gather per bond into G_b = Σ ±m, applied once per bond in pass 3.
    if (WithAngles) {
      constexpr double pi = 3.14159265358979323846;
      const std::uint32_t bond_mask = old_mask | newly_bonds;
      constexpr std::uint32_t all_bonds = (1u << NB) - 1u;
      for (int a = 0; a < NA; ++a) {
        const std::uint32_t abit = 1u << (NB + a);
        if (old_mask & abit) continue;  // ruptured by ε_θ earlier
        const int c0 = Topo::ac(a);
        const int b1 = Topo::bond_of(c0, Topo::ai(a)), b2 = Topo::bond_of(c0, Topo::ak(a));
        const std::uint32_t bbits = (1u << b1) | (1u << b2);
        if (old_mask & bbits) continue;  // inactive since one of its bonds ruptured
        const int k = c * NA + a;
        const Real lam = cb.lambda(k);
        if (lam == Real(0)) continue;  // no angle term (μ = 0.25): nothing to act or rupture
        // A negative λ (μ > 0.25) only softens a cell that all its bonds hold together; in a
        // cell that has lost a bond, its two bonds and the angle are a hinge of negative
        // stiffness, which snaps (energy out of nothing). So it dies with the cell's first bond.
        const std::uint32_t lifeline = lam < Real(0) ? all_bonds : bbits;
        if (old_mask & lifeline) continue;
        double dd = dphi[b2] - dphi[b1];
        if (dd > pi) dd -= 2 * pi;
        if (dd < -pi) dd += 2 * pi;
        const Real d = Real(dd);
        const Real half_l_d2 = Real(0.5) * lam * d * d;
        if (EnergyOnly) {
          energy += half_l_d2;
          continue;
        }
        if ((bond_mask & lifeline) || km::abs(d) > mat.eps_theta(cb.angle_mat(k))) {
          // dies with a bond ruptured this step, or ruptures itself: its energy is released
          if (!(bond_mask & lifeline)) newly_angles |= abit;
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
      cb.broken(c) = old_mask | newly_bonds | newly_angles | newly_shear;
      cb.released(c) += released;
      if (!WithCrackFaces) ruptured_flag(0) = 1;  // benign race: every writer writes 1
    }
    if (WithCrackFaces && friction != 0.0) cb.friction(c) += friction;
    // Pass 3: per bond, the central force along v, the angle force G_b perp(v)/|v|²
    // (∂φ/∂x_j = perp(v)/|v|² at the bond's end j, the opposite at its end i), and a crack
    // face's tangential force ft along perp(v)/|v|.
    for (int b = 0; b < NB; ++b) {
      const int i = Topo::bi(b), j = Topo::bj(b);
      Real g = WithAngles ? G[b] * inv_r[b] * inv_r[b] : Real(0);
      if (WithCrackFaces) g += ft[b] * inv_r[b];
      const Real qx = km::fma(f_over_r[b], vxb[b], -g * vyb[b]), qy = km::fma(f_over_r[b], vyb[b], g * vxb[b]);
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

  // The crack face of ruptured bond b (global index k), of gap s = r − l0 (formed in double, as
  // the stretch): repulsion when closed, and the shear spring on the sliding increment
  // (v_j − v_i)·t dt, t = perp(e), capped by friction. Sets the central force over r and the
  // tangential force (on node i, along t); in EnergyOnly mode adds the stored energy (closure
  // and shear spring) instead. Separated faces carry nothing.
  KOKKOS_INLINE_FUNCTION void crack_face(int k, int b, Real s, Real A, const int* nd, Real& f_over_r, Real& ft,
                                         double& energy, double& friction, Real vx_b, Real vy_b,
                                         Real inv_r) const {
    const Real Ac = cb.Ac(k);
    // (s, 0) for (r, l0): the contact law's r ≥ l0 and r − l0 are s ≥ 0 and s exactly
    const Real fn = crack_normal_force(s, Real(0), A, Ac, cp);
    Real fs = cb.fs(k);
    if (fn == Real(0)) {  // separated: the faces lose their shear history
      if (!EnergyOnly && fs != Real(0)) cb.fs(k) = Real(0);
      return;
    }
    const Real kn = cp.joint_normal ? cp.k_n * Ac : A;
    if (EnergyOnly) {
      energy += Real(0.5) * kn * s * s + Real(0.5) * fs * fs / (cp.k_s * Ac);
      return;
    }
    const int i = nd[Topo::bi(b)], j = nd[Topo::bj(b)];
    const Real tx = -vy_b * inv_r, ty = vx_b * inv_r;
    const Real du = Real(((vx(j) - vx(i)) * double(tx) + (vy(j) - vy(i)) * double(ty)) * dt);
    friction += crack_shear_update(fs, du, fn, Ac, cp);
    cb.fs(k) = fs;
    f_over_r = fn * inv_r;
    ft = fs;
  }
};

}  // namespace gbdvib
