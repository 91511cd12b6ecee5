/// \file test_damping_chain.cpp
/// Kelvin–Voigt attenuation of a wall-driven plane wave against alpha = Im k(omega), and the p = 1,
/// one-element-per-layer column against the discrete layer chain's dispersion
/// omega = 2 sqrt(K/M) |sin(k h/2)|. Tolerances are justified at each check.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <cstdio>

#include "tests/verification/continuum/column_fixture.h"

using namespace gw::continuum;
using namespace gw::continuum::test;

namespace {

/// |int f(t) exp(i omega t) dt| of a probe series (trapezoid rule).
double spectral_amplitude(const std::vector<ProbeSample>& s, unsigned plane, double omega) {
  std::complex<double> sum = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double h = s[i].time - s[i - 1].time;
    sum += 0.5 * h * (s[i - 1].displacement[plane][2] * std::exp(std::complex<double>(0, omega * s[i - 1].time)) +
                      s[i].displacement[plane][2] * std::exp(std::complex<double>(0, omega * s[i].time)));
  }
  return std::abs(sum);
}

/// Attenuation per metre between the two probe planes at omega.
double measured_alpha(const ColumnProblem& p, double omega, double t_end) {
  ElasticWaveSolver solver(p);
  const auto s = run_recorded(solver, t_end);
  return std::log(spectral_amplitude(s, 0, omega) / spectral_amplitude(s, 1, omega)) / (p.probe_z[1] - p.probe_z[0]);
}

}  // namespace

TEST_CASE("Kelvin–Voigt damping: a plane wave decays at Im k ~ eta omega^2 / (2 rho c^3)", "[continuum][damping]") {
  // Drive: a Gaussian tone burst g = A exp(-((t - t0)/tau)^2) sin(omega0 (t - t0)), f0 = 40 Hz,
  // tau = 0.025 s. For a linear, homogeneous column each frequency travels independently, so the
  // ratio of the probes' Fourier amplitudes at omega0 is exp(-alpha (z2 - z1)) with the exact
  // alpha = Im k, k = omega sqrt(rho / (C33 - i omega eta33)) (elastic_wave_solver.h), whatever the
  // burst's shape — provided both windows hold the whole burst: the burst has left z2 by t = 0.55 s, the
  // reflection from the free end (z = 1.2 m) reaches z2 at 0.9 s. eps = omega eta33 / C33 = 0.02: the
  // small-damping formula differs from Im k by 5 eps^2 / 8 = 2.5e-4 relative.
  // Mesh: p = 4, 96 elements (10 nodes per wavelength at 60 Hz, where the burst's spectrum is 1e-3
  // of its peak); the planes sit at element boundaries. The undamped scheme is lossless (its discrete
  // energy is invariant, test_column_waves.cpp): the same measurement without damping gave
  // |alpha| = 4e-11 1/m. Damped: alpha / Im k - 1 = -3.2e-3 measured (the damping force is second order
  // in dt through the predictor, and the fourth-order correction omits it: both O((omega dt)^2) with
  // omega0 dt = 0.2); bound 1e-2, while a wrong factor (e.g. eta/2 or omega instead of omega^2) fails.
  const double omega0 = 2 * M_PI * 40.0, tau = 0.025, t0 = 4 * tau, amp = 1e-6;
  const double c33 = kLambda + 2 * kMu, c = std::sqrt(c33 / kRho), eps = 0.02;
  const double eta33 = eps * c33 / omega0;
  ColumnProblem p;
  p.lo = {{0.0, 0.0, 0.0}};
  p.hi = {{0.1, 0.1, 1.2}};
  p.n_cells = {{1, 1, 96}};
  p.degree = 4;
  p.stiffness = VoigtStiffness::isotropic(kLambda, kMu);
  p.rho = kRho;
  p.scheme = TimeScheme::kFourthOrder;
  p.far_end = FarEnd::kFree;
  p.drive = [=](double t) { return amp * std::exp(-std::pow((t - t0) / tau, 2)) * std::sin(omega0 * (t - t0)); };
  p.probe_z = {0.2, 0.6};
  const double t_end = 0.85;
  p.viscosity = VoigtStiffness::isotropic(0.5 * eta33, 0.25 * eta33);  // eta33 = lambda_v + 2 mu_v
  ElasticWaveSolver probe_dt(p);
  const double alpha = measured_alpha(p, omega0, t_end);
  const std::complex<double> k = omega0 * std::sqrt(kRho / std::complex<double>(c33, -omega0 * eta33));
  const double alpha_small = eta33 * omega0 * omega0 / (2 * kRho * c * c * c);
  std::printf("[continuum] damping: alpha %.6f 1/m, Im k %.6f (rel %.2e), small-damping formula %.6f; "
              "dt %.3e s (dt * lambda_max(M^-1 D) = %.3f)\n",
              alpha, k.imag(), alpha / k.imag() - 1, alpha_small, probe_dt.dt(),
              probe_dt.dt() * probe_dt.damping_max());
  CHECK(std::abs(alpha / k.imag() - 1) < 1e-2);
  CHECK(std::abs(alpha_small / k.imag() - 1) < 5 * eps * eps / 8 * 1.1);
}

TEST_CASE("p = 1, one element per layer: the layer chain's dispersion 2 sqrt(K/M)|sin(kh/2)|",
          "[continuum][chain]") {
  // Why it must: with one periodic element across, the p = 1 column has one node per layer plane. Its
  // Gauss–Lobatto mass is diagonal, m = rho A h per node (the row sum of the consistent mass), and for a
  // laterally uniform field the trilinear stiffness is exactly the spring chain K (2 u_j - u_{j-1} -
  // u_{j+1}) with K = C33 A / h (P) or C55 A / h (S): the two-point rule integrates the constant strain
  // of each element exactly. So the semi-discrete column IS the mass–spring chain of the DEM layers
  // (M = rho_bulk A h, K the layer-to-layer stiffness whose homogenization gives C33 = K h / A), with
  // omega^2 = (4 K/M) sin^2(k h/2) for the Bloch mode cos(k z_j), k = 2 pi m / L.
  // Measurement: the mode is an exact eigenvector of M^-1 K (its lumped projection is cos(k z_j) times
  // a constant); started at rest, leapfrog keeps it a pure standing wave with u^{n+1} + u^{n-1} =
  // 2 cos(Omega dt) u^n, and omega^2 = 2 (1 - cos(Omega dt)) / dt^2 undoes the time discretization
  // exactly. Hence only roundoff remains: bound 1e-9 relative (measured ~1e-12).
  const unsigned n_layers = 60;
  const double h = 1.0 / n_layers;
  for (const bool p_wave : {true, false}) {
    for (const unsigned mode : {1u, 10u, 20u, 29u}) {
      const double k = 2 * M_PI * mode;  // L = 1 m
      ColumnProblem p;
      p.lo = {{0.0, 0.0, 0.0}};
      p.hi = {{0.1, 0.1, 1.0}};
      p.n_cells = {{1, 1, n_layers}};
      p.degree = 1;
      p.stiffness = VoigtStiffness::isotropic(kLambda, kMu);
      p.rho = kRho;
      p.periodic_z = true;
      p.scheme = TimeScheme::kLeapfrog;
      const unsigned comp = p_wave ? 2 : 0;
      p.initial.displacement = [=](const std::array<double, 3>& x) {
        std::array<double, 3> u{};
        u[comp] = 1e-6 * std::cos(k * x[2]);
        return u;
      };
      p.probe_z = {0.0, 7 * h};
      ElasticWaveSolver solver(p);
      std::vector<double> u;
      for (int n = 0; n < 400; ++n) {
        ProbeSample s;
        solver.step(&s);
        u.push_back(s.displacement[0][comp] + s.displacement[1][comp]);
      }
      double num = 0.0, den = 0.0;
      for (std::size_t n = 1; n + 1 < u.size(); ++n) {
        num += (u[n + 1] + u[n - 1]) * u[n];
        den += 2 * u[n] * u[n];
      }
      const double dt = solver.dt(), omega2 = 2 * (1 - num / den) / (dt * dt);
      const double km = (p_wave ? kLambda + 2 * kMu : kMu) / (kRho * h * h);  // K/M = C / (rho h^2)
      const double chain = 4 * km * std::pow(std::sin(k * h / 2), 2);
      std::printf("[continuum] chain %s, kh = %.4f: omega %.10e, chain %.10e (rel %.2e), continuum c k %.6e\n",
                  p_wave ? "P" : "S", k * h, std::sqrt(omega2), std::sqrt(chain), omega2 / chain - 1,
                  std::sqrt(km) * k * h);
      CHECK(std::abs(omega2 / chain - 1) < 1e-9);
    }
  }
}
