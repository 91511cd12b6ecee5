// Unit test of the batched pair kernel (dem/contact_forces.h, pair_forces) against a direct evaluation of
// the contact law written here in Vec3 arithmetic, pair by pair, from its defining formulas
// (contact_law.h: linear spring–dashpot normal force; the spring projected onto the tangent plane and
// rescaled to its old length, advanced by v_t dt, f_t = −k_t ξ − γ_t v_t,d, capped at μ f_n).
//
// The kernel evaluates the same formulas in another order (one division shared by 1/r and the spring's
// rescale factor, the Coulomb limit applied afterwards to the sliding lanes only, the tangential dashpot
// skipped when γ_t = 0), so the comparison is to round-off, relative to the largest force, torque or
// spring. The overlap δ = a_i + a_j − r carries an absolute error of a few ulps of r, k ε r ≈ 4e-14 N
// against forces up to 2 N, and 2e-14 is what is observed; the bound 1e-12 leaves a factor 50, while a
// wrong term (a missing dashpot, a wrong lever arm, the mid-step instead of the predicted velocity) is off
// by more than 1e-4.
//
// The scene: 300 separate sphere pairs with random radii (0.9–1.1 mm), random overlaps (some open), random
// velocities, predicted velocities, spins and stored springs, the springs tilted out of the tangent
// plane by up to 42° and large enough that about two thirds of the contacts slide; some pairs straddle a
// periodic face (image shift). Both the frictional kernel with a tangential dashpot and the one without
// (γ_t = 0) are checked, for the forces, torques, new springs and the contact and sliding counts.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "dem/contact_forces.h"
#include "dem/diagnostics.h"
#include "dem/engine.h"
#include "dem/pair_kernel_avx512.h"
#include "dem/pair_runs.h"
#include "dem/regular_packing.h"
#include "dem/system.h"

using namespace gw;
using namespace gw::dem;

namespace {

struct Expected {
  std::vector<Vec3> force, torque, spring;
  std::size_t n_contacts = 0, n_sliding = 0;
};

/// The law for one pair e of the list, from its formulas; adds into `ex` and sets ex.spring[e].
void reference_pair(const System& s, std::size_t e, double dt, Expected& ex) {
  const Particles& P = s.particles;
  const ContactParams& p = s.params;
  const std::uint32_t i = s.list.first()[e], j = s.list.partner()[e];
  const Vec3 l = P.position[i] - P.position[j] + s.list.shift(s.list.shift_code()[e]);
  const double r = norm(l), delta = P.radius[i] + P.radius[j] - r;
  if (delta <= 0) {
    ex.spring[e] = Vec3{};
    return;
  }
  ++ex.n_contacts;
  const Vec3 n = (1.0 / r) * l;
  const double fn = p.k_n * delta - p.gamma_n * dot(P.velocity_pred[i] - P.velocity_pred[j], n);
  const double arm_i = P.radius[i] - 0.5 * delta, arm_j = P.radius[j] - 0.5 * delta;
  auto tangential = [&](const Vec3& dv, const Vec3& wi, const Vec3& wj) {
    const Vec3 vc = dv - cross(arm_i * wi + arm_j * wj, n);
    return vc - dot(vc, n) * n;
  };
  const Vec3 vt = tangential(P.velocity[i] - P.velocity[j], P.omega[i], P.omega[j]);
  const Vec3 vt_d = tangential(P.velocity_pred[i] - P.velocity_pred[j], P.omega_pred[i], P.omega_pred[j]);
  const Vec3 xi0 = s.pair_spring.list()[e], proj = xi0 - dot(xi0, n) * n;
  Vec3 xi = (norm(proj) > 0 ? norm(xi0) / norm(proj) : 0.0) * proj + dt * vt;
  Vec3 ft = -p.k_t * xi - p.gamma_t * vt_d;
  const double f_max = p.mu * std::max(fn, 0.0);  // no friction under an attractive normal force
  if (norm(ft) > f_max) {
    ++ex.n_sliding;
    ft = (f_max / norm(ft)) * ft;
    xi = (-1.0 / p.k_t) * (ft + p.gamma_t * vt_d);
  }
  const Vec3 f = fn * n + ft;
  ex.force[i] += f;
  ex.force[j] -= f;
  ex.torque[i] -= arm_i * cross(n, ft);
  ex.torque[j] -= arm_j * cross(n, ft);
  ex.spring[e] = xi;
}

System make_pairs(double gamma_t, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.9e-3, 1.1e-3), gap(-2e-5, 5e-6);
  System s;
  s.params = {1e5, 0.04, 2e4, gamma_t, 0.3, DashpotTension::kAllow, ContactLawKind::kLinear, {}};
  s.box.hi = {0.1, 0.1, 0.03};
  s.box.periodic = {true, true, true};
  s.list = NeighbourList(0.1e-3);
  for (int c = 0; c < 300; ++c) {  // pair centres 10 mm apart: pairs do not touch each other
    const Vec3 centre{(c % 10) * 0.01 + (c % 7 == 0 ? 0.0 : 0.005), ((c / 10) % 10) * 0.01 + 0.005,
                      (c / 100) * 0.01 + 0.005};
    Vec3 dir{u(rng), u(rng), u(rng)};
    dir = (1.0 / norm(dir)) * dir;
    const double a1 = radius(rng), a2 = radius(rng), d = a1 + a2 - std::abs(gap(rng)) * (c % 5 == 0 ? -1 : 1);
    s.particles.add(s.box.wrap(centre + (0.5 * d) * dir), a1, 2000);
    s.particles.add(s.box.wrap(centre - (0.5 * d) * dir), a2, 2000);
  }
  return s;
}

void randomise_state(System& s, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double scale) { return Vec3{scale * u(rng), scale * u(rng), scale * u(rng)}; };
  Particles& P = s.particles;
  P.velocity_pred.resize(P.size());
  P.omega_pred.resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.velocity[i] = vec(0.05), P.velocity_pred[i] = vec(0.05);
    P.omega[i] = vec(50.0), P.omega_pred[i] = vec(50.0);
  }
  for (std::size_t e = 0; e < s.pair_spring.size(); ++e) {
    const std::uint32_t i = s.list.first()[e], j = s.list.partner()[e];
    const Vec3 l = P.position[i] - P.position[j] + s.list.shift(s.list.shift_code()[e]);
    const Vec3 n = (1.0 / norm(l)) * l;
    Vec3 t = cross(n, vec(1.0));
    t = (1.0 / norm(t)) * t;
    // |ξ| up to 3e-5 m (k_t |ξ| up to 0.6 N, as large as μ f_n at the largest overlap 2e-5 m, so that
    // about two thirds of the contacts slide), tilted out of the tangent plane by up to 42°.
    s.pair_spring.edit()[e] = (3e-5 * std::abs(u(rng))) * (t + (0.9 * u(rng)) * n);
  }
}

/// Largest |a_k − b_k| relative to the largest |b_k|.
double worst(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double err = 0, scale = 0;
  for (std::size_t k = 0; k < a.size(); ++k) err = std::max(err, norm(a[k] - b[k])), scale = std::max(scale, norm(b[k]));
  return err / scale;
}

/// Largest |v − v0 − h F/m| (and the same for ω with T/I) relative to the largest |h F/m|: the half
/// kick a kernel applied (h = 0: none).
double kick_error(const System& s, const std::vector<Vec3>& v0, const std::vector<Vec3>& w0, double h) {
  const Particles& P = s.particles;
  double err = 0, scale = 1e-300;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 dv = (h * P.inv_mass[i]) * P.force[i];
    err = std::max(err, norm(P.velocity[i] - v0[i] - dv)), scale = std::max(scale, norm(dv));
    if (!w0.empty()) {
      const Vec3 dw = (h * P.inv_inertia[i]) * P.torque[i];
      err = std::max(err, norm(P.omega[i] - w0[i] - dw) * norm(dv) / std::max(norm(dw), 1e-300));
    }
  }
  return h == 0 ? err : err / scale;
}

/// The seed's regular packing, 10 × 9 × 8 spheres (rows of 10 as in the seed's, so that runs of 8
/// straddle rows and the row ends' periodic images take the patched lanes, flipped ones included),
/// fully periodic, with radii varied by ±5 % (so
/// a_i ≠ a_j and some contacts open) and springs and velocities as in randomise_state.
System make_lattice(double gamma_t) {
  System s;
  s.params = {1e5, 0.04, 2e4, gamma_t, 0.3, DashpotTension::kAllow, ContactLawKind::kLinear, {}};
  RegularPackingSpec spec;
  spec.n_x = 10, spec.n_y = 9, spec.n_layers = 8, spec.pressure = 62e3, spec.periodic_z = true;
  build_regular_packing(spec, s.params.k_n, s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> f(0.95, 1.05);
  for (double& a : s.particles.radius) a *= f(rng);
  s.list = NeighbourList(0.2e-3);
  return s;
}

void check_kernel(double gamma_t, bool lattice) {
  std::mt19937_64 rng(gamma_t > 0 ? 11 : 12);
  System s = lattice ? make_lattice(gamma_t) : make_pairs(gamma_t, rng);
  Engine engine(s, 1e-7);  // builds the list, allocates springs and rotations
  if (lattice) {
    // Most pairs of a lattice lie in translation runs, the path of the vectorised kernel that loads
    // 8 consecutive particles at once (pair_runs.h); the row ends' images are patched lanes, seen
    // from i or flipped; the rest are gathered in leftover groups. Each path is exercised here.
    const PairRuns runs = find_translation_runs(s.list);
    CHECK(runs.n_leftovers() * 10 < s.list.n_pairs());
    CHECK(runs.n_runs() > 100);
    const auto n_flipped = static_cast<std::size_t>(
        std::count_if(runs.patches.begin(), runs.patches.end(), [](const auto& p) { return p.flip != 0; }));
    CHECK(n_flipped > 20);
    CHECK(runs.patches.size() > n_flipped + 20);
    CHECK(runs.n_groups() > 0);
  } else {
    REQUIRE(s.list.n_pairs() == 300);
  }
  randomise_state(s, rng);
  const double dt = 1e-7;
  Expected ex{std::vector<Vec3>(s.particles.size()), std::vector<Vec3>(s.particles.size()),
              std::vector<Vec3>(s.list.n_pairs())};
  for (std::size_t e = 0; e < s.list.n_pairs(); ++e) reference_pair(s, e, dt, ex);
  for (auto& f : s.particles.force) f = Vec3{};
  for (auto& t : s.particles.torque) t = Vec3{};
  StepCounters c;
  // With a half kick: the vectorised kernel applies it while it writes the sums (and says so), the
  // batched one leaves it to the caller.
  const double h = 1e-4;
  const std::vector<Vec3> v0 = s.particles.velocity, w0 = s.particles.omega;
  const bool kicked = pair_forces<true, true>(s, dt, c, h);
  if (kHaveAvx512PairKernel && lattice && gamma_t == 0) CHECK(kicked);
  if (!kicked) CHECK(kick_error(s, v0, w0, 0.0) == 0.0);
  else CHECK(kick_error(s, v0, w0, h) < 1e-12);
  CHECK(c.n_contacts == ex.n_contacts);
  CHECK(c.n_sliding == ex.n_sliding);
  CHECK(ex.n_sliding > 30);                    // the Coulomb branch is exercised
  CHECK(ex.n_sliding + 30 < ex.n_contacts);    // and so is sticking
  CHECK(ex.n_contacts + 30 < s.list.n_pairs());  // and open pairs
  // Every spring and force is checked, not only the counts: a run lane that read the wrong particle
  // or wrote the wrong spring is off by far more than the bound.
  CHECK(worst(s.particles.force, ex.force) < 1e-12);
  CHECK(worst(s.particles.torque, ex.torque) < 1e-12);
  CHECK(worst(s.pair_spring.list(), ex.spring) < 1e-12);
}

}  // namespace

TEST_CASE("batched pair kernel equals the contact law pair by pair, with a tangential dashpot",
          "[unit][dem][contact]") {
  check_kernel(1e-2, false);
}

TEST_CASE("batched pair kernel equals the contact law pair by pair, without a tangential dashpot",
          "[unit][dem][contact]") {
  check_kernel(0.0, false);
}

TEST_CASE("pair kernel equals the contact law pair by pair on a polydisperse lattice (translation runs)",
          "[unit][dem][contact]") {
  check_kernel(0.0, true);   // the seed's model (γ_t = 0): the vectorised kernel where the CPU has AVX-512
  check_kernel(1e-2, true);  // with a tangential dashpot: the batched kernel
}

/// Without friction: forces only, f = (k δ − γ_n (u_i − u_j)·n) n (contact_law.h normal_force), on the
/// lattice (the vectorised kernel's runs, patches and groups where the CPU has AVX-512) and on the
/// separate pairs; bound and reasoning as for the frictional kernel above.
void check_frictionless(bool lattice) {
  std::mt19937_64 rng(lattice ? 31 : 32);
  System s = lattice ? make_lattice(0.0) : make_pairs(0.0, rng);
  s.params.mu = 0.0;
  Engine engine(s, 1e-7);
  Particles& P = s.particles;
  REQUIRE_FALSE(P.has_rotation());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  P.velocity_pred.resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.velocity[i] = {0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)};
    P.velocity_pred[i] = {0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)};
  }
  std::vector<Vec3> f(P.size());
  std::size_t n_on = 0;
  for (std::size_t e = 0; e < s.list.n_pairs(); ++e) {
    const std::uint32_t i = s.list.first()[e], j = s.list.partner()[e];
    const Vec3 l = P.position[i] - P.position[j] + s.list.shift(s.list.shift_code()[e]);
    const double r = norm(l), delta = P.radius[i] + P.radius[j] - r;
    if (delta <= 0) continue;
    ++n_on;
    const Vec3 n = (1.0 / r) * l;
    const Vec3 fe = (s.params.k_n * delta - s.params.gamma_n * dot(P.velocity_pred[i] - P.velocity_pred[j], n)) * n;
    f[i] += fe, f[j] -= fe;
  }
  CHECK(n_on > 100);
  CHECK(n_on + 30 < s.list.n_pairs());
  const double h = 1e-4;
  const std::vector<Vec3> v0 = P.velocity;
  StepCounters c;
  const bool kicked = pair_forces<false, true>(s, 1e-7, c, h);
  if (kHaveAvx512PairKernel && lattice) CHECK(kicked);
  CHECK(kick_error(s, v0, {}, kicked ? h : 0.0) < (kicked ? 1e-12 : 1e-300));
  CHECK(c.n_contacts == n_on);
  CHECK(worst(P.force, f) < 1e-12);
}

TEST_CASE("frictionless pair kernel equals the normal force law pair by pair", "[unit][dem][contact]") {
  check_frictionless(true);
  check_frictionless(false);
}

TEST_CASE("springs held in run order across steps and list rebuilds give the same run as springs handed back every step",
          "[unit][dem][contact]") {
  // Where the CPU has AVX-512 the kernel keeps the run lanes' springs in its own order between steps,
  // elsewhere the batched kernel keeps them in batch order (pair_springs.h); either writes them back
  // only when someone reads them, or before a list rebuild remaps them. Run B hands them back after every step (edit(): written back and dropped, so the
  // kernel makes its copy from the list again); run A keeps them and reads energies now and then. The
  // arithmetic is the same, so the two runs agree bit for bit; a copy lost, stale or written to the
  // wrong pair at a rebuild would not. Random velocities of 3 m/s (overlaps up to ≈ 3 % of a radius)
  // make contacts open and close, pairs enter and leave the list and many slide; a common drift of
  // (1, 0.6, 0.4) m/s carries the lattice across the periodic faces: 12 list builds in 3000 steps.
  auto make = [] {
    System s = make_lattice(0.0);
    std::mt19937_64 rng(21);
    std::normal_distribution<double> g(0.0, 3.0);
    for (auto& v : s.particles.velocity) v = {1.0 + g(rng), 0.6 + g(rng), 0.4 + g(rng)};
    return s;
  };
  System a = make(), b = make();
  Engine ea(a, 1e-7), eb(b, 1e-7);
  std::size_t max_sliding = 0;
  double e_tangential = 0;
  for (int k = 1; k <= 3000; ++k) {
    ea.step();
    eb.step();
    b.pair_spring.edit();
    max_sliding = std::max(max_sliding, a.counters.n_sliding);
    if (k % 250 == 0) e_tangential = std::max(e_tangential, compute_energies(a).elastic_tangential);
  }
  CHECK(a.list.n_builds() >= 3);
  CHECK(max_sliding > 10);
  CHECK(e_tangential > 0);
  REQUIRE(a.pair_spring.size() == b.pair_spring.size());
  auto identical = [](const Vec3& p, const Vec3& q) { return p.x == q.x && p.y == q.y && p.z == q.z; };
  bool same = true;
  for (std::size_t i = 0; i < a.particles.size(); ++i)
    same = same && identical(a.particles.position[i], b.particles.position[i]) &&
           identical(a.particles.omega[i], b.particles.omega[i]);
  CHECK(same);
  const std::vector<Vec3>&xa = a.pair_spring.list(), &xb = b.pair_spring.list();
  bool same_springs = true;
  for (std::size_t e = 0; e < xa.size(); ++e) same_springs = same_springs && identical(xa[e], xb[e]);
  CHECK(same_springs);
}
