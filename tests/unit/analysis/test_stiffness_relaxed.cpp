// Unit tests of the relaxed (non-affine) stiffness tensor (analysis/relaxed_stiffness.h).
//
// - Cubic Bravais lattices (simple cubic, the seed's regular packing = FCC): every particle is a centre
//   of inversion, so under a homogeneous strain the contact forces on it cancel pairwise (l → −l), and the
//   torques Σ α k_t ℓ n × (ε n) = α k_t ℓ ε_kl e_ikj N_jl vanish because the fabric N is isotropic. Ξ = 0 up
//   to round-off, so C_relaxed = C_affine to 1e-10 relative (the bound leaves room for round-off in Ξ
//   amplified by H⁺; measured ≲ 1e-15).
// - A disordered network (random centres, pairs within 2a, z ≈ 10, normal springs): the relaxation lowers
//   the shear moduli by an O(1) factor (effective-medium estimates for central-force networks give
//   G/G_affine ≈ (z − 6)/z ≈ 0.4 at z = 10); we require below 0.6 × affine and still positive (z > 6, rigid).
// - The correction (1/V) Ξᵀ H⁺ Ξ is positive semidefinite: eigenvalues ≥ −1e-10 ‖C‖ (round-off).
// - The CG accuracy bound (relaxed_stiffness.h, "Accuracy"): with a loose ε = 1e-6 the Mandel entries
//   differ from the LDLᵀ solution by at most the reported estimate × max_c C_affine,cc (plus 1e-9 for
//   LDLᵀ's own regularization error η = 1e-12 amplified by H⁺), and the diagonal is an upper bound
//   (energy form: the error −EᵀHE/V is negative semidefinite) up to the same 1e-9.
// - Sub-isostatic frictionless network (z ≈ 5 < 2d = 6): floppy, the relaxed moduli vanish; checked to
//   1e-8 of the affine value (solver tolerance 1e-12 amplified by the near-singular H).
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "analysis/fabric.h"
#include "analysis/relaxed_stiffness.h"
#include "analysis/stiffness_tensor.h"
#include "common/errors.h"

using namespace gw::analysis;

namespace {
double rel_diff(const Tensor4& a, const Tensor4& b) { return (a - b).norm() / b.norm(); }

/// Random centres at number density `n_per_mm3` per (1 mm)³ with a = 0.5 mm: mean z ≈ 4.19 n_per_mm3.
Fabric random_network(int n, double n_per_mm3, double k_t, std::uint64_t seed) {
  LatticeSpec spec;
  spec.radius = 0.5e-3;
  spec.k_t = k_t;
  return random_fabric(spec, n, std::cbrt(n / n_per_mm3) * 1e-3, seed);
}
}  // namespace

TEST_CASE("cubic lattices: relaxed equals affine", "[stiffness][relaxed]") {
  LatticeSpec spec;
  spec.k_t = 0.2 * spec.k_n;
  for (const Fabric& fab : {simple_cubic_fabric(spec), regular_layers_fabric(spec)}) {
    for (RelaxSolver solver : {RelaxSolver::kLdlt, RelaxSolver::kConjugateGradient}) {
      RelaxOptions opt;
      opt.solver = solver;
      const RelaxedStiffness r = relaxed_stiffness(fab, {}, opt);
      INFO("n_particles " << fab.n_particles() << ", difference " << rel_diff(r.relaxed, r.affine));
      CHECK(rel_diff(r.relaxed, r.affine) < 1e-10);
      CHECK(r.n_dropped == 0);  // tangential springs constrain every rotation
    }
  }
}

TEST_CASE("disordered network: relaxed clearly below affine in shear, correction PSD", "[stiffness][relaxed]") {
  const Fabric fab = random_network(300, 2.4, 0.0, 3);
  const double z = 2.0 * fab.n_contacts() / fab.n_particles();
  REQUIRE(z > 8.0);
  const RelaxedStiffness r = relaxed_stiffness(fab, {});
  for (const auto& ij : {std::array<int, 2>{{0, 1}}, {{0, 2}}, {{1, 2}}}) {
    const double g_aff = r.affine(ij[0], ij[1], ij[0], ij[1]), g_rel = r.relaxed(ij[0], ij[1], ij[0], ij[1]);
    INFO("z = " << z << ", shear " << ij[0] << ij[1] << ": relaxed/affine = " << g_rel / g_aff);
    CHECK(g_rel < 0.6 * g_aff);
    CHECK(g_rel > 0.0);
  }
  Eigen::SelfAdjointEigenSolver<Matrix6> es(r.correction);
  const double scale = to_mandel(r.affine).norm();
  INFO("correction eigenvalues " << es.eigenvalues().transpose());
  CHECK(es.eigenvalues().minCoeff() > -1e-10 * scale);
  CHECK(es.eigenvalues().maxCoeff() > 0.1 * scale);  // the correction is not trivially zero
  // The relaxed tensor of a rigid network stays positive definite.
  CHECK(mandel_eigenvalues(r.relaxed).minCoeff() > 0.0);
}

TEST_CASE("frictional disordered network: LDLT and CG agree, correction PSD", "[stiffness][relaxed]") {
  // Both solvers converge to the same H⁺Ξ (the regularization η = 1e-12 and the CG tolerance 1e-12 each
  // perturb C by ≲ 1e-10 relative here; we allow 1e-8).
  const Fabric fab = random_network(300, 2.4, 5e4, 4);
  RelaxOptions ldlt, cg;
  ldlt.solver = RelaxSolver::kLdlt;
  cg.solver = RelaxSolver::kConjugateGradient;
  const RelaxedStiffness a = relaxed_stiffness(fab, {}, ldlt), b = relaxed_stiffness(fab, {}, cg);
  CHECK(rel_diff(a.relaxed, b.relaxed) < 1e-8);
  CHECK(b.iterations > 0);
  CHECK(a.residual < 1e-8);
  Eigen::SelfAdjointEigenSolver<Matrix6> es(a.correction);
  CHECK(es.eigenvalues().minCoeff() > -1e-10 * to_mandel(a.affine).norm());
  CHECK(a.relaxed(0, 2, 0, 2) < 0.9 * a.affine(0, 2, 0, 2));
}

TEST_CASE("CG error estimate bounds the error of the relaxed tensor", "[stiffness][relaxed]") {
  const Fabric fab = random_network(300, 2.4, 5e4, 8);
  RelaxOptions ldlt, cg;
  ldlt.solver = RelaxSolver::kLdlt;
  cg.tolerance = 1e-6;
  const RelaxedStiffness exact = relaxed_stiffness(fab, {}, ldlt), r = relaxed_stiffness(fab, {}, cg);
  const Matrix6 a = to_mandel(exact.affine), d = to_mandel(r.relaxed) - to_mandel(exact.relaxed);
  const double scale = a.diagonal().maxCoeff();
  INFO("estimate " << r.error_estimate << ", actual " << d.cwiseAbs().maxCoeff() / scale << ", " << r.iterations
                   << " iterations");
  CHECK(r.error_estimate <= 1e-6);
  CHECK(d.cwiseAbs().maxCoeff() <= (r.error_estimate + 1e-9) * scale);
  CHECK(d.diagonal().minCoeff() >= -1e-9 * scale);
}

TEST_CASE("sub-isostatic frictionless network is floppy and its rattlers are removed", "[stiffness][relaxed]") {
  const Fabric fab = random_network(300, 1.2, 0.0, 5);  // z ≈ 5
  REQUIRE(2.0 * fab.n_contacts() / fab.n_particles() < 6.0);
  const RelaxedStiffness r = relaxed_stiffness(fab, {});
  CHECK(r.n_rattlers > 0);                       // isolated particles exist at this density
  CHECK(r.n_dropped >= 3 * fab.n_particles());   // all rotations (no tangential springs) + rattlers
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(r.relaxed(i, i, i, i)) < 1e-8 * r.affine(i, i, i, i));
    CHECK(std::abs(r.relaxed(i, (i + 1) % 3, i, (i + 1) % 3)) < 1e-8 * r.affine(i, i, i, i));
  }
}

TEST_CASE("rotating the packing rotates the relaxed tensor", "[stiffness][relaxed]") {
  // Frame independence of the whole pipeline. CG stops at a relative residual of 1e-12 in each frame,
  // and its Jacobi preconditioner is not frame invariant, so the two solutions differ by more than
  // round-off; the bound is 1e-9 rather than the 1e-12 of the affine tensor.
  const Fabric fab = random_network(200, 2.4, 3e4, 6);
  const Eigen::Matrix3d q = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.4).normalized().toRotationMatrix();
  const RelaxedStiffness r = relaxed_stiffness(fab, {}), r_rot = relaxed_stiffness(rotated_fabric(fab, q), {});
  CHECK(rel_diff(r_rot.relaxed, rotate(r.relaxed, q)) < 1e-9);
  CHECK(rel_diff(r_rot.affine, rotate(r.affine, q)) < 1e-12);
}

TEST_CASE("relaxed stiffness rejects bad input", "[stiffness][relaxed]") {
  Fabric fab = regular_layers_fabric({});
  AveragingVolume outside;
  outside.slab = true;
  outside.z_lo = 1.0;
  outside.z_hi = 2.0;
  CHECK_THROWS_AS(relaxed_stiffness(fab, outside), gw::InputError);
  fab.contacts.clear();
  CHECK_THROWS_AS(relaxed_stiffness(fab, {}), gw::InputError);
}
