// The prestress (geometric) terms of the affine and relaxed tensors (analysis/stiffness_tensor.h,
// analysis/relaxed_stiffness.h) against the lattice dynamics with LatticeOptions::prestress, the exact
// linearization of the DEM forces.
//
// The packings carry a large overlap, δ/a = 0.05 (δ/ℓ ≈ 0.026), so that the geometric stiffness f_n/ℓ moves
// the speeds by 3–8 %: the checks below are ~10⁶ times tighter than that effect, and each test also
// requires that the tensor without the prestress misses the lattice by more than 100× its tolerance.
//
// Lattice slopes: ω/k at k ℓ = 4e-3 and 2e-3, Richardson-extrapolated, v0 = (4 v(k/2) − v(k))/3 (ω/k =
// v0 (1 + c (kℓ)² + O((kℓ)⁴)); ω² is even in k), leaving O((kℓ)⁴) ≈ 1e-10 with c of order 1; eigenvalue
// round-off ε‖D‖/ω² ≈ 1e-16 × 40/(kℓ)² ≈ 1e-9 in ω², 5e-10 in ω, × 5/3 through the extrapolation.
// Hence 1e-8 relative, 10⁶ below the prestress effect.
// Relaxed tensor: LDLᵀ with η = 1e-12 (error ≈ 1e-12 relative) and CG at ε = 1e-12 (|ΔC| ≤ 1e-12 of C_max):
// far inside 1e-8.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "analysis/christoffel.h"
#include "analysis/fabric.h"
#include "analysis/lattice_dynamics.h"
#include "analysis/relaxed_stiffness.h"
#include "analysis/stiffness_tensor.h"
#include "common/errors.h"

using namespace gw::analysis;

namespace {

/// The seed's regular packing (3 × 3 × 4 cells, spacing d = 2 mm) with the radii grown to d/1.95, so every
/// bond overlaps by δ = 0.05 a, linear springs f_n = k_n δ.
Fabric overlapped_layers(double k_t_ratio) {
  LatticeSpec spec;  // a = 1 mm, ρ = 2000 kg/m³, k_n = 1e5 N/m
  spec.n_x = spec.n_y = 3;
  spec.n_z = 4;
  spec.k_t = k_t_ratio * spec.k_n;
  Fabric fab = regular_layers_fabric(spec);
  const double d = 2 * spec.radius;
  for (double& a : fab.radius) a = d / 1.95;
  rebuild_contacts(fab, d * (1 + 1e-9), spec.k_n, spec.k_t);
  return fab;
}

/// Replaces the normal forces by the nearest (least squares) set that balances on every particle:
/// f ← f − Eᵀ (E Eᵀ)⁺ E f with E the 3N × N_c equilibrium matrix (column c: +n at i, −n at j).
void balance_normal_forces(Fabric& fab) {
  const auto n_c = static_cast<Eigen::Index>(fab.n_contacts());
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(3 * static_cast<Eigen::Index>(fab.n_particles()), n_c);
  Eigen::VectorXd f(n_c);
  for (Eigen::Index c = 0; c < n_c; ++c) {
    const Contact& k = fab.contacts[static_cast<std::size_t>(c)];
    e.block<3, 1>(3 * k.i, c) += k.normal;
    e.block<3, 1>(3 * k.j, c) -= k.normal;
    f[c] = k.f_n;
  }
  const Eigen::VectorXd y = (e * e.transpose()).completeOrthogonalDecomposition().solve(e * f);
  f -= e.transpose() * y;
  for (Eigen::Index c = 0; c < n_c; ++c) fab.contacts[static_cast<std::size_t>(c)].f_n = f[c];
}

/// Long-wave slopes of `cell` along `dir`, fastest first, Richardson-extrapolated (file comment).
std::array<double, 3> lattice_speeds(const LatticeCell& cell, const Eigen::Vector3d& dir, double ell) {
  return long_wave_limit(cell, dir, 4e-3 / ell);
}

/// Largest |v_tensor / v_lattice − 1| over the three waves along `dir`.
double worst_mismatch(const Tensor4& wave, double rho, const std::array<double, 3>& lattice, const Eigen::Vector3d& dir) {
  const ChristoffelWaves w = christoffel(wave, rho, dir);
  double worst = 0;
  for (std::size_t b = 0; b < 3; ++b) worst = std::max(worst, std::abs(w.waves[b].speed / lattice[b] - 1));
  return worst;
}

}  // namespace

TEST_CASE("prestress: the default tensors are unchanged and the geometric terms have their closed forms", "[stiffness][prestress]") {
  const Fabric fab = overlapped_layers(0.3);
  const AffineStiffness off = affine_stiffness(fab, {}), on = affine_stiffness(fab, {}, false, true);
  CHECK(off.prestress.norm() == 0);
  CHECK(off.initial_stress.norm() == 0);
  // C^η − C = C^f and σ⁰ = −(static stress): exact sums of the same terms, round-off only (1e-13).
  CHECK((on.total - off.total - on.prestress).norm() < 1e-13 * on.total.norm());
  const Eigen::Matrix3d sigma = fabric_stress(fab, {});  // compression positive, f_t = 0 here
  CHECK((on.initial_stress + sigma).norm() < 1e-13 * sigma.norm());
  // FCC, N particles with 6 bonds each (12 neighbours, pairs once) of force f and length ℓ, V = N ℓ³/√2:
  // Σ_6 n⊗n = 2 I gives σ⁰ = −(2√2 f/ℓ²) I (the pressure of effective_medium.h's f = √2 P a² at ℓ = 2a);
  // 4 of the 6 bonds have n_z² = ½, so Σ_6 n_z⁴ = 1 and C^f_zzzz = √2 f/ℓ². Round-off only: 1e-12.
  const Contact& c = fab.contacts.front();
  const double ell = c.branch.norm(), p = 2 * std::sqrt(2.0) * c.f_n / (ell * ell);
  CHECK((on.initial_stress + p * Eigen::Matrix3d::Identity()).norm() < 1e-12 * p);
  CHECK(on.prestress(2, 2, 2, 2) == Approx(0.5 * p).epsilon(1e-12));
  // relaxed_stiffness with the option off reproduces the default bit for bit (same code path)
  RelaxOptions ropt;
  const RelaxedStiffness r0 = relaxed_stiffness(fab, {}), r1 = relaxed_stiffness(fab, {}, ropt);
  CHECK((r0.relaxed - r1.relaxed).norm() == 0);
}

TEST_CASE("prestress: FCC with delta/a = 0.05, wave-tensor speeds equal the prestressed lattice's long-wave slopes",
          "[stiffness][prestress]") {
  for (double kt : {0.05, 0.3}) {
    const Fabric fab = overlapped_layers(kt);
    const double ell = fab.contacts.front().branch.norm();
    LatticeOptions lopt;
    lopt.prestress = true;
    const LatticeCell cell = primitive_cell(fab, 0, lopt);
    RelaxOptions ropt;
    ropt.prestress = true;
    ropt.solver = RelaxSolver::kLdlt;
    const RelaxedStiffness r = relaxed_stiffness(fab, {}, ropt);
    const AffineStiffness a = affine_stiffness(fab, {}, false, true);
    // FCC: every particle an inversion centre with Σ n⊗n = 4 I, so nothing relaxes (analysis/hertz_fcc.h):
    // the relaxed tensor is the affine one to round-off (1e-12 of the norm).
    CHECK((r.relaxed - a.total).norm() < 1e-12 * a.total.norm());
    const RelaxedStiffness plain = relaxed_stiffness(fab, {});
    for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 1, 1).normalized(),
                                       Eigen::Vector3d(1, 2, 3).normalized()}) {
      const std::array<double, 3> v = lattice_speeds(cell, dir, ell);
      const double with = worst_mismatch(wave_tensor(r.relaxed, r.initial_stress), r.rho_bulk, v, dir);
      const double without = worst_mismatch(plain.relaxed, plain.rho_bulk, v, dir);
      INFO("k_t/k_n " << kt << ", direction " << dir.transpose() << ": with the prestress " << with << ", without "
                      << without);
      CHECK(with < 1e-8);
      CHECK(without > 1e-6);  // the term matters at > 100× the tolerance
    }
  }
}

TEST_CASE("prestress: a balanced disordered packing, relaxed wave-tensor speeds equal the lattice's", "[stiffness][prestress]") {
  Fabric fab = overlapped_layers(0.3);
  const double d = fab.contacts.front().branch.norm() + fab.contacts.front().overlap;  // lattice spacing
  const double a = fab.radius[0];
  fab = jittered_fabric(fab, 0.006 * d, 2 * a, 11);  // contacts within 2a: every one overlaps
  REQUIRE(fab.n_contacts() == 6 * fab.n_particles());
  balance_normal_forces(fab);
  double f_min = 1e300, f_max = 0;
  for (const Contact& c : fab.contacts) f_min = std::min(f_min, c.f_n), f_max = std::max(f_max, c.f_n);
  INFO("balanced normal forces in [" << f_min << ", " << f_max << "] N");
  REQUIRE(f_min > 0.2 * f_max);  // still a compressed packing
  LatticeOptions lopt;
  lopt.prestress = true;
  const LatticeCell cell = lattice_cell(fab, lopt);
  const double ell = 2 * a;
  const RelaxedStiffness plain = relaxed_stiffness(fab, {});
  const AffineStiffness affine = affine_stiffness(fab, {}, false, true);
  for (RelaxSolver solver : {RelaxSolver::kLdlt, RelaxSolver::kConjugateGradient}) {
    RelaxOptions ropt;
    ropt.prestress = true;
    ropt.solver = solver;
    ropt.tolerance = 1e-12;
    const RelaxedStiffness r = relaxed_stiffness(fab, {}, ropt);
    CHECK((r.affine - affine.total).norm() < 1e-12 * affine.total.norm());  // the two affine sums agree
    for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 2, 3).normalized()}) {
      const std::array<double, 3> v = lattice_speeds(cell, dir, ell);
      const double with = worst_mismatch(wave_tensor(r.relaxed, r.initial_stress), r.rho_bulk, v, dir);
      const double without = worst_mismatch(plain.relaxed, plain.rho_bulk, v, dir);
      const double unrelaxed = worst_mismatch(wave_tensor(r.affine, r.initial_stress), r.rho_bulk, v, dir);
      INFO("solver " << static_cast<int>(solver) << ", direction " << dir.transpose() << ": with the prestress "
                     << with << ", without " << without << ", affine " << unrelaxed);
      CHECK(with < 1e-8);
      CHECK(without > 1e-6);
      CHECK(unrelaxed > 1e-6);  // the relaxation (with its geometric part) matters too
    }
  }
}

TEST_CASE("prestress: unbalanced normal forces leave the skew-gradient coupling the tensor omits", "[stiffness][prestress]") {
  // f_n = k_n δ on a jittered packing does not balance: the tensor then misses the load −ω × Σ f_n n that a
  // rotation gradient puts on each particle (relaxed_stiffness.h). The miss (1.8e-5 measured) is well above
  // the 1e-8 of the balanced case, showing that the balance is needed, and well below the prestress effect
  // itself (3 %), which the term still captures.
  Fabric fab = overlapped_layers(0.3);
  const double a = fab.radius[0], d = fab.contacts.front().branch.norm() + fab.contacts.front().overlap;
  fab = jittered_fabric(fab, 0.006 * d, 2 * a, 11);
  LatticeOptions lopt;
  lopt.prestress = true;
  RelaxOptions ropt;
  ropt.prestress = true;
  ropt.solver = RelaxSolver::kLdlt;
  const RelaxedStiffness r = relaxed_stiffness(fab, {}, ropt);
  const Eigen::Vector3d dir(0, 0, 1);
  const std::array<double, 3> v = lattice_speeds(lattice_cell(fab, lopt), dir, 2 * a);
  const double miss = worst_mismatch(wave_tensor(r.relaxed, r.initial_stress), r.rho_bulk, v, dir);
  WARN("unbalanced jittered packing: wave-tensor vs lattice speeds differ by " << miss);
  CHECK(miss > 1e-7);
  CHECK(miss < 1e-3);
}

TEST_CASE("prestress: a packing the geometric stiffness makes unstable is refused, not relaxed", "[stiffness][prestress]") {
  // Simple cubic, jittered, δ/a = 0.05, weak tangential springs k_t = 0.005 k_n: a particle's transverse
  // stiffness, of order k_t, is beaten by the prestress −Σ f_n/ℓ ≈ −4 × 0.026 k_n, so the prestressed H is
  // indefinite; without the prestress it is positive semidefinite and both solvers succeed.
  LatticeSpec spec;
  spec.k_t = 0.005 * spec.k_n;
  Fabric fab = simple_cubic_fabric(spec);
  const double d = 2 * spec.radius;
  for (double& a : fab.radius) a = d / 1.95;
  fab = jittered_fabric(fab, 0.005 * d, 1.02 * d, 3);
  REQUIRE(fab.n_contacts() == 3 * fab.n_particles());
  for (RelaxSolver solver : {RelaxSolver::kLdlt, RelaxSolver::kConjugateGradient}) {
    RelaxOptions opt;
    opt.solver = solver;
    CHECK_NOTHROW(relaxed_stiffness(fab, {}, opt));
    opt.prestress = true;
    CHECK_THROWS_AS(relaxed_stiffness(fab, {}, opt), gw::NumericalError);
  }
}
