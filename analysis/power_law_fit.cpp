#include "analysis/power_law_fit.h"

#include <cmath>
#include <limits>
#include <string>

#include "common/errors.h"

namespace gw::analysis {

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw InputError("", "y", "power-law fit: " + std::to_string(x.size()) + " x but " + std::to_string(y.size()) + " y");
  if (x.size() < 2) throw InputError("", "x", "power-law fit: needs at least 2 samples");
  const std::size_t n = x.size();
  std::vector<double> u(n), w(n);
  double u_mean = 0, w_mean = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(x[k] > 0) || !std::isfinite(x[k]))
      throw InputError("", "x", "power-law fit: sample " + std::to_string(k) + " is not finite and > 0");
    if (!(y[k] > 0) || !std::isfinite(y[k]))
      throw InputError("", "y", "power-law fit: sample " + std::to_string(k) + " is not finite and > 0");
    u[k] = std::log(x[k]);
    w[k] = std::log(y[k]);
    u_mean += u[k] / static_cast<double>(n);
    w_mean += w[k] / static_cast<double>(n);
  }
  double s_uu = 0, s_uw = 0;
  for (std::size_t k = 0; k < n; ++k) {
    s_uu += (u[k] - u_mean) * (u[k] - u_mean);
    s_uw += (u[k] - u_mean) * (w[k] - w_mean);
  }
  if (!(s_uu > 0)) throw InputError("", "x", "power-law fit: all x are equal");
  PowerLawFit f;
  f.n = n;
  f.exponent = s_uw / s_uu;                      // b = S_uw / S_uu
  f.log_prefactor = w_mean - f.exponent * u_mean;  // ln A = w̄ − b ū
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (n < 3) {
    f.exponent_error = f.log_prefactor_error = f.rms_log_residual = nan;
    return f;
  }
  double rss = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = w[k] - f.log_prefactor - f.exponent * u[k];
    rss += r * r;
  }
  const double s = std::sqrt(rss / static_cast<double>(n - 2));  // s² = RSS/(n − 2)
  f.rms_log_residual = s;
  f.exponent_error = s / std::sqrt(s_uu);                                                // SE(b)
  f.log_prefactor_error = s * std::sqrt(1.0 / static_cast<double>(n) + u_mean * u_mean / s_uu);  // SE(ln A)
  return f;
}

}  // namespace gw::analysis
