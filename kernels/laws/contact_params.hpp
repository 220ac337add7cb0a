// The parameters of the grain boundary's contact criterion and of the crack faces, in the
// kernel's precision (kernels/solver.cpp converts them from the host's ContactLaw once).
#pragma once

namespace gbdvib {

template <class Real>
struct ContactParams {
  Real tensile_strength = 0;  // σ̄_n (Pa)
  Real cohesion = 0;          // c (Pa)
  Real tan_phi = 0;           // tan φ
  Real k_n = 0;               // joint normal stiffness (Pa per m of closure)
  Real k_s = 0;               // joint shear stiffness (Pa per m of sliding)
  bool joint_normal = false;  // crack-face normal: k_n·A_c (true) or the bond's own A (false)
  bool cell_stress = false;   // interface σ_n, τ from the cell's stress (true) or the bond's force
  bool nonlocal = false;      // the cell reading's stress averaged over the cells within ℓ (kernels/nonlocal_stress.hpp)
  bool nonlocal_tensile_only = false;  // with nonlocal: only the tensile criterion reads the average, shear the cell's own
  bool shear_tension_cutoff = false;   // with nonlocal_tensile_only: the own σ_n in the shear envelope capped at σ̄_n
  bool nonlocal_intact = false;        // with nonlocal: the average over the neighbours without a ruptured bond
};

}  // namespace gbdvib
