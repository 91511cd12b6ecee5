// Verification: Coulomb stick–slip on a wall, the angular momentum given by a tangential impulse, and a
// sliding sphere that ends up rolling (v = (5/7) v0).
//
// Set-up common to all three: one sphere of the seed (a = 1 mm, ρ = 2000, k = 1e5, k_t = 0.2 k) on a fixed
// lower z wall. A constant external force through the centre (press force F_n along −z, push F_t along +x)
// is added to velocity Verlet exactly (dem_verification.h: the force enters both half kicks).
//
// 1. Coulomb, rotation locked (1/I = 0, so the sphere is a sliding block and the tangential contact force
//    balances the push), F_n = 0.01 N (δ = 1e-7 m), μ = 0.5, γ_n = 0.04, γ_t = 0.05 kg/s; the push is ramped
//    from 0 to 2 μ F_n over 0.05 s ≈ 400 tangential periods (2π √(m/k_t) = 1.3e-4 s), so the response is
//    quasi-static: the dynamic lag of the spring force behind the push is ~ (dF/dt)/(ω_t k_t) · k_t ≈ 1e-3
//    μ F_n and decays with γ_t. Asserted: while F_t < 0.98 μ F_n the contact sticks (no sliding step) and
//    the contact force balances the push, |f_t + F_t| < 0.01 μ F_n; once F_t > 1.02 μ F_n it slides and
//    |f_t| = μ f_n to 1e-12 relative at every step (f_n, f_t read from the contact force); the sliding
//    velocity gained after onset equals ∫(F_t − μ f_n) dt / m to 1 % (trapezoidal sum over the steps).
// 2. Tangential impulse: oblique impact on the wall (v = (v0, 0, −v0), v0 = 0.1 m/s, no spin, γ = 0,
//    μ = 0.1 so that it slides throughout: the slip velocity falls by 7 μ v0 (1 + r) / 2 < v0). The
//    friction impulse J_t acts at the contact point, arm b = a − δ/2 below the centre, so the angular
//    momentum about the centre gains L = −b n × J_t with J_t = m Δv_t measured from the linear momentum:
//    I Δω_y = b m |Δv_x|. b varies with δ ≤ v0/ω ≈ 1e-6 m, i.e. by ≤ 5e-4 a, so we use b = a and a
//    tolerance of 1e-3. Coulomb: |J_t| = μ J_n (sliding throughout) to 1 % (the spring needs a few steps to
//    reach the cone at first contact).
// 3. Rolling: F_n = 0.01 N, μ = 0.5, v0 = 0.1 m/s, ω0 = 0, γ_t = 0.05 kg/s. While sliding, friction μ F_n
//    decelerates the centre, m dv = −f dt, and spins the sphere up, I dω = b f dt, so I ω + m b v = m b v0
//    (angular momentum about the contact point is conserved; the press force and the normal reaction are
//    collinear). Slip stops when v = b ω, hence v_final = v0 / (1 + I/(m b²)) = v0 / (1 + (2/5)(a/b)²)
//    → (5/7) v0 for b → a (b = a − δ/2, δ/a = 1e-4 changes 5/7 by 3e-5). After slip stops the contact
//    sticks and the released tangential spring oscillates, damped by γ_t. Asserted: at the end v is
//    (5/7) v0 (the b-corrected value) to 2e-3 and the slip v − a ω is below 1e-3 v0 (Cundall–Strack spring
//    oscillations decay as exp(−γ_t t/(2 m_eff)); after 0.01 s they are far below this).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "dem_verification.h"

using namespace gw;
using namespace gw::dem;
using namespace gw::dem::test;


TEST_CASE("Coulomb: a sphere pressed on a wall sticks below mu f_n and slides at mu f_n", "[verification][dem]") {
  ContactParams p = seed_params(0.5);
  p.gamma_t = 0.05;
  const double f_press = 0.01, dt = kSeedDt, ramp = 0.05;
  System s = sphere_on_wall(p, f_press);
  Engine e(s, dt);
  s.particles.inv_inertia[0] = 0.0;  // rotation locked: a block on a plane
  const double m = s.particles.mass[0], f_limit = p.mu * f_press;
  const auto n_steps = static_cast<std::int64_t>(std::llround(ramp / dt));
  std::int64_t n_stick = 0, n_slide = 0, onset = -1;
  double worst_balance = 0, worst_cone = 0, impulse = 0, v_onset = 0, prev_excess = 0;
  for (std::int64_t k = 0; k < n_steps; ++k) {
    const double push = 2.0 * f_limit * (s.time + 0.5 * dt) / ramp;  // mid-step value of the ramp
    step_with_external_force(e, {push, 0, -f_press});
    const Vec3 f = s.particles.force[0];  // the wall contact force at the new positions
    const double f_n = f.z, f_t = std::hypot(f.x, f.y);
    const double push_now = 2.0 * f_limit * s.time / ramp;
    if (push_now < 0.98 * f_limit) {
      ++n_stick;
      CHECK(s.counters.n_sliding == 0);
      worst_balance = std::max(worst_balance, std::abs(f.x + push_now) / f_limit);
    } else if (push_now > 1.02 * f_limit) {
      ++n_slide;
      CHECK(s.counters.n_sliding == 1);
      worst_cone = std::max(worst_cone, std::abs(f_t / (p.mu * f_n) - 1));
      const double excess = push_now + f.x;  // F_t − μ f_n (f.x < 0 opposes the push)
      if (onset < 0) {
        onset = k;
        v_onset = s.particles.velocity[0].x;
      } else {
        impulse += 0.5 * (excess + prev_excess) * dt;
      }
      prev_excess = excess;
    }
  }
  const double dv = s.particles.velocity[0].x - v_onset, dv_expect = impulse / m;
  std::printf("[measured] Coulomb: stick steps %lld, worst |f_t + F_t|/(mu F_n) = %.2e; slide steps %lld, worst "
              "| |f_t|/(mu f_n) - 1 | = %.2e; sliding dv = %.6e m/s vs impulse/m = %.6e m/s\n",
              static_cast<long long>(n_stick), worst_balance, static_cast<long long>(n_slide), worst_cone, dv,
              dv_expect);
  REQUIRE(n_stick > 1000);
  REQUIRE(n_slide > 1000);
  CHECK(worst_balance < 0.01);
  CHECK(worst_cone < 1e-12);
  CHECK(dv == Approx(dv_expect).epsilon(0.01));
  CHECK(dv > 0);
}

TEST_CASE("a tangential impulse gives the angular momentum b n x J", "[verification][dem]") {
  ContactParams p = seed_params(0.1, 0.0);
  const double v0 = 0.1, dt = 1e-7;
  System s = sphere_on_wall(p, 0.0);
  s.particles.position[0].z = kRadius + 2.5 * v0 * dt;
  s.particles.velocity[0] = {v0, 0, -v0};
  Engine e(s, dt);
  const double m = s.particles.mass[0], I = 1.0 / s.particles.inv_inertia[0];
  REQUIRE(I == Approx(0.4 * m * kRadius * kRadius).epsilon(1e-14));
  bool touched = false;
  for (int k = 0; k < 5000; ++k) {
    e.step();
    if (s.counters.n_wall_contacts) touched = true;
    if (touched && !s.counters.n_wall_contacts) break;
  }
  REQUIRE(touched);
  REQUIRE(s.counters.n_wall_contacts == 0);
  const Vec3 v = s.particles.velocity[0], w = s.particles.omega[0];
  const double j_t = m * (v.x - v0), j_n = m * (v.z + v0);
  const double L_expect = kRadius * m * std::abs(v.x - v0);  // |−a n × J_t|, along +y
  std::printf("[measured] impulse: J_n = %.6e, J_t = %.6e (J_t/J_n = %.6f, mu = %.2f), I w_y = %.6e vs a |J_t| = %.6e\n",
              j_n, j_t, -j_t / j_n, p.mu, I * w.y, L_expect);
  CHECK(j_t < 0);                           // friction opposes the slip
  CHECK(-j_t / j_n == Approx(p.mu).epsilon(0.01));
  CHECK(I * w.y == Approx(L_expect).epsilon(1e-3));  // spin in the rolling sense (+y for motion along +x)
  CHECK(std::abs(w.x) < 1e-9 * std::abs(w.y));
  CHECK(std::abs(w.z) < 1e-9 * std::abs(w.y));
  CHECK(v.x - kRadius * w.y > 0);  // still slipping at the end: slid throughout
}

TEST_CASE("a sliding sphere ends up rolling at 5/7 of its initial speed", "[verification][dem]") {
  ContactParams p = seed_params(0.5);
  p.gamma_t = 0.05;
  const double f_press = 0.01, v0 = 0.1, dt = kSeedDt;
  System s = sphere_on_wall(p, f_press);
  Engine e(s, dt);
  s.particles.velocity[0] = {v0, 0, 0};
  const double a = kRadius, delta = f_press / p.k_n, b = a - 0.5 * delta;
  const double v_expect = v0 / (1.0 + 0.4 * (a / b) * (a / b));
  double t_roll = -1;
  for (int k = 0; k < 25000; ++k) {  // 0.01 s
    step_with_external_force(e, {0, 0, -f_press});
    if (t_roll < 0 && s.counters.n_sliding == 0) t_roll = s.time;
  }
  const double v = s.particles.velocity[0].x, w = s.particles.omega[0].y;
  const double t_roll_expect = 2.0 * v0 * s.particles.mass[0] / (7.0 * p.mu * f_press);  // Δv = (2/7) v0 at μ F_n / m
  std::printf("[measured] rolling: v = %.6f m/s vs (5/7) v0 = %.6f m/s (b-corrected %.6f), slip v - a w = %.2e m/s, "
              "slip stopped at t = %.3e s (expected %.3e s)\n",
              v, 5.0 / 7.0 * v0, v_expect, v - a * w, t_roll, t_roll_expect);
  CHECK(v == Approx(v_expect).epsilon(2e-3));
  CHECK(std::abs(v - a * w) < 1e-3 * v0);
  CHECK(t_roll == Approx(t_roll_expect).epsilon(0.05));
}
