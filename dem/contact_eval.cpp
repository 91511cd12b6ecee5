#include "dem/contact_eval.h"

#include "dem/hertz_mindlin_law.h"

namespace gw::dem {
namespace {

/// The incremental stiffnesses of a law at a contact (`law` = Law::at…).
inline void stiffness(const ContactParams& p, const LinearLaw::At<double>&, ContactEval& e) {
  e.k_n = p.k_n, e.k_t = p.k_t, e.gamma_n = p.gamma_n, e.gamma_t = p.gamma_t;
}
inline void stiffness(const ContactParams& p, const HertzMindlinLaw::At<double>& c, ContactEval& e) {
  e.k_n = c.k_n, e.k_t = 8.0 * p.hm.g_star * c.a, e.gamma_n = c.gamma_n, e.gamma_t = c.gamma_t;  // k_t = 8 G* a_c
}

template <class Law>
ContactEval evaluate(const ContactParams& p, const typename Law::template At<double>& law, double h, double delta,
                     double delta_dot, const Vec3& n, const Vec3& v_t, const Vec3& spring, bool frictional) {
  ContactEval e;
  e.f_n = Law::normal(p, law, delta, delta_dot);
  e.energy_n = Law::normal_energy(p, law, delta);
  stiffness(p, law, e);
  if (frictional) {
    Vec3Of<double> s = of(spring), f{};
    const bool slide = law_tangential<Law>(p, law, of(n), of(v_t), of(v_t), e.f_n, 0.0, s, f);
    e.t = {to_vec3(f), to_vec3(s), slide};
  }
  e.energy_t = h * norm2(spring);
  return e;
}

}  // namespace

ContactEval evaluate_pair(const ContactParams& p, double a_i, double a_j, double delta, double delta_dot,
                          const Vec3& n, const Vec3& v_t, const Vec3& spring, bool frictional) {
  if (p.hertz_mindlin())
    return evaluate<HertzMindlinLaw>(p, HertzMindlinLaw::at(p, a_i, a_j, delta),
                                     HertzMindlinLaw::spring_energy(p, a_i, a_j, delta), delta, delta_dot, n, v_t,
                                     spring, frictional);
  return evaluate<LinearLaw>(p, LinearLaw::at(p, a_i, a_j, delta), LinearLaw::spring_energy(p, a_i, a_j, delta),
                             delta, delta_dot, n, v_t, spring, frictional);
}

ContactEval evaluate_wall(const ContactParams& p, double a, double delta, double delta_dot, const Vec3& n,
                          const Vec3& v_t, const Vec3& spring, bool frictional) {
  if (p.hertz_mindlin())
    return evaluate<HertzMindlinLaw>(p, HertzMindlinLaw::at_wall(p, a, delta),
                                     HertzMindlinLaw::spring_energy_wall(p, a, delta), delta, delta_dot, n, v_t,
                                     spring, frictional);
  return evaluate<LinearLaw>(p, LinearLaw::at_wall(p, a, delta), LinearLaw::spring_energy_wall(p, a, delta), delta,
                             delta_dot, n, v_t, spring, frictional);
}

}  // namespace gw::dem
