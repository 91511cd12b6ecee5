// Verification: head-on collisions of two spheres and of a sphere with a wall against the closed forms
// of the linear spring–dashpot (seed §2.1):  ω = √(k/m_ij − η0²), η0 = γ0/(2 m_ij), t_c = π/ω,
// r = exp(−η0 t_c). With DashpotTension::kAllow the engine integrates exactly this linear ODE while
// δ > 0, so t_c and r are the exact continuous-time values and only the integrator's error remains.
//
// Seed parameters a = 1 mm, ρ = 2000 kg/m³ (m = 8.3776e-6 kg), k = 1e5 N/m, γ0 = 0.04 kg/s:
//   pair (m_ij = m/2 = 4.1888e-6 kg): η0 = 4774.6 1/s, ω = 1.54436e5 rad/s, t_c = 2.0343e-5 s, r = 0.9074;
//   wall (m_ij = m):                   η0 = 2387.3 1/s, ω = 1.09228e5 rad/s, t_c = 2.8762e-5 s, r = 0.9337.
// The seed prints t_c = 2.25e-5 s and r = 0.9. Its r is our 0.907 rounded to one digit; its t_c is 10.6 %
// above ours and is not reproduced by either m_ij = m/2 (2.03e-5 s) or m_ij = m (2.88e-5 s, the wall
// value): it corresponds to an effective mass k (t_c/π)² = 5.13e-6 kg = 1.22 m/2, e.g. a reduced mass
// from a slightly larger radius (a ≈ 1.07 mm) or a different definition of the contact duration. We test
// our formula (the seed's own closed form with the seed's parameters); the seed's printed t_c is
// reported, not asserted.
//
// Measurement: the contact start and end are the zero crossings of δ(t) = 2a − |x_1 − x_0| (or
// a − (z − z_wall)), linearly interpolated between the bracketing steps. Before the contact the motion is
// free flight, so the start crossing is exact; at the end the interpolation error is O(dt² δ̈) with
// δ̈ = γ δ̇/m_ij small at δ = 0, ≲ 1e-5 t_c here. r = −v'_n/v_n from the free-flight velocities before and
// after.
//
// The engine evaluates the dashpots with the predicted end-of-step velocity (engine.cpp,
// predict_velocities); an earlier version used the half-step velocity, which acts like a stiffness raised
// by 2 η0 (dt/2) and shortened the contact by a first-order η0 dt/2 (−1.14e-3 at t_c/50, missing the
// issue's 1e-3). With the prediction only second-order errors remain. Measured (Release):
//   pair: t_c/50: t_c −1.62e-4, r −2.17e-4;  t_c/100: −4.02e-5, −5.39e-5;  t_c/200: −1.00e-5, −1.34e-5.
//   γ0 = 0: t_c error −1.645e-4 at t_c/50 = Verlet's phase error −(ω dt)²/24 exactly.
// The test asserts |t_c error| and |r error| < 1e-3 at every dt (the tolerance at t_c/50), the
// t_c error within 30 % of −(ω dt)²/24 (the dashpot adds only an O(η0² dt²) part, 2 % here; a first-order
// lag would be 7× the model and fail), and second-order convergence (each halving of dt divides both
// errors by more than 3, i.e. order > 1.58). Without the dashpot only Verlet's (ω dt)²/24 remains
// (asserted to 15 %).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "dem/contact_params.h"
#include "dem/engine.h"
#include "dem_verification.h"

using namespace gw;
using namespace gw::dem;
using namespace gw::dem::test;

namespace {

struct Collision {
  double t_c = 0, r = 0;
};

/// Two spheres (or a sphere and a fixed wall) approaching head-on at relative speed `v_rel`.
Collision collide(bool wall, double dt, double gamma_n = kGamma, double v_rel = 0.1) {
  const double a = kRadius;
  // Start 3.37 steps of free flight before touching, so the crossing falls inside a step.
  System s = head_on(wall, 3.37 * v_rel * dt, v_rel, seed_params(0.0, gamma_n));  // frictionless: normal law only
  Engine e(s, dt);
  auto overlap = [&] {
    return wall ? a - s.particles.position[0].z
                : 2 * a - (s.particles.position[1].z - s.particles.position[0].z);
  };
  auto approach_speed = [&] {
    return wall ? -s.particles.velocity[0].z : s.particles.velocity[0].z - s.particles.velocity[1].z;
  };
  const double v_in = approach_speed();
  double t_start = -1, t_end = -1, d_prev = overlap(), t_prev = s.time;
  for (int k = 0; k < 100000 && t_end < 0; ++k) {
    e.step();
    const double d = overlap();
    if (t_start < 0 && d_prev <= 0 && d > 0) t_start = t_prev + (s.time - t_prev) * (-d_prev) / (d - d_prev);
    if (t_start >= 0 && d_prev > 0 && d <= 0) t_end = t_prev + (s.time - t_prev) * d_prev / (d_prev - d);
    d_prev = d;
    t_prev = s.time;
  }
  REQUIRE(t_start >= 0);
  REQUIRE(t_end > t_start);
  e.run(3);  // free flight
  REQUIRE(overlap() < 0);
  return {t_end - t_start, -approach_speed() / v_in};
}

void check_collision(bool wall) {
  const double m = sphere_mass();
  const double m_ij = wall ? m : 0.5 * m;
  const double t_c = contact_time(kStiffness, kGamma, m_ij);
  const double r = restitution(kStiffness, kGamma, m_ij);
  const double eta = damping_rate(kGamma, m_ij), omega = contact_frequency(kStiffness, kGamma, m_ij);
  // The closed forms, as stated in the header.
  CHECK(t_c == Approx(wall ? 2.8762e-5 : 2.0343e-5).epsilon(1e-4));
  CHECK(r == Approx(wall ? 0.9337 : 0.9074).epsilon(1e-4));
  const int div[3] = {50, 100, 200};
  double err_t[3], err_r[3];
  for (int q = 0; q < 3; ++q) {
    const double dt = t_c / div[q];
    const Collision c = collide(wall, dt);
    err_t[q] = c.t_c / t_c - 1;
    err_r[q] = c.r / r - 1;
    // Error model: Verlet's phase error −(ω dt)²/24 (the predicted dashpot velocity leaves no lag).
    const double model = -omega * omega * dt * dt / 24;
    std::printf("[measured] %s collision, dt = t_c/%d: t_c = %.6e s (rel. err %+.3e, model %+.3e), "
                "r = %.6f (rel. err %+.3e)\n",
                wall ? "wall" : "pair", div[q], c.t_c, err_t[q], model, c.r, err_r[q]);
    CHECK(err_t[q] == Approx(model).epsilon(0.3));
    CHECK(std::abs(err_t[q]) < 1e-3);
    CHECK(std::abs(err_r[q]) < 1e-3);
  }
  // Convergence: each halving of dt divides the errors by more than 3 (order > 1.58: second order).
  for (int q = 0; q < 2; ++q) {
    CHECK(std::abs(err_t[q + 1]) < std::abs(err_t[q]) / 3);
    CHECK(std::abs(err_r[q + 1]) < std::abs(err_r[q]) / 3);
  }
  (void)eta;

  // Without the dashpot the only error is Verlet's (second order), and the collision is elastic.
  const double t_c0 = contact_time(kStiffness, 0.0, m_ij);
  const double w0 = std::sqrt(kStiffness / m_ij);
  double r_err0[2];
  for (int q = 0; q < 2; ++q) {
    const double dt = t_c0 / div[q];
    const Collision c = collide(wall, dt, 0.0);
    const double e = c.t_c / t_c0 - 1, model = -w0 * w0 * dt * dt / 24;
    std::printf("[measured] %s collision, gamma = 0, dt = t_c/%d: t_c rel. err %+.3e (model %+.3e), r - 1 = %+.3e\n",
                wall ? "wall" : "pair", div[q], e, model, c.r - 1);
    CHECK(e == Approx(model).epsilon(0.15));
    // Symplectic, but the force has a kink at δ = 0 (its slope jumps from 0 to k), which costs an energy
    // error of higher order at entry and exit (measured 4.4e-6 at t_c/50, falling ~8x per halving).
    CHECK(std::abs(c.r - 1) < 1e-5);
    r_err0[q] = std::abs(c.r - 1);
  }
  CHECK(r_err0[1] < r_err0[0] / 4);
}

}  // namespace

TEST_CASE("two-particle head-on collision: t_c and r of the linear spring-dashpot", "[verification][dem]") {
  check_collision(false);
}

TEST_CASE("sphere-wall collision: t_c and r with reduced mass m", "[verification][dem]") {
  check_collision(true);
}

TEST_CASE("dashpot tension clipping shortens the contact and raises the restitution", "[verification][dem]") {
  // With kClip the force is max(0, k δ + γ δ̇): near the end of the collision the attractive part of the
  // dashpot force is not applied, so less momentum is taken back and r_clip > r (Schwager & Pöschel 2007),
  // while r_clip < 1 because the dashpot still dissipates during the repulsive part. The margin 1e-3 is
  // well below the expected increase (the attractive impulse of the seed's law is a few per cent of the
  // rebound momentum at r ≈ 0.9) and well above the integrator error at t_c/200 (< 1e-4, see above).
  const double m_ij = 0.5 * sphere_mass();
  const double t_c = contact_time(kStiffness, kGamma, m_ij), r = restitution(kStiffness, kGamma, m_ij);
  System s;
  s.params = seed_params(0.0);
  s.params.tension = DashpotTension::kClip;
  s.density = kDensity;
  s.box.lo = {-0.02, -0.02, -0.02};
  s.box.hi = {0.02, 0.02, 0.02};
  const double dt = t_c / 200, v = 0.05;
  s.particles.add({0, 0, -(kRadius + 1.1 * v * dt)}, kRadius, kDensity);
  s.particles.add({0, 0, kRadius + 1.1 * v * dt}, kRadius, kDensity);
  s.particles.velocity[0] = {0, 0, v};
  s.particles.velocity[1] = {0, 0, -v};
  s.list = NeighbourList(0.2 * kRadius);
  Engine e(s, dt);
  std::size_t tension = 0;
  for (int k = 0; k < 600; ++k) {
    e.step();
    tension += s.counters.n_tension;
  }
  const double r_clip = (s.particles.velocity[1].z - s.particles.velocity[0].z) / (2 * v);
  std::printf("[measured] kClip restitution %.6f vs kAllow closed form %.6f\n", r_clip, r);
  CHECK(tension == 0);  // never attractive
  CHECK(r_clip > r * (1 + 1e-3));
  CHECK(r_clip < 1.0);
}
