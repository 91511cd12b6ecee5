/// \file test_column_waves.cpp
/// Verification of the continuum column against closed-form results: lumped mass and the largest
/// eigenvalue of the p = 1 column (a 1-D spring chain), P and S arrival speeds for isotropic and
/// anisotropic C, the wall-driven stress -sigma_zz = rho c_P g'(t - z/c_P) before the first reflection,
/// and conservation of the discrete energy. Each tolerance is justified where it is asserted.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/verification/continuum/column_fixture.h"

using namespace gw::continuum;
using namespace gw::continuum::test;

namespace {

/// Speed from the centroid times of a displacement component at two probe planes (z1, z2):
/// c = (z2 - z1) / (t_c(z2) - t_c(z1)).
double centroid_speed(const ColumnProblem& p, double t_end, unsigned component) {
  ElasticWaveSolver solver(p);
  const auto s = run_recorded(solver, t_end);
  const double t1 = centroid(s, [&](const ProbeSample& x) { return x.displacement[0][component]; });
  const double t2 = centroid(s, [&](const ProbeSample& x) { return x.displacement[1][component]; });
  return (p.probe_z[1] - p.probe_z[0]) / (t2 - t1);
}

}  // namespace

TEST_CASE("p = 1 column: lumped mass is rho V and lambda_max is the spring chain's", "[continuum]") {
  // With one periodic element across, the p = 1 column has one node per z level: a chain of masses
  // m = rho A h and springs k = C33 A / h, fixed at both ends, with lambda_j = (4 k/m) sin^2(j pi / 2N),
  // j = 1..N-1 (Brillouin, Wave Propagation in Periodic Structures, ch. 1).
  const GaussianPulse g;
  const unsigned n = 16;
  ElasticWaveSolver solver(isotropic_column(1, n, TimeScheme::kLeapfrog, g));
  // The Gauss–Lobatto weights sum to the cell volume exactly: only roundoff (1e-13 relative) remains.
  CHECK(solver.total_mass() == Approx(kRho * 0.1 * 0.1 * 1.0).epsilon(1e-13));
  const double h = 1.0 / n, c2 = (kLambda + 2 * kMu) / kRho;
  const double exact = 4.0 * c2 / (h * h) * std::pow(std::sin((n - 1) * M_PI / (2.0 * n)), 2);
  std::printf("[continuum] p=1 lambda_max: power iteration %.10e, exact %.10e (rel %.2e)\n", solver.lambda_max(),
              exact, solver.lambda_max() / exact - 1);
  // The Rayleigh quotient is a lower bound (Courant–Fischer): it may not exceed the exact value beyond
  // roundoff; 100 iterations bring it within 1e-3 (the 5 % margin in dt_critical covers the rest).
  CHECK(solver.lambda_max() <= exact * (1 + 1e-12));
  CHECK(solver.lambda_max() >= exact * (1 - 1e-3));
  CHECK(solver.dt_critical() == Approx(2.0 / std::sqrt(1.05 * solver.lambda_max())).epsilon(1e-14));
}

TEST_CASE("isotropic column: P and S pulses travel at sqrt((lambda+2mu)/rho) and sqrt(mu/rho)", "[continuum]") {
  // The centroid of u(z, t) in t travels at the zero-frequency group speed, which a consistent
  // discretization reproduces exactly; what is left is the dispersive tail cut at the end of the
  // window and the trapezoid rule. The window closes before the reflection from z = 1 returns to
  // z = 0.5 (t = t0 + 1.5/c - 6 tau). Required: 1e-3 relative (issue #5).
  const GaussianPulse g;
  const double c_p = std::sqrt((kLambda + 2 * kMu) / kRho), c_s = std::sqrt(kMu / kRho);
  auto p = isotropic_column(4, 32, TimeScheme::kFourthOrder, g);
  p.probe_z = {0.25, 0.5};
  const double cp = centroid_speed(p, g.t0() + 1.5 / c_p - 6 * g.tau, 2);
  p.drive_direction = {{1.0, 0.0, 0.0}};
  const double cs = centroid_speed(p, g.t0() + 1.5 / c_s - 6 * g.tau, 0);
  std::printf("[continuum] isotropic: c_P %.8f (exact %.8f, rel %.2e), c_S %.8f (exact %.8f, rel %.2e)\n", cp, c_p,
              cp / c_p - 1, cs, c_s, cs / c_s - 1);
  CHECK(std::abs(cp / c_p - 1) < 1e-3);
  CHECK(std::abs(cs / c_s - 1) < 1e-3);
}

TEST_CASE("wall-driven column: -sigma_zz = rho c_P g'(t - z/c_P) before the first reflection", "[continuum]") {
  // d'Alembert: u_z = g(t - z/c) gives sigma_zz = (lambda + 2 mu) du_z/dz = -rho c g'(t - z/c), i.e.
  // rho c g' compression positive; sigma_xx = sigma_yy = lambda/(lambda + 2 mu) sigma_zz (uniaxial strain).
  // Tolerance: p = 4, 32 elements resolve the pulse's 1 % bandwidth with ~9 nodes per wavelength; the
  // stress is a derivative (one order less accurate than u) and the probe samples it at the worst
  // place; measured 8.4e-4 of the peak on the planes and 2.1e-4 at the wall (nodal reaction), so
  // 3e-3 and 1e-3 leave a factor 3.5-5 for platform differences while a wrong sign, factor or
  // speed (an error of order 1) fails.
  const GaussianPulse g;
  const double c_p = std::sqrt((kLambda + 2 * kMu) / kRho);
  auto p = isotropic_column(4, 32, TimeScheme::kFourthOrder, g);
  p.probe_z = {0.3, 0.55};
  ElasticWaveSolver solver(p);
  const auto s = run_recorded(solver, g.t0() + (2.0 - 0.55) / c_p - 6 * g.tau);
  const double peak = kRho * c_p * g.amplitude * std::sqrt(2.0) * std::exp(-0.5) / g.tau;  // max |rho c g'|
  double err_plane = 0.0, err_wall = 0.0, err_lateral = 0.0;
  for (const ProbeSample& x : s) {
    err_wall = std::max(err_wall, std::abs(x.wall_sigma_n[0] - kRho * c_p * g.derivative(x.time)));
    for (std::size_t k = 0; k < 2; ++k) {
      const double expected = kRho * c_p * g.derivative(x.time - p.probe_z[k] / c_p);
      err_plane = std::max(err_plane, std::abs(x.stress[k][2] - expected));
      err_lateral = std::max(err_lateral, std::abs(x.stress[k][0] - kLambda / (kLambda + 2 * kMu) * x.stress[k][2]));
    }
  }
  std::printf("[continuum] stress: max|err| / peak: planes %.2e, wall %.2e, lateral %.2e\n", err_plane / peak,
              err_wall / peak, err_lateral / peak);
  CHECK(err_plane < 3e-3 * peak);
  CHECK(err_wall < 1e-3 * peak);
  // sigma_xx / sigma_zz = C13 / C33 holds pointwise for a laterally uniform field: roundoff only.
  CHECK(err_lateral < 1e-12 * peak);
}

TEST_CASE("anisotropic C: P along z at sqrt(C33/rho), S at sqrt(C55/rho) and sqrt(C44/rho)", "[continuum]") {
  // A triclinic-looking tensor whose z-Christoffel matrix is diagonal (C34 = C35 = C45 = 0), so the
  // z-, x- and y-polarized waves along z are pure modes with speeds sqrt(C33/rho), sqrt(C55/rho),
  // sqrt(C44/rho) (Auld, ch. 7). C44 != C55 distinguishes the yz and xz Voigt slots; C13, C23, C36 != 0
  // make the lateral stresses of the P wave test the Voigt order of the output. Tolerance 1e-3 as
  // for the isotropic speeds.
  const double rho = 1.5;
  const double c[6][6] = {{9.0, 3.1, 2.2, 0.4, 0.0, 0.7}, {3.1, 8.0, 2.6, 0.0, 0.3, 0.5},
                          {2.2, 2.6, 6.0, 0.0, 0.0, 0.9}, {0.4, 0.0, 0.0, 2.5, 0.0, 0.2},
                          {0.0, 0.3, 0.0, 0.0, 1.7, 0.1}, {0.7, 0.5, 0.9, 0.2, 0.1, 3.0}};
  const GaussianPulse g;
  auto p = isotropic_column(4, 32, TimeScheme::kFourthOrder, g);
  p.stiffness = VoigtStiffness::from_row_major(&c[0][0], "test");
  REQUIRE(p.stiffness.is_positive_definite());
  p.rho = rho;
  p.probe_z = {0.25, 0.5};
  const auto v = p.stiffness.speeds_z(rho);  // ascending: C55, C44, C33
  CHECK(v[0] == Approx(std::sqrt(1.7 / rho)).epsilon(1e-12));
  CHECK(v[1] == Approx(std::sqrt(2.5 / rho)).epsilon(1e-12));
  CHECK(v[2] == Approx(std::sqrt(6.0 / rho)).epsilon(1e-12));
  struct Mode {
    std::array<double, 3> direction;
    unsigned component;
    double exact;
  };
  for (const Mode& m : {Mode{{{0, 0, 1}}, 2, std::sqrt(6.0 / rho)}, Mode{{{1, 0, 0}}, 0, std::sqrt(1.7 / rho)},
                        Mode{{{0, 1, 0}}, 1, std::sqrt(2.5 / rho)}}) {
    p.drive_direction = m.direction;
    const double speed = centroid_speed(p, g.t0() + 1.5 / m.exact - 6 * g.tau, m.component);
    std::printf("[continuum] anisotropic: component %u speed %.8f (exact %.8f, rel %.2e)\n", m.component, speed,
                m.exact, speed / m.exact - 1);
    CHECK(std::abs(speed / m.exact - 1) < 1e-3);
  }
  // P wave: only e_zz is non-zero, so sigma_I / sigma_zz = C_I3 / C33 at every time (roundoff only).
  p.drive_direction = {{0, 0, 1}};
  ElasticWaveSolver solver(p);
  const auto s = run_recorded(solver, 0.4);
  double worst = 0.0;
  for (const ProbeSample& x : s)
    for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(x.stress[1][i] - c[i][2] / c[2][2] * x.stress[1][2]));
  double peak = 0.0;
  for (const ProbeSample& x : s) peak = std::max(peak, std::abs(x.stress[1][2]));
  CHECK(peak > 0.0);
  CHECK(worst < 1e-12 * peak);
}

TEST_CASE("discrete energy: conserved after the drive and equal to the wall's work", "[continuum]") {
  // Without drive, E^{n-1/2} = (1/2)|du/dt|_M^2 + (1/2) u^n.K_eff u^{n-1} is an exact invariant of both
  // schemes (K_eff = K - dt^2/12 K M^-1 K for the fourth-order one; Hughes §9.1.4), so only roundoff
  // drifts: bound 1e-10 relative over ~1000 steps (measured ~1e-15). For leapfrog, the discrete wall
  // work sum (1/2)(u+ - u-).f equals the energy by construction of the nodal reaction: 1e-10. The
  // physical input rho c_P A int g'^2 dt (a wall driving a half-space) is matched by the leapfrog
  // invariant up to its O((omega dt)^2) offset from the physical energy (the kinetic term uses the
  // half-step velocity): measured -1.2e-3 at cfl 0.5 (-3e-4 at 0.25), bound 3e-3. The fourth-order
  // invariant sits further off at its larger dt (-5.7e-3, O(dt^2)), so only its drift is asserted.
  const GaussianPulse g;
  const double c_p = std::sqrt((kLambda + 2 * kMu) / kRho), area = 0.1 * 0.1;
  const double e_exact = kRho * c_p * area * g.amplitude * g.amplitude * std::sqrt(M_PI / 2) / g.tau;
  for (TimeScheme scheme : {TimeScheme::kLeapfrog, TimeScheme::kFourthOrder})
    for (FarEnd end : {FarEnd::kFixed, FarEnd::kFree}) {
      auto p = isotropic_column(4, 32, scheme, g);
      p.far_end = end;
      ElasticWaveSolver solver(p);
      run_to(solver, g.end_time());
      const double e0 = solver.energy(), w0 = solver.wall_work();
      double drift = 0.0;
      for (unsigned n = 1; solver.time() < 1.5; ++n) {
        solver.step();
        if (n % 25 == 0) drift = std::max(drift, std::abs(solver.energy() / e0 - 1));
      }
      std::printf("[continuum] energy (%s, %s): E/E_exact - 1 = %.2e, W/E - 1 = %.2e, drift %.2e\n",
                  scheme == TimeScheme::kLeapfrog ? "leapfrog" : "fourth-order",
                  end == FarEnd::kFixed ? "fixed" : "free", e0 / e_exact - 1, w0 / e0 - 1, drift);
      CHECK(drift < 1e-10);
      if (scheme == TimeScheme::kLeapfrog) {
        CHECK(std::abs(e0 / e_exact - 1) < 3e-3);
        CHECK(std::abs(w0 / e0 - 1) < 1e-10);
      }
    }
}
