#pragma once
/// \file contact_geometry.h
/// Where a contact's point of application lies, stated once for the DEM (forces, torques, stress,
/// stability operator), the fabric writer and the homogenization (contact Hessian, stiffness tensor):
/// the lever arm from a particle's centre to its contact point along the contact normal. Function
/// templates over the value type (double, or a SIMD vector of one contact per lane, dem/lanes.h).
///
/// Particle–particle: two spheres of radii a_i, a_j overlapping by δ touch in the plane mid-overlap,
/// at a_i − δ/2 from the centre of i and a_j − δ/2 from that of j (the convention of the linear law's
/// torques, Luding 2008, Granular Matter 10:235, §2; the arms sum to the centre distance a_i + a_j − δ).
/// Particle–wall: a sphere on a rigid plane touches it at the plane, at a − δ from the centre (the
/// wall does not deform; the branch from the plane to the centre then spans the whole gap, so a stress
/// Σ f ⊗ l over a volume bounded by the wall planes equals the wall's stress).

/// Inlined into every caller, so that a kernel's vectors stay in registers (GCC's inliner otherwise
/// leaves the larger SIMD helpers out of line and passes their vectors through memory).
#define GW_LANE_INLINE [[gnu::always_inline]] inline

namespace gw {

/// Lever arm a − δ/2 of a particle of radius `a` in a particle–particle contact of overlap `delta` [m].
template <class V>
GW_LANE_INLINE V pair_lever_arm(const V& a, const V& delta) {
  return a - V(0.5) * delta;
}

/// Lever arm a − δ of a particle of radius `a` on a wall plane with overlap `delta` [m].
template <class V>
GW_LANE_INLINE V wall_lever_arm(const V& a, const V& delta) {
  return a - delta;
}

}  // namespace gw
