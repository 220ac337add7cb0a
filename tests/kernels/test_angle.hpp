// The angle law (kernels/laws/angle.hpp) on one angle, on the backend under test: the bond
// rotation in both of its branches, the wrap of θ − θ0, the moment, energy, rupture, lifeline.
#pragma once
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/laws/angle.hpp"
#include "on_device.hpp"

namespace gbdvib::ktest {

// A bond of reference direction (cos a0, sin a0) turned to the angle a1, of length 1 mm; the
// inputs are formed on the host, so that only the law runs on the device.
template <class Real>
struct RotationOf {
  double vx, vy, inv_r, e0x, e0y;
  RotationOf(double a0, double a1)
      : vx(1e-3 * std::cos(a1)), vy(1e-3 * std::sin(a1)), inv_r(1e3), e0x(std::cos(a0)), e0y(std::sin(a0)) {}
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    out[0] = double(bond_rotation(Real(vx), Real(vy), Real(inv_r), Real(e0x), Real(e0y)));
  }
};

TEST(AngleLaw, BondRotationSeriesAndAtan2Agree) {
  // |sin Δφ| ≤ 1/16: the asin series; beyond, and backwards, the library atan2
  for (double d : {1e-7, -3e-4, 0.05, -0.0624, 0.3, -2.0, 3.1}) {
    const double got = on_device(RotationOf<double>{0.4, 0.4 + d}, 1)[0];
    EXPECT_NEAR(got, d, 1e-14) << d;
  }
}

struct AngleOf {
  double dphi_k, dphi_i, lambda, eps_theta;
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    const double d = angle_change<double>(dphi_k, dphi_i);
    out[0] = d;
    out[1] = angle_moment(lambda, d);
    out[2] = angle_energy(lambda, d);
    out[3] = angle_ruptures(d, eps_theta) ? 1.0 : 0.0;
  }
};

TEST(AngleLaw, ChangeWrapsIntoMinusPiPi) {
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(on_device(AngleOf{3.0, -3.0, 1, 1}, 4)[0], 6.0 - 2 * pi, 1e-15);
  EXPECT_NEAR(on_device(AngleOf{-3.0, 3.0, 1, 1}, 4)[0], 2 * pi - 6.0, 1e-15);
  EXPECT_EQ(on_device(AngleOf{0.25, 0.125, 1, 1}, 4)[0], 0.125);
}

TEST(AngleLaw, MomentEnergyAndRupture) {
  const double lam = 2.5, eps = 3.06e-3;
  const auto v = on_device(AngleOf{1e-3, -1e-3, lam, eps}, 4);
  EXPECT_EQ(v[1], lam * v[0]);
  EXPECT_EQ(v[2], 0.5 * lam * v[0] * v[0]);
  EXPECT_EQ(v[3], 0.0);
  EXPECT_EQ(on_device(AngleOf{eps * (1 + 1e-9), 0.0, lam, eps}, 4)[3], 1.0);
  EXPECT_EQ(on_device(AngleOf{-eps * (1 + 1e-9), 0.0, lam, eps}, 4)[3], 1.0);  // either sense
}

// The moment is the energy's slope, m = dE/dθ (the generalized force on θ, −dE/dθ = −m, turns
// the angle back): a central difference over ±h rad, exact for the quadratic E but for
// rounding, hence 1e-7 relative. Also across the wrap at ±π, where θ − θ0 is continuous.
TEST(AngleLaw, MomentIsTheSlopeOfTheEnergy) {
  const double lam = 2.5, eps = 1.0, h = 1e-7;
  for (double d : {-2e-3, -1e-5, 4e-4, 2.9e-3}) {
    const double m = on_device(AngleOf{d, 0.0, lam, eps}, 4)[1];
    const double ep = on_device(AngleOf{d + h, 0.0, lam, eps}, 4)[2], em = on_device(AngleOf{d - h, 0.0, lam, eps}, 4)[2];
    EXPECT_NEAR(m, (ep - em) / (2 * h), 1e-7 * std::abs(m)) << d;
  }
  // Rotations on either side of ±π: dk − di = 2π − 2e-3, which the wrap takes to −2e-3;
  // the energy's slope there is the moment as anywhere else.
  const double pi = 3.14159265358979323846, dk = pi - 1e-3, di = -pi + 1e-3;
  const auto w = on_device(AngleOf{dk, di, lam, eps}, 4);
  EXPECT_NEAR(w[0], -2e-3, 1e-15);
  const double ewp = on_device(AngleOf{dk + h, di, lam, eps}, 4)[2];
  const double ewm = on_device(AngleOf{dk - h, di, lam, eps}, 4)[2];
  EXPECT_NEAR(w[1], (ewp - ewm) / (2 * h), 1e-6 * std::abs(w[1]));
}

// The bond rotation is the rotation: its slope along a turn of the bond is 1, in the series
// branch (small Δφ) and in the atan2 branch (a cell turned far). Central differences of
// ±1e-6 rad, whose truncation error the smooth asin/atan2 keep below 1e-9.
TEST(AngleLaw, BondRotationTurnsWithTheBond) {
  const double h = 1e-6;
  for (double d : {2e-3, -0.05, 0.4, -2.5}) {
    const double up = on_device(RotationOf<double>{0.4, 0.4 + d + h}, 1)[0];
    const double down = on_device(RotationOf<double>{0.4, 0.4 + d - h}, 1)[0];
    EXPECT_NEAR((up - down) / (2 * h), 1.0, 1e-9) << d;
  }
}

struct LifelineOf {
  double lambda;
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const { out[0] = double(angle_lifeline(lambda, 0x5u, 0x3fu)); }
};

TEST(AngleLaw, NegativeStiffnessDiesWithTheCellsFirstBond) {
  EXPECT_EQ(on_device(LifelineOf{1.0}, 1)[0], double(0x5u));
  EXPECT_EQ(on_device(LifelineOf{-1.0}, 1)[0], double(0x3fu));
}

// The series branch is multiplications and explicit FMAs: the same bits on every backend. (The
// atan2 branch is the backend's library function, whose last bit may differ.)
// The angle friction's rupture strain on the device: ε_θ + β ⟨−(ε_1 + ε_2)/2⟩, by hand.
struct RuptureStrainOf {
  double eps_theta, beta, e1, e2;
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const { out[0] = angle_rupture_strain(eps_theta, beta, e1, e2); }
};

TEST(AngleLaw, FrictionGrowsTheRuptureStrainWithCompressionOnly) {
  const double eps = 3.06e-3;
  // β = 0 is the paper's ε_θ whatever the bonds do (bit for bit)
  for (double e : {-5e-3, 0.0, 4e-3}) EXPECT_TRUE(same_bits(on_device(RuptureStrainOf{eps, 0.0, e, -e / 2}, 1)[0], eps)) << e;
  // compressed bonds: mean compression 2e-3, β = 1.5 adds 3e-3 (fma: one rounding)
  EXPECT_NEAR(on_device(RuptureStrainOf{eps, 1.5, -1e-3, -3e-3}, 1)[0], eps + 1.5 * 2e-3, 1e-18);
  // one bond stretched more than the other is compressed: no compression on the mean, no gain
  EXPECT_EQ(on_device(RuptureStrainOf{eps, 1.5, 3e-3, -1e-3}, 1)[0], eps);
  EXPECT_EQ(on_device(RuptureStrainOf{eps, 1.5, 2e-3, 2e-3}, 1)[0], eps);
  // linear in the compression and in β
  const double a = on_device(RuptureStrainOf{eps, 2.0, -2e-3, -2e-3}, 1)[0] - eps;
  const double b = on_device(RuptureStrainOf{eps, 1.0, -4e-3, -4e-3}, 1)[0] - eps;
  EXPECT_NEAR(a, 4e-3, 1e-17);
  EXPECT_NEAR(b, 4e-3, 1e-17);
}

TEST(AngleLaw, SameBitsAsTheHost) {
  for (double d : {1e-7, -3e-4, 0.05, -0.06}) {
    EXPECT_TRUE(same_bits(on_device(RotationOf<double>{0.4, 0.4 + d}, 1)[0], on_host(RotationOf<double>{0.4, 0.4 + d}, 1)[0])) << d;
    EXPECT_TRUE(same_bits(on_device(RotationOf<float>{0.4, 0.4 + d}, 1)[0], on_host(RotationOf<float>{0.4, 0.4 + d}, 1)[0])) << d;
  }
}

}  // namespace gbdvib::ktest
