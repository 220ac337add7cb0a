// The bond-cell kernel, one cell per work item: it gathers the cell's node positions and
// parameters, applies the laws of kernels/laws/ in three passes (bonds, angles, forces on the
// nodes) and writes the force on each of its N nodes into its own slots, so no two items write
// the same memory and the node gather (node_update.hpp) sums them in a fixed order: bitwise
// deterministic. Angles are evaluated through the rotation of their two bonds, so a quad's 12
// angles cost 6 rotations. EnergyOnly evaluates the stored energy instead (sampling steps).
// What a scene lacks is compiled out: WithAngles (λ ≠ 0), WithInterfaces (interface cells).
// Crack faces act on ruptured bonds only, so a cell whose rupture mask holds no ruptured bond
// skips their terms, decided per cell on the device (no flag for the host to read each step);
// FacesEverywhere runs them in every cell instead (the skip off, for the bitwise comparison).
// VirialOnly writes an interface cell's virial for the nonlocal reading instead
// (kernels/nonlocal_stress.hpp): the forces as they act before this step's ruptures, and for the
// intact average whether the cell has a ruptured bond; nothing else.
#pragma once
#include "common/cell_layout.hpp"
#include "compat.hpp"
#include "device_state.hpp"
#include "laws/angle.hpp"
#include "laws/bond.hpp"
#include "laws/cell_confinement.hpp"
#include "laws/crack_face.hpp"
#include "laws/grain_boundary.hpp"
#include "nonlocal_stress.hpp"

namespace gbdvib {

// Bond b of a cell whose nodes are at (px, py): its vector v = x_j − x_i, r² and 1/r, in double
// from the double positions, and v and 1/r rounded to Real into vxb, vyb, inv_r[b] (the one-cell
// kernel and the packed path, cell_pack.hpp, alike).
struct BondGeometry {
  double dx, dy, r2, inv_r;
};

template <int N, class Real>
KOKKOS_FORCEINLINE_FUNCTION BondGeometry bond_geometry(const double* px, const double* py, int b, Real* vxb,
                                                       Real* vyb, Real* inv_r) {
  const int i = CellTopology<N>::bi(b), j = CellTopology<N>::bj(b);
  BondGeometry g;
  g.dx = px[j] - px[i];
  g.dy = py[j] - py[i];
  g.r2 = km::fma(g.dx, g.dx, g.dy * g.dy);
  g.inv_r = 1.0 / km::sqrt(g.r2);
  vxb[b] = Real(g.dx);
  vyb[b] = Real(g.dy);
  inv_r[b] = Real(g.inv_r);
  return g;
}

template <class Real, int N, bool WithAngles, bool EnergyOnly, bool WithInterfaces = false,
          bool FacesEverywhere = false, bool VirialOnly = false>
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
  NonlocalStress<Real> nl = {};  // the nonlocal reading (cp.nonlocal): the interface cells' virials
  int nl_offset = 0;             // this block's first interface cell in nl's global index
  bool nl_refresh = false;       // VirialOnly with the screen: this step refreshes its snapshot

  KOKKOS_INLINE_FUNCTION void operator()(const int c) const {
    int nd[N];
    double px[N], py[N];
    for (int a = 0; a < N; ++a) {
      nd[a] = cb.nodes(c, a);
      px[a] = x(nd[a]);
      py[a] = y(nd[a]);
    }
    const std::uint32_t old_mask = cb.rupture_mask(c);
    const std::uint32_t iface = WithInterfaces ? cb.iface(c) : 0u;
    // A bond that ruptures in this step is stretched past l0: its face carries nothing before
    // the next step, when the mask has its bit.
    const bool faces = FacesEverywhere || (old_mask & rupture_mask::bond_bits(NB)) != 0;
    std::uint32_t newly_bonds = 0, newly_angles = 0, newly_shear = 0;
    double rupture_energy = 0.0, energy = 0.0, friction = 0.0;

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
    // forces, moments and their sums, proportional to the deformation, stay in Real.
    Real vxb[NB], vyb[NB], inv_r[NB], f_over_r[NB], ft[NB], G[NB];
    Real stretch_of[NB];  // s = r − l0 of every bond: the angles' friction, the cell reading's deferred bonds
    Real energy_of[NB];   // of the interface bonds the cell reading defers
    std::uint32_t deferred = 0;
    double dphi[NB];
    for (int b = 0; b < NB; ++b) {
      const BondGeometry bg = bond_geometry<N>(px, py, b, vxb, vyb, inv_r);
      const double dx = bg.dx, dy = bg.dy, r2 = bg.r2, inv_rd = bg.inv_r;
      f_over_r[b] = Real(0);
      ft[b] = Real(0);
      G[b] = Real(0);
      if (WithAngles) dphi[b] = bond_rotation(dx, dy, inv_rd, double(cb.e0x(c, b)), double(cb.e0y(c, b)));
      const Real L0 = cb.l0(c, b), A = cb.A(c, b);
      const Real stretch = bond_stretch(r2, inv_rd, L0);
      stretch_of[b] = stretch;
      if (old_mask & rupture_mask::bond_bit(b)) {
        crack_face(c, b, stretch, A, nd, f_over_r[b], ft[b], energy, friction, vxb[b], vyb[b], inv_r[b]);
        continue;
      }
      const Real half_A_s2 = bond_energy(A, stretch);
      if (EnergyOnly) {
        energy += half_A_s2;
        continue;
      }
      const Real fn = bond_force(A, stretch);
      if (VirialOnly) {  // as it acts before this step's ruptures
        f_over_r[b] = fn * inv_r[b];
        continue;
      }
      bool rupture;
      if (WithInterfaces && cp.cell_stress && (iface & rupture_mask::bond_bit(b))) {
        // the cell reading decides after the angles, from the cell's whole stress
        deferred |= rupture_mask::bond_bit(b);
        energy_of[b] = half_A_s2;
        f_over_r[b] = fn * inv_r[b];
        continue;
      }
      if (WithInterfaces && (iface & rupture_mask::bond_bit(b))) {
        const int failure = interface_bond_failure(fn, cb.c_n(c, b), cb.c_s(c, b), cp);
        rupture = failure != contact_intact;
        if (failure == contact_shear) newly_shear |= rupture_mask::shear_bit(b);
      } else {
        rupture = bond_ruptures(stretch, L0, mat.eps_r(cb.bond_mat(c, b)));
      }
      if (rupture) {
        newly_bonds |= rupture_mask::bond_bit(b);
        rupture_energy += bond_rupture_energy(stretch, half_A_s2, crack_face_stiffness(A, cb.Ac(c, b), cp));
        continue;
      }
      f_over_r[b] = fn * inv_r[b];
    }

    // Pass 2, angles: θ − θ0 from the rotations of bonds c–i and c–k, rupture by ε_θ, and the
    // moment m = λ (θ − θ0). Since ∂θ/∂x = ∂φ(c–k)/∂x − ∂φ(c–i)/∂x, the moments gather per
    // bond into G_b = Σ ±m, applied once per bond in pass 3.
    const double rupture_energy_of_bonds = rupture_energy;
    if (WithAngles) angles(c, old_mask, old_mask | newly_bonds, dphi, stretch_of, G, newly_angles, rupture_energy, energy);

    if (VirialOnly) {
      const int g = nl_offset + c;
      const int cracked = (old_mask & rupture_mask::bond_bits(NB)) != 0u ? 1 : 0;
      if (cp.nonlocal_intact) nl.broken(g) = cracked;
      Real Sxx, Sxy, Syy;
      virial(vxb, vyb, inv_r, f_over_r, ft, G, faces, Sxx, Sxy, Syy);
      nl.sxx(g) = Sxx;
      nl.sxy(g) = Sxy;
      nl.syy(g) = Syy;
      if (nl.screen.on) nl.screen.record(g, Sxx, Sxy, Syy, cracked, nl_refresh);
      return;
    }

    // The cell reading's interface bonds: failed by the traction of the cell's stress (bonds,
    // angles and faces as they act now); a failure ends the angles it is a lifeline of, so the
    // angles are taken again without them (a rupture step only).
    if (WithInterfaces && !EnergyOnly && deferred) {
      const std::uint32_t failed = cell_stress_failures(c, deferred, vxb, vyb, inv_r, f_over_r, ft, G, faces, newly_shear);
      if (failed) {
        rupture_energy = rupture_energy_of_bonds;
        for (int b = 0; b < NB; ++b) {
          if (!(failed & rupture_mask::bond_bit(b))) continue;
          rupture_energy +=
              bond_rupture_energy(stretch_of[b], energy_of[b], crack_face_stiffness(cb.A(c, b), cb.Ac(c, b), cp));
          f_over_r[b] = Real(0);
        }
        newly_bonds |= failed;
        newly_angles = 0;
        if (WithAngles) angles(c, old_mask, old_mask | newly_bonds, dphi, stretch_of, G, newly_angles, rupture_energy, energy);
      }
    }

    if (EnergyOnly) {
      cb.energy(c) = energy;
      return;
    }
    if (newly_bonds | newly_angles) {
      cb.rupture_mask(c) = old_mask | newly_bonds | newly_angles | newly_shear;
      cb.rupture_energy(c) += rupture_energy;
    }
    if (friction != 0.0) cb.friction(c) += friction;
    // Pass 3: per bond, the central force along v, the angle force G_b perp(v)/|v|²
    // (∂φ/∂x_j = perp(v)/|v|² at the bond's end j, the opposite at its end i), and a crack
    // face's tangential force ft along perp(v)/|v|; then the slots.
    Real fx[N], fy[N];
    for (int a = 0; a < N; ++a) fx[a] = fy[a] = Real(0);
    for (int b = 0; b < NB; ++b) {
      const int i = Topo::bi(b), j = Topo::bj(b);
      Real g = WithAngles ? G[b] * inv_r[b] * inv_r[b] : Real(0);
      if (faces) g += ft[b] * inv_r[b];
      const Real qx = km::fma(f_over_r[b], vxb[b], -g * vyb[b]), qy = km::fma(f_over_r[b], vyb[b], g * vxb[b]);
      fx[i] += qx;
      fy[i] += qy;
      fx[j] -= qx;
      fy[j] -= qy;
    }
    for (int a = 0; a < N; ++a) {
      const int s = cell_slot(kCellOrder, cb.slot_offset, cb.ncell, N, c, a);
      fx_slot(s) = fx[a];
      fy_slot(s) = fy[a];
    }
  }

  // Pass 2 over the cell's angles, given the rupture mask before this step and the bonds'
  // mask now: sets G per bond, the angles that rupture (by ε_θ, grown by the compression of
  // their two bonds where the material has an angle friction), the energy they release (and the
  // stored energy in EnergyOnly mode).
  KOKKOS_INLINE_FUNCTION void angles(int c, std::uint32_t old_mask, std::uint32_t bond_mask, const double* dphi,
                                     const Real* stretch, Real* G, std::uint32_t& newly_angles,
                                     double& rupture_energy, double& energy) const {
    constexpr std::uint32_t all_bonds = rupture_mask::bond_bits(NB);
    for (int b = 0; b < NB; ++b) G[b] = Real(0);
    CellStrain strain;  // fitted at the first angle whose material has an angle confinement
    for (int a = 0; a < NA; ++a) {
      const std::uint32_t abit = rupture_mask::angle_bit(NB, a);
      if (old_mask & abit) continue;  // ruptured by ε_θ earlier
      const int c0 = Topo::ac(a);
      const int b1 = Topo::bond_of(c0, Topo::ai(a)), b2 = Topo::bond_of(c0, Topo::ak(a));
      const std::uint32_t bbits = rupture_mask::bond_bit(b1) | rupture_mask::bond_bit(b2);
      if (old_mask & bbits) continue;  // inactive since one of its bonds ruptured
      const Real lam = cb.lambda(c, a);
      if (lam == Real(0)) continue;  // no angle term (μ = 0.25): nothing to act or rupture
      const std::uint32_t lifeline = angle_lifeline(lam, bbits, all_bonds);
      if (old_mask & lifeline) continue;
      const Real d = angle_change<Real>(dphi[b2], dphi[b1]);
      const Real half_l_d2 = angle_energy(lam, d);
      if (EnergyOnly) {
        energy += half_l_d2;
        continue;
      }
      const int am = cb.angle_mat(c, a);
      if (!VirialOnly && ((bond_mask & lifeline) || angle_ruptures(d, rupture_strain(c, am, stretch, b1, b2, strain)))) {
        // dies with a bond ruptured this step, or ruptures itself: its energy is released
        if (!(bond_mask & lifeline)) newly_angles |= abit;
        rupture_energy += half_l_d2;
        continue;
      }
      const Real m = angle_moment(lam, d);
      G[b2] += m;
      G[b1] -= m;
    }
  }

  // A cell's strain fitted to its bonds' strains (cell_confinement.hpp), formed once per pass 2 and
  // only for an angle confinement; ok false where the bonds do not fix it (no confinement read).
  struct CellStrain {
    bool formed = false, ok = false;
    Real exx = 0, eyy = 0, exy = 0;
  };

  // The rupture strain of an angle of material am on bonds b1, b2: ε_θ, grown by their compression
  // where the material has an angle friction (their strains s/l0 formed only then), and by the
  // cell's confinement where it has an angle confinement.
  KOKKOS_INLINE_FUNCTION Real rupture_strain(int c, int am, const Real* stretch, int b1, int b2,
                                             CellStrain& strain) const {
    const Real beta = mat.angle_friction(am);
    const Real eps = beta == Real(0) ? mat.eps_theta(am)
                                     : angle_rupture_strain(mat.eps_theta(am), beta, stretch[b1] / cb.l0(c, b1),
                                                            stretch[b2] / cb.l0(c, b2));
    if (!mat.confined) return eps;
    const Real beta_c = mat.angle_confinement(am);
    if (beta_c == Real(0)) return eps;
    if (!strain.formed) {
      Real e[NB], ex[NB], ey[NB];
      for (int b = 0; b < NB; ++b) {
        e[b] = stretch[b] / cb.l0(c, b);
        ex[b] = cb.e0x(c, b);
        ey[b] = cb.e0y(c, b);
      }
      strain.formed = true;
      strain.ok = cell_strain_from_bonds<Real, NB>(e, ex, ey, strain.exx, strain.eyy, strain.exy);
    }
    if (!strain.ok) return eps;
    return angle_rupture_strain_confined(
        eps, beta_c, cell_confinement(strain.exx, strain.eyy, strain.exy, mat.confinement_weight(am)));
  }

  // The virial S = Σ_b v_b ⊗ q_b of the cell's pair forces (q_b as pass 3 applies it, on the
  // bond's first node).
  KOKKOS_INLINE_FUNCTION void virial(const Real* vxb, const Real* vyb, const Real* inv_r, const Real* f_over_r,
                                     const Real* ft, const Real* G, bool faces, Real& Sxx, Real& Sxy, Real& Syy) const {
    Sxx = Sxy = Syy = Real(0);
    for (int b = 0; b < NB; ++b) {
      Real g = WithAngles ? G[b] * inv_r[b] * inv_r[b] : Real(0);
      if (faces) g += ft[b] * inv_r[b];
      const Real qx = km::fma(f_over_r[b], vxb[b], -g * vyb[b]), qy = km::fma(f_over_r[b], vyb[b], g * vxb[b]);
      Sxx += vxb[b] * qx;
      Syy += vyb[b] * qy;
      Sxy += Real(0.5) * (vxb[b] * qy + vyb[b] * qx);
    }
  }

  // The deferred interface bonds that the traction of the cell's stress fails (their shear bits
  // into newly_shear): its own virial, or in the nonlocal reading the average over ℓ.
  KOKKOS_INLINE_FUNCTION std::uint32_t cell_stress_failures(int c, std::uint32_t deferred, const Real* vxb,
                                                            const Real* vyb, const Real* inv_r, const Real* f_over_r,
                                                            const Real* ft, const Real* G, bool faces,
                                                            std::uint32_t& newly_shear) const {
    Real Sxx, Sxy, Syy, Axx = 0, Axy = 0, Ayy = 0;
    const bool split = cp.nonlocal && cp.nonlocal_tensile_only;  // tension averaged, shear local
    if (cp.nonlocal && !split) average(nl_offset + c, Sxx, Sxy, Syy);
    else virial(vxb, vyb, inv_r, f_over_r, ft, G, faces, Sxx, Sxy, Syy);
    const bool averaged = split && tensile_average(nl_offset + c, deferred, Axx, Axy, Ayy);
    std::uint32_t failed = 0;
    for (int b = 0; b < NB; ++b) {
      if (!(deferred & rupture_mask::bond_bit(b))) continue;
      const Real a = cb.c_n(c, b), bb = cb.c_s(c, b);
      const int failure = !split    ? cell_traction_failure(Sxx, Sxy, Syy, a, bb, cp)
                          : averaged ? cell_traction_failure_tensile_nonlocal(Axx, Axy, Ayy, Sxx, Sxy, Syy, a, bb, cp)
                                     : cell_traction_failure_local_shear(Sxx, Sxy, Syy, a, bb, cp);
      if (failure == contact_intact) continue;
      failed |= rupture_mask::bond_bit(b);
      if (failure == contact_shear) newly_shear |= rupture_mask::shear_bit(b);
    }
    return failed;
  }

  // The tensile criterion's average A at interface cell g of deferred bonds `deferred`, unless
  // the screen clears every one of them (then false, A untouched: no bond can fail in tension).
  KOKKOS_INLINE_FUNCTION bool tensile_average(int g, std::uint32_t deferred, Real& Axx, Real& Axy, Real& Ayy) const {
    const NonlocalScreen<Real>& sc = nl.screen;
    if (!sc.on) {
      average(g, Axx, Axy, Ayy);
      return true;
    }
    const int mode = sc.mode_of(g);
    if (mode == screen_bound) {
      const int c = g - nl_offset;
      bool cleared = true;
      for (int b = 0; b < NB && cleared; ++b)
        if (deferred & rupture_mask::bond_bit(b)) cleared = sc.clears(g, cb.c_n(c, b), cb.c_s(c, b), cp.tensile_strength);
      if (cleared) return false;
    }
    average(g, Axx, Axy, Ayy);
    sc.averages(g) += 1;
    if (mode == screen_refresh) sc.keep(g, Axx, Axy, Ayy);
    return true;
  }

  // The nonlocal average at interface cell g: over every neighbour, or over the intact ones.
  KOKKOS_INLINE_FUNCTION void average(int g, Real& Sxx, Real& Sxy, Real& Syy) const {
    if (cp.nonlocal_intact) nl.averaged_intact(g, Sxx, Sxy, Syy);
    else nl.averaged(g, Sxx, Sxy, Syy);
  }

  // The crack face of cell c's ruptured bond b, of gap s = r − l0 (formed in double, as
  // the stretch): reads the face's contact area and shear force, applies the crack-face law and
  // writes the shear force back. Sets the central force over r and the tangential force (on
  // node i, along t); in EnergyOnly mode adds the stored energy instead. Separated faces carry
  // nothing and lose their shear history.
  KOKKOS_INLINE_FUNCTION void crack_face(int c, int b, Real s, Real A, const int* nd, Real& f_over_r, Real& ft,
                                         double& energy, double& friction, Real vx_b, Real vy_b,
                                         Real inv_r) const {
    const Real Ac = cb.Ac(c, b);
    // (s, 0) for (r, l0): the law's r ≥ l0 and r − l0 are s ≥ 0 and s exactly
    const Real fn = crack_normal_force(s, Real(0), A, Ac, cp);
    Real fs = cb.fs(c, b);
    if (fn == Real(0)) {
      if (!EnergyOnly && !VirialOnly && fs != Real(0)) cb.fs(c, b) = Real(0);
      return;
    }
    if (VirialOnly) {  // the shear force of the last step: nothing written
      f_over_r = fn * inv_r;
      ft = fs;
      return;
    }
    if (EnergyOnly) {
      energy += crack_face_energy(s, fs, crack_face_stiffness(A, Ac, cp), Ac, cp);
      return;
    }
    const int i = nd[Topo::bi(b)], j = nd[Topo::bj(b)];
    const Real du = crack_sliding(vx_b, vy_b, inv_r, vx(j) - vx(i), vy(j) - vy(i), dt);
    friction += crack_shear_update(fs, du, fn, Ac, cp);
    cb.fs(c, b) = fs;
    f_over_r = fn * inv_r;
    ft = fs;
  }
};

}  // namespace gbdvib
