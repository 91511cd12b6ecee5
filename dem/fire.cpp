#include "dem/fire.h"

#include <algorithm>
#include <cmath>

namespace gw::dem {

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
  double power = 0, v2 = 0, f2 = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    power += dot(P.force[i], P.velocity[i]);  // F1: P = F·v (+ T·ω)
    v2 += norm2(P.velocity[i]);
    f2 += norm2(P.force[i]);
    if (rot) {
      const double a = P.radius[i];
      power += dot(P.torque[i], P.omega[i]);
      v2 += a * a * norm2(P.omega[i]);
      f2 += norm2(P.torque[i]) / (a * a);
    }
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
