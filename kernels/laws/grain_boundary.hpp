// The grain-boundary contact criterion of an interface bond (the paper's eq. 2.3–2.4): its
// force resolved on the boundary fails it in tension or in shear. A device function on one bond.
#pragma once
#include "kernels/compat.hpp"
#include "kernels/laws/contact_params.hpp"

namespace gbdvib {

enum ContactFailure : int { contact_intact = 0, contact_tensile = 1, contact_shear = 2 };

// σ_n, τ: the bond force's normal and tangential components on the boundary over A_c, tension
// positive. Tensile failure when σ_n > σ̄_n; shear failure when |τ| > c − σ_n tan φ (the
// paper's c + σ_n tan φ with compression positive). Tension is checked first.
template <class Real>
KOKKOS_INLINE_FUNCTION int contact_failure(Real sigma_n, Real tau, const ContactParams<Real>& p) {
  if (sigma_n > p.tensile_strength) return contact_tensile;
  if (km::abs(tau) > p.cohesion - sigma_n * p.tan_phi) return contact_shear;
  return contact_intact;
}

// An interface bond of central force f_n: σ_n = f_n c_n, τ = f_n c_s, with c_n = (e0·n)/A_c and
// c_s = (e0·s)/A_c fixed per bond (the bond's force turns with it; n, s the boundary's normal
// and tangent).
template <class Real>
KOKKOS_INLINE_FUNCTION int interface_bond_failure(Real fn, Real c_n, Real c_s, const ContactParams<Real>& p) {
  return contact_failure(fn * c_n, fn * c_s, p);
}

// The cell reading (grain_boundary.contact_stress = "cell"): the boundary takes the traction of
// its cell's stress, σ = S/V with S = Σ_b v_b ⊗ q_b the virial of every force the cell puts on
// its nodes (bonds, angles, crack faces; q_b the pair force on bond b's first node, v_b the bond
// vector): σ_n = n·σ·n, τ = s·σ·n with s = perp(n). A homogeneous stress then gives the
// continuum's traction, where a bond's own force also carries the Poisson stretch of the
// lattice (a bond across a vertical boundary is pulled under axial compression). Per bond
// (a, b) = n/√V, so σ_n = a² Sxx + 2ab Sxy + b² Syy and τ = ab (Syy − Sxx) + (a² − b²) Sxy.
template <class Real>
KOKKOS_INLINE_FUNCTION Real cell_normal_traction(Real Sxx, Real Sxy, Real Syy, Real a, Real b) {
  return a * a * Sxx + Real(2) * a * b * Sxy + b * b * Syy;
}
template <class Real>
KOKKOS_INLINE_FUNCTION Real cell_shear_traction(Real Sxx, Real Sxy, Real Syy, Real a, Real b) {
  return a * b * (Syy - Sxx) + (a * a - b * b) * Sxy;
}
template <class Real>
KOKKOS_INLINE_FUNCTION int cell_traction_failure(Real Sxx, Real Sxy, Real Syy, Real a, Real b,
                                                 const ContactParams<Real>& p) {
  return contact_failure(cell_normal_traction(Sxx, Sxy, Syy, a, b), cell_shear_traction(Sxx, Sxy, Syy, a, b), p);
}

// The nonlocal reading with grain_boundary.nonlocal_criteria = "tensile" (ours): the tensile
// criterion reads the averaged stress (Axx, Axy, Ayy: the volume average over the interface cells
// within ℓ), the shear criterion the cell's own (Sxx, Sxy, Syy). Why: the cell reading's tension
// strength falls with the mesh as its interface cells resolve the grain corners' concentrations
// of σ_n, while its compressive strength, set by shear on the boundaries, holds (docs/model.md,
// "Nonlocal stress"); averaging τ and σ_n over ℓ as well left the boundary nearly unbreakable in
// compression. Tension is checked first, as in contact_failure.
// With p.shear_tension_cutoff (grain_boundary.shear_tension_cutoff = true, ours) the shear
// envelope is Mohr-Coulomb's with a tension cut-off: its σ_n is the cell's own but at most σ̄_n,
// so its strength never falls below c − σ̄_n tan φ. Why: the own σ_n may pass σ̄_n while the
// average has not (that is what the average is for), and the open envelope then fails the bond
// in shear at τ ≈ 0 once σ_n passes c / tan φ: a tensile failure booked as shear, before the
// tensile criterion has said the boundary cracks.
// First its shear criterion alone, on the cell's own stress: the whole criterion where the screen
// (kernels/nonlocal_screen.hpp) has shown that the averaged one cannot fail the bond in tension.
template <class Real>
KOKKOS_INLINE_FUNCTION int cell_traction_failure_local_shear(Real Sxx, Real Sxy, Real Syy, Real a, Real b,
                                                             const ContactParams<Real>& p) {
  Real sigma_n = cell_normal_traction(Sxx, Sxy, Syy, a, b);
  if (p.shear_tension_cutoff && sigma_n > p.tensile_strength) sigma_n = p.tensile_strength;
  if (km::abs(cell_shear_traction(Sxx, Sxy, Syy, a, b)) > p.cohesion - sigma_n * p.tan_phi) return contact_shear;
  return contact_intact;
}

template <class Real>
KOKKOS_INLINE_FUNCTION int cell_traction_failure_tensile_nonlocal(Real Axx, Real Axy, Real Ayy, Real Sxx, Real Sxy,
                                                                  Real Syy, Real a, Real b,
                                                                  const ContactParams<Real>& p) {
  if (cell_normal_traction(Axx, Axy, Ayy, a, b) > p.tensile_strength) return contact_tensile;
  return cell_traction_failure_local_shear(Sxx, Sxy, Syy, a, b, p);
}

}  // namespace gbdvib
