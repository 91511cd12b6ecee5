#pragma once
/// \file contact_eval.h
/// One contact evaluated by the scene's contact law (contact_law.h, hertz_mindlin_law.h) in scalar
/// form, for the passes that are not force kernels: the read-only diagnostics, the preparation's
/// measurements, the stability operator and the fabric. The law is picked here, once, from
/// ContactParams::law, as the force kernels pick it in contact_forces.cpp.
#include "common/vec3.h"
#include "dem/contact_law.h"

namespace gw::dem {

/// A contact's forces at dt = 0 (the stored spring rotated into the tangent plane, not advanced) and
/// what the law says of it there.
struct ContactEval {
  double f_n = 0;        ///< normal force [N], positive repulsive
  TangentialResult t{};  ///< tangential force, spring, sliding (zero without `frictional`)
  double energy_n = 0;   ///< elastic energy of the normal spring [J]
  double energy_t = 0;   ///< energy of the tangential spring as stored [J]
  double k_n = 0;        ///< incremental normal stiffness dF_n/dδ [N/m]
  double k_t = 0;        ///< incremental tangential stiffness [N/m]
  double gamma_n = 0;    ///< normal dashpot [kg/s]
  double gamma_t = 0;    ///< tangential dashpot [kg/s]
};

/// A pair of radii a_i, a_j at overlap δ > 0, normal `n`, δ̇, tangential velocity `v_t` and stored
/// spring; the tangential law only with `frictional`.
ContactEval evaluate_pair(const ContactParams& p, double a_i, double a_j, double delta, double delta_dot,
                          const Vec3& n, const Vec3& v_t, const Vec3& spring, bool frictional);

/// A particle of radius `a` on a wall (an infinite, immobile partner of the grains' material).
ContactEval evaluate_wall(const ContactParams& p, double a, double delta, double delta_dot, const Vec3& n,
                          const Vec3& v_t, const Vec3& spring, bool frictional);

}  // namespace gw::dem
