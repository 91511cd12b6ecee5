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
/// With `sample`, the step runs at its sampling level (contact_sample.h).
inline void step_with_external_force(Engine& e, const Vec3& f_ext, ContactSample* sample = nullptr) {
  System& s = e.system();
  const double h = 0.5 * e.dt();
  s.particles.force[0] += f_ext;
  if (sample) e.step(*sample);
  else e.step();
  s.particles.velocity[0] += (h * s.particles.inv_mass[0]) * f_ext;
}

/// Two spheres (or a sphere and a fixed floor) `gap` apart approaching head-on at relative speed `v_rel`
/// along z, in a 4 cm box.
inline System head_on(bool wall, double gap, double v_rel, const ContactParams& p) {
  System s;
  s.params = p;
  s.density = kDensity;
  s.box.lo = {-0.02, -0.02, -0.02};
  s.box.hi = {0.02, 0.02, 0.02};
  const double a = kRadius;
  if (wall) {
    s.walls = {floor_wall()};
    s.particles.add({0, 0, a + gap}, a, kDensity);
    s.particles.velocity[0] = {0, 0, -v_rel};
  } else {
    s.particles.add({0, 0, -(a + 0.5 * gap)}, a, kDensity);
    s.particles.add({0, 0, a + 0.5 * gap}, a, kDensity);
    s.particles.velocity[0] = {0, 0, 0.5 * v_rel};
    s.particles.velocity[1] = {0, 0, -0.5 * v_rel};
  }
  s.list = NeighbourList(0.2 * a);
  return s;
}

/// One sphere on a fixed floor (periodic in x and y) at the equilibrium overlap δ = F_n / k of a press
/// force `f_press`, so that the normal direction is at rest.
inline System sphere_on_wall(const ContactParams& p, double f_press) {
  System s;
  s.params = p;
  s.density = kDensity;
  s.box.lo = {-0.01, -0.01, -0.01};
  s.box.hi = {0.01, 0.01, 0.01};
  s.box.periodic = {true, true, false};
  s.walls = {floor_wall()};
  s.particles.add({0, 0, kRadius - f_press / p.k_n}, kRadius, kDensity);
  s.list = NeighbourList(0.2 * kRadius);
  return s;
}

}  // namespace gw::dem::test
