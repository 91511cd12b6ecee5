/// \file test_convergence.cpp
/// Convergence of the continuum column to the d'Alembert solution u = g(t - z/c_P) e_z (a P pulse
/// before its first reflection): in h for p = 1, 2, 4 and in dt for both time schemes. Orders are
/// measured between successive refinements and asserted with margins stated at each check.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "tests/verification/continuum/column_fixture.h"

using namespace gw::continuum;
using namespace gw::continuum::test;

namespace {

constexpr double kEvalTime = 0.45;  // [s] the pulse occupies z in [0.3, 0.9]: no reflection yet

/// Relative L2 error ||u_h - u|| / ||u|| at kEvalTime.
double relative_error(const ColumnProblem& p, const GaussianPulse& g) {
  ElasticWaveSolver solver(p);
  run_to(solver, kEvalTime);
  const double c = std::sqrt(p.stiffness.c[2][2] / p.rho), t = solver.time();
  const auto e = solver.l2_error([&](const std::array<double, 3>& x) {
    return std::array<double, 3>{{0.0, 0.0, g.value(t - x[2] / c)}};
  });
  return e[0] / e[1];
}

/// Observed orders log(e_i / e_{i+1}) / log(r_i) for refinement ratios r_i.
std::vector<double> orders(const std::vector<double>& e, double ratio) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < e.size(); ++i) out.push_back(std::log(e[i] / e[i + 1]) / std::log(ratio));
  return out;
}

}  // namespace

TEST_CASE("h-convergence to d'Alembert for p = 1, 2, 4", "[continuum][convergence]") {
  // Expected asymptotic L2 order p + 1 (interpolation error; the spectral-element dispersion error,
  // O((kh)^2p) in the phase, is of higher order for p >= 2 and equal for p = 1; Cohen 2002, ch. 8;
  // Ainsworth 2004, J. Comput. Phys. 198). The time error is made negligible: fourth-order scheme at
  // the finest mesh's dt for every mesh (checked in the dt test to be far below these errors).
  const GaussianPulse g;
  struct Study {
    unsigned degree;
    std::vector<unsigned> nz;
  };
  for (const Study& study : {Study{1, {64, 128, 256}}, Study{2, {32, 64, 128}}, Study{4, {8, 16, 32}}}) {
    auto finest = isotropic_column(study.degree, study.nz.back(), TimeScheme::kFourthOrder, g);
    const double dt = ElasticWaveSolver(finest).dt();
    std::vector<double> err;
    for (unsigned nz : study.nz) {
      auto p = isotropic_column(study.degree, nz, TimeScheme::kFourthOrder, g);
      p.dt = dt;
      err.push_back(relative_error(p, g));
    }
    const auto q = orders(err, 2.0);
    std::printf("[continuum] h-convergence p=%u: errors %.3e %.3e %.3e, orders %.2f %.2f\n", study.degree, err[0],
                err[1], err[2], q[0], q[1]);
    // Margin: 0.3 below p + 1 for the finest pair (pre-asymptotic curvature on these meshes).
    CHECK(q.back() > study.degree + 1 - 0.3);
    CHECK(err.back() < err.front());
  }
}

TEST_CASE("dt-convergence: order 2 (leapfrog) and 4 (fourth order)", "[continuum][convergence]") {
  // p = 4 on 32 elements; dt = T / n with n = n0, 2 n0, 4 n0, so all runs end at the same t = T
  // (n0 from 0.8 dt_crit for leapfrog and 1.3 dt_crit(leapfrog) = 0.75 dt_crit for the fourth-order
  // scheme). Leapfrog: its time error (1e-2..6e-4) dominates the spatial floor (~5e-5), so the order is
  // measured against d'Alembert. Fourth order: its time error (~1e-5..1e-7) sits below that floor, so
  // it is measured against the same scheme and mesh at dt/4 of the finest run (whose own time error is
  // 4^-4 = 0.4 % of the smallest difference measured).
  const GaussianPulse g;
  const double c = std::sqrt((kLambda + 2 * kMu) / kRho);
  const auto exact = [&](double t) {
    return [&g, c, t](const std::array<double, 3>& x) {
      return std::array<double, 3>{{0.0, 0.0, g.value(t - x[2] / c)}};
    };
  };
  auto base = isotropic_column(4, 32, TimeScheme::kLeapfrog, g);
  const double dt_crit = ElasticWaveSolver(base).dt_critical();
  for (TimeScheme scheme : {TimeScheme::kLeapfrog, TimeScheme::kFourthOrder}) {
    const bool leapfrog = scheme == TimeScheme::kLeapfrog;
    const unsigned n0 = static_cast<unsigned>(std::ceil(kEvalTime / ((leapfrog ? 0.8 : 1.3) * dt_crit)));
    auto p = isotropic_column(4, 32, scheme, g);
    p.dt = kEvalTime / (4 * 4 * n0);
    std::unique_ptr<ElasticWaveSolver> reference;
    if (!leapfrog) {
      reference = std::make_unique<ElasticWaveSolver>(p);
      run_to(*reference, kEvalTime);
    }
    std::vector<double> err_exact, err_ref;
    for (unsigned n : {n0, 2 * n0, 4 * n0}) {
      p.dt = kEvalTime / n;
      ElasticWaveSolver solver(p);
      run_to(solver, kEvalTime);
      const auto e = solver.l2_error(exact(solver.time()));
      err_exact.push_back(e[0] / e[1]);
      if (reference) err_ref.push_back(solver.l2_difference(*reference) / e[1]);
    }
    const auto& err = leapfrog ? err_exact : err_ref;
    const auto q = orders(err, 2.0);
    std::printf("[continuum] dt-convergence %s (n0 = %u): errors %.3e %.3e %.3e (%s), orders %.2f %.2f; "
                "vs d'Alembert %.3e %.3e %.3e\n",
                leapfrog ? "leapfrog" : "fourth-order", n0, err[0], err[1], err[2],
                leapfrog ? "vs d'Alembert" : "vs dt/4", q[0], q[1], err_exact[0], err_exact[1], err_exact[2]);
    // Margins: -0.2 / +0.5 around the design order (a higher order would mean a wrong error measure).
    const double expected = leapfrog ? 2.0 : 4.0;
    CHECK(q.back() > expected - 0.2);
    CHECK(q.back() < expected + 0.5);
  }
}
