#pragma once
/// \file contact_point.h
/// The geometry of a contact, one definition each for particle–particle and particle–wall contacts,
/// used by the force kernels, the read-only diagnostics, the preparation's measurements and the
/// stability operator: branch vector, overlap, normal, lever arms (common/contact_geometry.h) and the
/// relative velocity at the contact point. Templates over the value type (dem/lanes.h) where a kernel
/// evaluates them on lanes.
#include "common/contact_geometry.h"
#include "common/vec3.h"
#include "dem/lanes.h"
#include "dem/wall.h"

namespace gw::dem {

/// Branch vector l = x_i − x_j + shift of a pair (shift: the periodic image of j) [m]; the unit
/// normal from j to i is l/|l| and the overlap a_i + a_j − |l|.
GW_LANE_INLINE Vec3 pair_branch(const Vec3& x_i, const Vec3& x_j, const Vec3& shift) { return x_i - x_j + shift; }

/// Overlap δ = a − (x_axis − x_wall)·inward of a particle of radius `a` with a wall [m] (> 0 in contact).
GW_LANE_INLINE double wall_overlap(const Wall& wall, const Vec3& x, double a) {
  return a - (x[wall.axis] - wall.position) * wall.inward();
}

/// Unit normal from a wall into the particles (a box axis).
GW_LANE_INLINE Vec3 wall_normal(const Wall& wall) {
  Vec3 n{};
  n[wall.axis] = wall.inward();
  return n;
}

/// Tangential part of the relative velocity of i with respect to its partner at the contact point,
/// v_t = v_c − (v_c·n) n with v_c = dv − ws × n: `dv` = v_i − v_j (v_i − v_wall for a wall), `ws` =
/// arm_i ω_i + arm_j ω_j (arm ω_i for a wall, which does not spin), `n` the unit normal towards i.
template <class V>
GW_LANE_INLINE Vec3Of<V> tangential_velocity(const Vec3Of<V>& dv, const Vec3Of<V>& ws, const Vec3Of<V>& n) {
  const Vec3Of<V> vc = {dv.x - (ws.y * n.z - ws.z * n.y), dv.y - (ws.z * n.x - ws.x * n.z),
                        dv.z - (ws.x * n.y - ws.y * n.x)};
  const V vcn = vc.x * n.x + vc.y * n.y + vc.z * n.z;
  return {vc.x - vcn * n.x, vc.y - vcn * n.y, vc.z - vcn * n.z};
}

/// ws = arm_i ω_i + arm_j ω_j, the spins' share of the contact-point velocity of a pair.
template <class V>
GW_LANE_INLINE Vec3Of<V> pair_spin(const V& arm_i, const Vec3Of<V>& w_i, const V& arm_j, const Vec3Of<V>& w_j) {
  return {arm_i * w_i.x + arm_j * w_j.x, arm_i * w_i.y + arm_j * w_j.y, arm_i * w_i.z + arm_j * w_j.z};
}

/// The tangential velocity of a pair at its contact point (Vec3 form for the scalar passes).
GW_LANE_INLINE Vec3 pair_tangential_velocity(const Vec3& dv, const Vec3& n, double delta, double a_i, const Vec3& w_i,
                                     double a_j, const Vec3& w_j) {
  const Vec3Of<double> ws =
      pair_spin(pair_lever_arm(a_i, delta), of(w_i), pair_lever_arm(a_j, delta), of(w_j));
  return to_vec3(tangential_velocity(of(dv), ws, of(n)));
}

/// The tangential velocity of a particle on a wall at the contact point (dv = v_i − v_wall).
GW_LANE_INLINE Vec3 wall_tangential_velocity(const Vec3& dv, const Vec3& n, double delta, double a, const Vec3& w) {
  const double arm = wall_lever_arm(a, delta);
  return to_vec3(tangential_velocity(of(dv), of(arm * w), of(n)));
}

}  // namespace gw::dem
