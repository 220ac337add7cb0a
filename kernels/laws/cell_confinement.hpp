// The confinement a cell's angles feel (ours, not the paper's; docs/model.md "Angle
// confinement"): the cell's least compressive principal stress σ_III, in units of 2G, read from
// its bonds' strains. The angle friction (angle.hpp) grows an angle's rupture strain with the
// compression of its own two bonds, which the axial load itself compresses: in uniaxial
// compression the grains then strengthen with the load they carry, and past β ≈ 2(1 + ν)/(1 − ν)
// a right angle in a homogeneous uniaxial strain can no longer rupture at all. σ_III is the part
// of the stress that a confinement sets (σ3 of the test, about 0 in uniaxial compression): an
// angle capacity grown by it is Mohr–Coulomb's σ1 = σ_c + k σ3 for the intra-granular shear
// cracks, without the self-strengthening.
//
// The cell's strain ε (εxx, εyy, εxy) is the least-squares fit of ε_b = n_b · ε · n_b to its
// bonds' strains ε_b = (r_b − l0_b)/l0_b along their reference directions n_b: for a triangle,
// whose three bond lengths fix a homogeneous strain, the exact one. Its stress over 2G in plane
// strain, σ/(2G) = ε + w tr(ε) I with w = μ/(1 − 2μ) (μ the material's Poisson ratio, which the
// continuum elasticity reading makes the specimen's), has the larger principal value
// s_max = w tr ε + (εxx + εyy)/2 + √(((εxx − εyy)/2)² + εxy²); the confinement is ⟨−s_max⟩.
#pragma once
#include "kernels/compat.hpp"

namespace gbdvib {

// The strain tensor fitted to NB bond strains eps[b] along unit directions (ex[b], ey[b]). false
// (and ε untouched) when the directions do not fix it (fewer than three independent ones).
template <class Real, int NB>
KOKKOS_INLINE_FUNCTION bool cell_strain_from_bonds(const Real* eps, const Real* ex, const Real* ey, Real& exx,
                                                   Real& eyy, Real& exy) {
  // rows r_b = (nx², ny², 2 nx ny) against unknowns (εxx, εyy, εxy): the normal equations M u = q
  Real m00 = 0, m01 = 0, m02 = 0, m11 = 0, m12 = 0, m22 = 0, q0 = 0, q1 = 0, q2 = 0;
  for (int b = 0; b < NB; ++b) {
    const Real r0 = ex[b] * ex[b], r1 = ey[b] * ey[b], r2 = Real(2) * ex[b] * ey[b];
    m00 += r0 * r0;
    m01 += r0 * r1;
    m02 += r0 * r2;
    m11 += r1 * r1;
    m12 += r1 * r2;
    m22 += r2 * r2;
    q0 += r0 * eps[b];
    q1 += r1 * eps[b];
    q2 += r2 * eps[b];
  }
  const Real c00 = m11 * m22 - m12 * m12, c01 = m02 * m12 - m01 * m22, c02 = m01 * m12 - m02 * m11;
  const Real det = m00 * c00 + m01 * c01 + m02 * c02;
  // the rows are of unit scale (nx² + ny² = 1): a determinant this small is a collinear cell
  if (!(km::abs(det) > Real(1e-12))) return false;
  const Real c11 = m00 * m22 - m02 * m02, c12 = m01 * m02 - m00 * m12, c22 = m00 * m11 - m01 * m01;
  const Real inv = Real(1) / det;
  exx = (c00 * q0 + c01 * q1 + c02 * q2) * inv;
  eyy = (c01 * q0 + c11 * q1 + c12 * q2) * inv;
  exy = (c02 * q0 + c12 * q1 + c22 * q2) * inv;
  return true;
}

// w = μ/(1 − 2μ): the weight of tr ε in σ/(2G) (plane strain), μ < 1/2.
inline double confinement_trace_weight(double mu) { return mu / (1.0 - 2.0 * mu); }

// ⟨−σ_III/(2G)⟩ of the strain (εxx, εyy, εxy) for trace weight w: 0 wherever some direction is
// not in compression.
template <class Real>
KOKKOS_INLINE_FUNCTION Real cell_confinement(Real exx, Real eyy, Real exy, Real w) {
  const Real half_diff = Real(0.5) * (exx - eyy);
  const Real s_max = w * (exx + eyy) + Real(0.5) * (exx + eyy) + km::sqrt(half_diff * half_diff + exy * exy);
  return s_max < Real(0) ? -s_max : Real(0);
}

}  // namespace gbdvib
