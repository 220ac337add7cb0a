// Hoek–Brown fit of intact-rock strengths (host/analysis/hoek_brown.hpp) with Eigen's least squares.
#include "host/analysis/hoek_brown.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gbdvib {
namespace {

std::string mpa(double pa) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g MPa", pa * 1e-6);
  return b;
}

}  // namespace

double hoek_brown_sigma1(double sigma_c, double m_i, double sigma3) {
  return sigma3 + sigma_c * std::sqrt(std::max(0.0, m_i * sigma3 / sigma_c + 1.0));
}

HoekBrownFit fit_hoek_brown(const std::vector<double>& sigma3, const std::vector<double>& sigma1) {
  const std::size_t n = sigma3.size();
  if (sigma1.size() != n)
    throw std::invalid_argument("Hoek-Brown fit: " + std::to_string(n) + " values of sigma3 but " +
                                std::to_string(sigma1.size()) + " of sigma1");
  double scale = 0.0;  // the largest stress: the fit runs in units of it, near 1
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(sigma3[k]) || !std::isfinite(sigma1[k]))
      throw std::invalid_argument("Hoek-Brown fit: pair " + std::to_string(k + 1) + " is not finite");
    if (sigma1[k] < sigma3[k])
      throw std::invalid_argument("Hoek-Brown fit: pair " + std::to_string(k + 1) + " has sigma1 = " +
                                  mpa(sigma1[k]) + " below sigma3 = " + mpa(sigma3[k]) +
                                  " (compression positive; a strength is at least its confinement)");
    scale = std::max({scale, std::abs(sigma3[k]), std::abs(sigma1[k])});
  }
  std::vector<double> distinct = sigma3;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 2)
    throw std::invalid_argument("Hoek-Brown fit: needs at least 2 distinct sigma3 values, got " +
                                std::to_string(distinct.size()) + " (" + std::to_string(n) +
                                " pairs); add runs at other confining pressures");

  // y = (σ1 − σ3)² = a σ3 + b with a = m_i σc, b = σc²; stresses divided by `scale`.
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double s3 = sigma3[k] / scale, d = (sigma1[k] - sigma3[k]) / scale;
    A(k, 0) = s3;
    A(k, 1) = 1.0;
    y(k) = d * d;
  }
  const Eigen::Vector2d ab = A.colPivHouseholderQr().solve(y);
  if (!(ab(1) > 0))
    throw std::invalid_argument("Hoek-Brown fit: the intercept sigma_c^2 of (sigma1 - sigma3)^2 against sigma3 is " +
                                std::string(ab(1) == 0 ? "zero" : "negative") +
                                ", so there is no real sigma_c; the strengths do not follow Hoek-Brown "
                                "(check the runs, or the range of sigma3)");
  HoekBrownFit f;
  const double sc = std::sqrt(ab(1));
  f.sigma_c = sc * scale;
  f.m_i = ab(0) / sc;  // a = m_i σc, both in units of `scale`: m_i is dimensionless

  double mean = 0.0;
  for (double s : sigma1) mean += s;
  mean /= double(n);
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double fit = hoek_brown_sigma1(f.sigma_c, f.m_i, sigma3[k]);
    f.sigma1_fit.push_back(fit);
    f.residuals.push_back(sigma1[k] - fit);
    ss_res += (sigma1[k] - fit) * (sigma1[k] - fit);
    ss_tot += (sigma1[k] - mean) * (sigma1[k] - mean);
  }
  f.rms_residual = std::sqrt(ss_res / double(n));
  f.r2 = ss_tot > 0 ? 1.0 - ss_res / ss_tot : (ss_res == 0 ? 1.0 : 0.0);
  return f;
}

}  // namespace gbdvib
