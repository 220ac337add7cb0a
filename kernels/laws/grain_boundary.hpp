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

}  // namespace gbdvib
