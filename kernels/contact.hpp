// The grain-boundary contact criterion of an interface bond (the paper's eq. 2.3–2.4) and the
// crack-face law of a ruptured bond (MODEL.md "Crack faces"), as device functions.
#pragma once
#include "compat.hpp"

namespace gbdvib {

// Grain-boundary and crack-face parameters, SI, in the kernel's precision.
template <class Real>
struct ContactParams {
  Real tensile_strength = 0;  // σ̄_n (Pa)
  Real cohesion = 0;          // c (Pa)
  Real tan_phi = 0;           // tan φ
  Real k_n = 0;               // joint normal stiffness (Pa per m of closure)
  Real k_s = 0;               // joint shear stiffness (Pa per m of sliding)
  bool joint_normal = false;  // crack-face normal: k_n·A_c (true) or the bond's own A (false)
};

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

// Crack face of a ruptured bond with current length r, reference l0, contact area A_c (m per
// m of thickness) and bond stiffness A: the normal force f_n (≤ 0, repulsive) when closed.
template <class Real>
KOKKOS_INLINE_FUNCTION Real crack_normal_force(Real r, Real l0, Real A, Real Ac, const ContactParams<Real>& p) {
  if (r >= l0) return Real(0);
  return p.joint_normal ? p.k_n * Ac * (r - l0) : A * (r - l0);
}

// Incremental shear spring k_s·A_c on the sliding increment du (m), capped by Coulomb
// friction |f_s| ≤ tan φ |f_n|. Updates fs (N per m); returns the energy dissipated by slip
// in this increment (≥ 0, J per m).
template <class Real>
KOKKOS_INLINE_FUNCTION Real crack_shear_update(Real& fs, Real du, Real fn, Real Ac, const ContactParams<Real>& p) {
  const Real ks = p.k_s * Ac;
  const Real trial = fs + ks * du;
  const Real cap = p.tan_phi * km::abs(fn);
  if (km::abs(trial) <= cap) {
    fs = trial;
    return Real(0);
  }
  fs = trial > Real(0) ? cap : -cap;
  // slip beyond the elastic part of the spring, at the cap force
  return cap * (km::abs(trial) - cap) / ks;
}

}  // namespace gbdvib
