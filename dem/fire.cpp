#include "dem/fire.h"

#include <algorithm>
#include <cmath>

namespace gw::dem {
namespace {

/// Σ f·v, Σ v², Σ f² over the n spheres' Vec3 (as 3n doubles), in four interleaved partial sums:
/// independent chains, so that the loop is not bound by the latency of one running sum.
void power_and_norms(const Vec3* f, const Vec3* v, std::size_t n, double& power, double& v2, double& f2) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are read as flat doubles");
  const double* a = &f[0].x;
  const double* b = &v[0].x;
  const std::size_t m = 3 * n;
  double fv[4] = {0, 0, 0, 0}, vv[4] = {0, 0, 0, 0}, ff[4] = {0, 0, 0, 0};
  std::size_t k = 0;
  for (; k + 4 <= m; k += 4)
    for (int q = 0; q < 4; ++q) {
      fv[q] += a[k + q] * b[k + q];
      vv[q] += b[k + q] * b[k + q];
      ff[q] += a[k + q] * a[k + q];
    }
  for (; k < m; ++k) fv[0] += a[k] * b[k], vv[0] += b[k] * b[k], ff[0] += a[k] * a[k];
  power += (fv[0] + fv[1]) + (fv[2] + fv[3]);
  v2 += (vv[0] + vv[1]) + (vv[2] + vv[3]);
  f2 += (ff[0] + ff[1]) + (ff[2] + ff[3]);
}

}  // namespace

FireMinimiser::FireMinimiser(System& s, double dt_md, const FireParams& p) : s_(&s), p_(p), alpha_(p.alpha_start) {
  const double up = std::log(p.f_inc);
  rung_md_ = static_cast<std::size_t>(std::lround(std::log(p.dt_max_factor) / up));
  rungs_down_ = static_cast<std::size_t>(std::max(1L, std::lround(-std::log(p.f_dec) / up)));
  const std::size_t n_rungs = rung_md_ + 3 * rungs_down_ + 1;  // down to Δt_md / 8
  const double dt_max = dt_md * std::pow(p.f_inc, static_cast<double>(rung_md_));
  for (std::size_t k = 0; k < n_rungs; ++k)
    engines_.push_back(std::make_unique<Engine>(s, dt_max * std::pow(p.f_inc, -static_cast<double>(k))));
  rung_ = rung_md_;
}

void FireMinimiser::restart() {
  for (auto& v : s_->particles.velocity) v = Vec3{};
  for (auto& w : s_->particles.omega) w = Vec3{};
  alpha_ = p_.alpha_start;
  rung_ = std::max(rung_, rung_md_);
  n_positive_ = 0;
}

void FireMinimiser::step() {
  engines_[rung_]->step();  // MD: velocity Verlet with the engine's contact laws
  Particles& P = s_->particles;
  const bool rot = P.has_rotation();
  double power = 0, v2 = 0, f2 = 0;  // F1: P = F·v (+ T·ω)
  if (P.size()) power_and_norms(P.force.data(), P.velocity.data(), P.size(), power, v2, f2);
  if (rot)
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double a = P.radius[i];
      power += dot(P.torque[i], P.omega[i]);
      v2 += a * a * norm2(P.omega[i]);
      f2 += norm2(P.torque[i]) / (a * a);
    }
  if (power <= 0) {  // F4: uphill: freeze, halve Δt, reset α
    for (auto& v : P.velocity) v = Vec3{};
    for (auto& w : P.omega) w = Vec3{};
    rung_ = std::min(engines_.size() - 1, rung_ + rungs_down_);
    alpha_ = p_.alpha_start;
    n_positive_ = 0;
    ++n_restarts_;
    return;
  }
  // F2: v ← (1 − α) v + α |V| F̂ (for rotations a ω ← (1 − α) a ω + α |V| (T/a)/|F|).
  const double mix = f2 > 0 ? alpha_ * std::sqrt(v2 / f2) : 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) P.velocity[i] = (1.0 - alpha_) * P.velocity[i] + mix * P.force[i];
  if (rot)
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double a = P.radius[i];
      P.omega[i] = (1.0 - alpha_) * P.omega[i] + (mix / (a * a)) * P.torque[i];
    }
  if (++n_positive_ > p_.n_min) {  // F3: downhill long enough: grow Δt, reduce α
    rung_ = rung_ > 0 ? rung_ - 1 : 0;
    alpha_ *= p_.f_alpha;
  }
}

}  // namespace gw::dem
