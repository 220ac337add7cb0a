// The grain-boundary contact criterion (kernels/laws/grain_boundary.hpp, the paper's eq. 2.4)
// on one interface bond, on the backend under test.
#pragma once
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/laws/grain_boundary.hpp"
#include "on_device.hpp"

namespace gbdvib::ktest {

inline ContactParams<double> paper_boundary() {
  ContactParams<double> p;
  p.tensile_strength = 39.75e6;
  p.cohesion = 45e6;
  p.tan_phi = std::tan(28.0 * M_PI / 180.0);
  p.k_n = 1e10;
  p.k_s = 1e6;
  return p;
}

struct FailureAt {
  double sigma_n, tau;
  ContactParams<double> p = paper_boundary();
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const { out[0] = contact_failure(sigma_n, tau, p); }
};
inline int failure(double sigma_n, double tau) { return int(on_device(FailureAt{sigma_n, tau}, 1)[0]); }

TEST(GrainBoundaryLaw, PureTensionFailsAtTensileStrength) {
  const auto p = paper_boundary();
  EXPECT_EQ(failure(p.tensile_strength * (1 - 1e-9), 0.0), contact_intact);
  EXPECT_EQ(failure(p.tensile_strength * (1 + 1e-9), 0.0), contact_tensile);
}

TEST(GrainBoundaryLaw, PureShearFailsAtCohesion) {
  const auto p = paper_boundary();
  EXPECT_EQ(failure(0.0, p.cohesion * (1 - 1e-9)), contact_intact);
  EXPECT_EQ(failure(0.0, p.cohesion * (1 + 1e-9)), contact_shear);
  EXPECT_EQ(failure(0.0, -p.cohesion * (1 + 1e-9)), contact_shear);  // either sense
}

TEST(GrainBoundaryLaw, CompressionRaisesShearStrengthBySigmaTanPhi) {
  const auto p = paper_boundary();
  for (double sigma : {-1e6, -20e6, -150e6}) {  // compression is negative
    const double strength = p.cohesion - sigma * p.tan_phi;
    EXPECT_EQ(failure(sigma, strength * (1 - 1e-9)), contact_intact) << sigma;
    EXPECT_EQ(failure(sigma, strength * (1 + 1e-9)), contact_shear) << sigma;
  }
  // tension lowers it: at σ_n = 10 MPa the shear strength is c − 10 MPa tan φ
  const double s10 = p.cohesion - 10e6 * p.tan_phi;
  EXPECT_EQ(failure(10e6, s10 * (1 + 1e-9)), contact_shear);
  EXPECT_EQ(failure(10e6, s10 * (1 - 1e-9)), contact_intact);
}

struct InterfaceBondAt {
  double fn, c_n, c_s;
  ContactParams<double> p = paper_boundary();
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const { out[0] = interface_bond_failure(fn, c_n, c_s, p); }
};

TEST(GrainBoundaryLaw, InterfaceBondResolvesItsForceOnTheBoundary) {
  // a bond at 60° to the boundary's normal, contact area 1e-4 m: σ_n = f cos 60°/A_c, τ = f sin 60°/A_c
  const double Ac = 1e-4, c_n = std::cos(M_PI / 3) / Ac, c_s = std::sin(M_PI / 3) / Ac;
  const auto p = paper_boundary();
  const double f_shear = p.cohesion / (c_s + c_n * p.tan_phi);  // |τ| = c − σ_n tan φ, σ_n > 0
  EXPECT_EQ(on_device(InterfaceBondAt{f_shear * (1 - 1e-9), c_n, c_s}, 1)[0], contact_intact);
  EXPECT_EQ(on_device(InterfaceBondAt{f_shear * (1 + 1e-9), c_n, c_s}, 1)[0], contact_shear);
  EXPECT_EQ(on_device(InterfaceBondAt{p.tensile_strength / c_n * 1.01, c_n, 0.0}, 1)[0], contact_tensile);
}

struct SplitAt {
  double A[3], S[3], a, b;  // averaged and own stress (xx, xy, yy), the bond's n/√V
  ContactParams<double> p = paper_boundary();
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    out[0] = cell_traction_failure_tensile_nonlocal(A[0], A[1], A[2], S[0], S[1], S[2], a, b, p);
  }
};

TEST(GrainBoundaryLaw, TensileNonlocalReadsTheAverageForTensionAndTheCellForShear) {
  // the boundary's normal along y (a = 0, b = 1): σ_n = Syy, τ = Sxy
  const auto p = paper_boundary();
  const double t = p.tensile_strength;
  auto at = [&](double Ayy, double Syy, double Sxy) {
    return int(on_device(SplitAt{{0.0, 0.0, Ayy}, {0.0, Sxy, Syy}, 0.0, 1.0}, 1)[0]);
  };
  // the cell's own σ_n twice σ̄_n, the average below: intact (the corner's concentration averaged out)
  EXPECT_EQ(at(t * (1 - 1e-9), 2 * t, 0.0), contact_intact);
  // but the shear criterion's own envelope reaches into tension: an own σ_n beyond c / tan φ
  // fails the bond in shear at τ = 0 (no tension cut-off on the cell's own stress)
  const double apex = p.cohesion / p.tan_phi;
  EXPECT_EQ(at(t * (1 - 1e-9), apex * (1 - 1e-9), 0.0), contact_intact);
  EXPECT_EQ(at(t * (1 - 1e-9), apex * (1 + 1e-9), 0.0), contact_shear);
  // the average above σ̄_n fails it in tension whatever the cell's own stress
  EXPECT_EQ(at(t * (1 + 1e-9), -t, 0.0), contact_tensile);
  // shear from the cell's own stress: its τ against c − σ_n tan φ with its own σ_n (compression)
  const double sigma = -50e6, strength = p.cohesion - sigma * p.tan_phi;
  EXPECT_EQ(at(0.0, sigma, strength * (1 + 1e-9)), contact_shear);
  EXPECT_EQ(at(0.0, sigma, strength * (1 - 1e-9)), contact_intact);
  // an averaged σ_n does not enter the shear strength: the same own stress, a very different average
  EXPECT_EQ(at(-500e6, sigma, strength * (1 + 1e-9)), contact_shear);
}

TEST(GrainBoundaryLaw, ShearTensionCutoffHoldsTheEnvelopeAtTheTensileStrength) {
  // grain_boundary.shear_tension_cutoff: the own σ_n enters the shear envelope only up to σ̄_n,
  // so beyond it the shear strength stays c − σ̄_n tan φ (not the open envelope's c − σ_n tan φ)
  ContactParams<double> p = paper_boundary();
  p.shear_tension_cutoff = true;
  const double t = p.tensile_strength, floor = p.cohesion - t * p.tan_phi;
  auto at = [&](double Ayy, double Syy, double Sxy) {
    SplitAt f{{0.0, 0.0, Ayy}, {0.0, Sxy, Syy}, 0.0, 1.0};
    f.p = p;
    return int(on_device(f, 1)[0]);
  };
  const double apex = p.cohesion / p.tan_phi;  // where the open envelope closes (test above)
  for (double own : {1.5 * t, apex * (1 + 1e-9), 10 * apex}) {
    EXPECT_EQ(at(t * (1 - 1e-9), own, 0.0), contact_intact) << own;
    EXPECT_EQ(at(t * (1 - 1e-9), own, floor * (1 - 1e-9)), contact_intact) << own;
    EXPECT_EQ(at(t * (1 - 1e-9), own, -floor * (1 + 1e-9)), contact_shear) << own;
  }
  // below σ̄_n, and in compression, the envelope is the open one's
  for (double own : {0.5 * t, -50e6}) {
    const double strength = p.cohesion - own * p.tan_phi;
    EXPECT_EQ(at(0.0, own, strength * (1 - 1e-9)), contact_intact) << own;
    EXPECT_EQ(at(0.0, own, strength * (1 + 1e-9)), contact_shear) << own;
  }
  // the tensile criterion still reads the average
  EXPECT_EQ(at(t * (1 + 1e-9), 0.0, 0.0), contact_tensile);
}

}  // namespace gbdvib::ktest
