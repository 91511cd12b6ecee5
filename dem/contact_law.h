#pragma once
/// \file contact_law.h
/// The contact laws as pure functions of geometry, parameters, their own history and dt (design.md §3).
/// Both particle pairs and particle–wall contacts call these; nothing here touches shared state.
#include <cmath>

#include "common/vec3.h"
#include "dem/contact_params.h"

namespace gw::dem {

/// max(a, b) as one maxsd/vmaxpd (std::fmax is a libm call that blocks vectorisation).
inline double max_of(double a, double b) { return a > b ? a : b; }

/// Linear spring–dashpot normal force magnitude f_n = k δ + γ_n δ̇ (seed §2.1), positive = repulsive.
/// With DashpotTension::kClip the force is never attractive: f_n = max(0, k δ + γ_n δ̇).
inline double normal_force(const ContactParams& p, double delta, double delta_dot) {
  const double f = p.k_n * delta + p.gamma_n * delta_dot;
  // Branch-free (a max with a floor of 0 or −∞) so that the batched contact loop vectorises.
  const double floor = p.tension == DashpotTension::kClip ? 0.0 : -HUGE_VAL;
  return max_of(f, floor);
}

/// Tangential part of the relative velocity at the contact point, v_t = v_c − (v_c·n) n with
/// v_c = dv − ws × n: `dv` = v_i − v_j, `ws` = arm_i ω_i + arm_j ω_j, `n` the unit normal from j to i.
/// Scalars only, so that the batched contact loop vectorises.
inline void contact_point_tangential(const double dv[3], const double ws[3], const double n[3], double vt[3]) {
  const double vc[3] = {dv[0] - (ws[1] * n[2] - ws[2] * n[1]), dv[1] - (ws[2] * n[0] - ws[0] * n[2]),
                        dv[2] - (ws[0] * n[1] - ws[1] * n[0])};
  const double vcn = vc[0] * n[0] + vc[1] * n[1] + vc[2] * n[2];
  for (int d = 0; d < 3; ++d) vt[d] = vc[d] - vcn * n[d];
}

/// Keeps the stored spring in the current tangent plane as the contact rotates: ξ is projected onto the
/// plane normal to `n` and rescaled to its old length, so a rigid rotation of a contact pair does not
/// change |ξ| (convention of Luding 2008, "Cohesive, frictional powders", Granular Matter 10:235, §2.2,
/// projection; the rescaling makes the rotation objective to all orders, as in LAMMPS' "history"
/// tangential models). Then the Cundall–Strack spring with dashpot and Coulomb limit (Cundall & Strack
/// 1979; Luding 2008 §2.2):
///   ξ ← rotate(ξ) + v_t dt,   f_t = −k_t ξ − γ_t v_t,
///   if |f_t| > μ f_n:  f_t ← μ f_n f_t/|f_t|  and  ξ ← −(f_t + γ_t v_t)/k_t  (the spring sits at the cone).
/// `n` is the unit normal, `vt` the tangential relative velocity of i w.r.t. j at the contact point that
/// advances the spring (mid-step in velocity Verlet), `vt_d` the one the dashpot sees (the predicted
/// end-of-step velocity, see engine.h; equal to vt outside the time loop), `s` the spring (updated in
/// place), `f` receives the tangential force on i. Returns 1 when sliding, else 0.
/// Written on scalars, without branches or aggregates, so that the batched contact loop vectorises;
/// a spring along n leaves a zero projection, and the floors keep every quotient finite.
inline double tangential_law(const ContactParams& p, const double n[3], const double vt[3], const double vt_d[3],
                             double f_n, double dt, double s[3], double f[3]);

/// The factor that restores |ξ| after the projection onto the tangent plane: |proj|² = |ξ|² − (ξ·n)², so
/// it is sqrt(|ξ|² / |proj|²) (one division and one square root). `s2` = |ξ|², `sn2` = (ξ·n)². Floors:
/// ξ = 0 gives 1, ξ along n caps the factor at 1e15 (its projection is zero up to round-off).
inline double spring_rescale(double s2, double sn2) {
  const double s2f = max_of(s2, 1e-200);
  return std::sqrt(s2f / max_of(s2f - sn2, 1e-30 * s2f));
}

/// The first half of tangential_law, before the Coulomb limit: ξ' = rescale (ξ − (ξ·n) n) + v_t dt and
/// f_t = −k_t ξ' − γ_t v_t,d. `sn` = ξ·n and `rescale` = spring_rescale(|ξ|², sn²) are passed in (the
/// batched pair loop computes them with a division it shares with 1/r).
inline void spring_force(const ContactParams& p, const double n[3], const double vt[3], const double vt_d[3],
                         double dt, double sn, double rescale, const double s[3], double xi[3], double ft[3]) {
  for (int d = 0; d < 3; ++d) {
    xi[d] = rescale * (s[d] - sn * n[d]) + dt * vt[d];
    ft[d] = -p.k_t * xi[d] - p.gamma_t * vt_d[d];
  }
}

/// 1 if the trial force `ft` lies outside the Coulomb cone |f_t| ≤ μ f_n, else 0.
inline double is_sliding(const ContactParams& p, double f_n, const double ft[3]) {
  const double f_max = p.mu * max_of(f_n, 0.0);
  return static_cast<double>(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2] > f_max * f_max);
}

/// The second half of tangential_law: from the trial spring `xi` and force `ft`, the force `f` and the
/// new spring `s`, capped at the Coulomb cone when sliding. Returns 1 when sliding, else 0.
inline double coulomb_limit(const ContactParams& p, double f_n, const double vt_d[3], const double xi[3],
                            const double ft[3], double f[3], double s[3]) {
  const double f_max = p.mu * max_of(f_n, 0.0);
  const double ft2 = ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2];
  const double slide = is_sliding(p, f_n, ft);
  const double cap = f_max / std::sqrt(max_of(ft2, 1e-300));  // evaluated always: no branch
  const double scale = slide * cap + (1.0 - slide);
  for (int d = 0; d < 3; ++d) {
    f[d] = scale * ft[d];
    const double xi_cone = (-1.0 / p.k_t) * (f[d] + p.gamma_t * vt_d[d]);
    s[d] = slide * xi_cone + (1.0 - slide) * xi[d];
  }
  return slide;
}

inline double tangential_law(const ContactParams& p, const double n[3], const double vt[3], const double vt_d[3],
                             double f_n, double dt, double s[3], double f[3]) {
  const double s2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  const double sn = s[0] * n[0] + s[1] * n[1] + s[2] * n[2];
  double xi[3], ft[3];
  spring_force(p, n, vt, vt_d, dt, sn, spring_rescale(s2, sn * sn), s, xi, ft);
  return coulomb_limit(p, f_n, vt_d, xi, ft, f, s);
}

/// Power of the normal dashpot on the relative motion [W]: the force beyond the spring, f_n − k_n δ
/// (γ_n δ̇, or −k_n δ where DashpotTension::kClip cut f_n to 0), times δ̇; ≥ 0 in both cases. `f_n`
/// the normal force of normal_force(p, delta, delta_dot), `delta_dot` the one the dashpot saw.
inline double normal_dashpot_power(const ContactParams& p, double delta, double delta_dot, double f_n) {
  return (f_n - p.k_n * delta) * delta_dot;
}

/// Energy the Coulomb limit took from the spring in one step [J], consistent with the integrator.
/// Over a step the spring goes from ξ_r (the old spring rotated into the tangent plane, spring_force)
/// to the trial ξ' = ξ_r + Δ (Δ = v_t dt) and is then cut back to ξ on the cone. Velocity Verlet
/// applies each force over half a step on both sides of its evaluation, so the spring force does the
/// trapezoidal work ½ k_t (ξ_r + ξ)·Δ on the relative motion while the spring's energy changes by
/// ½ k_t (|ξ|² − |ξ_r|²); the difference is the energy lost,
///   D = ½ k_t (ξ_r + ξ)·Δ − ½ k_t (|ξ|² − |ξ_r|²) = ½ k_t (ξ' − ξ)·(ξ_r + ξ),
/// zero for a sticking contact (ξ = ξ'), μ f_n |Δ| for steady sliding (ξ_r = ξ on the cone, along Δ:
/// the Coulomb work μ F_n × slip), and ½ k_t (|ξ_r|² + ξ_r·Δ) for a spring forgotten by an opening
/// contact (ξ = 0). (The bare drop ½ k_t (|ξ'|² − |ξ|²) would add ½ k_t (ξ' − ξ)·Δ, second order per
/// step and so first order over a run.) With a tangential dashpot the spring on the cone is
/// −(f_t + γ_t v_t)/k_t, which lies beyond ξ' where the dashpot's force alone exceeds the cone: D < 0
/// there, and the dashpot's γ_t |v_t|² carries the difference. `xt` = ξ', `xr` = ξ_r, `xn` = ξ.
inline double sliding_loss(double k_t, const double xt[3], const double xr[3], const double xn[3]) {
  return 0.5 * k_t * ((xt[0] - xn[0]) * (xr[0] + xn[0]) + (xt[1] - xn[1]) * (xr[1] + xn[1]) +
                      (xt[2] - xn[2]) * (xr[2] + xn[2]));
}

/// Result of the tangential law.
struct TangentialResult {
  Vec3 force;      ///< tangential force on particle i [N]
  Vec3 spring;     ///< new tangential spring elongation ξ [m]
  bool sliding;    ///< the Coulomb limit was reached this step
};

/// The tangential law on Vec3 (see tangential_law), with one velocity for spring and dashpot.
inline TangentialResult tangential_force(const ContactParams& p, const Vec3& n, const Vec3& v_t, double f_n,
                                         const Vec3& spring, double dt) {
  const double nn[3] = {n.x, n.y, n.z}, vv[3] = {v_t.x, v_t.y, v_t.z};
  double s[3] = {spring.x, spring.y, spring.z}, f[3];
  const double slide = tangential_law(p, nn, vv, vv, f_n, dt, s, f);
  return {{f[0], f[1], f[2]}, {s[0], s[1], s[2]}, slide > 0.5};
}

/// The spring rotation alone (used by tests): ξ projected on the plane normal to n, length kept.
inline Vec3 rotate_spring(const Vec3& spring, const Vec3& n) {
  // k_t = 1, no dashpot, no cap; μ = 1e100 (not 1e300) keeps μ² and the cap μ/|f_t| finite, so a zero
  // projection gives 0 · cap = 0 rather than 0 · inf = NaN.
  const ContactParams unit{0, 0, 1, 0, 1e100, DashpotTension::kAllow};
  return -1.0 * tangential_force(unit, n, {}, 1.0, spring, 0.0).force;
}

}  // namespace gw::dem
