// Unit tests of the band-limiting low-pass (analysis/band_limit.h) and the inverse real FFT it uses.
// Tolerances: round-off for the FFT pair; the filter leaves in-band content unchanged to the out-of-band
// leakage each case states.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <vector>

#include "analysis/band_limit.h"
#include "analysis/spectrum.h"

namespace an = gw::analysis;

TEST_CASE("inverse_real_fft undoes real_fft", "[unit][spectrum]") {
  std::vector<double> x(100);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.3 * double(i)) + 0.01 * double(i % 7);
  const std::vector<double> y = an::inverse_real_fft(an::real_fft(x, 128), 128);
  REQUIRE(y.size() == 128);
  for (std::size_t i = 0; i < 128; ++i) CHECK(y[i] == Approx(i < x.size() ? x[i] : 0.0).margin(1e-12));  // round-off
  CHECK_THROWS_AS(an::inverse_real_fft(std::vector<std::complex<double>>(10), 128), std::invalid_argument);
}

TEST_CASE("low_pass: zero phase, passes the band, removes what lies above it", "[unit][band]") {
  const double dt = 1e-6;
  const an::Band band{20e3, 40e3, ""};
  CHECK(an::band_gain(band, 10e3) == 1.0);
  CHECK(an::band_gain(band, 30e3) == Approx(0.5));
  CHECK(an::band_gain(band, 50e3) == 0.0);
  const std::size_t lead = an::band_lead_samples(band, dt);
  CHECK(lead == 200);  // 4 / (Δ dt)
  // A Gaussian of sd 40 µs (its spectrum e^{-(2 pi f sd)^2/2} is 1e-9 of its peak at 20 kHz) plus a
  // 100 kHz tone: the pulse comes through unchanged and in place, the tone goes.
  std::vector<double> x(2000), pulse(2000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = double(i) * dt;
    pulse[i] = std::exp(-0.5 * std::pow((t - 8e-4) / 4e-5, 2));
    x[i] = pulse[i] + 0.3 * std::sin(2 * M_PI * 1e5 * t);
  }
  const std::vector<double> y = an::low_pass(x, dt, band);
  REQUIRE(y.size() == lead + x.size());
  double err = 0;
  std::size_t at = 0;
  for (std::size_t i = 200; i < 1800; ++i) {
    err = std::max(err, std::abs(y[lead + i] - pulse[i]));
    if (y[lead + i] > y[lead + at]) at = i;
  }
  // Away from the record's ends (where the tone is cut: a kink at either end leaks into the band, decaying
  // as the filter's t^-3 tail) the pulse is what remains, to the tone's leakage at 0.2 ms from the ends
  // (≈ 0.3 × (Δ t)^-3 ≈ 5e-5) and the pulse's own spectrum above 20 kHz (3e-6).
  CHECK(err < 1e-3);
  CHECK(at == 800);  // zero phase: the peak stays on its sample
  CHECK_THROWS_AS(an::low_pass({}, dt, band), std::invalid_argument);
  CHECK_THROWS_AS(an::low_pass(x, dt, an::Band{40e3, 20e3, ""}), std::invalid_argument);
}

TEST_CASE("band_limited: the lead keeps a pulse at the record start whole, the receiver follows the sender sign",
          "[unit][band]") {
  // A source pulse at t = 20 µs at the sender (negative) and, 100 µs later, at the receiver the pulse's
  // two edges: a positive lobe and a negative one of equal size, 20 µs apart (a box passing a plane in a
  // continuum).
  const double dt = 1e-6, w = 3e-6;
  const auto g = [w](double t) { return std::exp(-0.5 * t * t / (w * w)); };
  an::ProbePair p;
  p.sampling = {0.0, dt};
  p.position0 = 0.0, p.position1 = 0.02;
  for (int i = 0; i < 400; ++i) {
    const double t = i * dt;
    p.s0.push_back(-g(t - 20e-6));
    p.s1.push_back(0.5 * g(t - 120e-6) - 0.5 * g(t - 140e-6) + 1e-6 * g(t - 120e-6) * g(t - 120e-6));  // the + lobe a hair larger
  }
  const an::Band band{150e3, 300e3, ""};
  const an::ProbePair b = an::band_limited(p, band);
  CHECK(b.sender_sign);
  CHECK(b.source_time == 0.0);
  CHECK(b.sampling.t0 == Approx(-double(an::band_lead_samples(band, dt)) * dt));
  bool timed = false;
  for (const an::SpeedResult& r : an::probe_wave_speeds(b))
    if (r.tof.method == an::TofMethod::kPeak) {
      REQUIRE(r.ok);
      // The sender's negative peak at 20 µs, the receiver's negative lobe at 140 µs (not the larger |s|
      // of the positive one): zero phase leaves a symmetric pulse's centre in place, the lobes' overlap
      // moves the negative one by (20 µs / w²) g(20 µs) / (1 / w²) = 5e-15 s, and each peak lies on a
      // sample, where the parabola through it and its neighbours has no offset.
      CHECK(r.tof.time0 == Approx(20e-6).margin(1e-7));
      CHECK(r.tof.time1 == Approx(140e-6).margin(1e-7));
      timed = true;
    }
  CHECK(timed);
}
