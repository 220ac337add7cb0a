// fit_modulus (host/analysis/modulus.hpp): the slope of the linear part of a stress–strain curve, on
// series whose slope is known.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "host/analysis/modulus.hpp"

using namespace gbdvib;

namespace {

constexpr double kE = 40e9, kB = 2e6;  // Pa: the slope and the intercept of the linear part

}  // namespace

// A straight line with noise of 0.2 % of the peak: the slope within 0.5 %. With n ≈ 400 points
// over 40 % of the strain range the slope's standard error is about 0.09 %, so the bound is
// about six of them; the seed makes the series the same on every run.
TEST(FitModulus, NoisyLineGivesItsSlope) {
  const int n = 1000;
  const double eps_max = 2e-3, peak = kE * eps_max + kB;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.002 * peak);
  std::vector<double> strain, stress;
  for (int i = 0; i <= n; ++i) {
    strain.push_back(eps_max * i / n);
    stress.push_back(kE * strain.back() + kB + (i == n ? 0.0 : noise(rng)));
  }
  const ModulusFit f = fit_modulus(strain, stress);
  EXPECT_NEAR(f.E, kE, 5e-3 * kE);
  EXPECT_NEAR(f.intercept, kB, 0.01 * peak);
  // About 40 % of the points lie between 10 % and 50 % of the peak.
  EXPECT_GT(f.points, 380);
  EXPECT_LT(f.points, 420);
  EXPECT_GT(f.r2, 0.99);
  EXPECT_LT(f.r2, 1.0);
  EXPECT_NE(f.method.find("10-50 %"), std::string::npos) << f.method;
}

// Linear to 60 % of the peak, then a hardening tail to the peak and a drop after it through the
// fitting window again: only the pre-peak points between 10 % and 50 % count, all on the line,
// so the slope is exact to rounding (1e-9 relative); taking the tail or the drop in would move
// it by far more.
TEST(FitModulus, NonLinearTailAndPostPeakAreLeftOut) {
  std::vector<double> strain, stress;
  const double eps_lin = 1.5e-3, s_lin = kE * eps_lin;  // the end of the linear part
  for (int i = 0; i <= 300; ++i) {
    strain.push_back(eps_lin * i / 300);
    stress.push_back(kE * strain.back());
  }
  // Hardening: the tangent falls from kE to 0 over h of strain (a parabola), to the peak.
  const double h = 1.23e-3, peak = s_lin + 0.5 * kE * h;  // 84.6 MPa: the window's ends fall between samples
  for (int i = 1; i <= 200; ++i) {
    const double d = h * i / 200;
    strain.push_back(eps_lin + d);
    stress.push_back(s_lin + kE * (d - 0.5 * d * d / h));
  }
  ASSERT_DOUBLE_EQ(stress.back(), peak);
  ASSERT_LT(s_lin / peak, 0.8);  // the tail starts below 80 % of the peak, above the window
  ASSERT_GT(s_lin / peak, 0.5);
  // After the peak: a steep drop to 5 % of the peak, through the 10–50 % window.
  for (int i = 1; i <= 100; ++i) {
    strain.push_back(strain.back() + 1e-6);
    stress.push_back(peak * (1.0 - 0.95 * i / 100));
  }
  const ModulusFit f = fit_modulus(strain, stress);
  EXPECT_NEAR(f.E, kE, 1e-9 * kE);
  EXPECT_NEAR(f.intercept, 0.0, 1e-9 * peak);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  // The linear points with 0.1 ≤ σ/peak ≤ 0.5: i from ceil(0.1·p) to floor(0.5·p), p = 300 peak / s_lin.
  const double p = 300 * peak / s_lin;
  EXPECT_EQ(f.points, int(std::floor(0.5 * p)) - int(std::ceil(0.1 * p)) + 1);

  // A window of 60–90 % of the peak reaches into the tail: its slope is about 0.88 kE.
  const ModulusFit tail = fit_modulus(strain, stress, 0.6, 0.9);
  EXPECT_LT(tail.E, 0.9 * kE);
}

// No fit where there is nothing to fit: an empty series, no positive stress, one point.
TEST(FitModulus, NothingToFitGivesZero) {
  EXPECT_EQ(fit_modulus({}, {}).E, 0.0);
  EXPECT_EQ(fit_modulus({0.0, 1e-3}, {0.0, -1e6}).E, 0.0);
  const ModulusFit one = fit_modulus({0.0, 1e-3, 2e-3}, {0.0, 3e6, 10e6});  // only 3 MPa in 1–5 MPa
  EXPECT_EQ(one.points, 1);
  EXPECT_EQ(one.E, 0.0);
}
