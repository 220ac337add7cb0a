// The three-body angle of a cell (the paper's Φ3): the change θ − θ0 of the angle between two
// bonds at a node, evaluated through the two bonds' rotations; the moment m = λ (θ − θ0), the
// stored energy ½ λ (θ − θ0)², rupture when |θ − θ0| passes ε_θ. Device functions on one angle.
#pragma once
#include "kernels/compat.hpp"

namespace gbdvib {

// The rotation Δφ of a bond from its reference direction e0 (unit), given its current vector
// v and 1/|v|: atan2(e0 × v, e0 · v) with sin and cos of Δφ formed directly. Bonds of intact
// angles rotate little against each other, but a bond can rotate far with its cell (rigid
// motion): the series of asin, exact to double round-off for |sin Δφ| ≤ 1/16, replaces the
// library atan2 only where it is valid. In three parts, so that the cells' packed path
// (kernels/cell_pack.hpp) can take the series in every lane and check its range apart.
template <class Real>
KOKKOS_INLINE_FUNCTION void bond_rotation_sin_cos(Real vx, Real vy, Real inv_r, Real e0x, Real e0y, Real& S,
                                                  Real& C) {
  S = km::fma(e0x, vy, -e0y * vx) * inv_r;
  C = km::fma(e0x, vx, e0y * vy) * inv_r;
}

template <class Real>
KOKKOS_INLINE_FUNCTION bool rotation_series_valid(Real S, Real C) {
  return (C > Real(0)) & (km::abs(S) <= Real(0.0625));  // & not &&: the packed path takes it branch-free
}

// asin S = S + S³/6 + 3S⁵/40 + …; the first omitted term is below 1e-18 relative
template <class Real>
KOKKOS_INLINE_FUNCTION Real rotation_series(Real S) {
  const Real x2 = S * S;
  Real p = Real(231) / 13312;
  p = km::fma(p, x2, Real(63) / 2816);
  p = km::fma(p, x2, Real(35) / 1152);
  p = km::fma(p, x2, Real(5) / 112);
  p = km::fma(p, x2, Real(3) / 40);
  p = km::fma(p, x2, Real(1) / 6);
  return km::fma(S * x2, p, S);
}

template <class Real>
KOKKOS_INLINE_FUNCTION Real bond_rotation(Real vx, Real vy, Real inv_r, Real e0x, Real e0y) {
  Real S, C;
  bond_rotation_sin_cos(vx, vy, inv_r, e0x, e0y, S, C);
  if (rotation_series_valid(S, C)) return rotation_series(S);
  return km::atan2(S, C);
}

// θ − θ0 = Δφ(c–k) − Δφ(c–i), the signed angle from bond c–i to bond c–k, taken into (−π, π]
// (each rotation is in (−π, π], their difference is not). Formed in double, rounded once.
template <class Real>
KOKKOS_INLINE_FUNCTION Real angle_change(double dphi_k, double dphi_i) {
  constexpr double pi = 3.14159265358979323846;
  double dd = dphi_k - dphi_i;
  if (dd > pi) dd -= 2 * pi;
  if (dd < -pi) dd += 2 * pi;
  return Real(dd);
}

template <class Real>
KOKKOS_INLINE_FUNCTION Real angle_energy(Real lambda, Real d) {
  return Real(0.5) * lambda * d * d;
}

template <class Real>
KOKKOS_INLINE_FUNCTION Real angle_moment(Real lambda, Real d) {
  return lambda * d;
}

template <class Real>
KOKKOS_INLINE_FUNCTION bool angle_ruptures(Real d, Real eps_theta) {
  return km::abs(d) > eps_theta;
}

// The angle's rupture strain under compression (ours, not the paper's; docs/model.md "Angle
// friction"). The paper's ε_θ is fixed, so an intra-granular shear crack needs the same angle
// change at any confinement, and confined strength grows only through the grain boundary's
// Mohr–Coulomb and the crack faces' friction. With the angle friction β ≥ 0 the capacity grows
// with the compression of the angle's own two bonds, Mohr–Coulomb's τ_c = c + σ_n tan φ read in
// strain: ε_θ + β ⟨−(ε_1 + ε_2)/2⟩, ε_b = (r_b − l0_b)/l0_b (compression negative). β = 0
// returns ε_θ itself: the paper's law, bit for bit.
template <class Real>
KOKKOS_INLINE_FUNCTION Real angle_rupture_strain(Real eps_theta, Real beta, Real eps1, Real eps2) {
  if (beta == Real(0)) return eps_theta;
  const Real compression = -Real(0.5) * (eps1 + eps2);
  return compression > Real(0) ? km::fma(beta, compression, eps_theta) : eps_theta;
}

// The angle's rupture strain grown by its cell's confinement (ours; docs/model.md "Angle
// confinement"): ε + β_c χ, with ε the rupture strain so far (ε_θ, or the angle friction's) and
// χ = ⟨−σ_III/(2G)⟩ of its cell (cell_confinement.hpp). Read as the largest angle change against
// the principal stress difference, (σ1 − σ3)/(2G), it is σ1 = σ_c + (1 + β_c) σ3: Mohr–Coulomb's
// k = (1 + sin φ)/(1 − sin φ) = 1 + β_c for the intra-granular shear cracks. β_c = 0 returns ε.
template <class Real>
KOKKOS_INLINE_FUNCTION Real angle_rupture_strain_confined(Real eps, Real beta_c, Real chi) {
  return beta_c == Real(0) ? eps : km::fma(beta_c, chi, eps);
}

// The bonds whose rupture ends the angle (a rupture-mask subset): its own two. A negative λ
// (μ > 0.25) only softens a cell that all its bonds hold together; in a cell that has lost a
// bond, its two bonds and the angle are a hinge of negative stiffness, which snaps (energy out
// of nothing). So such an angle dies with the cell's first bond.
template <class Real>
KOKKOS_INLINE_FUNCTION std::uint32_t angle_lifeline(Real lambda, std::uint32_t own_bonds, std::uint32_t all_bonds) {
  return lambda < Real(0) ? all_bonds : own_bonds;
}

}  // namespace gbdvib
