// The bond law (kernels/laws/bond.hpp) on one bond, on the backend under test.
#pragma once
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/laws/bond.hpp"
#include "on_device.hpp"

namespace gbdvib::ktest {

// A bond of l0 = 1 mm at length r: its stretch, force, energy, rupture at ε_r, and the energy
// its rupture releases (k_face: the crack face's normal stiffness).
template <class Real>
struct BondAt {
  double r;
  Real l0 = Real(1e-3), A = Real(5e9), eps_r = Real(3.6e-3), k_face = Real(5e9);
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    const double r2 = r * r, inv_r = 1.0 / r;
    const Real s = bond_stretch(r2, inv_r, l0);
    const Real e = bond_energy(A, s);
    out[0] = double(s);
    out[1] = double(bond_force(A, s));
    out[2] = double(e);
    out[3] = bond_ruptures(s, l0, eps_r) ? 1.0 : 0.0;
    out[4] = double(bond_rupture_energy(s, e, k_face));
  }
};

TEST(BondLaw, ForceAndEnergyOfTheStretch) {
  const double l0 = 1e-3, A = 5e9, r = l0 * (1 + 1e-3);
  const auto v = on_device(BondAt<double>{r}, 5);
  EXPECT_NEAR(v[0], r - l0, 1e-15 * l0);
  EXPECT_NEAR(v[1], A * (r - l0), 1e-9 * A * (r - l0));
  EXPECT_NEAR(v[2], 0.5 * A * (r - l0) * (r - l0), 1e-9 * v[2]);
  EXPECT_EQ(v[3], 0.0);
  EXPECT_EQ(v[4], v[2]);  // a bond that ruptures in tension releases all it held
}

TEST(BondLaw, RupturesPastTheCriticalStrain) {
  const double l0 = 1e-3, eps_r = 3.6e-3;
  EXPECT_EQ(on_device(BondAt<double>{l0 * (1 + eps_r * (1 - 1e-9))}, 5)[3], 0.0);
  EXPECT_EQ(on_device(BondAt<double>{l0 * (1 + eps_r * (1 + 1e-9))}, 5)[3], 1.0);
  EXPECT_EQ(on_device(BondAt<double>{l0 * (1 - 2 * eps_r)}, 5)[3], 0.0);  // never in compression
}

TEST(BondLaw, CompressedRuptureKeepsTheFaceEnergy) {
  const double l0 = 1e-3, r = l0 * (1 - 1e-3);
  BondAt<double> same{r};  // the face as stiff as the bond: it keeps everything
  EXPECT_EQ(on_device(same, 5)[4], 0.0);
  BondAt<double> softer{r};
  softer.k_face = 1e9;
  const auto v = on_device(softer, 5);
  EXPECT_NEAR(v[4], v[2] - 0.5 * 1e9 * v[0] * v[0], 1e-12 * v[2]);
  EXPECT_GT(v[4], 0.0);
}

// The force is the energy's slope, f_n = dE/ds (the tension; on the bond's ends it acts as
// −dE/dr along the bond): a central difference of the energy over ±h. E is quadratic in s, so
// the difference has no truncation error; what remains is the rounding of s (about 1e-19 m
// against h = 1e-9 m), hence a relative tolerance of 1e-7.
TEST(BondLaw, ForceIsTheSlopeOfTheEnergy) {
  const double l0 = 1e-3, h = 1e-9;
  for (double strain : {-2e-3, -1e-4, 3e-4, 2.5e-3}) {
    const double r = l0 * (1 + strain);
    const double f = on_device(BondAt<double>{r}, 5)[1];
    const double ep = on_device(BondAt<double>{r + h}, 5)[2], em = on_device(BondAt<double>{r - h}, 5)[2];
    EXPECT_NEAR(f, (ep - em) / (2 * h), 1e-7 * std::abs(f)) << strain;
  }
}

TEST(BondLaw, SameBitsAsTheHost) {
  for (double r : {0.9993e-3, 1.0e-3, 1.00071e-3, 1.0041e-3}) {
    const auto d = on_device(BondAt<double>{r}, 5), h = on_host(BondAt<double>{r}, 5);
    const auto df = on_device(BondAt<float>{r}, 5), hf = on_host(BondAt<float>{r}, 5);
    for (int k = 0; k < 5; ++k) {
      EXPECT_TRUE(same_bits(d[k], h[k])) << "double, r = " << r << ", output " << k;
      EXPECT_TRUE(same_bits(df[k], hf[k])) << "float, r = " << r << ", output " << k;
    }
  }
}

}  // namespace gbdvib::ktest
