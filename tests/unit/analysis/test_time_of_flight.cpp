// Unit tests of the time-of-flight estimators on synthetic Gaussian pulses with a known delay:
// clean signals (issue 3 demands <= 1e-3 relative error), white noise (the reported uncertainty must
// match the observed scatter), and a dispersed (broadened) later pulse (each method as documented).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "analysis/time_of_flight.h"

namespace ga = gw::analysis;

namespace {
const ga::Sampling kSampling{-2e-5, 1e-6};  // t0 [s], dt [s]
constexpr std::size_t kN = 2000;
constexpr double kCentre0 = 4.003e-4;  // [s], off the sample grid
constexpr double kDelay = 7.3137e-4;   // [s] = 731.37 samples
constexpr double kWidth = 12e-6;       // Gaussian sigma [s] = 12 samples
constexpr double kBaseline = 5.0;      // a static level (like P0 on a wall) that must be removed

/// baseline + a exp(-(t - c)^2 / (2 w^2)) sampled on kSampling, plus white noise of sd `noise`.
std::vector<double> gaussian(double c, double w, double a, double noise = 0.0, std::mt19937_64* rng = nullptr) {
  std::vector<double> s(kN);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (std::size_t i = 0; i < kN; ++i) {
    const double t = kSampling.t0 + i * kSampling.dt;
    s[i] = kBaseline + a * std::exp(-(t - c) * (t - c) / (2 * w * w)) + (rng ? noise * n01(*rng) : 0.0);
  }
  return s;
}

ga::TofOptions options(ga::TofMethod m) {
  ga::TofOptions o;
  o.method = m;
  o.polarity = ga::Polarity::kPositive;
  o.threshold_fraction = 0.2;
  return o;
}
const ga::TofMethod kMethods[] = {ga::TofMethod::kPeak, ga::TofMethod::kThreshold, ga::TofMethod::kCrossCorrelation};
}  // namespace

TEST_CASE("clean pulses: every method recovers the delay within 1e-3 and within its uncertainty", "[tof]") {
  const auto s0 = gaussian(kCentre0, kWidth, 1.0), s1 = gaussian(kCentre0 + kDelay, kWidth, 0.6);
  for (auto m : kMethods) {
    const auto r = ga::time_of_flight(s0, s1, kSampling, 0.01, 0.04, options(m));
    const double err = std::abs(r.delay - kDelay);
    INFO(ga::method_name(m) << ": delay error " << err << " s, reported " << r.delay_uncertainty << " s");
    CHECK(err / kDelay < 1e-3);  // the requirement
    // The reported uncertainty (a leading-order bias bound on clean data) must cover the true error;
    // a floor of 1e-6 samples absorbs the next Taylor order, which the bound does not include.
    CHECK(err <= 1.5 * r.delay_uncertainty + 1e-12);
    CHECK(r.speed == Approx(0.03 / r.delay).epsilon(1e-14));
    CHECK(r.level0.baseline == Approx(kBaseline).epsilon(1e-9));  // pre-arrival part is flat
    CHECK(r.level0.noise < 1e-9);
  }
  // The peak times themselves (not only their difference) are right to 1e-3 samples: 3-point parabolic
  // bias for a Gaussian of 12 samples is <= 0.048 / 12^2 = 3.3e-4 samples.
  const auto r = ga::time_of_flight(s0, s1, kSampling, 0.01, 0.04, options(ga::TofMethod::kPeak));
  CHECK(std::abs(r.time0 - kCentre0) < 1e-3 * kSampling.dt);
  CHECK(std::abs(r.time1 - (kCentre0 + kDelay)) < 1e-3 * kSampling.dt);
}

TEST_CASE("noisy pulses: the reported uncertainty matches the observed scatter", "[tof]") {
  // 200 seeded realisations with noise sd 0.2 % of the sender's peak. The sample sd of 200 draws is
  // within +-10 % (2 sd) of the true one, so a ratio observed/reported outside [0.75, 1.33] means the
  // uncertainty model is wrong, not bad luck; the mean error must be below 4 sd / sqrt(200) (no bias).
  std::mt19937_64 rng(20240611);
  for (auto m : kMethods) {
    double sum = 0.0, sum2 = 0.0, reported = 0.0;
    const int n_real = 200;
    for (int k = 0; k < n_real; ++k) {
      const auto s0 = gaussian(kCentre0, kWidth, 1.0, 0.002, &rng);
      const auto s1 = gaussian(kCentre0 + kDelay, kWidth, 0.6, 0.002, &rng);
      const auto r = ga::time_of_flight(s0, s1, kSampling, 0.0, 0.03, options(m));
      const double e = r.delay - kDelay;
      sum += e, sum2 += e * e, reported += r.delay_uncertainty;
    }
    const double mean = sum / n_real, sd = std::sqrt(sum2 / n_real - mean * mean);
    reported /= n_real;
    INFO(ga::method_name(m) << ": observed sd " << sd / kSampling.dt << " samples, reported "
                            << reported / kSampling.dt << " samples, mean error " << mean / kSampling.dt);
    CHECK(sd / reported > 0.75);
    CHECK(sd / reported < 1.33);
    CHECK(std::abs(mean) < 4.0 * sd / std::sqrt(n_real));
  }
}

TEST_CASE("dispersed pulse: peak and cross-correlation follow the centre, threshold arrives early", "[tof]") {
  // The later pulse is twice as wide with the same area (a diffusive broadening). For Gaussians the
  // peak stays at the centre and the cross-correlation of widths w0, w1 is a Gaussian centred at the
  // delay, so both give kDelay; the threshold crossing at fraction f sits w sqrt(2 ln(1/f)) before
  // each centre, so the threshold delay is kDelay - (w1 - w0) sqrt(2 ln(1/f)) (documented behaviour).
  const double w1 = 2 * kWidth;
  const auto s0 = gaussian(kCentre0, kWidth, 1.0), s1 = gaussian(kCentre0 + kDelay, w1, 0.5);
  const auto peak = ga::time_of_flight(s0, s1, kSampling, 0.0, 0.03, options(ga::TofMethod::kPeak));
  const auto xc = ga::time_of_flight(s0, s1, kSampling, 0.0, 0.03, options(ga::TofMethod::kCrossCorrelation));
  const auto thr = ga::time_of_flight(s0, s1, kSampling, 0.0, 0.03, options(ga::TofMethod::kThreshold));
  CHECK(std::abs(peak.delay - kDelay) / kDelay < 1e-3);
  CHECK(std::abs(xc.delay - kDelay) / kDelay < 1e-3);
  const double expected = kDelay - (w1 - kWidth) * std::sqrt(2 * std::log(1 / 0.2));
  CHECK(std::abs(thr.delay - expected) / kDelay < 1e-3);
  CHECK(thr.speed > 1.03 * peak.speed);  // the early front overestimates the speed by ~ 3.5 % here
}

TEST_CASE("time-of-flight options: polarity, windows, lag range and errors", "[tof]") {
  // A negative pulse followed by a larger positive reflection: the window and polarity pick the first.
  auto s0 = gaussian(kCentre0, kWidth, -1.0), s1 = gaussian(kCentre0 + kDelay, kWidth, -0.6);
  const auto refl = gaussian(kCentre0 + 1.2e-3, kWidth, 3.0);
  for (std::size_t i = 0; i < kN; ++i) s0[i] += refl[i] - kBaseline;
  ga::TofOptions o = options(ga::TofMethod::kPeak);
  o.polarity = ga::Polarity::kNegative;
  CHECK(ga::time_of_flight(s0, s1, kSampling, 0, 1, o).delay == Approx(kDelay).epsilon(1e-4));
  o.polarity = ga::Polarity::kAbsolute;  // |s| now sees the reflection in s0 (after s1's peak) ...
  CHECK_THROWS_WITH(ga::time_of_flight(s0, s1, kSampling, 0, 1, o), Catch::Contains("not positive"));
  o.window0 = {0.0, 8e-4};  // ... unless it is windowed out
  CHECK(ga::time_of_flight(s0, s1, kSampling, 0, 1, o).delay == Approx(kDelay).epsilon(1e-4));
  // Peak on the window edge and non-positive delays are errors, not silent numbers.
  o.window0 = {0.0, 3.9e-4};
  CHECK_THROWS_AS(ga::time_of_flight(s0, s1, kSampling, 0, 1, o), std::runtime_error);
  CHECK_THROWS_AS(ga::wave_speed(1.0, 0.0, 0.0), std::runtime_error);
  ga::TofOptions x = options(ga::TofMethod::kCrossCorrelation);
  x.max_delay = 5e-4;  // the true lag is outside the searched range: maximum on the range end
  CHECK_THROWS_AS(ga::time_of_flight(gaussian(kCentre0, kWidth, 1), gaussian(kCentre0 + kDelay, kWidth, 1),
                                     kSampling, 0, 1, x),
                  std::runtime_error);
  CHECK_THROWS_AS(ga::time_of_flight(std::vector<double>(10), std::vector<double>(11), kSampling, 0, 1, o),
                  std::invalid_argument);
}

TEST_CASE("wave speed propagates the uncertainties to first order", "[tof]") {
  // v = d / tau; sigma_v = sqrt((sigma_d / tau)^2 + (d sigma_tau / tau^2)^2), exact arithmetic here.
  const auto v = ga::wave_speed(0.03, 1.5e-4, 3e-6, 4e-4);
  CHECK(v.speed == Approx(200.0).epsilon(1e-14));
  CHECK(v.uncertainty == Approx(200.0 * std::hypot(0.02, 4e-4 / 0.03)).epsilon(1e-12));
}
