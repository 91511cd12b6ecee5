// The linearised contact network of the stability estimate (dem/stability.h, network_stiffness_product)
// checked against the contact law itself, differentiated numerically: the DEM's force passes
// (pair_forces, wall_forces, contact_law.h) evaluated on a small frictional cluster on a wall, displaced
// by ±h along a random direction q = (u, θ) per particle with the velocities q h / dt over one step (so
// that the tangential springs, zero before, become the contact-point displacement, v_t dt), give
// −dF/dq q by central differences. The operator leaves out the pre-stress (geometric) term of each pair,
// −(f_n/r)(I − n⊗n)(u_i − u_j) on i (the normal turns as the branch does; a wall's normal does not), so
// that term is added to its product here, from the law's f_n. What is compared is then the normal and
// tangential springs and every lever arm: a pair's a − δ/2 and a wall's a − δ (common/contact_geometry.h).
//
// Overlaps of 8–20 µm on radii of 0.9–1.1 mm (δ/a ≈ 1e-2), so that a wrong arm (a − δ/2 on a wall)
// changes the torques by ≈ 5e-3 and a missing geometric term the forces by ≈ f_n/(k r) ≈ 5e-3. The step
// h = 1e-10 m keeps every contact closed; the central difference is exact for the linear parts and its
// h² error is ~ (h/r)² ≈ 1e-14; round-off in δ (a few ulps of r, 4e-19 m, times k) over 2h gives
// ≈ 2e-9 of the products. Bound 1e-7.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dem/contact_forces.h"
#include "dem/contact_point.h"
#include "dem/engine.h"
#include "dem/stability.h"

using namespace gw;
using namespace gw::dem;

namespace {

constexpr double kDt = 1e-7;

/// Four spheres on a bottom wall at z = 0, two of them touching it, three touching each other.
System cluster() {
  System s;
  s.params = {1e5, 0.0, 3e4, 0.0, 1e6, DashpotTension::kAllow};  // μ large: every contact sticks
  s.density = 2000;
  s.box.lo = {-0.01, -0.01, -0.01};
  s.box.hi = {0.01, 0.01, 0.01};
  const double a[4] = {1.0e-3, 0.9e-3, 1.1e-3, 1.0e-3};
  auto unit = [](Vec3 v) { return (1.0 / norm(v)) * v; };
  const Vec3 x0{0, 0, a[0] - 1e-5};
  const Vec3 x1 = x0 + (a[0] + a[1] - 2e-5) * unit({1, 0.3, 0.8});
  const Vec3 x2 = x0 + (a[0] + a[2] - 1.5e-5) * unit({-0.5, 0.7, 0.6});
  const Vec3 x3{-2.1e-3, 0.9e-3, a[3] - 0.8e-5};
  for (const auto& [x, r] : {std::pair{x0, a[0]}, {x1, a[1]}, {x2, a[2]}, {x3, a[3]}}) s.particles.add(x, r, s.density);
  Wall w;
  w.name = "bottom", w.axis = 2, w.side = -1, w.area = 4e-4;
  s.walls = {w};
  s.list = NeighbourList(0.2e-3);
  return s;
}

/// Forces and torques (6 per particle) of the law after one step from the state displaced by h q.
std::vector<double> law_forces(const System& s0, const std::vector<double>& q, double h) {
  System s = s0;
  Particles& P = s.particles;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 u{q[6 * i], q[6 * i + 1], q[6 * i + 2]}, th{q[6 * i + 3], q[6 * i + 4], q[6 * i + 5]};
    P.position[i] += h * u;
    P.velocity[i] = (h / kDt) * u, P.omega[i] = (h / kDt) * th;
  }
  P.velocity_pred = P.velocity, P.omega_pred = P.omega;
  StepCounters c;
  pair_forces<true, false>(s, kDt, c);
  wall_forces<true, false>(s, kDt, c);
  std::vector<double> f(6 * P.size());
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int d = 0; d < 3; ++d) f[6 * i + d] = P.force[i][d], f[6 * i + 3 + d] = P.torque[i][d];
  return f;
}

/// The pairs' pre-stress term, +(f_n/r)(I − n⊗n)(u_i − u_j) on i and its opposite on j, times −1 (K q).
std::vector<double> geometric_product(const System& s, const std::vector<double>& q) {
  const Particles& P = s.particles;
  std::vector<double> y(q.size(), 0.0);
  for (std::size_t e = 0; e < s.list.n_pairs(); ++e) {
    const std::uint32_t i = s.list.first()[e], j = s.list.partner()[e];
    const Vec3 l = pair_branch(P.position[i], P.position[j], s.list.shift(s.list.shift_code()[e]));
    const double r = norm(l), delta = P.radius[i] + P.radius[j] - r;
    if (delta <= 0) continue;
    const Vec3 n = (1.0 / r) * l;
    const Vec3 du{q[6 * i] - q[6 * j], q[6 * i + 1] - q[6 * j + 1], q[6 * i + 2] - q[6 * j + 2]};
    const Vec3 g = (-s.params.k_n * delta / r) * (du - dot(du, n) * n);  // −(f_n/r) Δu_⊥, f_n = k δ
    for (int d = 0; d < 3; ++d) y[6 * i + d] += g[d], y[6 * j + d] -= g[d];
  }
  return y;
}

/// Largest |a − b| over the force rows (t = 0) or torque rows (t = 1), relative to the largest |b| there.
double worst(const std::vector<double>& a, const std::vector<double>& b, int t) {
  double err = 0, scale = 1e-300;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (static_cast<int>((k % 6) / 3) == t) err = std::max(err, std::abs(a[k] - b[k])), scale = std::max(scale, std::abs(b[k]));
  return err / scale;
}

}  // namespace

TEST_CASE("the stability operator is the numerical derivative of the contact law, arms and springs",
          "[unit][dem][stability]") {
  System s = cluster();
  Engine engine(s, kDt);  // the list, the wall candidates, zero springs and the rotational arrays
  StepCounters c;
  pair_forces<true, false>(s, kDt, c);
  wall_forces<true, false>(s, kDt, c);
  REQUIRE(c.n_wall_contacts == 2);
  REQUIRE(c.n_contacts >= 2);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> q(6 * s.particles.size());
  for (std::size_t k = 0; k < q.size(); ++k) q[k] = (k % 6) < 3 ? g(rng) : 1e3 * g(rng);  // θ ~ u / a
  const double h = 1e-10;
  const std::vector<double> fp = law_forces(s, q, h), fm = law_forces(s, q, -h);
  std::vector<double> numeric(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) numeric[k] = -(fp[k] - fm[k]) / (2 * h);
  std::vector<double> expected = network_stiffness_product(s, q);
  const std::vector<double> geo = geometric_product(s, q);
  for (std::size_t k = 0; k < q.size(); ++k) expected[k] += geo[k];
  CHECK(worst(numeric, expected, 0) < 1e-7);
  CHECK(worst(numeric, expected, 1) < 1e-7);
  // The geometric term is what the operator leaves out, and it is resolved here (not round-off).
  CHECK(worst(network_stiffness_product(s, q), expected, 0) > 1e-4);
}
