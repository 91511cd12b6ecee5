#pragma once
/// \file column_fixture.h
/// Shared set-up of the continuum verification tests: a smooth analytic drive, the isotropic test
/// column, a runner that records probe samples, and the pulse centroid used to measure arrival times.
#include <cmath>
#include <functional>
#include <vector>

#include "continuum/elastic_wave_solver.h"

namespace gw::continuum::test {

/// g(t) = A exp(-((t - t0)/tau)^2) with t0 = 6 tau, so g(0)/A = e^-36 ~ 2e-16 (starts at rest to roundoff)
/// and g is C-infinity: convergence orders are not capped by the drive's smoothness.
struct GaussianPulse {
  double amplitude = 1e-3;  ///< [m]
  double tau = 0.025;       ///< [s]
  double t0() const { return 6.0 * tau; }
  double value(double t) const { return amplitude * std::exp(-std::pow((t - t0()) / tau, 2)); }
  double derivative(double t) const { return -2.0 * (t - t0()) / (tau * tau) * value(t); }
  /// Time after which g < 2e-16 A.
  double end_time() const { return 12.0 * tau; }
};

/// Isotropic test material: lambda = 2, mu = 1, rho = 1 (Pa, Pa, kg/m^3), so c_P = 2 m/s, c_S = 1 m/s.
constexpr double kLambda = 2.0, kMu = 1.0, kRho = 1.0;

/// A column [0, 0.1]^2 x [0, 1] with one element across (periodic x, y: a laterally uniform, 1-D wave).
inline ColumnProblem isotropic_column(unsigned degree, unsigned nz, TimeScheme scheme, const GaussianPulse& g,
                                      std::array<double, 3> direction = {{0.0, 0.0, 1.0}}) {
  ColumnProblem p;
  p.lo = {{0.0, 0.0, 0.0}};
  p.hi = {{0.1, 0.1, 1.0}};
  p.n_cells = {{1, 1, nz}};
  p.degree = degree;
  p.stiffness = VoigtStiffness::isotropic(kLambda, kMu);
  p.rho = kRho;
  p.scheme = scheme;
  p.drive = [g](double t) { return g.value(t); };
  p.drive_direction = direction;
  return p;
}

/// Steps until t >= t_end - dt/2, recording a probe sample every step.
inline std::vector<ProbeSample> run_recorded(ElasticWaveSolver& solver, double t_end) {
  std::vector<ProbeSample> out;
  while (solver.time() < t_end - 0.5 * solver.dt()) {
    out.emplace_back();
    solver.step(&out.back());
  }
  return out;
}

/// Steps until t >= t_end - dt/2 without probes.
inline void run_to(ElasticWaveSolver& solver, double t_end) {
  while (solver.time() < t_end - 0.5 * solver.dt()) solver.step();
}

/// Centroid t_c = int t f dt / int f dt of f(t) = value(sample) over the samples (trapezoid rule).
inline double centroid(const std::vector<ProbeSample>& s, const std::function<double(const ProbeSample&)>& value) {
  double m0 = 0.0, m1 = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double h = s[i].time - s[i - 1].time, f0 = value(s[i - 1]), f1 = value(s[i]);
    m0 += 0.5 * h * (f0 + f1);
    m1 += 0.5 * h * (s[i - 1].time * f0 + s[i].time * f1);
  }
  return m1 / m0;
}

}  // namespace gw::continuum::test
