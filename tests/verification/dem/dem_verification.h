#pragma once
// Shared set-up for the DEM verification tests: the seed's parameters (Mouraille & Luding §2.2), small
// regular packings, random perturbations, and velocity Verlet with a constant external force.
#include <cstdio>
#include <random>

#include "dem/diagnostics.h"
#include "dem/engine.h"
#include "dem/regular_packing.h"
#include "dem/system.h"

namespace gw::dem::test {

constexpr double kRadius = 1e-3;     ///< a [m]
constexpr double kDensity = 2000;    ///< ρ [kg/m³]
constexpr double kStiffness = 1e5;   ///< k [N/m]
constexpr double kGamma = 0.04;      ///< γ0 [kg/s]
constexpr double kSeedDt = 4e-7;     ///< the seed's time step [s]
constexpr double kSeedP0 = 62e3;     ///< P0 [Pa]

/// m = ρ (4/3) π a³.
inline double sphere_mass(double a = kRadius, double rho = kDensity) { return rho * (4.0 / 3.0) * M_PI * a * a * a; }

/// The seed's contact parameters: k, γ0, k_t = 0.2 k, μ.
/// A fixed floor: the plane z = 0, particles above it.
inline Wall floor_wall() {
  Wall w;
  w.name = "floor";
  w.axis = 2;
  w.side = -1;
  w.position0 = w.position = 0.0;
  w.area = 1.0;
  return w;
}

inline ContactParams seed_params(double mu = 0.5, double gamma_n = kGamma) {
  ContactParams p;
  p.k_n = kStiffness;
  p.gamma_n = gamma_n;
  p.k_t = 0.2 * kStiffness;
  p.mu = mu;
  return p;
}

/// A regular packing of n_x × n_y × n_layers spheres at pressure P0.
inline System regular_packing(int n_x, int n_y, int n_layers, double p0, bool periodic_z, const ContactParams& p) {
  System s;
  s.params = p;
  RegularPackingSpec spec;
  spec.n_x = n_x;
  spec.n_y = n_y;
  spec.n_layers = n_layers;
  spec.radius = kRadius;
  spec.density = kDensity;
  spec.pressure = p0;
  spec.periodic_z = periodic_z;
  build_regular_packing(spec, p.k_n, s);
  s.list = NeighbourList(0.2 * kRadius);
  return s;
}

/// Adds uniform random velocities in [−v, v]³ (and angular velocities in [−w, w]³ if rotations are on).
inline void perturb(System& s, std::uint64_t seed, double v, double w = 0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& vi : s.particles.velocity) vi += Vec3{v * u(rng), v * u(rng), v * u(rng)};
  for (auto& wi : s.particles.omega) wi += Vec3{w * u(rng), w * u(rng), w * u(rng)};
}

/// Velocity Verlet with a constant external force on particle 0 (through the centre, no torque):
/// the force array carries the contact forces F; adding F_ext before the first half kick and
/// correcting the second half kick by h F_ext / m is exactly velocity Verlet with F + F_ext.
inline void step_with_external_force(Engine& e, const Vec3& f_ext) {
  System& s = e.system();
  const double h = 0.5 * e.dt();
  s.particles.force[0] += f_ext;
  e.step();
  s.particles.velocity[0] += (h * s.particles.inv_mass[0]) * f_ext;
}

}  // namespace gw::dem::test
