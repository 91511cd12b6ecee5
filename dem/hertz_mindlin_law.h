#pragma once
/// \file hertz_mindlin_law.h
/// The Hertz–Mindlin contact law, with the members of LinearLaw (contact_law.h) so that every force path
/// takes it as its template argument.
///
/// Normal (Johnson 1985, *Contact Mechanics*, §4.2): two spheres of effective radius R* = a_i a_j/(a_i + a_j)
/// (a grain on a wall: R* = a) overlapping by δ touch on a disc of radius a_c = √(R* δ) and repel with
///   F_el = (4/3) E* √R* δ^{3/2} = (2/3) k_n δ,   k_n = dF_el/dδ = 2 E* a_c,
/// storing the energy (8/15) E* √R* δ^{5/2} = (4/15) k_n δ².
///
/// Tangential (Mindlin 1949, no slip): the incremental stiffness k_t = 8 G* a_c, applied incrementally,
/// dF_t = −k_t dξ_t, as in Di Renzo & Di Maio 2004 (Chem. Eng. Sci. 59:525, §2.3) and the "mindlin/force"
/// history convention of LAMMPS' granular pair style: a change of the contact radius does not change the
/// force already carried, only the stiffness of further tangential motion. In the spring representation
/// of contact_law.h the stored history is ζ = ∫ a_c dξ_t [m²], advanced by a_c v_t dt and rotated with the
/// tangent plane as ξ is, with f_t = −8 G* ζ − γ_t v_t; the Coulomb limit sets ζ = −(f_t + γ_t v_t)/(8 G*).
/// The spring then holds the energy |f_t|²/(2 k_t) = (4 G*/a_c) |ζ|² it would give back unloading at
/// the current stiffness; with a varying a_c the incremental law has no potential: a change of a_c alone
/// changes that energy by Δ(4 G*/a_c) |ζ|² without work, which the energy balance books with the sliding
/// loss (contact_forces.cpp), so that E + D − W stays constant.
///
/// Dashpots: γ_n = c √(m* k_n), γ_t = c √(m* k_t), m* = m_i m_j/(m_i + m_j) (m_i on a wall), the
/// viscoelastic form of Tsuji, Tanaka & Ishida 1992 (Powder Technol. 71:239), whose damping grows as
/// δ^{1/4}: the restitution coefficient of a collision then depends on c alone, not on the impact velocity
/// (hertz_restitution.h maps c ↔ e exactly by integrating the collision).
#include <cmath>

#include "dem/contact_law.h"

namespace gw::dem {

struct HertzMindlinLaw {
  template <class V>
  struct At {
    V a;        ///< contact radius a_c [m]
    V k_n;      ///< 2 E* a_c [N/m]
    V gamma_n;  ///< c √(m* k_n) [kg/s]
    V gamma_t;  ///< c √(m* k_t) [kg/s]
  };

  /// m = (4/3) π ρ a³ of a grain [kg].
  template <class V>
  GW_LANE_INLINE static V mass(const ContactParams& p, const V& a) {
    return V(4.0 / 3.0 * M_PI * p.hm.density) * a * a * a;
  }

  template <class V>
  GW_LANE_INLINE static At<V> from(const ContactParams& p, const V& r_star, const V& m_star, const V& delta) {
    At<V> c;
    c.a = sqrt_of(r_star * max_of(delta, V(0.0)));
    c.k_n = V(2.0 * p.hm.e_star) * c.a;
    const V cm(p.hm.damping);
    c.gamma_n = cm * sqrt_of(m_star * c.k_n);
    c.gamma_t = cm * sqrt_of(m_star * V(8.0 * p.hm.g_star) * c.a);
    return c;
  }
  template <class V>
  GW_LANE_INLINE static At<V> at(const ContactParams& p, const V& a_i, const V& a_j, const V& delta) {
    const V m_i = mass(p, a_i), m_j = mass(p, a_j);
    return from(p, a_i * a_j / (a_i + a_j), m_i * m_j / (m_i + m_j), delta);
  }
  template <class V>
  GW_LANE_INLINE static At<V> at_wall(const ContactParams& p, const V& a, const V& delta) {
    return from(p, a, mass(p, a), delta);
  }

  template <class V>
  GW_LANE_INLINE static V elastic_normal(const ContactParams&, const At<V>& c, const V& delta) {
    return V(2.0 / 3.0) * c.k_n * delta;
  }
  /// f_n = F_el + γ_n δ̇, never attractive with DashpotTension::kClip.
  template <class V>
  GW_LANE_INLINE static V normal(const ContactParams& p, const At<V>& c, const V& delta, const V& delta_dot) {
    const V f = elastic_normal(p, c, delta) + c.gamma_n * delta_dot;
    return max_of(f, V(p.tension == DashpotTension::kClip ? 0.0 : -HUGE_VAL));
  }
  template <class V>
  GW_LANE_INLINE static V normal_energy(const ContactParams&, const At<V>& c, const V& delta) {
    return V(4.0 / 15.0) * c.k_n * delta * delta;
  }

  template <class V>
  GW_LANE_INLINE static SpringTrial<V> tangential_trial(const ContactParams& p, const At<V>& c, const Vec3Of<V>& n,
                                                        const Vec3Of<V>& vt, const Vec3Of<V>& vt_d, const V& dt,
                                                        const V& sn, const V& rescale, const Vec3Of<V>& s) {
    SpringTrial<V> t;
    const V k(-8.0 * p.hm.g_star), adt = c.a * dt;
    t.xi = {rescale * (s.x - sn * n.x) + adt * vt.x, rescale * (s.y - sn * n.y) + adt * vt.y,
            rescale * (s.z - sn * n.z) + adt * vt.z};
    t.ft = {k * t.xi.x - c.gamma_t * vt_d.x, k * t.xi.y - c.gamma_t * vt_d.y, k * t.xi.z - c.gamma_t * vt_d.z};
    return t;
  }
  template <class V>
  GW_LANE_INLINE static void coulomb(const ContactParams& p, const At<V>& c, const V& f_n, const Vec3Of<V>& vt_d,
                                     const SpringTrial<V>& t, const Mask<V>& slide, Vec3Of<V>& f, Vec3Of<V>& s) {
    coulomb_limit_with(p, V(-1.0 / (8.0 * p.hm.g_star)), c.gamma_t, f_n, vt_d, t, slide, f, s);
  }
  template <class V>
  GW_LANE_INLINE static V tangential_damping(const ContactParams&, const At<V>& c) {
    return c.gamma_t;
  }
  /// h = 4 G*/a_c of a pair at the overlap `delta` the spring last had.
  template <class V>
  GW_LANE_INLINE static V spring_energy(const ContactParams& p, const V& a_i, const V& a_j, const V& delta) {
    const V a = sqrt_of(a_i * a_j / (a_i + a_j) * max_of(delta, V(0.0)));
    return V(4.0 * p.hm.g_star) / max_of(a, V(1e-30));
  }
  /// ζ' = ζ_r + a_c v_t dt.
  template <class V>
  GW_LANE_INLINE static V spring_step(const At<V>& c, const V& dt) {
    return c.a * dt;
  }
  static constexpr bool kVaryingSpring = true;
  /// spring_energy() of a grain of radius `a` on a wall.
  GW_LANE_INLINE static double spring_energy_wall(const ContactParams& p, double a, double delta) {
    return 4.0 * p.hm.g_star / std::max(std::sqrt(a * std::max(delta, 0.0)), 1e-30);
  }
};

}  // namespace gw::dem
