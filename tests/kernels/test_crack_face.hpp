// The crack-face law (kernels/laws/crack_face.hpp) on one ruptured bond, on the backend under
// test: repulsion only in closure, a shear spring capped by friction that dissipates, the
// sliding increment along the face, the stored energy.
#pragma once
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/laws/crack_face.hpp"
#include "on_device.hpp"
#include "test_grain_boundary.hpp"

namespace gbdvib::ktest {

struct NormalForceAt {
  double r, l0, A, Ac;
  ContactParams<double> p;
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const { out[0] = crack_normal_force(r, l0, A, Ac, p); }
};

TEST(CrackFaceLaw, NormalForceOnlyInClosure) {
  auto p = paper_boundary();
  const double A = 5e9, l0 = 2e-4, Ac = 1e-4, r = l0 * 0.999;
  EXPECT_EQ(on_device(NormalForceAt{l0 * 1.001, l0, A, Ac, p}, 1)[0], 0.0);
  const double f = on_device(NormalForceAt{r, l0, A, Ac, p}, 1)[0];
  EXPECT_NEAR(f, A * (r - l0), 1e-12 * A * l0);
  EXPECT_LT(f, 0.0);  // repulsive
  p.joint_normal = true;
  EXPECT_NEAR(on_device(NormalForceAt{r, l0, A, Ac, p}, 1)[0], p.k_n * Ac * (r - l0), 1e-12 * p.k_n * Ac * l0);
}

// 400 sliding increments du under the normal force fn: the final shear force, the work
// dissipated, the largest |f_s| on the way.
struct SlidingUnder {
  double fn, du, Ac;
  ContactParams<double> p = paper_boundary();
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    double fs = 0.0, dissipated = 0.0, largest = 0.0;
    for (int k = 0; k < 400; ++k) {
      dissipated += crack_shear_update(fs, du, fn, Ac, p);
      largest = km::max(largest, km::abs(fs));
    }
    out[0] = fs;
    out[1] = dissipated;
    out[2] = largest;
  }
};

TEST(CrackFaceLaw, SlidingFrictionCappedAndDissipative) {
  const auto p = paper_boundary();
  // k_s A_c du = 0.01 N per m per increment against a cap of about 1.06 N per m
  const double Ac = 1e-4, fn = -2.0, du = 1e-4;
  const double cap = p.tan_phi * std::abs(fn);
  const auto v = on_device(SlidingUnder{fn, du, Ac}, 3);
  EXPECT_LE(v[2], cap * (1 + 1e-12));
  EXPECT_NEAR(v[0], cap, 1e-9 * cap);  // the spring k_s A_c du reached the cap and stays there
  EXPECT_GT(v[1], 0.0);
  // Elastic up to the cap (a travel of cap / k_s A_c), slip at the cap after that: the friction
  // work is the cap times the slip.
  EXPECT_NEAR(v[1], cap * (400 * du - cap / (p.k_s * Ac)), 1e-9 * v[1]);
}

struct SlidingOf {
  double vx, vy, inv_r, dvx, dvy, dt;
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const { out[0] = crack_sliding(vx, vy, inv_r, dvx, dvy, dt); }
};

TEST(CrackFaceLaw, SlidingIsTheRelativeVelocityAlongTheFace) {
  // a bond along x: t = (0, 1); its end j moving at +2 m/s in y slides 2 dt
  EXPECT_NEAR(on_device(SlidingOf{1e-3, 0.0, 1e3, 0.0, 2.0, 1e-8}, 1)[0], 2e-8, 1e-22);
  EXPECT_EQ(on_device(SlidingOf{1e-3, 0.0, 1e3, 5.0, 0.0, 1e-8}, 1)[0], 0.0);  // opening is not sliding
}

struct FaceEnergyOf {
  double s, fs, k_face, Ac;
  ContactParams<double> p = paper_boundary();
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    out[0] = crack_face_energy(s, fs, k_face, Ac, p);
    out[1] = crack_face_stiffness(k_face, Ac, p);
  }
};

TEST(CrackFaceLaw, StoredEnergyOfClosureAndShearSpring) {
  const auto p = paper_boundary();
  const double s = -1e-6, fs = 0.3, k = 5e9, Ac = 1e-4;
  const auto v = on_device(FaceEnergyOf{s, fs, k, Ac}, 2);
  EXPECT_NEAR(v[0], 0.5 * k * s * s + 0.5 * fs * fs / (p.k_s * Ac), 1e-12 * v[0]);
  EXPECT_EQ(v[1], k);  // the bond's own A unless the case asks for the joint's k_n
}

// A closed face at gap s < 0 after an elastic slide u from rest (f_s = k_s A_c u): its normal
// force, shear force and stored energy.
struct ClosedFaceAt {
  double s, u, A = 5e9, Ac = 1e-4;
  ContactParams<double> p = paper_boundary();
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    double fs = 0.0;
    crack_shear_update(fs, u, -1e3, Ac, p);  // |f_n| = 1e3 N per m: a cap far above k_s A_c u
    out[0] = crack_normal_force(s, 0.0, A, Ac, p);
    out[1] = fs;
    out[2] = crack_face_energy(s, fs, crack_face_stiffness(A, Ac, p), Ac, p);
  }
};

// The face's forces are the slopes of its stored energy: f_n = ∂E/∂s (negative, pushing the
// faces apart, in closure) and f_s = ∂E/∂u while the shear spring is elastic. Central
// differences of E, quadratic in both, so only rounding remains: 1e-7 relative.
TEST(CrackFaceLaw, ForcesAreTheSlopesOfTheStoredEnergy) {
  const double s = -2e-6, u = 3e-5, hs = 1e-10, hu = 1e-6;
  const auto v = on_device(ClosedFaceAt{s, u}, 3);
  ASSERT_LT(v[0], 0.0);
  ASSERT_GT(v[1], 0.0);
  const double dEds = (on_device(ClosedFaceAt{s + hs, u}, 3)[2] - on_device(ClosedFaceAt{s - hs, u}, 3)[2]) / (2 * hs);
  const double dEdu = (on_device(ClosedFaceAt{s, u + hu}, 3)[2] - on_device(ClosedFaceAt{s, u - hu}, 3)[2]) / (2 * hu);
  EXPECT_NEAR(v[0], dEds, 1e-7 * std::abs(v[0]));
  EXPECT_NEAR(v[1], dEdu, 1e-7 * std::abs(v[1]));
}

}  // namespace gbdvib::ktest
