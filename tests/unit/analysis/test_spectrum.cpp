// Unit tests of the spectra: Parseval (exact for the rectangular window, with and without padding),
// a sinusoid's peak frequency and amplitude, and the transfer function of a delayed, scaled copy
// (|H| = scale, phase = -2 pi f tau, attenuation = -ln(scale) / d).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "analysis/spectrum.h"

namespace ga = gw::analysis;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<double> sinusoid(std::size_t n, double dt, double f, double a) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = a * std::sin(2 * kPi * f * i * dt + 0.3);
  return x;
}

std::vector<double> gaussian(std::size_t n, double dt, double c, double w, double a) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = a * std::exp(-(i * dt - c) * (i * dt - c) / (2 * w * w));
  return x;
}
}  // namespace

TEST_CASE("Parseval: total power equals the mean square", "[spectrum]") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (std::size_t n : {1000u, 1001u, 1024u}) {
    std::vector<double> x(n);
    double ms = 0.0;
    for (auto& v : x) v = 3.0 + n01(rng), ms += v * v;
    ms /= static_cast<double>(n);
    for (bool pad : {false, true}) {
      ga::SpectrumOptions o;
      o.pad_to_power_of_two = pad;
      const auto ps = ga::power_spectrum(x, 1e-4, o);
      INFO("n " << n << " pad " << pad << " M " << ps.n_fft);
      // Exact identity; only rounding in ~1e3-term sums remains (1e-12 relative).
      CHECK(ps.total_power() == Approx(ms).epsilon(1e-12));
      CHECK(ps.frequency.back() == Approx((ps.n_fft / 2) / (ps.n_fft * 1e-4)).epsilon(1e-14));
    }
    // Hann: the documented identity sum psd df = sum (w x)^2 / sum w^2.
    ga::SpectrumOptions h;
    h.window = ga::Window::kHann;
    h.n_fft = 3000;
    const auto w = ga::window_weights(ga::Window::kHann, n);
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < n; ++i) num += w[i] * w[i] * x[i] * x[i], den += w[i] * w[i];
    CHECK(ga::power_spectrum(x, 1e-4, h).total_power() == Approx(num / den).epsilon(1e-12));
  }
}

TEST_CASE("a pure sinusoid peaks at its frequency with its amplitude", "[spectrum]") {
  const std::size_t n = 1024;
  const double dt = 1e-5, a = 2.5, df = 1.0 / (n * dt);
  for (auto win : {ga::Window::kRectangular, ga::Window::kHann}) {
    ga::SpectrumOptions o;
    o.window = win;
    // Bin-centred (37 df): the coherent-gain normalization makes the peak read a exactly (to rounding).
    const auto ps = ga::power_spectrum(sinusoid(n, dt, 37 * df, a), dt, o);
    std::size_t k = 0;
    for (std::size_t i = 0; i < ps.psd.size(); ++i)
      if (ps.amplitude[i] > ps.amplitude[k]) k = i;
    CHECK(k == 37);
    CHECK(ps.amplitude[k] == Approx(a).epsilon(1e-10));
    // Power a^2/2: in one bin for the rectangular window, in bins 36..38 for Hann (its 3-bin main lobe).
    const double p = win == ga::Window::kHann ? (ps.psd[36] + ps.psd[37] + ps.psd[38]) * ps.df : ps.psd[37] * ps.df;
    CHECK(p == Approx(a * a / 2).epsilon(1e-10));
  }
  // Off-bin frequency with Hann and 8x zero padding: peak within half a padded bin; amplitude within
  // the Hann scalloping loss at 1/16 of an unpadded bin, (pi/16)^2/6 ~ 0.6 % (tolerance 1 %).
  ga::SpectrumOptions o;
  o.window = ga::Window::kHann;
  o.n_fft = 8 * n;
  const double f = 123.37 * df;
  const auto ps = ga::power_spectrum(sinusoid(n, dt, f, a), dt, o);
  std::size_t k = 0;
  for (std::size_t i = 0; i < ps.psd.size(); ++i)
    if (ps.amplitude[i] > ps.amplitude[k]) k = i;
  CHECK(std::abs(ps.frequency[k] - f) <= 0.5 * ps.df);
  CHECK(ps.amplitude[k] == Approx(a).epsilon(0.01));
}

TEST_CASE("transfer function of a delayed, scaled copy", "[spectrum]") {
  // A Gaussian of sd 20 dt is band-limited to double precision (its spectrum at Nyquist is
  // exp(-2 pi^2 20^2 / 4) ~ 1e-857), and both pulses lie well inside the record, so S1 = 0.5 e^{-2 pi i f tau} S0
  // holds to rounding on the valid band; tolerances 1e-8 allow rounding at |S0| down to 1e-3 of its peak.
  const std::size_t n = 1000;
  const double dt = 1e-6, tau = 123.4 * dt, scale = 0.5, d = 0.02;
  const auto s0 = gaussian(n, dt, 200 * dt, 20 * dt, 1.0), s1 = gaussian(n, dt, 200 * dt + tau, 20 * dt, scale);
  const auto tf = ga::transfer_function(s0, s1, dt);  // rectangular, padded to 1024
  const auto alpha = ga::attenuation(tf, d);
  std::size_t n_valid = 0;
  for (std::size_t k = 0; k < tf.h.size() && tf.valid[k]; ++k, ++n_valid) {
    INFO("f = " << tf.frequency[k]);
    CHECK(std::abs(tf.magnitude[k] - scale) < 1e-8);
    CHECK(std::abs(tf.phase[k] + 2 * kPi * tf.frequency[k] * tau) < 1e-8);
    CHECK(std::abs(alpha[k] - std::log(2.0) / d) < 1e-6);  // 1e-8 / 0.5 / d
  }
  // The valid band reaches where exp(-2 pi^2 w^2 f^2) = 1e-3: f = sqrt(ln 1e3 / 2) / (pi w) = 29.6 kHz,
  // i.e. ~30 bins of 0.977 kHz; the phase there is ~ -23 rad, so the unwrapping was exercised.
  CHECK(n_valid >= 29);
  CHECK(n_valid <= 32);
  CHECK(!tf.valid.back());
  CHECK(std::isnan(alpha.back()));
}

TEST_CASE("spectra from several threads share the plan cache safely", "[spectrum]") {
  // Plans for new lengths (900..907) are created concurrently; each thread's result must equal the one
  // computed serially afterwards with the cached plan (bitwise-equal arithmetic, tolerance 1e-14).
  const auto x = sinusoid(777, 1e-3, 50.0, 1.0);
  std::vector<double> par(16, 0.0);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < par.size(); ++t)
    threads.emplace_back([&, t] { par[t] = ga::power_spectrum(x, 1e-3, {ga::Window::kHann, 900 + t % 8}).total_power(); });
  for (auto& th : threads) th.join();
  for (std::size_t t = 0; t < par.size(); ++t)
    CHECK(par[t] == Approx(ga::power_spectrum(x, 1e-3, {ga::Window::kHann, 900 + t % 8}).total_power()).epsilon(1e-14));
  CHECK_THROWS_AS(ga::power_spectrum(x, 1e-3, {ga::Window::kRectangular, 100}), std::invalid_argument);
}
