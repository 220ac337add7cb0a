// The two-body bond of a cell (the paper's Φ2): stretch s = r − l0, central force f_n = A s,
// stored energy ½ A s², rupture when the bond strain s/l0 passes ε_r (irreversible). Device
// functions on one bond; the cell kernel (kernels/cell_forces.hpp) gathers their inputs.
#pragma once
#include "kernels/compat.hpp"

namespace gbdvib {

// The stretch from the bond's squared length r² and 1/r, both formed in double from the
// double positions: r ≈ l0, so s is a small difference of large numbers and is rounded to
// Real only as a result (its error is then relative to the deformation, not u·l0).
template <class Real>
KOKKOS_INLINE_FUNCTION Real bond_stretch(double r2, double inv_r, Real l0) {
  return Real(r2 * inv_r - double(l0));
}

template <class Real>
KOKKOS_INLINE_FUNCTION Real bond_energy(Real A, Real s) {
  return Real(0.5) * A * s * s;
}

template <class Real>
KOKKOS_INLINE_FUNCTION Real bond_force(Real A, Real s) {
  return A * s;
}

// r/l0 − 1 > ε_r, without the division.
template <class Real>
KOKKOS_INLINE_FUNCTION bool bond_ruptures(Real s, Real l0, Real eps_r) {
  return s > eps_r * l0;
}

// The energy a rupture releases, of a bond that held `energy` (= bond_energy). A bond that
// ruptures compressed (a shear failure) goes on as a closed crack face, which keeps ½ k s² of
// it (k_face, the face's normal stiffness; all of it when k_face = A): only the rest is
// released, or the energy balance would count the kept part twice.
template <class Real>
KOKKOS_INLINE_FUNCTION Real bond_rupture_energy(Real s, Real energy, Real k_face) {
  return s < Real(0) ? energy - Real(0.5) * k_face * s * s : energy;
}

}  // namespace gbdvib
