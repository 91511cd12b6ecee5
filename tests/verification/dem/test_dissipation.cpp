// Verification: the dissipation that the force pass measures (System::dissipation, contact_sample.h)
// against closed forms, and the energy balance E(t) + D(t) − E0 of a packing.
//
// 1. Head-on collision, two spheres and a sphere on a wall (seed parameters, DashpotTension::kAllow):
//    the linear spring–dashpot returns the relative speed times r = exp(−η0 t_c) (seed §2.1), so the
//    dashpot takes E_in (1 − r²) of the kinetic energy of the relative motion E_in = ½ m_ij v². The
//    integrator's r is off by ≤ 2.2e-4 relative at t_c/50 (test_collision.cpp), which moves 1 − r² by
//    2 r²/(1 − r²) × 2.2e-4 ≤ 2.1e-3 (pair, r = 0.907; 2.9e-3 at the wall's r = 0.934); and the recorded
//    power uses the predicted velocity u instead of the synchronised v (engine.h), u − v = (dt²/2) ω² v
//    at the contact frequency ω, an excess of (ω dt)²/2 = 2.0e-3 (pair) of the dissipation. Asserted:
//    D within 5e-3 of E_in (1 − r²), the balance |E_out + D − E_in| within (ω dt)² E_in (1 − r²) (twice
//    the excess), and second order: halving dt divides the balance error by more than 3.
// 2. A block sliding on a wall (rotation locked, pressed by F_n = 0.01 N, μ = 0.5, v0 = 0.3 m/s, no
//    tangential dashpot): the Coulomb cut must account for μ F_n × the slip, the distance the block moved
//    minus the spring's own stretch ξ (contact_law.h sliding_loss). At the step where the block stops,
//    D_sliding equals μ F_n (Δx − ξ_x) to 1e-3: the force is −k_t ξ with ξ on the cone while sliding, so
//    the only difference is the last, partial step (v dt / slip = 1.2e-7 m / 9e-5 m ≈ 1.3e-3 of it is
//    sticking or sliding, weighted by less than one). And the kinetic energy ½ m v0² equals D_sliding plus
//    the spring's ½ k_t ξ² to 1e-3 (the normal direction is at rest at its equilibrium overlap, so its
//    dashpot takes ~0).
// 3. A frictional periodic packing of the seed (4 × 4 × 8 spheres at P0 = 62 kPa, γ_n = 0.04 kg/s, μ = 0.01
//    of the seed's Fig. 3 sweep) given random velocities (1e-3 m/s, 30 rad/s: the spins load the springs
//    to ~1e-7 m, beyond the cone μ f_n/k_t ≈ 1.2e-7 m at many contacts, so they slide), with γ_t = 0 (the AVX-512 run
//    kernel where the CPU has it) and γ_t = 0.05 kg/s (the batched kernel): the residual
//    R = E + D − E0 stays below (ω_max dt)² (D + E_wave), E_wave = E0 − E_static. Justification: the
//    dashpot power is recorded with u instead of v, an excess ≤ (ω_max dt)²/2 of D; velocity Verlet's
//    energy oscillates by O((ω dt)²) of the wave energy (shadow Hamiltonian, Hairer, Lubich & Wanner,
//    Geometric Numerical Integration, §IX.8); the sliding loss is consistent with the trapezoidal work to
//    O(dt²) per step. Second order is asserted again (halving dt divides max |R| by more than 3).
//    Measured (docs/benchmarks.md has the table): 7.3e-5 and 1.4e-4 of D + E_wave at the seed's dt. Not
//    asserted: with a tangential dashpot whose force alone reaches the cone (γ_t |v_t| ≳ μ f_n, e.g.
//    γ_t = 0.05 kg/s here) the spring on the cone, −(f_t + γ_t v_t)/k_t, flips side from step to step
//    and the balance closes only to first order (1.4e-2, then 7.0e-3 at dt/2).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "dem/contact_params.h"
#include "dem/diagnostics.h"
#include "dem/engine.h"
#include "dem/stability.h"
#include "dem_verification.h"

using namespace gw;
using namespace gw::dem;
using namespace gw::dem::test;

namespace {

/// One step of `e` at the dissipation-only sampling level (what dem_run runs between energy samples).
void dissipation_step(Engine& e) {
  ContactSample smp;
  smp.level = kSampleDissipation;
  e.step(smp);
}

struct CollisionEnergy {
  double e_in = 0, e_out = 0, dissipated = 0;  // kinetic energy before and after, D_dashpot [J]
};

/// A head-on collision at relative speed 0.1 m/s (two spheres, or a sphere on a fixed floor), stepped
/// at the dissipation level until 3 steps after the contact opened.
CollisionEnergy collide(bool wall, double dt) {
  System s = head_on(wall, 2.37 * 0.1 * dt, 0.1, seed_params(0.0));
  Engine e(s, dt);
  CollisionEnergy out;
  out.e_in = compute_energies(s).kinetic;
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    dissipation_step(e);
    const std::size_t n = s.counters.n_contacts + s.counters.n_wall_contacts;
    if (n > 0) touched = true;
    if (touched && n == 0) break;
  }
  REQUIRE(touched);
  for (int k = 0; k < 3; ++k) dissipation_step(e);
  out.e_out = compute_energies(s).total();
  out.dissipated = s.dissipation.dashpot;
  CHECK(s.dissipation.sliding == 0.0);
  return out;
}

void check_collision_dissipation(bool wall) {
  const double m_ij = wall ? sphere_mass() : 0.5 * sphere_mass();
  const double t_c = contact_time(kStiffness, kGamma, m_ij), r = restitution(kStiffness, kGamma, m_ij);
  const double omega = contact_frequency(kStiffness, kGamma, m_ij);
  double balance[2];
  for (int q = 0; q < 2; ++q) {
    const double dt = t_c / (50 << q);
    const CollisionEnergy c = collide(wall, dt);
    const double expect = c.e_in * (1 - r * r);
    balance[q] = std::abs(c.e_out + c.dissipated - c.e_in);
    std::printf("[measured] %s collision dt = t_c/%d: D = %.6e J vs E_in (1 - r^2) = %.6e J (rel. %+.2e); "
                "balance E_out + D - E_in = %+.3e J (%.2e of D, bound (omega dt)^2 = %.2e)\n",
                wall ? "wall" : "pair", 50 << q, c.dissipated, expect, c.dissipated / expect - 1,
                c.e_out + c.dissipated - c.e_in, balance[q] / expect, omega * omega * dt * dt);
    CHECK(c.dissipated == Approx(expect).epsilon(5e-3));
    CHECK(balance[q] < omega * omega * dt * dt * expect);
  }
  CHECK(balance[1] < balance[0] / 3);
}

struct PackingBalance {
  double max_residual = 0, dissipated = 0, sliding = 0, e_wave = 0, omega_max = 0;
  std::size_t max_sliding = 0;
};

/// The seed's frictional periodic packing with random velocities and spins, run for `n_steps` steps of
/// `dt` at the dissipation level, E + D − E0 sampled every `every` steps.
PackingBalance packing_balance(double gamma_t, double dt, int n_steps, int every) {
  ContactParams p = seed_params(0.01);
  p.gamma_t = gamma_t;
  System s = regular_packing(4, 4, 8, kSeedP0, true, p);
  Engine e(s, dt);
  PackingBalance out;
  out.omega_max = estimate_stability(s).omega_max;
  const double e_static = compute_energies(s).total();
  perturb(s, 5, 1e-3, 30.0);
  evaluate_forces_readonly(s, 0.0);  // F(0) and the dashpot power of the perturbed state
  const double e0 = compute_energies(s).total();
  out.e_wave = e0 - e_static;
  for (int k = 1; k <= n_steps; ++k) {
    dissipation_step(e);
    out.max_sliding = std::max(out.max_sliding, s.counters.n_sliding);
    if (k % every) continue;
    const double d = s.dissipation.dashpot + s.dissipation.sliding;
    out.max_residual = std::max(out.max_residual, std::abs(compute_energies(s).total() + d - e0));
  }
  out.dissipated = s.dissipation.dashpot + s.dissipation.sliding;
  out.sliding = s.dissipation.sliding;
  return out;
}

void check_packing_balance(double gamma_t) {
  double res[2];
  for (int q = 0; q < 2; ++q) {
    const double dt = kSeedDt / (1 << q);
    const PackingBalance b = packing_balance(gamma_t, dt, 1500 << q, 10 << q);
    const double w2 = b.omega_max * b.omega_max * dt * dt, bound = w2 * (b.dissipated + b.e_wave);
    res[q] = b.max_residual;
    std::printf("[measured] packing balance gamma_t = %g, dt = %.1e s: E_wave %.4e J, D %.4e J (sliding %.4e J, "
                "at most %zu sliding), max |E + D - E0| = %.3e J = %.2e (D + E_wave), bound (omega_max dt)^2 = %.2e\n",
                gamma_t, dt, b.e_wave, b.dissipated, b.sliding, b.max_sliding, b.max_residual,
                b.max_residual / (b.dissipated + b.e_wave), w2);
    REQUIRE(b.max_sliding > 0);      // the Coulomb cut is exercised
    CHECK(b.sliding > 1e-3 * b.dissipated);
    CHECK(b.dissipated > 0.1 * b.e_wave);  // the dashpots have had time to take a good part
    CHECK(b.max_residual < bound);
  }
  CHECK(res[1] < res[0] / 3);
}

}  // namespace

TEST_CASE("dashpot work of a two-sphere collision is E_in (1 - r^2)", "[verification][dem][energy]") {
  check_collision_dissipation(false);
}

TEST_CASE("dashpot work of a sphere-wall collision is E_in (1 - r^2)", "[verification][dem][energy]") {
  check_collision_dissipation(true);
}

TEST_CASE("sliding work of a block on a wall is mu F_n times the slip", "[verification][dem][energy]") {
  const double f_press = 0.01, v0 = 0.3, dt = kSeedDt;
  System s = sphere_on_wall(seed_params(0.5), f_press);
  s.particles.velocity[0] = {v0, 0, 0};
  Engine e(s, dt);
  s.particles.inv_inertia[0] = 0.0;  // rotation locked
  const double m = s.particles.mass[0], x0 = s.particles.position[0].x, mu_fn = s.params.mu * f_press;
  int k = 0;
  ContactSample smp;
  smp.level = kSampleDissipation;
  for (; k < 100000 && s.particles.velocity[0].x > 0; ++k)  // until the block stops
    step_with_external_force(e, {0, 0, -f_press}, &smp);
  REQUIRE(k > 100);
  const double xi = s.wall_spring[0][0].x, slip = s.particles.position[0].x - x0 - xi;
  const double e_spring = 0.5 * s.params.k_t * norm2(s.wall_spring[0][0]);
  const double e_kin0 = 0.5 * m * v0 * v0, e_kin = compute_energies(s).kinetic;
  std::printf("[measured] sliding block: %d steps, slip %.6e m, D_sliding = %.6e J vs mu F_n slip = %.6e J (rel. "
              "%+.2e); 1/2 m v0^2 = %.6e J vs D_sliding + spring %.6e J + kinetic %.3e J; D_dashpot %.3e J\n",
              k, slip, s.dissipation.sliding, mu_fn * slip, s.dissipation.sliding / (mu_fn * slip) - 1, e_kin0,
              e_spring, e_kin, s.dissipation.dashpot);
  CHECK(s.dissipation.sliding == Approx(mu_fn * slip).epsilon(1e-3));
  CHECK(s.dissipation.sliding + e_spring + e_kin + s.dissipation.dashpot == Approx(e_kin0).epsilon(1e-3));
  CHECK(s.dissipation.dashpot < 1e-6 * e_kin0);
}

TEST_CASE("energy balance of a damped frictional packing closes to the integrator's order, gamma_t = 0",
          "[verification][dem][energy]") {
  check_packing_balance(0.0);
}

TEST_CASE("energy balance of a damped frictional packing closes to the integrator's order, gamma_t > 0",
          "[verification][dem][energy]") {
  check_packing_balance(0.005);
}
