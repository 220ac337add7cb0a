// The crack face of a ruptured bond (docs/model.md, "Crack faces"): repulsion when closed, a
// shear spring on the faces' sliding capped by Coulomb friction, nothing once they separate.
// Device functions on one ruptured bond.
#pragma once
#include "kernels/compat.hpp"
#include "kernels/laws/contact_params.hpp"

namespace gbdvib {

// The faces' normal stiffness: k_n·A_c of the joint, or the bond's own A.
template <class Real>
KOKKOS_INLINE_FUNCTION Real crack_face_stiffness(Real A, Real Ac, const ContactParams<Real>& p) {
  return p.joint_normal ? p.k_n * Ac : A;
}

// Crack face of a ruptured bond with current length r, reference l0, contact area A_c (m per
// m of thickness) and bond stiffness A: the normal force f_n (≤ 0, repulsive) when closed.
template <class Real>
KOKKOS_INLINE_FUNCTION Real crack_normal_force(Real r, Real l0, Real A, Real Ac, const ContactParams<Real>& p) {
  if (r >= l0) return Real(0);
  return p.joint_normal ? p.k_n * Ac * (r - l0) : A * (r - l0);
}

// The sliding increment (v_j − v_i)·t dt of the faces, t = perp(v)/|v| of the bond's current
// vector v, from the relative velocity of its ends at the half step (double, as the nodes').
template <class Real>
KOKKOS_INLINE_FUNCTION Real crack_sliding(Real vx, Real vy, Real inv_r, double dvx, double dvy, double dt) {
  const Real tx = -vy * inv_r, ty = vx * inv_r;
  return Real((dvx * double(tx) + dvy * double(ty)) * dt);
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

// The energy a closed face stores at gap s: the closure ½ k s² and the shear spring's
// ½ f_s² / (k_s A_c).
template <class Real>
KOKKOS_INLINE_FUNCTION Real crack_face_energy(Real s, Real fs, Real k_face, Real Ac, const ContactParams<Real>& p) {
  return Real(0.5) * k_face * s * s + Real(0.5) * fs * fs / (p.k_s * Ac);
}

}  // namespace gbdvib
