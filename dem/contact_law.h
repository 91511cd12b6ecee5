#pragma once
/// \file contact_law.h
/// The contact laws as pure functions of geometry, parameters, their own history and dt (design.md §3).
/// Both particle pairs and particle–wall contacts call these; nothing here touches shared state.
#include <cmath>

#include "common/vec3.h"
#include "dem/contact_params.h"

namespace gw::dem {

/// Linear spring–dashpot normal force magnitude f_n = k δ + γ_n δ̇ (seed §2.1), positive = repulsive.
/// With DashpotTension::kClip the force is never attractive: f_n = max(0, k δ + γ_n δ̇).
inline double normal_force(const ContactParams& p, double delta, double delta_dot) {
  const double f = p.k_n * delta + p.gamma_n * delta_dot;
  return (p.tension == DashpotTension::kClip && f < 0) ? 0.0 : f;
}

/// Result of the tangential law.
struct TangentialResult {
  Vec3 force;      ///< tangential force on particle i [N]
  Vec3 spring;     ///< new tangential spring elongation ξ [m]
  bool sliding;    ///< the Coulomb limit was reached this step
};

/// Keeps the stored spring in the current tangent plane as the contact rotates: ξ is projected onto the
/// plane normal to `n` and rescaled to its old length, so a rigid rotation of a contact pair does not
/// change |ξ| (convention of Luding 2008, "Cohesive, frictional powders", Granular Matter 10:235, §2.2,
/// projection; the rescaling makes the rotation objective to all orders, as in LAMMPS' "history"
/// tangential models). A spring exactly along n has no tangential part and is dropped.
inline Vec3 rotate_spring(const Vec3& spring, const Vec3& n) {
  const double s2 = norm2(spring);
  if (s2 == 0.0) return spring;
  const Vec3 proj = spring - dot(spring, n) * n;
  const double p2 = norm2(proj);
  return p2 > 0.0 ? proj * std::sqrt(s2 / p2) : Vec3{};
}

/// Cundall–Strack tangential spring with dashpot and Coulomb limit (Cundall & Strack 1979; Luding 2008 §2.2):
///   ξ ← rotate(ξ) + v_t dt,   f_t = −k_t ξ − γ_t v_t,
///   if |f_t| > μ f_n:  f_t ← μ f_n f_t/|f_t|  and  ξ ← −(f_t + γ_t v_t)/k_t  (the spring sits at the cone).
/// `v_t` is the tangential relative velocity of i with respect to j at the contact point.
inline TangentialResult tangential_force(const ContactParams& p, const Vec3& n, const Vec3& v_t, double f_n,
                                         const Vec3& spring, double dt) {
  Vec3 xi = rotate_spring(spring, n) + dt * v_t;
  Vec3 ft = -p.k_t * xi - p.gamma_t * v_t;
  const double f_max = p.mu * (f_n > 0.0 ? f_n : 0.0);
  const double ft2 = norm2(ft);
  if (ft2 > f_max * f_max) {
    ft *= f_max / std::sqrt(ft2);
    xi = (-1.0 / p.k_t) * (ft + p.gamma_t * v_t);
    return {ft, xi, true};
  }
  return {ft, xi, false};
}

}  // namespace gw::dem
