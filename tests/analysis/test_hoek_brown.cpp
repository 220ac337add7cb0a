// The Hoek–Brown fit: exact recovery of σc and m_i from points on the criterion, sensible values
// from noisy points, and clear errors for input it cannot fit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "host/analysis/hoek_brown.hpp"

using namespace gbdvib;

namespace {

// The paper's granite envelope (σc 184.7 MPa, m_i 23.2) at confining pressures 0–40 MPa.
constexpr double kSc = 184.7e6, kMi = 23.2;
const std::vector<double> kS3 = {0.0, 5e6, 10e6, 20e6, 40e6};

std::vector<double> on_criterion(const std::vector<double>& s3) {
  std::vector<double> s1;
  for (double s : s3) s1.push_back(s + kSc * std::sqrt(kMi * s / kSc + 1.0));
  return s1;
}

std::string error_of(const std::vector<double>& s3, const std::vector<double>& s1) {
  try {
    fit_hoek_brown(s3, s1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(HoekBrown, RecoversSigmaCAndMiExactly) {
  const std::vector<double> s1 = on_criterion(kS3);
  const HoekBrownFit f = fit_hoek_brown(kS3, s1);
  EXPECT_NEAR(f.sigma_c / kSc - 1.0, 0.0, 1e-6);
  EXPECT_NEAR(f.m_i / kMi - 1.0, 0.0, 1e-6);
  ASSERT_EQ(f.residuals.size(), kS3.size());
  for (std::size_t k = 0; k < kS3.size(); ++k) {
    EXPECT_NEAR(f.residuals[k], 0.0, 1e-6 * s1[k]) << "pair " << k;
    EXPECT_NEAR(f.sigma1_fit[k], s1[k], 1e-6 * s1[k]);
  }
  EXPECT_LT(f.rms_residual, 1e-6 * kSc);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
}

TEST(HoekBrown, TwoDistinctConfinementsSuffice) {
  const std::vector<double> s3 = {10e6, 10e6, 30e6};
  const HoekBrownFit f = fit_hoek_brown(s3, on_criterion(s3));
  EXPECT_NEAR(f.sigma_c / kSc - 1.0, 0.0, 1e-6);
  EXPECT_NEAR(f.m_i / kMi - 1.0, 0.0, 1e-6);
}

TEST(HoekBrown, NoisyDataGivesSensibleValues) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 2e6);  // 2 MPa scatter, about 1 % of the strength
  std::vector<double> s3, s1;
  for (int rep = 0; rep < 3; ++rep)
    for (double s : kS3) {
      s3.push_back(s);
      s1.push_back(on_criterion({s})[0] + noise(rng));
    }
  const HoekBrownFit f = fit_hoek_brown(s3, s1);
  EXPECT_NEAR(f.sigma_c, kSc, 0.03 * kSc);
  EXPECT_NEAR(f.m_i, kMi, 0.15 * kMi);
  EXPECT_GT(f.rms_residual, 0.5e6);  // the scatter shows in the residuals ...
  EXPECT_LT(f.rms_residual, 4e6);    // ... and no more than the scatter
  EXPECT_GT(f.r2, 0.99);
  double sum = 0;
  for (std::size_t k = 0; k < s1.size(); ++k) {
    EXPECT_DOUBLE_EQ(f.residuals[k], s1[k] - f.sigma1_fit[k]);
    sum += f.residuals[k] * f.residuals[k];
  }
  EXPECT_DOUBLE_EQ(f.rms_residual, std::sqrt(sum / double(s1.size())));
}

TEST(HoekBrown, BadInputThrowsWithAClearMessage) {
  EXPECT_NE(error_of({10e6, 10e6}, {200e6, 210e6}).find("at least 2 distinct sigma3"), std::string::npos);
  EXPECT_NE(error_of({}, {}).find("at least 2 distinct sigma3"), std::string::npos);
  EXPECT_NE(error_of({0, 10e6}, {200e6}).find("2 values of sigma3 but 1 of sigma1"), std::string::npos);
  EXPECT_NE(error_of({0, 10e6}, {200e6, 5e6}).find("below sigma3"), std::string::npos);
  EXPECT_NE(error_of({0, NAN}, {200e6, 250e6}).find("not finite"), std::string::npos);
  // The deviator grows so fast with σ3 that the line through (σ3, (σ1 − σ3)²) meets σ3 = 0
  // below zero: no real σc.
  const std::string e = error_of({10e6, 20e6}, {20e6, 220e6});
  EXPECT_NE(e.find("negative"), std::string::npos) << e;
  EXPECT_NE(e.find("no real sigma_c"), std::string::npos) << e;
}

TEST(HoekBrown, CriterionBeyondTheTensileLimit) {
  EXPECT_DOUBLE_EQ(hoek_brown_sigma1(kSc, kMi, 0.0), kSc);
  const double s3 = -kSc / kMi * 1.5;  // m_i σ3/σc + 1 < 0: the root is taken as 0
  EXPECT_DOUBLE_EQ(hoek_brown_sigma1(kSc, kMi, s3), s3);
}

}  // namespace
