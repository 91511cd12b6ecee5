// The log–log least-squares exponent fit (analysis/power_law_fit.h).
//
// - Exact power laws: ln y is linear in ln x, so b and ln A come out to round-off: |ln y| ≲ 20 with
//   ε ≈ 1e-16 over a spread of ln x of 7, 1e-13 absolute; the residual scatter is round-off too (SE < 1e-13).
// - Noisy power law, y = A x^b e^{ξ}, ξ ~ N(0, σ²), σ = 0.02, n = 30 log-spaced x over 1e3 … 1e6: over 500
//   seeds the spread of b̂ is σ/√S_uu (checked to 10 %: the sample standard deviation of 500 draws has a
//   relative error 1/√1000 ≈ 3 %), and b lies within ±SE(b) for the t-distribution's share P(|t₂₈| ≤ 1) =
//   0.674 of the seeds (checked to ±0.08, four binomial standard deviations of 0.021).
// - The Hertzian FCC speeds of analysis/hertz_fcc.h from 1 kPa to 1 MPa: the fitted exponent lies between
//   the local exponents d ln v/d ln P at the two ends (the local exponent is monotonic), near 1/6.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analysis/hertz_fcc.h"
#include "analysis/power_law_fit.h"
#include "common/errors.h"

using namespace gw::analysis;

namespace {

std::vector<double> log_spaced(double lo, double hi, int n) {
  std::vector<double> x;
  for (int k = 0; k < n; ++k) x.push_back(lo * std::pow(hi / lo, static_cast<double>(k) / (n - 1)));
  return x;
}

}  // namespace

TEST_CASE("power-law fit: exact power laws", "[power_law_fit]") {
  for (const auto& [a, b] : {std::pair<double, double>{2.5, 1.0 / 6.0}, {1e-3, -1.5}, {7e8, 1.0 / 3.0}}) {
    const std::vector<double> x = log_spaced(1e3, 1e6, 7);
    std::vector<double> y;
    for (double v : x) y.push_back(a * std::pow(v, b));
    const PowerLawFit f = fit_power_law(x, y);
    INFO("A = " << a << ", b = " << b);
    CHECK(std::abs(f.exponent - b) < 1e-13);
    CHECK(std::abs(f.log_prefactor - std::log(a)) < 1e-11);  // ln A = w̄ − b ū: ū ≈ 10 amplifies b's round-off
    CHECK(f.exponent_error < 1e-13);
    CHECK(f.n == 7);
  }
  const PowerLawFit two = fit_power_law({1.0, 8.0}, {3.0, 6.0});  // y = 3 x^{1/3}
  CHECK(two.exponent == Approx(1.0 / 3.0).epsilon(1e-14));
  CHECK(std::isnan(two.exponent_error));
}

TEST_CASE("power-law fit: a noisy power law, the spread of the exponent and its standard error", "[power_law_fit]") {
  const double a = 300, b = 1.0 / 6.0, sigma = 0.02;
  const std::vector<double> x = log_spaced(1e3, 1e6, 30);
  double u_mean = 0, s_uu = 0;
  for (double v : x) u_mean += std::log(v) / 30;
  for (double v : x) s_uu += (std::log(v) - u_mean) * (std::log(v) - u_mean);
  const int n_seeds = 500;
  int covered = 0;
  double sum = 0, sum2 = 0;
  for (int seed = 0; seed < n_seeds; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) + 1);
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<double> y;
    for (double v : x) y.push_back(a * std::pow(v, b) * std::exp(noise(rng)));
    const PowerLawFit f = fit_power_law(x, y);
    if (std::abs(f.exponent - b) <= f.exponent_error) ++covered;
    sum += f.exponent;
    sum2 += f.exponent * f.exponent;
    if (seed == 0) CHECK(std::abs(f.exponent - b) < 4 * f.exponent_error);
  }
  const double mean = sum / n_seeds, sd = std::sqrt((sum2 - n_seeds * mean * mean) / (n_seeds - 1));
  const double expected_sd = sigma / std::sqrt(s_uu);
  INFO("b mean " << mean << ", sd " << sd << " (expected " << expected_sd << "), covered " << covered << "/" << n_seeds);
  CHECK(std::abs(sd / expected_sd - 1) < 0.1);
  CHECK(std::abs(mean - b) < 4 * expected_sd / std::sqrt(n_seeds));  // unbiased
  CHECK(std::abs(static_cast<double>(covered) / n_seeds - 0.674) < 0.08);
}

TEST_CASE("power-law fit: the Hertzian FCC speeds against pressure", "[power_law_fit]") {
  ElasticGrain glass;
  glass.youngs_modulus = 70e9;
  glass.poisson_ratio = 0.2;
  const std::vector<double> p = log_spaced(1e3, 1e6, 7);
  std::vector<double> v;
  for (double x : p) v.push_back(hertz_fcc(glass, 2500, 1e-4, x).z_prestress.s);
  const PowerLawFit f = fit_power_law(p, v);
  const double lo = pressure_exponents(glass, 2500, 1e-4, 1e6)[3], hi = pressure_exponents(glass, 2500, 1e-4, 1e3)[3];
  INFO("fitted " << f.exponent << " ± " << f.exponent_error << ", local exponents " << lo << " … " << hi);
  CHECK(f.exponent > lo);
  CHECK(f.exponent < hi);
}

TEST_CASE("power-law fit: bad input", "[power_law_fit]") {
  CHECK_THROWS_AS(fit_power_law({1, 2}, {1}), gw::InputError);
  CHECK_THROWS_AS(fit_power_law({1}, {1}), gw::InputError);
  CHECK_THROWS_AS(fit_power_law({1, 0}, {1, 2}), gw::InputError);
  CHECK_THROWS_AS(fit_power_law({1, 2}, {1, -2}), gw::InputError);
  CHECK_THROWS_AS(fit_power_law({2, 2, 2}, {1, 2, 3}), gw::InputError);
  CHECK_THROWS_AS(fit_power_law({1, 2}, {1, std::nan("")}), gw::InputError);
}
