// Unit tests of the contact laws as pure functions (dem/contact_law.h) and of the objectivity of the
// force evaluation (dem/engine.h, evaluate_forces_readonly) under a rigid rotation of a contact pair.
//
// What is checked and why the tolerances are what they are:
//  * normal_force: f_n = k δ + γ δ̇ evaluated on exactly representable inputs; compared to the same
//    expression with a relative tolerance of 1e-15 (one rounding of a product and a sum). kClip must
//    return exactly 0 for an attractive result and leave repulsive results untouched.
//  * tangential_force: below the Coulomb cone the spring is ξ_new = ξ + v_t dt and f_t = −k_t ξ_new − γ_t v_t
//    (1e-14 relative: a few roundings); at the cone |f_t| = μ f_n to 1e-14 relative and the stored spring
//    reproduces the capped force (−k_t ξ − γ_t v_t = f_t); with f_n ≤ 0 no friction is possible.
//  * rotate_spring / a contact rotated rigidly step by step (v_t = 0 for a rigid rotation): |ξ| and hence
//    |f_t| are kept to 1e-12 relative after 10^4 steps (each step rescales, so errors do not accumulate
//    beyond round-off), ξ stays in the tangent plane (ξ·n / |ξ| < 1e-12), and for a rotation about an
//    axis normal to ξ the spring follows the rotation exactly (projection + rescale is exact there).
//  * objectivity of the full force evaluation: rotating positions, velocities, angular velocities and the
//    stored spring of a frictional pair by a rotation R rotates the forces and torques by R (R f, 1e-12
//    relative to |f|: a handful of roundings in coordinates of order 1e-3 m) and keeps |f_n|, |f_t|.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "dem/contact_law.h"
#include "dem/hertz_mindlin_law.h"
#include "dem/engine.h"
#include "dem/system.h"

using namespace gw;
using namespace gw::dem;

namespace {

using Mat3 = std::array<Vec3, 3>;  // rows

Mat3 rotation_matrix(Vec3 axis, double angle) {  // Rodrigues
  const double n = norm(axis);
  axis = (1.0 / n) * axis;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  return {Vec3{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
          Vec3{t * x * y + s * z, t * y * y + c, t * y * z - s * x},
          Vec3{t * x * z - s * y, t * y * z + s * x, t * z * z + c}};
}
Vec3 rot(const Mat3& R, const Vec3& v) { return {dot(R[0], v), dot(R[1], v), dot(R[2], v)}; }

ContactParams frictional_params() {
  ContactParams p;
  p.k_n = 1e5;
  p.gamma_n = 0.04;
  p.k_t = 2e4;
  p.gamma_t = 0.01;
  p.mu = 0.5;
  return p;
}

}  // namespace

TEST_CASE("normal force: linear spring-dashpot, kAllow and kClip", "[unit][dem][contact]") {
  ContactParams p = frictional_params();
  const double delta = 1e-6, vdot = 0.25;  // approaching: repulsive spring and dashpot
  CHECK(normal_force(p, delta, vdot) == Approx(p.k_n * delta + p.gamma_n * vdot).epsilon(1e-15));
  // Separating fast: k δ + γ δ̇ = 0.1 − 0.04 = 0.06 > 0 at δ̇ = −1, attractive at δ̇ = −5.
  const double f_sep = normal_force(p, delta, -1.0);
  CHECK(f_sep == Approx(0.1 - 0.04).epsilon(1e-14));
  const double f_att = normal_force(p, delta, -5.0);
  CHECK(f_att == Approx(0.1 - 0.2).epsilon(1e-14));
  CHECK(f_att < 0);  // the seed's law (kAllow) lets the dashpot pull
  p.tension = DashpotTension::kClip;
  CHECK(normal_force(p, delta, -5.0) == 0.0);             // never attractive
  CHECK(normal_force(p, delta, -1.0) == f_sep);            // repulsive values untouched
  CHECK(normal_force(p, delta, vdot) == Approx(p.k_n * delta + p.gamma_n * vdot).epsilon(1e-15));
}

TEST_CASE("tangential force: sticks below mu f_n, slides at exactly mu f_n", "[unit][dem][contact]") {
  const ContactParams p = frictional_params();
  const Vec3 n{0, 0, 1};
  const double f_n = 0.1, dt = 1e-7;
  SECTION("stick: pure Cundall-Strack spring plus dashpot") {
    const Vec3 xi{1e-7, -2e-7, 0}, vt{1e-3, 2e-3, 0};
    const TangentialResult r = tangential_force(p, n, vt, f_n, xi, dt);
    const Vec3 xi_new = xi + dt * vt;
    const Vec3 f_expect = -p.k_t * xi_new - p.gamma_t * vt;
    REQUIRE(norm(f_expect) < p.mu * f_n);
    CHECK_FALSE(r.sliding);
    CHECK(norm(r.spring - xi_new) <= 1e-14 * norm(xi_new));
    CHECK(norm(r.force - f_expect) <= 1e-14 * norm(f_expect));
  }
  SECTION("slide: capped at the cone, spring consistent with the capped force") {
    const Vec3 xi{3e-6, 1e-6, 0}, vt{0.02, -0.01, 0};
    const TangentialResult r = tangential_force(p, n, vt, f_n, xi, dt);
    const Vec3 f_trial = -p.k_t * (xi + dt * vt) - p.gamma_t * vt;
    REQUIRE(norm(f_trial) > p.mu * f_n);
    CHECK(r.sliding);
    CHECK(norm(r.force) == Approx(p.mu * f_n).epsilon(1e-14));
    // Direction unchanged by the cap.
    CHECK(dot(r.force, f_trial) == Approx(norm(r.force) * norm(f_trial)).epsilon(1e-14));
    // The stored spring reproduces the capped force: −k_t ξ − γ_t v_t = f_t.
    const Vec3 f_from_spring = -p.k_t * r.spring - p.gamma_t * vt;
    CHECK(norm(f_from_spring - r.force) <= 1e-12 * norm(r.force));
  }
  SECTION("just below and just above the cone") {
    const double f_max = p.mu * f_n;
    ContactParams q = p;
    q.gamma_t = 0;
    const Vec3 xi_below{0.999 * f_max / q.k_t, 0, 0}, xi_above{1.001 * f_max / q.k_t, 0, 0};
    const TangentialResult below = tangential_force(q, n, {}, f_n, xi_below, dt);
    const TangentialResult above = tangential_force(q, n, {}, f_n, xi_above, dt);
    CHECK_FALSE(below.sliding);
    CHECK(norm(below.force) == Approx(0.999 * f_max).epsilon(1e-14));
    CHECK(above.sliding);
    CHECK(norm(above.force) == Approx(f_max).epsilon(1e-14));
  }
  SECTION("no normal force, no friction") {
    const TangentialResult r = tangential_force(p, n, {0.01, 0, 0}, -0.05, {1e-6, 0, 0}, dt);
    CHECK(r.sliding);
    CHECK(norm(r.force) == 0.0);
  }
}

TEST_CASE("spring rotation keeps |xi| and the tangent plane under a rigid rotation", "[unit][dem][contact]") {
  const ContactParams p = frictional_params();
  const double f_n = 0.1, dt = 4e-7;
  const Vec3 n0{0, 0, 1};
  SECTION("rotation about an axis normal to xi: the spring follows exactly") {
    const Vec3 xi0{2e-6, 0, 0};  // |f_t| = 0.04 < μ f_n = 0.05: sticking
    const Vec3 axis{0, 1, 0};
    const int n_steps = 10000;
    const double total = 0.5 * M_PI;
    Vec3 xi = xi0;
    for (int k = 1; k <= n_steps; ++k) {
      const Vec3 n = rot(rotation_matrix(axis, total * k / n_steps), n0);
      // A rigid rotation has no relative velocity at the contact point: v_t = 0.
      const TangentialResult r = tangential_force(p, n, {}, f_n, xi, dt);
      REQUIRE_FALSE(r.sliding);
      xi = r.spring;
    }
    const Vec3 n_end = rot(rotation_matrix(axis, total), n0);
    const Vec3 xi_expect = rot(rotation_matrix(axis, total), xi0);
    CHECK(norm(xi) == Approx(norm(xi0)).epsilon(1e-12));
    CHECK(std::abs(dot(xi, n_end)) <= 1e-12 * norm(xi0));
    CHECK(norm(xi - xi_expect) <= 1e-10 * norm(xi0));
  }
  SECTION("general axis: magnitude and tangency kept") {
    const Vec3 xi0{1.5e-6, -1e-6, 0};
    const Vec3 axis{0.3, -0.8, 0.5};
    Vec3 xi = xi0;
    const double f0 = norm(-p.k_t * xi0);
    for (int k = 1; k <= 10000; ++k) {
      const Vec3 n = rot(rotation_matrix(axis, 2.0 * k / 10000), n0);
      const TangentialResult r = tangential_force(p, n, {}, f_n, xi, dt);
      xi = r.spring;
      REQUIRE(std::abs(dot(xi, n)) <= 1e-12 * norm(xi0));
      REQUIRE(norm(r.force) == Approx(f0).epsilon(1e-12));
    }
    CHECK(norm(xi) == Approx(norm(xi0)).epsilon(1e-12));
  }
  SECTION("a spring along n is dropped") {
    CHECK(norm(rotate_spring({0, 0, 1e-6}, n0)) == 0.0);
    CHECK(norm(rotate_spring({}, n0)) == 0.0);
  }
}

TEST_CASE("rigid rotation of a contacting pair rotates the forces and keeps their magnitudes",
          "[unit][dem][contact]") {
  // Two spheres in contact, sticking, with a stored spring, arbitrary velocities and spins.
  auto make = [](const Mat3& R, const Vec3& centre) {
    System s;
    s.params = frictional_params();
    s.density = 2000;
    s.box.lo = centre - Vec3{0.05, 0.05, 0.05};
    s.box.hi = centre + Vec3{0.05, 0.05, 0.05};
    const double a = 1e-3, r = 2 * a - 2e-6;
    const Vec3 l0{0.6 * r, 0.0, 0.8 * r};  // x_i − x_j before rotation
    s.particles.add(centre + rot(R, 0.5 * l0), a, 2000);
    s.particles.add(centre + rot(R, -0.5 * l0), a, 2000);
    s.list = NeighbourList(0.2 * a);
    Engine engine(s, 1e-7);  // allocates springs and rotations
    s.particles.velocity[0] = rot(R, Vec3{1e-3, -2e-3, 5e-4});
    s.particles.velocity[1] = rot(R, Vec3{-3e-4, 1e-3, 0});
    s.particles.omega[0] = rot(R, Vec3{0.3, 0.1, -0.2});
    s.particles.omega[1] = rot(R, Vec3{-0.1, 0.4, 0.2});
    REQUIRE(s.pair_spring.size() == 1);
    const Vec3 n0 = (1.0 / norm(l0)) * l0;
    const Vec3 xi0{4e-7, 1e-7, -4e-7 * 0.6 / 0.8};  // ⟂ n0
    REQUIRE(std::abs(dot(xi0, n0)) < 1e-20);
    s.pair_spring.edit()[0] = rot(R, xi0);
    evaluate_forces_readonly(s, 0.0);
    return s;
  };
  const Mat3 I = rotation_matrix({0, 0, 1}, 0.0);
  const Mat3 R = rotation_matrix({1, -2, 0.5}, 2.1);
  const Vec3 c{0.01, 0.02, 0.03};
  const System s0 = make(I, c), s1 = make(R, c);
  REQUIRE(s0.counters.n_contacts == 1);
  REQUIRE(s1.counters.n_contacts == 1);
  REQUIRE(s0.counters.n_sliding == 0);
  for (int i = 0; i < 2; ++i) {
    const Vec3 f0 = s0.particles.force[i], f1 = s1.particles.force[i];
    const Vec3 t0 = s0.particles.torque[i], t1 = s1.particles.torque[i];
    CHECK(norm(f1 - rot(R, f0)) <= 1e-12 * norm(f0));
    CHECK(norm(t1 - rot(R, t0)) <= 1e-12 * norm(t0));
    CHECK(norm(f1) == Approx(norm(f0)).epsilon(1e-12));
    CHECK(norm(t0) > 0);
  }
  // The normal and tangential parts separately.
  auto split = [](const System& s) {
    const Vec3 l = s.particles.position[0] - s.particles.position[1];
    const Vec3 n = (1.0 / norm(l)) * l;
    const Vec3 f = s.particles.force[0];
    return std::array<double, 2>{dot(f, n), norm(f - dot(f, n) * n)};
  };
  const auto a0 = split(s0), a1 = split(s1);
  CHECK(a1[0] == Approx(a0[0]).epsilon(1e-12));
  CHECK(a1[1] == Approx(a0[1]).epsilon(1e-10));
  CHECK(a0[1] > 0);
}

// Hertz–Mindlin (dem/hertz_mindlin_law.h): the normal force, its stiffness and energy are one family
// (k_n = dF/dδ and F = dE/dδ, checked by central differences to 1e-8: the h² error at h = 1e-4 δ is
// 1e-9 relative); the tangential spring is incremental, dF_t = −k_t(a_c) dξ with k_t = 8 G* a_c: a change
// of the overlap alone keeps the force, and the next displacement meets the new stiffness.
TEST_CASE("Hertz-Mindlin law: force, stiffness and energy agree, and the tangential spring is incremental", "[unit][dem][hertz]") {
  ContactParams p;
  p.law = ContactLawKind::kHertzMindlin;
  p.hm.e_star = 3.6e10, p.hm.g_star = 1.5e10, p.hm.density = 2500;
  p.mu = 0.5;
  const double a = 1e-4, delta = 2e-8, r_star = 0.5 * a;
  const auto at = [&](double d) { return HertzMindlinLaw::at(p, a, a, d); };
  const auto force = [&](double d) { return HertzMindlinLaw::elastic_normal(p, at(d), d); };
  const auto energy = [&](double d) { return HertzMindlinLaw::normal_energy(p, at(d), d); };
  CHECK(force(delta) == Approx(4.0 / 3.0 * p.hm.e_star * std::sqrt(r_star) * std::pow(delta, 1.5)).epsilon(1e-14));
  const double h = 1e-4 * delta;
  CHECK((force(delta + h) - force(delta - h)) / (2 * h) == Approx(at(delta).k_n).epsilon(1e-8));
  CHECK((energy(delta + h) - energy(delta - h)) / (2 * h) == Approx(force(delta)).epsilon(1e-8));
  CHECK(HertzMindlinLaw::normal(p, at(delta), delta, 0.0) == force(delta));
  CHECK(HertzMindlinLaw::normal(p, at(-1e-9), -1e-9, -1.0) == 0.0);  // open: a_c = 0, no dashpot either

  const Vec3Of<double> n{0.0, 0.0, 1.0}, vt{1e-3, 0.0, 0.0}, zero{0.0, 0.0, 0.0};
  const double dt = 1e-8, shift = 1e-3 * dt;  // the tangential displacement of one step [m]
  Vec3Of<double> s = zero, f = zero;
  const double fn = force(delta);
  REQUIRE_FALSE(law_tangential<HertzMindlinLaw>(p, at(delta), n, vt, zero, fn, dt, s, f));
  const double k_t = 8.0 * p.hm.g_star * at(delta).a;
  CHECK(f.x == Approx(-k_t * shift).epsilon(1e-14));
  // The spring's energy factor: |f_t|² / (2 k_t) = h |ζ|².
  CHECK(HertzMindlinLaw::spring_energy(p, a, a, delta) * dot(s, s) == Approx(f.x * f.x / (2 * k_t)).epsilon(1e-12));
  // Overlap ×4 (a_c ×2), no tangential motion: the force is kept.
  const double delta2 = 4 * delta, fx = f.x;
  REQUIRE_FALSE(law_tangential<HertzMindlinLaw>(p, at(delta2), n, zero, zero, force(delta2), dt, s, f));
  CHECK(f.x == Approx(fx).epsilon(1e-14));
  // The next step's displacement meets the stiffness at a_c ×2.
  REQUIRE_FALSE(law_tangential<HertzMindlinLaw>(p, at(delta2), n, vt, zero, force(delta2), dt, s, f));
  CHECK(f.x - fx == Approx(-2.0 * k_t * shift).epsilon(1e-9));
  // Coulomb: a large displacement caps |f_t| at μ f_n and leaves the spring on the cone, −8 G* ζ = f_t.
  const Vec3Of<double> fast{10.0, 0.0, 0.0};
  REQUIRE(law_tangential<HertzMindlinLaw>(p, at(delta2), n, fast, zero, force(delta2), dt, s, f));
  CHECK(f.x == Approx(-p.mu * force(delta2)).epsilon(1e-14));
  CHECK(-8.0 * p.hm.g_star * s.x == Approx(f.x).epsilon(1e-14));
}
