#pragma once
/// \file power_law_fit.h
/// Exponent of a power law y = A x^b from samples (x_k, y_k): ordinary least squares of ln y on ln x,
///   b = Σ (u_k − ū)(w_k − w̄) / S_uu,   ln A = w̄ − b ū,   u = ln x, w = ln y, S_uu = Σ (u_k − ū)²,
/// with the standard errors of the slope and intercept from the residual variance s² = RSS / (n − 2),
///   SE(b) = s / √S_uu,   SE(ln A) = s √(1/n + ū²/S_uu)                 (e.g. Draper & Smith 1998, §1.4)
/// which assume independent errors of equal variance in ln y (a relative error of equal size on every y).
/// Used for speeds and moduli against pressure (v ∝ P^{1/6}, C ∝ P^{1/3} for Hertzian packings,
/// analysis/hertz_fcc.h).
#include <cstddef>
#include <vector>

namespace gw::analysis {

/// The fitted power law.
struct PowerLawFit {
  double exponent = 0;          ///< b [1]
  double exponent_error = 0;    ///< SE(b) [1] (NaN with two points: no residual degree of freedom)
  double log_prefactor = 0;     ///< ln A, A in the units of y per unit of x^b
  double log_prefactor_error = 0;  ///< SE(ln A) [1] (NaN with two points)
  double rms_log_residual = 0;  ///< s = √(RSS/(n − 2)), the scatter of ln y about the fit [1] (NaN with two points)
  std::size_t n = 0;            ///< number of samples
};

/// Fits y = A x^b. Throws gw::InputError (key "x" or "y") when the sizes differ, there are fewer than
/// two samples, a sample is not finite or not > 0, or all x are equal.
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace gw::analysis
