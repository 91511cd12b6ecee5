#pragma once
/// \file law_derivative.h
/// For tests of the linearised contact network (the stability operator, the contact Hessian) against the
/// contact law: a small frictional cluster on a wall, the DEM's forces and torques after one step from a
/// state displaced along q (so that the law, differentiated numerically, gives −dF/dq q), and the pairs'
/// pre-stress term that the linearised operators leave out.
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "dem/contact_eval.h"
#include "dem/contact_forces.h"
#include "dem/contact_point.h"
#include "dem/system.h"

namespace gw::test {

using namespace gw::dem;

inline constexpr double kDt = 1e-7;  // the step of law_forces [s]

/// Four spheres on a bottom wall at z = 0, two of them touching it, three touching each other; with the
/// linear law, or with `hertz` the Hertz–Mindlin law (E* = 1e9 Pa, G* = 4e8 Pa: k_n ≈ 4e3–6e3 N/m at
/// these overlaps, the nonlinear force's curvature resolved by the central difference to ~(h/δ)²).
inline System cluster(bool hertz = false) {
  System s;
  s.params.k_n = 1e5, s.params.k_t = 3e4, s.params.mu = 1e6;  // μ large: every contact sticks
  if (hertz) {
    s.params.law = ContactLawKind::kHertzMindlin;
    s.params.hm.e_star = 1e9, s.params.hm.g_star = 4e8, s.params.hm.density = 2000;
  }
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
inline std::vector<double> law_forces(const System& s0, const std::vector<double>& q, double h) {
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
inline std::vector<double> geometric_product(const System& s, const std::vector<double>& q) {
  const Particles& P = s.particles;
  std::vector<double> y(q.size(), 0.0);
  for (std::size_t e = 0; e < s.list.n_pairs(); ++e) {
    const std::uint32_t i = s.list.first()[e], j = s.list.partner()[e];
    const Vec3 l = pair_branch(P.position[i], P.position[j], s.list.shift(s.list.shift_code()[e]));
    const double r = norm(l), delta = P.radius[i] + P.radius[j] - r;
    if (delta <= 0) continue;
    const Vec3 n = (1.0 / r) * l;
    const Vec3 du{q[6 * i] - q[6 * j], q[6 * i + 1] - q[6 * j + 1], q[6 * i + 2] - q[6 * j + 2]};
    const double f_n = evaluate_pair(s.params, P.radius[i], P.radius[j], delta, 0.0, n, {}, {}, false).f_n;
    const Vec3 g = (-f_n / r) * (du - dot(du, n) * n);  // −(f_n/r) Δu_⊥, f_n the law's static force
    for (int d = 0; d < 3; ++d) y[6 * i + d] += g[d], y[6 * j + d] -= g[d];
  }
  return y;
}

/// Largest |a − b| over the force rows (t = 0) or torque rows (t = 1), relative to the largest |b| there.
inline double worst(const std::vector<double>& a, const std::vector<double>& b, int t) {
  double err = 0, scale = 1e-300;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (static_cast<int>((k % 6) / 3) == t) err = std::max(err, std::abs(a[k] - b[k])), scale = std::max(scale, std::abs(b[k]));
  return err / scale;
}


/// A random direction q: 6 values per particle, u ~ N(0, 1) and θ ~ N(0, 1) / a (a ≈ 1 mm), seed fixed.
inline std::vector<double> random_direction(std::size_t n_particles) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> q(6 * n_particles);
  for (std::size_t k = 0; k < q.size(); ++k) q[k] = (k % 6) < 3 ? g(rng) : 1e3 * g(rng);
  return q;
}

/// −dF/dq q of the law by central differences with step h (see law_forces).
inline std::vector<double> law_derivative(const System& s, const std::vector<double>& q, double h) {
  const std::vector<double> fp = law_forces(s, q, h), fm = law_forces(s, q, -h);
  std::vector<double> d(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) d[k] = -(fp[k] - fm[k]) / (2 * h);
  return d;
}

}  // namespace gw::test
