// The Hoek–Brown criterion of intact rock, σ1 = σ3 + σc·sqrt(m_i σ3/σc + 1), fitted to
// (σ3, σ1) strength pairs by linear least squares (a confined-compression study's result).
#pragma once
#include <vector>

namespace gbdvib {

struct HoekBrownFit {
  double sigma_c = 0;              // σc, the uniaxial compressive strength (Pa)
  double m_i = 0;                  // m_i, the intact-rock constant
  std::vector<double> sigma1_fit;  // σ1 of the fitted criterion at each σ3 (Pa)
  std::vector<double> residuals;   // σ1 measured − σ1 fitted, per pair (Pa)
  double rms_residual = 0;         // Pa
  double r2 = 0;                   // coefficient of determination of σ1 (1: exact)
};

// Fits (σ1 − σ3)² = m_i σc σ3 + σc², linear in (m_i σc, σc²), to the pairs (Pa, compression
// positive), then reports the residuals in σ1 itself. Throws std::invalid_argument with the
// reason: sizes differ, a value is not finite, σ1 < σ3 for a pair, fewer than 2 distinct σ3,
// or a fit whose intercept σc² is not positive (no real σc).
HoekBrownFit fit_hoek_brown(const std::vector<double>& sigma3, const std::vector<double>& sigma1);

// σ1 of the criterion at σ3 (Pa); where m_i σ3/σc + 1 < 0 (beyond the tensile strength) the
// root is taken as 0, so σ1 = σ3 there.
double hoek_brown_sigma1(double sigma_c, double m_i, double sigma3);

}  // namespace gbdvib
