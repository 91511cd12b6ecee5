// The closed form of a Hertz–Mindlin FCC packing under pressure (analysis/hertz_fcc.h) against the
// homogenization and the lattice dynamics of a fabric carrying the closed form's per-contact δ, f_n, k_n,
// k_t, for glass (E = 70 GPa, ν = 0.2, ρ = 2500 kg/m³, a = 0.1 mm) at P = 1 kPa … 1 MPa.
//
// Tolerances. Closed form vs tensors: the same sums in another order and a rotation by 45°: round-off,
// 1e-12 relative. Christoffel speeds: a 3 × 3 symmetric eigenproblem, 1e-12. Lattice slopes: Richardson at
// kℓ = 1e-2 and 5e-3 (lattice_dynamics.h long_wave_limit()): the O((kℓ)⁴) rest is ≈ (kℓ)⁴/720 ≈ 1e-11 and
// the round-off ε‖D‖/ω² ≈ 1e-16 × 40 (k_t/k_n)/(kℓ)² ≈ 1e-10 at kℓ = 5e-3 (at kℓ = 2e-3 it reached 2.6e-9,
// measured), checked at 1e-9. The prestress moves the [001] speeds by ½ (2/3 … 2)·(δ/d)/(1 + k_t/k_n):
// P 1.05e-6 … 1.05e-4, S 3.2e-6 … 3.2e-4 from 1 kPa to 1 MPa, more than 100× the tolerance (checked).
// Exponent: the plain closed form has the exact d ln v/d ln P = (¼ − δ/d)/(3/2 + 2δ/d) (ρ v² ∝ √δ d²,
// f ∝ δ^{3/2} = P d²/(2√2)); the Richardson central difference (truncation ~1e-8) is checked against it at
// 1e-7.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/christoffel.h"
#include "analysis/hertz_fcc.h"
#include "analysis/lattice_dynamics.h"
#include "analysis/relaxed_stiffness.h"
#include "analysis/stiffness_tensor.h"

using namespace gw::analysis;

namespace {

ElasticGrain glass() {
  ElasticGrain g;
  g.youngs_modulus = 70e9;
  g.poisson_ratio = 0.2;
  return g;
}
constexpr double kDensity = 2500, kRadius = 1e-4;

double rel(double a, double b) { return std::abs(a / b - 1); }

void check_speeds(const std::array<double, 3>& v, const AxisSpeeds& closed, double tol) {
  INFO("P " << v[0] << " vs " << closed.p << ", S " << v[1] << ", " << v[2] << " vs " << closed.s);
  CHECK(rel(v[0], closed.p) < tol);
  CHECK(rel(v[1], closed.s) < tol);
  CHECK(rel(v[2], closed.s) < tol);
}

std::array<double, 3> christoffel_speeds(const Tensor4& c, double rho, const Eigen::Vector3d& dir) {
  const ChristoffelWaves w = christoffel(c, rho, dir);
  return {w.waves[0].speed, w.waves[1].speed, w.waves[2].speed};
}

}  // namespace

TEST_CASE("hertz_fcc: force balance, contact laws of effective_medium.h", "[hertz_fcc]") {
  const HertzPair pair = hertz_pair(glass(), kRadius, glass(), kRadius);
  CHECK(pair.e_star == Approx(70e9 / (2 * (1 - 0.04))).epsilon(1e-14));               // E* = E/(2(1 − ν²))
  CHECK(pair.g_star == Approx(70e9 / (2 * 1.2) / (2 * (2 - 0.2))).epsilon(1e-14));      // G* = G/(2(2 − ν))
  CHECK(pair.r_star == Approx(kRadius / 2).epsilon(1e-14));
  for (double p : {1e3, 1e4, 1e5, 1e6}) {
    const HertzFcc s = hertz_fcc(glass(), kDensity, kRadius, p);
    INFO("P = " << p << " Pa: delta/a = " << s.overlap / kRadius);
    // the exact balance P = 2√2 f_n/d² with d = 2a − δ (Newton to 1e-14 in δ, so f to 1.5e-14)
    CHECK(rel(2 * std::sqrt(2.0) * s.force / (s.spacing * s.spacing), p) < 1e-13);
    CHECK(s.spacing == 2 * kRadius - s.overlap);
    const HertzContact c = hertz_contact(pair, s.overlap);
    CHECK(s.k_n == c.k_n);
    CHECK(s.k_t == c.k_t);
    CHECK(rel(s.force, (4.0 / 3.0) * pair.e_star * std::sqrt(pair.r_star) * std::pow(s.overlap, 1.5)) < 1e-14);
  }
  CHECK_THROWS_AS(hertz_fcc(glass(), kDensity, kRadius, 0.0), std::invalid_argument);
}

TEST_CASE("hertz_fcc: closed form equals the affine, relaxed and lattice results of its fabric", "[hertz_fcc]") {
  for (double p : {1e3, 1e4, 1e5, 1e6}) {
    const HertzFcc s = hertz_fcc(glass(), kDensity, kRadius, p);
    const Fabric fab = hertz_fcc_fabric(s, 3);
    REQUIRE(fab.n_contacts() == 6 * fab.n_particles());
    INFO("P = " << p << " Pa");
    const AffineStiffness plain = affine_stiffness(fab, {}), pre = affine_stiffness(fab, {}, false, true);
    CHECK(rel(plain.rho_bulk, s.rho_bulk) < 1e-12);
    CHECK((plain.total - packing_frame_tensor(s.plain)).norm() < 1e-12 * plain.total.norm());
    CHECK((pre.total - packing_frame_tensor(s.lagrangian)).norm() < 1e-12 * pre.total.norm());
    CHECK((pre.initial_stress + p * Eigen::Matrix3d::Identity()).norm() < 1e-12 * p);
    // nothing relaxes in FCC (header), with or without the prestress: round-off of the solve, 1e-12
    RelaxOptions ropt;
    ropt.solver = RelaxSolver::kLdlt;
    CHECK((relaxed_stiffness(fab, {}, ropt).relaxed - plain.total).norm() < 1e-12 * plain.total.norm());
    ropt.prestress = true;
    const RelaxedStiffness r = relaxed_stiffness(fab, {}, ropt);
    CHECK((r.relaxed - pre.total).norm() < 1e-12 * pre.total.norm());
    const Tensor4 wave = wave_tensor(r.relaxed, r.initial_stress);
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), d111 = packing_d111();
    check_speeds(christoffel_speeds(plain.total, s.rho_bulk, z), s.z_plain, 1e-12);
    check_speeds(christoffel_speeds(wave, s.rho_bulk, z), s.z_prestress, 1e-12);
    check_speeds(christoffel_speeds(plain.total, s.rho_bulk, d111), s.d111_plain, 1e-12);
    check_speeds(christoffel_speeds(wave, s.rho_bulk, d111), s.d111_prestress, 1e-12);
    // lattice dynamics of the one-particle cell, with and without the geometric stiffness
    LatticeOptions lopt;
    const double k_small = 1e-2 / s.spacing;
    check_speeds(long_wave_limit(primitive_cell(fab, 0, lopt), z, k_small), s.z_plain, 1e-9);
    check_speeds(long_wave_limit(primitive_cell(fab, 0, lopt), d111, k_small), s.d111_plain, 1e-9);
    lopt.prestress = true;
    const LatticeCell cell = primitive_cell(fab, 0, lopt);
    check_speeds(long_wave_limit(cell, z, k_small), s.z_prestress, 1e-9);
    check_speeds(long_wave_limit(cell, d111, k_small), s.d111_prestress, 1e-9);
    CHECK(rel(s.z_prestress.p, s.z_plain.p) > 1e-7);  // the term is resolved at 100× the tolerance
    CHECK(rel(s.z_prestress.s, s.z_plain.s) > 1e-7);
  }
}

TEST_CASE("hertz_fcc: the pressure exponent tends to 1/6, and its deviation at 1 MPa", "[hertz_fcc]") {
  for (double p : {1.0, 1e3, 1e6}) {
    const HertzFcc s = hertz_fcc(glass(), kDensity, kRadius, p);
    const std::array<double, 4> e = pressure_exponents(glass(), kDensity, kRadius, p);
    const double x = s.overlap / s.spacing;
    const double exact = (0.25 - x) / (1.5 + 2 * x);  // the plain closed form's exponent (file comment)
    INFO("P = " << p << " Pa, delta/d = " << x << ": exponents P " << e[0] << ", S " << e[1] << ", with the prestress P "
                << e[2] << ", S " << e[3]);
    CHECK(std::abs(e[0] - exact) < 1e-7);
    CHECK(std::abs(e[1] - exact) < 1e-7);
    // the prestress lowers ρv² by (2/3)(δ/d)/(1 + r) (P) and 2(δ/d)/(1 + r) (S), r = k_t/k_n, and δ/d ∝ P^{2/3}:
    // to first order in δ/d the exponent drops by a third of that; checked to 10 % (the O((δ/d)²) rest)
    const double r = s.k_t / s.k_n;
    CHECK(std::abs((e[2] - e[0]) / (-(2.0 / 9.0) * x / (1 + r)) - 1) < 0.1);
    CHECK(std::abs((e[3] - e[1]) / (-(2.0 / 3.0) * x / (1 + r)) - 1) < 0.1);
    if (p == 1.0) for (double v : e) CHECK(std::abs(v - 1.0 / 6.0) < 1e-6);  // δ/d ≈ 5e-8 at 1 Pa
    if (p == 1e6) WARN("at 1 MPa: delta/d = " << x << ", exponent - 1/6: P " << e[0] - 1.0 / 6 << ", S " << e[1] - 1.0 / 6
                       << " (plain), P " << e[2] - 1.0 / 6 << ", S " << e[3] - 1.0 / 6 << " (prestress)");
  }
}
