#include "dem/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "dem/contact_eval.h"
#include "dem/contact_point.h"

namespace gw::dem {
namespace {

/// Which degrees of freedom take part: bit 0 translations, bit 1 rotations.
enum Block { kTrans = 1, kRot = 2, kBoth = 3 };

/// The linearised contact network, gathered once for the many products of a Lanczos run: each closed
/// contact's particles (j < 0: a wall), normal and lever arms, and each particle's 1/sqrt(m) and 1/sqrt(I).
struct Network {
  struct Link {
    std::uint32_t i;
    std::int64_t j;
    Vec3 n;
    double arm_i, arm_j;
    double k_n, k_t;  ///< the law's incremental stiffnesses at this contact (contact_eval.h)
  };
  std::vector<Link> links;
  std::vector<double> sm, si;

  explicit Network(const System& s) {
    const Particles& P = s.particles;
    const std::size_t n = P.size();
    sm.resize(n), si.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      sm[i] = std::sqrt(P.inv_mass[i]);
      si[i] = P.inv_inertia.size() == n ? std::sqrt(P.inv_inertia[i]) : 0.0;
    }
    const auto& start = s.list.row_start();
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t e = start[i]; e < start[i + 1]; ++e) {
        const std::uint32_t j = s.list.partner()[e];
        const Vec3 l = pair_branch(P.position[i], P.position[j], s.list.shift(s.list.shift_code()[e]));
        const double r = norm(l), delta = P.radius[i] + P.radius[j] - r;
        if (delta > 0) {
          const Vec3 nrm = (1.0 / r) * l;
          const ContactEval c = evaluate_pair(s.params, P.radius[i], P.radius[j], delta, 0.0, nrm, {}, {}, false);
          links.push_back({i, j, nrm, pair_lever_arm(P.radius[i], delta), pair_lever_arm(P.radius[j], delta), c.k_n, c.k_t});
        }
      }
    for (std::size_t w = 0; w < s.walls.size(); ++w) {
      const Wall& wall = s.walls[w];
      const Vec3 nrm = wall_normal(wall);
      for (std::uint32_t i : s.wall_candidates[w]) {
        const double delta = wall_overlap(wall, P.position[i], P.radius[i]);
        if (delta > 0) {
          const ContactEval c = evaluate_wall(s.params, P.radius[i], delta, 0.0, nrm, {}, {}, false);
          links.push_back({i, -1, nrm, wall_lever_arm(P.radius[i], delta), 0.0, c.k_n, c.k_t});
        }
      }
    }
  }
};

/// y = M^{-1/2} K M^{-1/2} x for the linearised network; x, y hold 6 values per particle (u, θ).
template <bool kTangential, int kBlock>
void apply(const Network& net, const std::vector<double>& x, std::vector<double>& y) {
  constexpr bool kT = (kBlock & kTrans) != 0, kR = (kBlock & kRot) != 0;
  std::fill(y.begin(), y.end(), 0.0);
  auto u = [&](std::size_t i) { return Vec3{x[6 * i], x[6 * i + 1], x[6 * i + 2]} * net.sm[i]; };
  auto th = [&](std::size_t i) { return Vec3{x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]} * net.si[i]; };
  auto add = [&](std::size_t i, const Vec3& f, const Vec3& t) {
    for (int d = 0; d < 3; ++d) {
      if constexpr (kT) y[6 * i + d] -= net.sm[i] * f[d];
      if constexpr (kR) y[6 * i + 3 + d] -= net.si[i] * t[d];
    }
  };
  // One contact: relative displacement Δ = u_i − u_j − (arm_i θ_i + arm_j θ_j) × n (j may be a wall).
  for (const Network::Link& c : net.links) {
    Vec3 d = kT ? u(c.i) : Vec3{};
    Vec3 w = kR ? c.arm_i * th(c.i) : Vec3{};
    if (c.j >= 0) {
      if constexpr (kT) d -= u(static_cast<std::size_t>(c.j));
      if constexpr (kR) w += c.arm_j * th(static_cast<std::size_t>(c.j));
    }
    if constexpr (kTangential) d -= cross(w, c.n);
    const double dn = dot(d, c.n);
    Vec3 f = (-c.k_n * dn) * c.n;  // force on i
    Vec3 ft{};
    if constexpr (kTangential) ft = -c.k_t * (d - dn * c.n);
    f += ft;
    const Vec3 nxf = cross(c.n, ft);
    add(c.i, f, -c.arm_i * nxf);
    if (c.j >= 0) add(static_cast<std::size_t>(c.j), -1.0 * f, -c.arm_j * nxf);
  }
}

/// apply() with its compile-time choices made from the run-time ones.
void apply(const Network& net, bool tangential, int block, const std::vector<double>& x, std::vector<double>& y) {
  if (!tangential) apply<false, kTrans>(net, x, y);
  else if (block == kTrans) apply<true, kTrans>(net, x, y);
  else if (block == kRot) apply<true, kRot>(net, x, y);
  else apply<true, kBoth>(net, x, y);
}

/// Largest eigenvalue of a symmetric tridiagonal matrix (diagonal `a`, off-diagonal `b`) by bisection on
/// the Sturm sequence count (Golub & Van Loan, Matrix Computations, §8.4.1).
double tridiagonal_max_eigenvalue(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t m = a.size();
  double lo = a[0], hi = a[0];
  for (std::size_t k = 0; k < m; ++k) {  // Gershgorin bounds
    const double r = (k > 0 ? std::abs(b[k - 1]) : 0.0) + (k + 1 < m ? std::abs(b[k]) : 0.0);
    lo = std::min(lo, a[k] - r);
    hi = std::max(hi, a[k] + r);
  }
  auto count_above = [&](double x) {  // number of eigenvalues > x
    int neg = 0;
    double q = 1.0;
    for (std::size_t k = 0; k < m; ++k) {
      q = a[k] - x - (k > 0 ? b[k - 1] * b[k - 1] / q : 0.0);
      if (q == 0.0) q = 1e-300;
      if (q < 0) ++neg;
    }
    return static_cast<int>(m) - neg;
  };
  for (int it = 0; it < 200 && hi - lo > 1e-14 * std::max(std::abs(hi), 1.0); ++it) {
    const double mid = 0.5 * (lo + hi);
    (count_above(mid) > 0 ? lo : hi) = mid;
  }
  return hi;
}

/// Lanczos (no reorthogonalisation: ghosts do not move the extreme Ritz value) on the network operator.
double lanczos_max(const System& s, bool tangential, int block, int max_it, int* n_it) {
  const std::size_t dim = 6 * s.particles.size();
  if (dim == 0) return 0.0;
  const Network net(s);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> q(dim), q_prev(dim, 0.0), w(dim), alpha, beta;
  for (std::size_t k = 0; k < dim; ++k) {
    const bool rot = (k % 6) >= 3;
    q[k] = ((rot && (block & kRot)) || (!rot && (block & kTrans))) ? g(rng) : 0.0;
  }
  double nq = 0;
  for (double v : q) nq += v * v;
  for (double& v : q) v /= std::sqrt(nq);
  double b_prev = 0, top_prev = 0;
  const int m = static_cast<int>(std::min<std::size_t>(max_it, dim));
  for (int it = 0; it < m; ++it) {
    apply(net, tangential, block, q, w);
    double a = 0;
    for (std::size_t k = 0; k < dim; ++k) a += w[k] * q[k];
    double nb = 0;
    for (std::size_t k = 0; k < dim; ++k) {
      w[k] -= a * q[k] + b_prev * q_prev[k];
      nb += w[k] * w[k];
    }
    alpha.push_back(a);
    *n_it = it + 1;
    nb = std::sqrt(nb);
    if (nb < 1e-12 * std::abs(a) || it + 1 == m) break;
    // The top Ritz value grows monotonically to the top eigenvalue; once it has moved by less than
    // 1e-10 of itself over 10 iterations, later ones change dt_critical by less than that.
    if ((it + 1) % 10 == 0) {
      const double top = tridiagonal_max_eigenvalue(alpha, beta);
      if (std::abs(top - top_prev) <= 1e-10 * std::abs(top)) break;
      top_prev = top;
    }
    beta.push_back(nb);
    for (std::size_t k = 0; k < dim; ++k) {
      q_prev[k] = q[k];
      q[k] = w[k] / nb;
    }
    b_prev = nb;
  }
  beta.resize(alpha.size() > 0 ? alpha.size() - 1 : 0);
  return tridiagonal_max_eigenvalue(alpha, beta);
}

/// The same operator on two touching smallest particles and on one such particle touching a wall.
double isolated_pair_max(const System& s, bool tangential, int block) {
  if (s.particles.size() == 0) return 0.0;
  const std::size_t i_min = static_cast<std::size_t>(
      std::min_element(s.particles.mass.begin(), s.particles.mass.end()) - s.particles.mass.begin());
  const double a = s.particles.radius[i_min];
  const double rho = s.particles.mass[i_min] / ((4.0 / 3.0) * M_PI * a * a * a);
  System pair;
  pair.params = s.params;
  pair.box.lo = {-10 * a, -10 * a, -10 * a};
  pair.box.hi = {10 * a, 10 * a, 10 * a};
  pair.particles.add({0, 0, 0}, a, rho);
  // Touching (the linear law's stiffness does not depend on the overlap), or for Hertz–Mindlin at the
  // reference overlap, the stiffest the scene's contacts are expected to reach.
  const double delta = s.params.hertz_mindlin() ? s.params.hm.reference_overlap : 2 * a * 1e-9;
  pair.particles.add({0, 0, 2 * a - delta}, a, rho);
  pair.list = NeighbourList(0.1 * a);
  pair.list.build(pair.particles.position, pair.particles.radius, pair.box);
  int it = 0;
  double lam = lanczos_max(pair, tangential, block, 12, &it);
  System wall_sys = pair;
  wall_sys.particles = Particles{};
  wall_sys.particles.add({0, 0, a - (s.params.hertz_mindlin() ? delta : a * 1e-9)}, a, rho);
  Wall w;
  w.axis = 2;
  w.side = -1;
  w.area = 1;
  wall_sys.walls = {w};
  wall_sys.wall_candidates = {{0}};
  wall_sys.list.build(wall_sys.particles.position, wall_sys.particles.radius, wall_sys.box);
  return std::max(lam, lanczos_max(wall_sys, tangential, block, 6, &it));
}

/// Spectral radius of the one-step map of the engine's scheme on x'' = −ω² x − c x', state (x, v, a):
/// v½ = v + (dt/2) a, x' = x + dt v½, v_pred = v½ + (dt/2) a, a' = −ω² x' − c v_pred, v' = v½ + (dt/2) a'.
double spectral_radius(double omega, double c, double dt) {
  double m[3][3];
  for (int col = 0; col < 3; ++col) {
    // Basis (x, v/ω, a/ω²) keeps the entries of comparable size (a similarity: same spectrum).
    const double x = col == 0, v = omega * (col == 1), a = omega * omega * (col == 2);
    const double vh = v + 0.5 * dt * a, x1 = x + dt * vh, vp = vh + 0.5 * dt * a;
    const double a1 = -omega * omega * x1 - c * vp;
    m[0][col] = x1;
    m[1][col] = (vh + 0.5 * dt * a1) / omega;
    m[2][col] = a1 / (omega * omega);
  }
  // ρ = lim ||M^k||^{1/k}: square 40 times, renormalising, and accumulate the logarithms.
  double log_norm = 0;
  for (int it = 0; it < 40; ++it) {
    double sq[3][3] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) sq[i][j] += m[i][k] * m[k][j];
    double nrm = 0;
    for (auto& row : sq)
      for (double v : row) nrm = std::max(nrm, std::abs(v));
    if (nrm == 0) return 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = sq[i][j] / nrm;
    log_norm = 2 * log_norm + std::log(nrm);
  }
  return std::exp(log_norm / std::pow(2.0, 40));
}

}  // namespace

std::vector<double> network_stiffness_product(const System& s, const std::vector<double>& x) {
  Network net(s);
  std::fill(net.sm.begin(), net.sm.end(), 1.0);  // K x, not M^{-1/2} K M^{-1/2} x
  std::fill(net.si.begin(), net.si.end(), 1.0);
  std::vector<double> y(x.size());
  apply(net, s.params.k_t > 0 && s.params.mu > 0, kBoth, x, y);
  return y;
}

double damped_verlet_limit(double omega, double c) {
  if (omega <= 0) return INFINITY;
  double lo = 0.0, hi = 2.0 / omega * 1.5;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (spectral_radius(omega, c, mid) <= 1.0 + 1e-9 ? lo : hi) = mid;
  }
  return lo;
}

StabilityReport estimate_stability(const System& s, int max_iterations) {
  StabilityReport r;
  const bool tangential = s.params.k_t > 0 && s.params.mu > 0;
  int it = 0;
  auto top = [&](int block) {
    return std::sqrt(std::max(lanczos_max(s, tangential, block, max_iterations, &it),
                              isolated_pair_max(s, tangential, block)));
  };
  r.omega_translation = top(kTrans);
  r.omega_rotation = tangential ? top(kRot) : 0.0;
  r.omega_max = tangential ? top(kBoth) : r.omega_translation;
  r.n_iterations = it;
  r.dt_critical_undamped = r.omega_max > 0 ? 2.0 / r.omega_max : INFINITY;  // |1 − ω²dt²/2| ≤ 1 (Verlet)
  const double ratio = std::max(s.params.gamma_n / s.params.k_n, tangential ? s.params.gamma_t / s.params.k_t : 0.0);
  r.zeta_max = 0.5 * r.omega_max * ratio;
  r.dt_critical = damped_verlet_limit(r.omega_max, r.omega_max * r.omega_max * ratio);
  return r;
}

}  // namespace gw::dem
