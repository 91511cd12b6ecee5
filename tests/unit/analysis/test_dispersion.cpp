// Unit tests of the k–ω map, ridge extraction and mode fit (analysis/dispersion.h).
//
// - Plane waves cos(k0 z ∓ ω0 t) with k0 and ω0 on grid points and the rectangular window put all their
//   power in the single bin (±k0, ω0) (exact orthogonality of the discrete Fourier basis): the peak bin
//   holds the mean square A²/2 to 1e-12, the mirror bin (∓k0, ω0) nothing. This fixes the sign
//   convention e^{i(kz − ωt)}: +z travelling waves at k > 0.
// - Parseval: Σ power = Σ (w s)²/(n_l Σ w²) for random signals, any window and padding, to 1e-12
//   (round-off of O(10⁵) terms).
// - Ridge of a synthetic chain dispersion ω = 2√(k/m)|sin(kd/2)| off the frequency grid: the log-parabola
//   refinement of a Hann peak is biased by a few hundredths of a bin (its main lobe is not Gaussian;
//   measured 0.016 bin here, leakage of the other modes included); tolerance 0.1 bin.
// - Mode fit of the same signal (travelling waves both ways, damped, plus an optical branch in every
//   mode): ω(k_n) to 1e-6 relative as asked (noise-free: variable projection converges to round-off,
//   measured 2e-16), damping rate to 1e-6 of ω.
// - Group velocity of the fitted ω(k_n) vs the chain's d√(k/m) cos(kd/2): second-order differences
//   err by (Δk d/2)² /6 inside and twice that at the ends (Taylor remainder with ω''' = −(d/2)² ω'),
//   tolerance 1.5× the end-point bound.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analysis/dispersion.h"
#include "common/errors.h"

using namespace gw::analysis;

namespace {

LayerSignals blank(std::size_t n_t, std::size_t n_l, double dt, double dz) {
  LayerSignals s;
  s.n_t = n_t;
  s.n_l = n_l;
  s.dt = dt;
  s.dz = dz;
  s.z0 = 0.5 * dz;
  s.values.assign(n_t * n_l, 0.0);
  return s;
}

std::size_t index_of(const std::vector<double>& grid, double x) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (std::abs(grid[i] - x) < std::abs(grid[best] - x)) best = i;
  return best;
}

/// The chain of the test header: d = 2 mm, k_n/m = 1e5 / 8.4e-6 (seed's contact on a seed grain).
struct Chain {
  double d = 2e-3, w0 = 2 * std::sqrt(1e5 / 8.37758e-6);
  double omega(double k) const { return w0 * std::abs(std::sin(k * d / 2)); }
  double group(double k) const { return w0 * d / 2 * std::cos(k * d / 2); }
};

/// Waves of the chain in every mode n = 1 .. n_l/2 − 1, both directions, damped by γ_n = ε ω_n, and an
/// optical branch ω_opt(k) = 1.3 w0 (1 + 0.1 cos(kd)) in every mode when `optical`.
LayerSignals chain_signal(const Chain& ch, std::size_t n_t, std::size_t n_l, double eps, bool optical) {
  const double dt = 0.05 * 2 * M_PI / (1.5 * ch.w0);
  LayerSignals s = blank(n_t, n_l, dt, ch.d);
  for (std::size_t n = 1; 2 * n < n_l; ++n) {
    const double k = 2 * M_PI * static_cast<double>(n) / s.period(), w = ch.omega(k);
    const double w_opt = 1.3 * ch.w0 * (1 + 0.1 * std::cos(k * ch.d));
    for (std::size_t i = 0; i < n_t; ++i) {
      const double t = static_cast<double>(i) * dt, env = std::exp(-eps * w * t);
      for (std::size_t l = 0; l < n_l; ++l) {
        const double z = s.z0 + static_cast<double>(l) * s.dz;
        double v = env * (std::cos(k * z - w * t + 0.3 * n) + 0.6 * std::cos(k * z + w * t + 1.1));
        if (optical) v += 0.4 * std::sin(k * z - w_opt * t + 0.7 * n);
        s.values[i * n_l + l] += v / static_cast<double>(n);
      }
    }
  }
  return s;
}

}  // namespace

TEST_CASE("k-omega map: a plane wave lands on its ridge with the right sign", "[dispersion]") {
  const std::size_t n_t = 256, n_l = 16;
  const double dt = 1e-6, dz = 1.4e-3, amp = 2.5;
  for (int dir : {+1, -1}) {
    LayerSignals s = blank(n_t, n_l, dt, dz);
    const double k0 = 2 * M_PI * 3 / s.period(), w0 = 2 * M_PI * 20 / (n_t * dt);
    for (std::size_t i = 0; i < n_t; ++i)
      for (std::size_t l = 0; l < n_l; ++l)
        s.values[i * n_l + l] = amp * std::cos(k0 * (s.z0 + l * dz) - dir * w0 * i * dt);
    KwMapOptions opt;
    opt.window = Window::kRectangular;
    const KwMap map = kw_map(s, opt);
    const std::size_t iw = index_of(map.omega, w0), ik = index_of(map.k, dir * k0), im = index_of(map.k, -dir * k0);
    REQUIRE(map.k[ik] == Approx(dir * k0).epsilon(1e-12));
    REQUIRE(map.omega[iw] == Approx(w0).epsilon(1e-12));
    INFO("direction " << dir << ": peak " << map.at(ik, iw) << ", mirror " << map.at(im, iw));
    CHECK(map.at(ik, iw) == Approx(amp * amp / 2).epsilon(1e-12));
    CHECK(map.at(im, iw) < 1e-20 * amp * amp);
    CHECK(map.total_power() == Approx(amp * amp / 2).epsilon(1e-12));
  }
}

TEST_CASE("k-omega map: Parseval", "[dispersion]") {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  LayerSignals s = blank(301, 12, 2e-7, 1e-3);
  for (double& v : s.values) v = 3.0 + g(rng);
  for (Window win : {Window::kRectangular, Window::kHann}) {
    for (std::size_t n_fft : {std::size_t{0}, std::size_t{1024}}) {
      KwMapOptions opt;
      opt.window = win;
      opt.n_fft = n_fft;
      opt.remove_mean = false;
      const std::vector<double> w = window_weights(win, s.n_t);
      double sum = 0, w2 = 0;
      for (std::size_t i = 0; i < s.n_t; ++i) {
        w2 += w[i] * w[i];
        for (std::size_t l = 0; l < s.n_l; ++l) sum += std::pow(w[i] * s.at(i, l), 2);
      }
      const double expected = sum / (static_cast<double>(s.n_l) * w2);
      CHECK(kw_map(s, opt).total_power() == Approx(expected).epsilon(1e-12));
    }
  }
}

TEST_CASE("k-omega ridge follows a dispersive branch", "[dispersion]") {
  const Chain ch;
  const LayerSignals s = chain_signal(ch, 2048, 32, 0.0, false);
  const KwMap map = kw_map(s);
  RidgeOptions opt;
  opt.k_min = 0.5 * map.dk;
  opt.guide = [&](double k) { return ch.omega(k); };
  const std::vector<RidgePoint> ridge = extract_ridge(map, opt);
  REQUIRE(ridge.size() == 15);  // n = 1 .. 15 (k_max = π/d excluded: the Nyquist column is at −π/d)
  for (const RidgePoint& p : ridge) {
    INFO("k " << p.k << ": ridge " << p.omega << ", chain " << ch.omega(p.k) << ", bin " << map.domega);
    CHECK(std::abs(p.omega - ch.omega(p.k)) < 0.1 * map.domega);
  }
}

TEST_CASE("mode fit recovers the chain dispersion to 1e-6", "[dispersion]") {
  const Chain ch;
  const std::size_t n_l = 32;
  for (bool optical : {false, true}) {
    const double eps = 2e-3;
    const LayerSignals s = chain_signal(ch, 2000, n_l, eps, optical);
    std::vector<int> modes;
    for (int n = 1; 2 * n < static_cast<int>(n_l); ++n) modes.push_back(n);
    SinusoidFitOptions opt;
    opt.n_components = optical ? 3 : 1;  // asks for one more than present: the threshold must reject it
    const std::vector<ModeFit> fits = fit_modes(s, modes, opt);
    std::vector<double> k, omega;
    for (const ModeFit& mf : fits) {
      const double w = ch.omega(mf.k);
      REQUIRE(mf.fit.omega.size() == (optical ? 2u : 1u));
      INFO("optical " << optical << ", n " << mf.n << ": fit " << mf.fit.omega[0] << ", chain " << w
                      << ", residual " << mf.fit.relative_residual);
      CHECK(std::abs(mf.fit.omega[0] / w - 1) < 1e-6);
      CHECK(std::abs(mf.fit.gamma[0] - eps * w) < 1e-6 * w);
      if (optical) {
        const double w_opt = 1.3 * ch.w0 * (1 + 0.1 * std::cos(mf.k * ch.d));
        CHECK(std::abs(mf.fit.omega[1] / w_opt - 1) < 1e-6);
        CHECK(std::abs(mf.fit.gamma[1]) < 1e-6 * w_opt);
      }
      k.push_back(mf.k);
      omega.push_back(mf.fit.omega[0]);
    }
    const std::vector<double> vg = group_velocity(k, omega), vp = phase_velocity(k, omega);
    const double h = k[1] - k[0], bound = 2 * std::pow(h * ch.d / 2, 2) / 6;
    for (std::size_t i = 0; i < k.size(); ++i) {
      INFO("k " << k[i] << ": group " << vg[i] << ", exact " << ch.group(k[i]));
      CHECK(std::abs(vg[i] - ch.group(k[i])) < 1.5 * bound * ch.w0 * ch.d / 2);
      CHECK(vp[i] == Approx(ch.omega(k[i]) / k[i]).epsilon(1e-6));
    }
  }
}

TEST_CASE("dispersion: bad input", "[dispersion]") {
  LayerSignals s = blank(100, 8, 1e-6, 1e-3);
  CHECK_THROWS_AS(fit_modes(s, {5}, {}), gw::InputError);
  s.values.pop_back();
  CHECK_THROWS_AS(kw_map(s), gw::InputError);
  CHECK_THROWS_AS(group_velocity({1.0, 1.0}, {0.0, 1.0}), gw::InputError);
}
