#pragma once
/// \file particles.h
/// Particle state as a structure of arrays (design.md §3). SI units.
#include <cstdint>
#include <vector>

#include "common/vec3.h"

namespace gw::dem {

/// Spheres: one array per quantity. Rotational arrays are empty when the scene has no rotations.
struct Particles {
  std::vector<Vec3> position;          ///< centre [m]
  std::vector<Vec3> velocity;          ///< [m/s]
  std::vector<Vec3> force;             ///< total force [N]
  std::vector<Vec3> omega;             ///< angular velocity [rad/s] (rotating scenes only)
  std::vector<Vec3> torque;            ///< [N m] (rotating scenes only)
  std::vector<Vec3> velocity_pred;     ///< predicted end-of-step velocity for the dashpots (damped scenes only)
  std::vector<Vec3> omega_pred;        ///< predicted end-of-step angular velocity (scenes with γ_t > 0 only)
  std::vector<double> radius;          ///< a [m]
  std::vector<double> mass;            ///< m = ρ (4/3) π a³ [kg]
  std::vector<double> inv_mass;        ///< 1/m [1/kg]
  std::vector<double> inv_inertia;     ///< 1/I, I = (2/5) m a² [1/(kg m²)]

  std::size_t size() const { return position.size(); }
  /// Appends a sphere of radius `a` [m] and density `rho` [kg/m³] at rest.
  void add(const Vec3& x, double a, double rho);
  /// Renumbers the spheres: sphere k becomes the former sphere order[k] (`order` a permutation).
  void reorder(const std::vector<std::uint32_t>& order);
  /// Allocates (or frees) the rotational arrays.
  void enable_rotation(bool on);
  bool has_rotation() const { return omega.size() == size() && size() > 0; }
};

}  // namespace gw::dem
