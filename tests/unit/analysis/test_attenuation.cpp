// Unit tests of the windowed attenuation estimator (analysis/attenuation.h) on signals propagated
// exactly: a tone burst at z = 0 is carried to each receiver by the damped layer chain's transfer
// function in the frequency domain (H(f) = exp(i conj(k) z) in FFTW's sign convention, a delay of z / v_p
// and a decay exp(-alpha z)), on a record long enough (2^14 samples) for the dispersed, attenuated burst
// to stay inside it and inside every window. The estimator must then return the chain's own alpha, v_p and
// v_g at the burst's frequencies: the only errors are the window's cut of the burst's dispersed tail (its
// components near the zone edge, v_g -> 0, still arrive after the window; measured: |H| off by <= 8e-7,
// v_p by <= 3e-8) and the group delay's central difference (df = 1e-3 f: 1e-7 relative). Tolerances:
// |H| to 2e-6 (alpha to 2e-6 / z [Np/m]), v_p to 1e-7, v_g to 1e-5 relative.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <vector>

#include "analysis/attenuation.h"
#include "analysis/damped_waves.h"
#include "analysis/spectrum.h"
#include "common/errors.h"
#include "common/pulse.h"

using namespace gw::analysis;

namespace {

/// The seed's chain along z (K = 2 (k_n + k_t), G = 2 gamma_n, h = sqrt(2) a, m of a 1 mm sphere).
LayerChain seed_chain(double gamma_n) {
  LayerChain c;
  c.mass = 2000.0 * 4.0 / 3.0 * M_PI * 1e-9;
  c.stiffness = 2 * (1e5 + 2e4);
  c.damping = 2 * gamma_n;
  c.spacing = std::sqrt(2.0) * 1e-3;
  return c;
}

/// x(t) carried over distance z by the chain: inverse real DFT of X_k exp(i conj(k(w_k)) z).
std::vector<double> propagate(const std::vector<double>& x, double dt, const LayerChain& c, double z) {
  const std::size_t n = x.size();
  const std::vector<std::complex<double>> X = real_fft(x, n);
  std::vector<std::complex<double>> Y(X.size());
  for (std::size_t k = 1; k < X.size(); ++k) {
    const double w = 2 * M_PI * static_cast<double>(k) / (static_cast<double>(n) * dt);
    const DampedWave dw = chain_wave(c, w);
    // Above the zone edge (undamped) the wave is evanescent; the burst has no energy there (< 1e-12).
    Y[k] = X[k] * std::exp(std::complex<double>(-dw.alpha * z, -dw.wavenumber * z));
  }
  Y[0] = X[0];
  return inverse_real_fft(Y, n);
}

}  // namespace

TEST_CASE("attenuation of a tone burst through the damped chain is the chain's own", "[unit][analysis][attenuation]") {
  for (double gamma_n : {0.0, 0.04}) {
    const LayerChain c = seed_chain(gamma_n);
    const double dt = 1.6e-6, f0 = 2e4;
    const gw::Pulse burst(gw::Pulse::Shape::kToneBurst, 1.0, 5.0 / f0, 2e-5, 5);
    std::vector<double> x(1u << 14);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = burst.value(static_cast<double>(i) * dt);
    const std::vector<double> distance{0.0, 0.02, 0.05};
    std::vector<std::vector<double>> s;
    for (double z : distance) s.push_back(propagate(x, dt, c, 0.03 + z));
    ReceiverRow row;
    for (const auto& v : s) row.series.push_back(&v);
    row.distance = distance;
    row.dt = dt;
    row.reference_speed = c.long_wave_speed();
    // The burst leaves z = 0 at 2e-5 s, reaches the first receiver 1.5e-4 s later; the window starts 1e-4 s
    // before that. It lasts 2.5e-4 s, plus at most 4e-5 s of lag at the far receiver (v_g >= 0.9 c below
    // 2.4e4 Hz + the lobe), so a 1e-3 s window whose 5e-5 s tapers (taper 0.1) see only zeros holds it.
    row.window_start = 0.03 / row.reference_speed - 1e-4;
    row.window_length = 1e-3;
    INFO("gamma_n = " << gamma_n);
    for (double f : {1.6e4, 2e4, 2.4e4}) {
      const AttenuationPoint p = attenuation_between(row, {f}).front();
      const DampedWave w = chain_wave(c, 2 * M_PI * f);
      INFO("f = " << f << ": alpha " << p.alpha << " vs " << w.alpha);
      CHECK(std::abs(p.alpha - w.alpha) < 2e-6 / 0.05);
      CHECK(p.phase_velocity == Approx(w.phase_velocity).epsilon(1e-7));
      CHECK(p.group_velocity == Approx(w.group_velocity).epsilon(1e-5));
    }
    if (gamma_n == 0.0) CHECK(attenuation_between(row, {f0}).front().magnitude == Approx(1.0).epsilon(2e-6));
  }
}

TEST_CASE("a window cut short shows an attenuation that is not there", "[unit][analysis][attenuation]") {
  // The same lossless burst with a window ending mid-burst at the far receiver: |H| < 1. This is why the
  // caller must end the windows after the whole direct wave (the estimator cannot tell).
  const LayerChain c = seed_chain(0.0);
  const double dt = 1.6e-6, f0 = 2e4;
  const gw::Pulse burst(gw::Pulse::Shape::kToneBurst, 1.0, 5.0 / f0, 2e-5, 5);
  std::vector<double> x(1u << 13);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = burst.value(static_cast<double>(i) * dt);
  const std::vector<double> s0 = propagate(x, dt, c, 0.0), s1 = propagate(x, dt, c, 0.05);
  ReceiverRow row;
  row.series = {&s0, &s1};
  row.distance = {0.0, 0.05};
  row.dt = dt;
  row.reference_speed = c.long_wave_speed();
  row.window_length = 1.5e-4;  // 60 % of the burst's 2.5e-4 s
  CHECK(attenuation_between(row, {f0}).front().magnitude < 0.9);
  row.window_start = 1.0;  // beyond the record
  CHECK_THROWS_AS(attenuation_between(row, {f0}), std::invalid_argument);
}
