#pragma once
/// \file contact_law.h
/// The linear contact law as pure functions of geometry, parameters, their own history and dt (design.md
/// §3), written once as templates over the value type V (dem/lanes.h): V = double for one contact (wall
/// contacts, diagnostics, preparation, tests), V = DoubleLanes for one contact per lane (the batched pair
/// kernel). Branches are masks and select(), so both compile from the same text. LinearLaw bundles the
/// law for the kernels, which take the law as a template argument (contact_forces.cpp picks it).
#include <cmath>

#include "common/vec3.h"
#include "dem/contact_params.h"
#include "dem/lanes.h"

namespace gw::dem {

/// Floor of |ξ|² in the spring's rescale factor [m²]: ξ = 0 gives the factor 1 with every quotient
/// finite, and |ξ|² r² (r ≈ 1e-3 m) stays a normal double in the batched kernel's shared division.
inline constexpr double kSpringFloor2 = 1e-100;
/// Floor of |proj|²/|ξ|² (a spring along n: its projection is zero up to round-off; factor ≤ 1e15).
inline constexpr double kProjectionFloor = 1e-30;
/// Floor of |f_t|² under the Coulomb cap's square root [N²] (f_t = 0 never slides: the cap is unused).
inline constexpr double kForceFloor2 = 1e-300;

/// Linear spring–dashpot normal force magnitude f_n = k δ + γ_n δ̇ (seed §2.1), positive = repulsive.
/// With DashpotTension::kClip the force is never attractive: f_n = max(0, k δ + γ_n δ̇).
template <class V>
GW_LANE_INLINE V normal_force(const ContactParams& p, const V& delta, const V& delta_dot) {
  const V f = V(p.k_n) * delta + V(p.gamma_n) * delta_dot;
  return max_of(f, V(p.tension == DashpotTension::kClip ? 0.0 : -HUGE_VAL));
}

/// The factor that restores |ξ| after the projection onto the tangent plane: |proj|² = |ξ|² − (ξ·n)², so
/// it is sqrt(|ξ|² / |proj|²). `s2` = |ξ|², `sn2` = (ξ·n)²; floors as above.
template <class V>
GW_LANE_INLINE V spring_rescale(const V& s2, const V& sn2) {
  const V s2f = max_of(s2, V(kSpringFloor2));
  return sqrt_of(s2f / max_of(s2f - sn2, V(kProjectionFloor) * s2f));
}

/// The trial spring and force of the tangential law, before the Coulomb limit.
template <class V>
struct SpringTrial {
  Vec3Of<V> xi;  ///< ξ' = rescale (ξ − (ξ·n) n) + v_t dt [m]
  Vec3Of<V> ft;  ///< f_t = −k_t ξ' − γ_t v_t,d [N]
};

/// The Cundall–Strack spring kept in the current tangent plane (Cundall & Strack 1979; Luding 2008,
/// "Cohesive, frictional powders", Granular Matter 10:235, §2.2): ξ is projected onto the plane normal
/// to `n` and rescaled to its old length, so a rigid rotation of a contact pair does not change |ξ|
/// (the rescaling as in LAMMPS' "history" tangential models), then advanced: ξ' = rescale (ξ − (ξ·n) n)
/// + v_t dt and f_t = −k_t ξ' − γ_t v_t,d. `vt` advances the spring (mid-step in velocity Verlet), `vt_d`
/// is what the dashpot sees (the predicted end-of-step velocity, engine.h). `sn` = ξ·n and `rescale` =
/// spring_rescale(|ξ|², sn²) are passed in (the batched kernel shares a division with 1/r for them).
template <class V>
GW_LANE_INLINE SpringTrial<V> spring_force(const ContactParams& p, const Vec3Of<V>& n, const Vec3Of<V>& vt,
                                           const Vec3Of<V>& vt_d, const V& dt, const V& sn, const V& rescale,
                                           const Vec3Of<V>& s) {
  SpringTrial<V> t;
  const V kt(-p.k_t), gt(p.gamma_t);
  t.xi = {rescale * (s.x - sn * n.x) + dt * vt.x, rescale * (s.y - sn * n.y) + dt * vt.y,
          rescale * (s.z - sn * n.z) + dt * vt.z};
  t.ft = {kt * t.xi.x - gt * vt_d.x, kt * t.xi.y - gt * vt_d.y, kt * t.xi.z - gt * vt_d.z};
  return t;
}

/// Whether the trial force lies outside the Coulomb cone |f_t| ≤ μ max(f_n, 0).
template <class V>
GW_LANE_INLINE Mask<V> is_sliding(const ContactParams& p, const V& f_n, const Vec3Of<V>& ft) {
  const V f_max = V(p.mu) * max_of(f_n, V(0.0));
  return dot(ft, ft) > f_max * f_max;
}

/// The Coulomb limit of the lanes in `slide`: f_t ← μ f_n f_t/|f_t| and the spring at the cone, ξ ←
/// −(f_t + γ_t v_t,d)/K (Luding 2008 §2.2), written into the lanes `slide` of the force `f` and the
/// spring `s`; the other lanes of f and s are left as they are. `neg_inv_k` = −1/K, the inverse of the
/// spring's modulus (f_t = −K ξ), `gt` = γ_t.
template <class V>
GW_LANE_INLINE void coulomb_limit_with(const ContactParams& p, const V& neg_inv_k, const V& gt, const V& f_n,
                                       const Vec3Of<V>& vt_d, const SpringTrial<V>& t, const Mask<V>& slide,
                                       Vec3Of<V>& f, Vec3Of<V>& s) {
  const V f_max = V(p.mu) * max_of(f_n, V(0.0));
  const V cap = f_max / sqrt_of(max_of(dot(t.ft, t.ft), V(kForceFloor2)));
  const Vec3Of<V> fc = cap * t.ft;
  const Vec3Of<V> sc = {neg_inv_k * (fc.x + gt * vt_d.x), neg_inv_k * (fc.y + gt * vt_d.y),
                        neg_inv_k * (fc.z + gt * vt_d.z)};
  f = select(slide, fc, f);
  s = select(slide, sc, s);
}

/// coulomb_limit_with() for the linear law (K = k_t, γ_t of the scene).
template <class V>
GW_LANE_INLINE void coulomb_limit(const ContactParams& p, const V& f_n, const Vec3Of<V>& vt_d,
                                  const SpringTrial<V>& t, const Mask<V>& slide, Vec3Of<V>& f, Vec3Of<V>& s) {
  coulomb_limit_with(p, V(-1.0 / p.k_t), V(p.gamma_t), f_n, vt_d, t, slide, f, s);
}

/// The whole tangential law: spring `s` (updated in place) and force `f` on i; returns the sliding mask.
template <class V>
GW_LANE_INLINE Mask<V> tangential_law(const ContactParams& p, const Vec3Of<V>& n, const Vec3Of<V>& vt,
                                      const Vec3Of<V>& vt_d, const V& f_n, const V& dt, Vec3Of<V>& s, Vec3Of<V>& f) {
  const V sn = dot(s, n);
  const SpringTrial<V> t = spring_force(p, n, vt, vt_d, dt, sn, spring_rescale(dot(s, s), sn * sn), s);
  const Mask<V> slide = is_sliding(p, f_n, t.ft);
  f = t.ft, s = t.xi;
  if (any_of(slide)) coulomb_limit(p, f_n, vt_d, t, slide, f, s);
  return slide;
}

/// Power of the normal dashpot on the relative motion [W]: the force beyond the spring, f_n − k_n δ
/// (γ_n δ̇, or −k_n δ where DashpotTension::kClip cut f_n to 0), times δ̇; ≥ 0 in both cases.
template <class V>
GW_LANE_INLINE V normal_dashpot_power(const ContactParams& p, const V& delta, const V& delta_dot, const V& f_n) {
  return (f_n - V(p.k_n) * delta) * delta_dot;
}

/// Energy the Coulomb limit took from the spring in one step [J], consistent with the integrator.
/// Over a step the spring goes from ξ_r (the old spring rotated into the tangent plane) to the trial
/// ξ' = ξ_r + Δ (Δ = v_t dt) and is then cut back to ξ on the cone. Velocity Verlet applies each force
/// over half a step on both sides of its evaluation, so the spring force does the trapezoidal work
/// ½ k_t (ξ_r + ξ)·Δ while the spring's energy changes by ½ k_t (|ξ|² − |ξ_r|²); the difference is
///   D = ½ k_t (ξ' − ξ)·(ξ_r + ξ),
/// zero for a sticking contact (ξ = ξ'), μ f_n |Δ| for steady sliding, ½ k_t (|ξ_r|² + ξ_r·Δ) for a
/// spring forgotten by an opening contact (ξ = 0). With a tangential dashpot the spring on the cone is
/// −(f_t + γ_t v_t)/k_t, beyond ξ' where the dashpot's force alone exceeds the cone: D < 0 there, and
/// the dashpot's γ_t |v_t|² carries the difference. `xt` = ξ', `xr` = ξ_r, `xn` = ξ.
template <class V>
GW_LANE_INLINE V sliding_loss(double k_t, const Vec3Of<V>& xt, const Vec3Of<V>& xr, const Vec3Of<V>& xn) {
  return V(0.5 * k_t) * dot(xt - xn, xr + xn);
}

/// sliding_loss() with the spring's energy factor as a lane value, h = ½ k_t (½ K / a for Hertz–Mindlin).
template <class V>
GW_LANE_INLINE V sliding_loss_h(const V& h, const Vec3Of<V>& xt, const Vec3Of<V>& xr, const Vec3Of<V>& xn) {
  return h * dot(xt - xn, xr + xn);
}

/// The linear law as one type, the template argument of the force kernels. A law supplies:
///   At<V>            what the law needs of one contact beyond (δ, δ̇): nothing here;
///   at(p, a_i, a_j, δ), at_wall(p, a, δ)   that, for a pair and for a particle on a wall;
///   normal, elastic_normal, normal_energy   f_n, its elastic part, the stored normal energy;
///   tangential_trial, coulomb               the tangential law (contact_law.h above);
///   tangential_damping                      γ_t;
///   spring_energy(p, a_i, a_j, δ)           h: the tangential spring's energy is h |ξ|², its loss in a
///   spring_energy_wall(p, a, δ)             step sliding_loss_h(h, …) (δ: the overlap the spring last had).
struct LinearLaw {
  template <class V>
  struct At {};
  template <class V>
  GW_LANE_INLINE static At<V> at(const ContactParams&, const V&, const V&, const V&) { return {}; }
  template <class V>
  GW_LANE_INLINE static At<V> at_wall(const ContactParams&, const V&, const V&) { return {}; }
  template <class V>
  GW_LANE_INLINE static V normal(const ContactParams& p, const At<V>&, const V& delta, const V& delta_dot) {
    return normal_force(p, delta, delta_dot);
  }
  template <class V>
  GW_LANE_INLINE static V elastic_normal(const ContactParams& p, const At<V>&, const V& delta) {
    return V(p.k_n) * delta;
  }
  template <class V>
  GW_LANE_INLINE static V normal_energy(const ContactParams& p, const At<V>&, const V& delta) {
    return V(0.5 * p.k_n) * delta * delta;
  }
  template <class V>
  GW_LANE_INLINE static SpringTrial<V> tangential_trial(const ContactParams& p, const At<V>&, const Vec3Of<V>& n,
                                                        const Vec3Of<V>& vt, const Vec3Of<V>& vt_d, const V& dt,
                                                        const V& sn, const V& rescale, const Vec3Of<V>& s) {
    return spring_force(p, n, vt, vt_d, dt, sn, rescale, s);
  }
  template <class V>
  GW_LANE_INLINE static void coulomb(const ContactParams& p, const At<V>&, const V& f_n, const Vec3Of<V>& vt_d,
                                     const SpringTrial<V>& t, const Mask<V>& slide, Vec3Of<V>& f, Vec3Of<V>& s) {
    coulomb_limit(p, f_n, vt_d, t, slide, f, s);
  }
  template <class V>
  GW_LANE_INLINE static V spring_energy(const ContactParams& p, const V&, const V&, const V&) {
    return V(0.5 * p.k_t);
  }
  GW_LANE_INLINE static double spring_energy_wall(const ContactParams& p, double, double) { return 0.5 * p.k_t; }
  /// The spring's advance per unit tangential velocity in a step of `dt`: ξ' = ξ_r + (this) v_t.
  template <class V>
  GW_LANE_INLINE static V spring_step(const At<V>&, const V& dt) {
    return dt;
  }
  /// Whether the spring's energy factor h changes with the overlap (the balance then books that change).
  static constexpr bool kVaryingSpring = false;
  template <class V>
  GW_LANE_INLINE static V tangential_damping(const ContactParams& p, const At<V>&) {
    return V(p.gamma_t);
  }
};

/// The whole tangential law of `Law` for one contact (`law`: Law::at… of it): spring `s` (updated in
/// place) and force `f` on i; returns the sliding mask. tangential_law() is this for the linear law.
template <class Law, class V>
GW_LANE_INLINE Mask<V> law_tangential(const ContactParams& p, const typename Law::template At<V>& law,
                                      const Vec3Of<V>& n, const Vec3Of<V>& vt, const Vec3Of<V>& vt_d, const V& f_n,
                                      const V& dt, Vec3Of<V>& s, Vec3Of<V>& f) {
  const V sn = dot(s, n);
  const SpringTrial<V> t = Law::tangential_trial(p, law, n, vt, vt_d, dt, sn, spring_rescale(dot(s, s), sn * sn), s);
  const Mask<V> slide = is_sliding(p, f_n, t.ft);
  f = t.ft, s = t.xi;
  if (any_of(slide)) Law::coulomb(p, law, f_n, vt_d, t, slide, f, s);
  return slide;
}

/// Result of the tangential law on Vec3.
struct TangentialResult {
  Vec3 force;      ///< tangential force on particle i [N]
  Vec3 spring;     ///< new tangential spring elongation ξ [m]
  bool sliding;    ///< the Coulomb limit was reached this step
};

/// The tangential law on Vec3 (tangential_law), with one velocity for spring and dashpot.
GW_LANE_INLINE TangentialResult tangential_force(const ContactParams& p, const Vec3& n, const Vec3& v_t, double f_n,
                                         const Vec3& spring, double dt) {
  Vec3Of<double> s = of(spring), f{};
  const bool slide = tangential_law(p, of(n), of(v_t), of(v_t), f_n, dt, s, f);
  return {to_vec3(f), to_vec3(s), slide};
}

/// The spring rotation alone (used by tests): ξ projected on the plane normal to n, length kept.
GW_LANE_INLINE Vec3 rotate_spring(const Vec3& spring, const Vec3& n) {
  // k_t = 1, no dashpot, no cap; μ = 1e100 (not 1e300) keeps μ² finite.
  ContactParams unit;
  unit.k_t = 1.0, unit.mu = 1e100;
  return -1.0 * tangential_force(unit, n, {}, 1.0, spring, 0.0).force;
}

}  // namespace gw::dem
