// Unit test of the long-wave speed (analysis/speed_table.h long_wave_speed) on synthetic layer signals.
//
// The branch ω(k) = v0 k (1 − 0.01 (k/k1)²) has ω/k = v0 − c k², so the Richardson combination
// (4 v1 − v2)/3 of the phase velocities at k1 and k2 = 2 k1 is v0 exactly; the signals are noise-free
// sums of standing waves, which the mode fit resolves to round-off (test_dispersion.cpp: 2e-16), hence
// the 1e-9 tolerance. Each mode carries a second line: mode 1 a faster optical-like one (5 ω1), and mode 2
// a leak of mode 1 at ω1 — what a disordered column shows (its standing waves are not eigenmodes) — with
// half the amplitude of the branch. Taking the lowest line at k2, as for a lattice, would give
// v2 = v1/2 and v0 = 184.8 m/s instead of 160; the fit must follow the branch.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/speed_table.h"

using namespace gw::analysis;

TEST_CASE("long-wave speed follows the branch at k2 past a leak of mode 1", "[speed_table]") {
  const std::size_t n_l = 32, n_t = 4000;
  const double dz = 2e-3, L = n_l * dz, k1 = 2 * M_PI / L, v0 = 160.0;
  const auto omega = [&](double k) { return v0 * k * (1 - 0.01 * (k / k1) * (k / k1)); };
  const double w1 = omega(k1), w2 = omega(2 * k1);
  LayerSignals s;
  s.n_t = n_t;
  s.n_l = n_l;
  s.dz = dz;
  s.z0 = 0.5 * dz;
  s.dt = 0.05 / w1;  // 5 ω1 dt = 0.25 rad
  s.values.assign(n_t * n_l, 0.0);
  for (std::size_t i = 0; i < n_t; ++i)
    for (std::size_t l = 0; l < n_l; ++l) {
      const double t = static_cast<double>(i) * s.dt, z = s.z0 + static_cast<double>(l) * dz;
      const double m1 = std::cos(w1 * t) + 0.3 * std::cos(5 * w1 * t + 0.4);
      const double m2 = std::cos(w2 * t + 0.2) + 0.5 * std::cos(w1 * t + 1.0);
      s.values[i * n_l + l] = std::cos(k1 * z) * m1 + std::sin(2 * k1 * z) * m2;
    }
  const LongWaveFit fit = long_wave_speed(s, 2);
  INFO("v1 " << fit.v1 << " (exact " << w1 / k1 << "), v2 " << fit.v2 << " (exact " << w2 / (2 * k1) << "), v0 " << fit.speed);
  CHECK(std::abs(fit.v1 / (w1 / k1) - 1) < 1e-9);
  CHECK(std::abs(fit.v2 / (w2 / (2 * k1)) - 1) < 1e-9);
  CHECK(std::abs(fit.speed / v0 - 1) < 1e-9);
}
