// The cell's confinement (kernels/laws/cell_confinement.hpp) and the angle confinement's rupture
// strain (kernels/laws/angle.hpp) on the backend under test: the strain fitted to bond strains
// against the strain they were made from, the confinement against plane-strain stress states
// worked out by hand (σ → ε by the inverse of σ/(2G) = ε + w tr ε I).
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "kernels/laws/angle.hpp"
#include "kernels/laws/cell_confinement.hpp"
#include "on_device.hpp"

namespace gbdvib::ktest {

// NB bond directions (angles a[b]) and the small-strain bond strains n·ε·n of a strain (exx, eyy,
// exy), formed on the host: the fit on the device gives back (exx, eyy, exy, ok).
template <int NB>
struct StrainFitOf {
  double e[NB], ex[NB], ey[NB];
  StrainFitOf(std::array<double, NB> a, double exx, double eyy, double exy) {
    for (int b = 0; b < NB; ++b) {
      ex[b] = std::cos(a[b]);
      ey[b] = std::sin(a[b]);
      e[b] = exx * ex[b] * ex[b] + eyy * ey[b] * ey[b] + 2 * exy * ex[b] * ey[b];
    }
  }
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    double fx = -1, fy = -1, fxy = -1;
    const bool ok = cell_strain_from_bonds<double, NB>(e, ex, ey, fx, fy, fxy);
    out[0] = fx;
    out[1] = fy;
    out[2] = fxy;
    out[3] = ok ? 1.0 : 0.0;
  }
};

TEST(CellConfinement, TheFitGivesBackTheStrainTheBondsWereMadeFrom) {
  const double exx = 1.3e-3, eyy = -2.1e-3, exy = 0.7e-3;
  // a triangle (its three bonds fix the strain) and a quad with its diagonals (six, least squares)
  const auto tri = on_device(StrainFitOf<3>({0.0, 1.249, 2.1}, exx, eyy, exy), 4);
  const auto quad = on_device(StrainFitOf<6>({0.0, 1.5708, 0.7854, 2.3562, 0.1, 1.7}, exx, eyy, exy), 4);
  for (const auto& f : {tri, quad}) {
    EXPECT_EQ(f[3], 1.0);
    EXPECT_NEAR(f[0], exx, 1e-15);
    EXPECT_NEAR(f[1], eyy, 1e-15);
    EXPECT_NEAR(f[2], exy, 1e-15);
  }
  // three bonds along two directions do not fix a strain: no fit, the outputs untouched
  const auto flat = on_device(StrainFitOf<3>({0.3, 0.3, 0.3 + 3.14159265358979}, exx, eyy, exy), 4);
  EXPECT_EQ(flat[3], 0.0);
  EXPECT_EQ(flat[0], -1.0);
}

// The confinement of the plane-strain strain that carries the in-plane stress (σ1, σ2) rotated by
// angle t, in units of 2G = 1 (ε = σ − w tr ε I with tr ε = tr σ / (1 + 2w), formed on the host).
struct ConfinementOf {
  double exx, eyy, exy, w;
  ConfinementOf(double s1, double s2, double t, double w_) : w(w_) {
    const double c = std::cos(t), s = std::sin(t);
    const double sxx = s1 * c * c + s2 * s * s, syy = s1 * s * s + s2 * c * c, sxy = (s1 - s2) * s * c;
    const double tr = (sxx + syy) / (1 + 2 * w);
    exx = sxx - w * tr;
    eyy = syy - w * tr;
    exy = sxy;
  }
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const { out[0] = cell_confinement(exx, eyy, exy, w); }
};

TEST(CellConfinement, IsTheLeastCompressivePrincipalStressWhereBothCompress) {
  const double w = confinement_trace_weight(0.2);
  EXPECT_NEAR(w, 0.2 / 0.6, 1e-16);
  for (double t : {0.0, 0.4, 1.3}) {
    // uniaxial compression: σ_III = 0, however the axes lie
    EXPECT_NEAR(on_device(ConfinementOf(-150e-3, 0.0, t, w), 1)[0], 0.0, 1e-16) << t;
    // a confined compression σ1 = −150, σ3 = −20 (units of 2G × 1e-3): confinement 20e-3
    EXPECT_NEAR(on_device(ConfinementOf(-150e-3, -20e-3, t, w), 1)[0], 20e-3, 1e-16) << t;
    EXPECT_NEAR(on_device(ConfinementOf(-20e-3, -150e-3, t, w), 1)[0], 20e-3, 1e-16) << t;
    // any tension in the plane: none
    EXPECT_EQ(on_device(ConfinementOf(-150e-3, 5e-3, t, w), 1)[0], 0.0) << t;
    EXPECT_EQ(on_device(ConfinementOf(10e-3, 5e-3, t, w), 1)[0], 0.0) << t;
  }
}

struct ConfinedRuptureStrainOf {
  double eps, beta_c, chi;
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    out[0] = angle_rupture_strain_confined(eps, beta_c, chi);
  }
};

TEST(AngleLaw, ConfinementGrowsTheRuptureStrainLinearly) {
  const double eps = 3.06e-3;
  // β_c = 0: the rupture strain as it was, bit for bit, whatever the confinement
  for (double chi : {0.0, 2e-3, 1.0}) EXPECT_TRUE(same_bits(on_device(ConfinedRuptureStrainOf{eps, 0.0, chi}, 1)[0], eps));
  EXPECT_NEAR(on_device(ConfinedRuptureStrainOf{eps, 6.0, 1e-3}, 1)[0], eps + 6e-3, 1e-18);
  EXPECT_EQ(on_device(ConfinedRuptureStrainOf{eps, 6.0, 0.0}, 1)[0], eps);
}

}  // namespace gbdvib::ktest
