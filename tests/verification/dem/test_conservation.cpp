// Verification: conservation laws of the integrator on fully periodic regular packings.
//
// 1. Energy, γ0 = 0 and sticking friction (seed k_t = 0.2 k, μ = 0.5; the test asserts that no contact ever
//    reaches the Coulomb limit, so friction is a pure spring and the dynamics is Hamiltonian), 4×4×8
//    spheres at P0 = 62 kPa with random velocities (1e-4 m/s) and spins (0.1 rad/s): velocity Verlet is
//    symplectic, so the energy error stays bounded, O(dt²), with no secular drift.
//    * Drift over 1e5 steps of the seed's dt = 4e-7 s: the difference of the mean total energy over the
//      first and the last 5 % of the run, relative to the total energy (which includes the pre-stress
//      energy ½ k δ0² of every contact), must be < 1e-6 (the bound). Because the pre-stress energy is
//      ~5e4 times the perturbation's, we also require the drift to be < 1e-3 of the perturbation energy
//      E − E_static (the bounded O(dt²) fluctuation itself is ~1e-4–1e-3 of it, see the measured values
//      printed; a drift would grow linearly and exceed it).
//    * Order: the largest |E(t) − E(0)| over the same 2e-3 s at dt and dt/2; the observed order
//      log2(err(dt)/err(dt/2)) must lie in [1.8, 2.2] (velocity Verlet is second order; the network is
//      effectively linear at these amplitudes, so the asymptotic regime is reached at once).
// 2. Momentum, frictional with dashpots (γ0 = 0.04, γ_t = 0.01 kg/s), a regular packing diluted by 25 %
//    with large random velocities (0.2 m/s) and spins (200 rad/s) so that contacts open and close, particles cross the periodic faces and
//    the neighbour list is rebuilt: Newton's third law is applied per pair, so Σ m v changes only by
//    round-off: per step ~ dt · ε · Σ|f| ≈ 4e-7 · 2e-16 · 1e2 · 0.1 N ≈ 1e-21 kg m/s, over 2e4 steps
//    < 3e-17 kg m/s, i.e. < 1e-12 of Σ m |v| ≈ 5e-5 kg m/s; the bound used is 1e-11 of Σ m|v|.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "dem_verification.h"

using namespace gw;
using namespace gw::dem;
using namespace gw::dem::test;

namespace {

struct EnergyRun {
  std::vector<double> e;   // total energy samples
  double e_static = 0;     // energy of the unperturbed packing
  std::size_t max_sliding = 0;
};

EnergyRun energy_run(double dt, std::int64_t n_steps, int every) {
  System s = regular_packing(4, 4, 8, kSeedP0, true, seed_params(0.5, 0.0));
  Engine e(s, dt);
  EnergyRun out;
  out.e_static = compute_energies(s).total();
  perturb(s, 7, 1e-4, 0.1);
  evaluate_forces_readonly(s, 0.0);  // forces for the perturbed velocities (no dashpots: unchanged)
  out.e.push_back(compute_energies(s).total());
  for (std::int64_t k = 1; k <= n_steps; ++k) {
    e.step();
    out.max_sliding = std::max(out.max_sliding, s.counters.n_sliding);
    if (k % every == 0) out.e.push_back(compute_energies(s).total());
  }
  return out;
}

double max_error(const EnergyRun& r) {
  double m = 0;
  for (double v : r.e) m = std::max(m, std::abs(v - r.e.front()));
  return m;
}

}  // namespace

TEST_CASE("energy is conserved without dashpots, sticking friction, periodic packing", "[verification][dem]") {
  const double dt = kSeedDt;
  const EnergyRun run = energy_run(dt, 100000, 10);
  REQUIRE(run.max_sliding == 0);  // friction stayed a pure spring
  const std::size_t n = run.e.size(), w = n / 20;
  double first = 0, last = 0;
  for (std::size_t k = 0; k < w; ++k) {
    first += run.e[k] / w;
    last += run.e[n - w + k] / w;
  }
  const double e_total = run.e.front(), e_pert = e_total - run.e_static;
  const double drift = std::abs(last - first);
  std::printf("[measured] energy: E_total = %.6e J, E_perturbation = %.6e J, drift over 1e5 steps = %.3e J "
              "(%.3e of E_total, %.3e of E_pert), max |E - E0| = %.3e of E_pert\n",
              e_total, e_pert, drift, drift / e_total, drift / e_pert, max_error(run) / e_pert);
  REQUIRE(e_pert > 0);
  CHECK(drift / e_total < 1e-6);
  CHECK(drift / e_pert < 1e-3);

  // Second order: the same 2e-3 s at dt and dt/2.
  const EnergyRun coarse = energy_run(dt, 5000, 1), fine = energy_run(0.5 * dt, 10000, 2);
  const double err_c = max_error(coarse), err_f = max_error(fine);
  const double order = std::log2(err_c / err_f);
  std::printf("[measured] energy error max|E - E0|: dt = %.1e s: %.3e J, dt/2: %.3e J, order %.3f\n", dt, err_c, err_f,
              order);
  CHECK(order > 1.8);
  CHECK(order < 2.2);
}

TEST_CASE("total momentum is conserved in a fully periodic frictional box", "[verification][dem]") {
  ContactParams p = seed_params(0.5);
  p.gamma_t = 0.01;
  System s = regular_packing(4, 4, 4, 0.0, true, p);
  // Dilute it by 25 % (a dense gas) so that particles travel, cross the periodic faces and collide.
  for (Vec3& x : s.particles.position) x *= 1.25;
  s.box.hi *= 1.25;
  Engine e(s, kSeedDt);
  perturb(s, 11, 0.2, 200.0);
  auto momentum = [&] {
    Vec3 P;
    for (std::size_t i = 0; i < s.particles.size(); ++i) P += s.particles.mass[i] * s.particles.velocity[i];
    return P;
  };
  double scale = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) scale += s.particles.mass[i] * norm(s.particles.velocity[i]);
  const Vec3 p0 = momentum();
  const std::size_t builds0 = s.list.n_builds();
  double worst = 0;
  std::size_t max_sliding = 0, max_contacts = 0;
  for (int k = 0; k < 20000; ++k) {
    e.step();
    max_sliding = std::max(max_sliding, s.counters.n_sliding);
    max_contacts = std::max(max_contacts, s.counters.n_contacts);
    if (k % 10 == 0) worst = std::max(worst, norm(momentum() - p0));
  }
  std::printf("[measured] momentum: |P(t) - P(0)| max = %.3e kg m/s (%.3e of sum m|v|), %zu rebuilds, "
              "max %zu contacts, max %zu sliding\n",
              worst, worst / scale, s.list.n_builds() - builds0, max_contacts, max_sliding);
  // The run exercised what it should: collisions, sliding friction, rebuilds across periodic faces.
  CHECK(s.list.n_builds() - builds0 > 5);
  CHECK(max_contacts > 0);
  CHECK(max_sliding > 0);
  CHECK(worst < 1e-11 * scale);
}
