// Verification: the numerical stability limit of velocity Verlet on the seed's frictional regular packing
// against the predicted dt_crit = 2/ω_max of estimate_stability (Lanczos on the linearised contact
// network, translations and rotations coupled).
//
// Scene: 4×4×4 fully periodic regular packing, k = 1e5, k_t = 0.2 k, μ = 0.5, rotations on, P0 = 62 kPa,
// random velocities of 1e-6 m/s (the network stays linear; no contact slides). Predicted (printed):
// ω_max = 3.385e5 rad/s (translational branch; rotational 3.089e5), dt_crit = 5.908e-6 s.
// Instability criterion of our own: E − E_static grows by 1e8 over the initial perturbation energy.
// * γ0 = 0: dt = 0.5, 0.9, 0.99 × dt_crit for 2e4 steps stay bounded, max (E − E_static)/(E0 − E_static)
//   < 200 (below the limit Verlet conserves a shadow energy; the true/shadow ratio of a mode at
//   ω dt = 2 s is ≤ 1/(1 − s²) = 50 at s = 0.99; measured 1.15, 1.99, 3.57); 1.01 and 1.2 grow past 1e8
//   (|λ| = 1.33 per step at 1.01). Bisected limit (to 2e-4): measured 1.0001 × predicted, asserted to 2e-3
//   (neglected pre-stress stiffness is δ0/2a ≈ 4e-4 relative).
// * Seed γ0 = 0.04: the dashpots lower the limit. estimate_stability models the top mode as a damped
//   oscillator with c = ω_max² γ_n/k_n (the dashpot matrix is γ/k times the normal spring matrix) and takes
//   the exact limit of the engine's scheme (predicted dashpot velocity) on it: 0.874 × 2/ω_max here. The
//   top mode also carries undamped tangential springs, so its true damping is a little lower and the
//   prediction is on the safe side: measured 1.023 × predicted. Asserted: the measured limit lies in
//   [1, 1.05] × predicted (safe, and tight to 5 %), 0.99 × predicted stays bounded, run_simulation flags
//   1.2 × predicted with "at step N" and runs through 0.5 and 0.9; its energy criterion (energy created
//   without a source vs the wave energy, run_driver.h) also flags 1.1 × the measured limit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "dem/run_driver.h"
#include "dem/stability.h"
#include "dem_verification.h"

using namespace gw;
using namespace gw::dem;
using namespace gw::dem::test;

namespace {

System prepared(double gamma_n) {
  System s = regular_packing(4, 4, 4, kSeedP0, true, seed_params(0.5, gamma_n));
  perturb(s, 3, 1e-6);
  return s;
}

struct Probe {
  double e_static = 0;
  StabilityReport st;
};

Probe probe(double gamma_n) {
  Probe p;
  System s = regular_packing(4, 4, 4, kSeedP0, true, seed_params(0.5, gamma_n));
  Engine e(s, kSeedDt);  // builds the list
  p.e_static = compute_energies(s).total();
  p.st = estimate_stability(s);
  return p;
}

/// Steps the perturbed packing; returns max_t (E − E_static)/(E(0) − E_static), stopping early once it
/// exceeds 1e8 (linear instability: a bounded run stays below 1/(1 − s²) ≈ 50 at s = 0.99).
double growth(double dt, double gamma_n, std::int64_t n_steps, double e_static) {
  System s = prepared(gamma_n);
  Engine e(s, dt);
  const double e0 = compute_energies(s).total() - e_static;
  double worst = 1;
  for (std::int64_t k = 1; k <= n_steps; ++k) {
    e.step();
    if (k % 10) continue;
    const double r = (compute_energies(s).total() - e_static) / e0;
    if (!std::isfinite(r)) return INFINITY;
    worst = std::max(worst, r);
    if (worst > 1e8) break;
  }
  return worst;
}

/// Bisects the measured limit in units of dt_crit (unstable: growth above 1e8 within 1e4 steps).
double bisect(const Probe& p, double gamma_n, double lo, double hi) {
  REQUIRE(growth(lo * p.st.dt_critical, gamma_n, 10000, p.e_static) < 1e8);
  REQUIRE(growth(hi * p.st.dt_critical, gamma_n, 10000, p.e_static) > 1e8);
  while (hi - lo > 2e-4) {
    const double mid = 0.5 * (lo + hi);
    (growth(mid * p.st.dt_critical, gamma_n, 10000, p.e_static) > 1e8 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

RunResult driver_run(double dt, double gamma_n) {
  System s = prepared(gamma_n);
  RunSettings rs;
  rs.dt = dt;
  rs.n_steps = 20000;
  rs.energy_every = 0;
  rs.check_every = 10;
  RunRecord rec;
  return run_simulation(s, rs, rec);
}

}  // namespace

TEST_CASE("stability sweep around the predicted limit, frictional packing with rotations", "[verification][dem]") {
  // Without the normal dashpot: the prediction is the exact limit of the linearised integrator.
  const Probe p = probe(0.0);
  std::printf("[measured] stability (gamma0 = 0): omega_translation = %.6e, omega_rotation = %.6e, omega_max = %.6e "
              "rad/s, dt_crit = %.6e s (%d Lanczos iterations); seed dt = 4e-7 s is %.3f dt_crit\n",
              p.st.omega_translation, p.st.omega_rotation, p.st.omega_max, p.st.dt_critical, p.st.n_iterations,
              kSeedDt / p.st.dt_critical);
  REQUIRE(std::isfinite(p.st.dt_critical));
  CHECK(p.st.omega_rotation > 0);
  CHECK(p.st.omega_max >= std::max(p.st.omega_translation, p.st.omega_rotation) * (1 - 1e-12));
  for (double f : {0.5, 0.9, 0.99}) {
    const double g = growth(f * p.st.dt_critical, 0.0, 20000, p.e_static);
    std::printf("[measured] gamma0 = 0, dt = %.2f dt_crit: max (E - E_static)/(E0 - E_static) = %.3g\n", f, g);
    CHECK(g < 200);
  }
  for (double f : {1.01, 1.2}) {
    const double g = growth(f * p.st.dt_critical, 0.0, 20000, p.e_static);
    std::printf("[measured] gamma0 = 0, dt = %.2f dt_crit: growth %.3g\n", f, g);
    CHECK(g > 1e8);
  }
  const double measured = bisect(p, 0.0, 0.9, 1.1);
  std::printf("[measured] stability limit (gamma0 = 0): measured %.5f x predicted dt_crit = %.6e s\n", measured,
              measured * p.st.dt_critical);
  CHECK(measured == Approx(1.0).epsilon(2e-3));
}

TEST_CASE("the run driver reports a blow-up with the step, seed parameters", "[verification][dem]") {
  const Probe p = probe(kGamma);
  for (double f : {0.5, 0.9}) {
    const RunResult r = driver_run(f * p.st.dt_critical, kGamma);
    CHECK_FALSE(r.blew_up);
    CHECK(r.steps_done == 20000);
  }
  const RunResult r = driver_run(1.2 * p.st.dt_critical, kGamma);
  std::printf("[measured] seed params, dt = 1.2 dt_crit: blew_up = %d after %lld steps: %s\n", r.blew_up,
              static_cast<long long>(r.steps_done), r.message.c_str());
  CHECK(r.blew_up);
  CHECK(r.steps_done < 20000);
  CHECK(r.message.find("at step " + std::to_string(r.steps_done)) != std::string::npos);
}

TEST_CASE("the seed's normal dashpot lowers the stability limit, and the damped prediction is safe and tight",
          "[verification][dem]") {
  const Probe p = probe(kGamma);
  CHECK(p.st.dt_critical < 0.9 * p.st.dt_critical_undamped);  // ζ_max = 0.068: 0.874 × 2/ω_max
  const double measured = bisect(p, kGamma, 0.8, 1.2);
  const double g099 = growth(0.99 * p.st.dt_critical, kGamma, 20000, p.e_static);
  const RunResult r_above = driver_run(1.1 * measured * p.st.dt_critical, kGamma);
  std::printf("[measured] stability limit (seed gamma0 = 0.04): measured %.5f x predicted dt_crit = %.6e s "
              "(undamped 2/omega_max = %.6e s, zeta_max = %.4f); at 0.99 dt_crit the energy grows by %.3g; "
              "run_simulation at 1.1 x measured: blew_up = %d after %lld steps\n",
              measured, p.st.dt_critical, p.st.dt_critical_undamped, p.st.zeta_max, g099, r_above.blew_up,
              static_cast<long long>(r_above.steps_done));
  CHECK(measured >= 1.0);
  CHECK(measured < 1.05);
  CHECK(g099 < 200);
  CHECK(r_above.blew_up);
}
