// Unit tests of the affine stiffness tensor (analysis/stiffness_tensor.h) against closed forms.
//
// Closed forms. For a Bravais lattice of touching spheres (branch ℓ = d = 2a on every contact) with
// volume V_p per particle and the contacts counted once each (half of the coordination number):
//   C^n_ijkl = (k_n d²/V_p) A_ijkl,          A_ijkl = Σ_c n_i n_j n_k n_l,
//   C^t_ijkl = (k_t d²/V_p) [S_ijkl − A_ijkl], S_ijkl = ¼ (δ_ik N_jl + δ_jk N_il + δ_il N_jk + δ_jl N_ik),
// with the fabric N = Σ_c n⊗n (sums over one particle's share of 6 or 3 contacts).
//
// Simple cubic: V_p = d³, contacts e_x, e_y, e_z, N = 1, A_xxxx = 1, all other A = 0:
//   C_xxxx = k_n/d,   C_xxyy = 0,   C_xyxy = k_t/(2d).
// The seed's regular packing (square layers of spacing d, each in the holes of the one below, layer
// height h = d/√2): V_p = d²·h = d³/√2; per particle the in-plane contacts e_x, e_y and the four
// upward ones (±1, ±1, √2)/2. Then N = 2·1 (isotropic) and
//   A_zzzz = 4·(1/4) = 1,  A_xxxx = 1 + 4/16 = 5/4,  A_xxzz = A_xzxz = 4·(1/2)(1/4) = 1/2,  A_xxyy = A_xyxy = 1/4,
// S = δ_ik δ_jl + δ_il δ_jk, so with c_n = √2 k_n/d and c_t = √2 k_t/d:
//   C_zzzz = c_n + c_t,         C_xxxx = (5/4) c_n + (3/4) c_t,  C_xxzz = (c_n − c_t)/2,
//   C_xzxz = (c_n + c_t)/2,     C_xxyy = (c_n − c_t)/4,          C_xyxy = c_n/4 + (3/4) c_t.
// Normal springs only: C_zzzz/C_zzxx = 2 exactly (the seed's ratio), and C_zzxx = C_xzxz (Cauchy).
//
// Tolerances: the lattice positions carry round-off ~1e-16 relative, so closed forms hold to 1e-12.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "analysis/fabric.h"
#include "analysis/relaxed_stiffness.h"
#include "analysis/stiffness_tensor.h"
#include "analysis/tensor4.h"
#include "common/errors.h"

using namespace gw::analysis;
using Catch::Matchers::WithinRel;

namespace {
constexpr int kX = 0, kY = 1, kZ = 2;
constexpr double kK = 1e5, kA = 1e-3, kD = 2 * kA;  // seed: k = 1e5 N/m, a = 1 mm

double max_rel_diff(const Tensor4& a, const Tensor4& b) { return (a - b).norm() / b.norm(); }
}  // namespace

TEST_CASE("simple cubic lattice: closed-form entries", "[stiffness][affine]") {
  LatticeSpec spec;
  spec.k_n = kK;
  spec.k_t = 0.2 * kK;
  const Fabric fab = simple_cubic_fabric(spec);
  REQUIRE(fab.n_contacts() == 3 * fab.n_particles());
  const AffineStiffness c = affine_stiffness(fab, {});
  CHECK_THAT(c.total(kX, kX, kX, kX), WithinRel(kK / kD, 1e-12));
  CHECK(std::abs(c.total(kX, kX, kY, kY)) < 1e-12 * kK / kD);
  CHECK_THAT(c.total(kX, kY, kX, kY), WithinRel(spec.k_t / (2 * kD), 1e-12));
  CHECK(std::abs(c.tangential(kZ, kZ, kZ, kZ)) < 1e-12 * kK / kD);
  // ρ_bulk = m / d³ = (π/6) ρ_p for simple cubic.
  CHECK_THAT(c.rho_bulk, WithinRel(M_PI / 6 * spec.density, 1e-12));
}

TEST_CASE("seed regular packing, normal springs only: closed forms and the seed's ratio 2", "[stiffness][affine]") {
  LatticeSpec spec;
  spec.k_n = kK;
  const Fabric fab = regular_layers_fabric(spec);
  REQUIRE(fab.n_contacts() == 6 * fab.n_particles());  // 12 contacts per particle
  const AffineStiffness c = affine_stiffness(fab, {}, true);
  const double c_n = std::sqrt(2.0) * kK / kD;  // 7.0711e7 Pa
  CHECK_THAT(c.total(kZ, kZ, kZ, kZ), WithinRel(c_n, 1e-12));
  CHECK_THAT(c.total(kX, kX, kX, kX), WithinRel(1.25 * c_n, 1e-12));
  CHECK_THAT(c.total(kZ, kZ, kX, kX), WithinRel(0.5 * c_n, 1e-12));
  CHECK_THAT(c.total(kX, kZ, kX, kZ), WithinRel(0.5 * c_n, 1e-12));
  CHECK_THAT(c.total(kX, kX, kY, kY), WithinRel(0.25 * c_n, 1e-12));
  CHECK_THAT(c.total(kZ, kZ, kZ, kZ) / c.total(kZ, kZ, kX, kX), WithinRel(2.0, 1e-12));
  // ρ_bulk = ν ρ_p with the FCC packing fraction ν = π√2/6 ≈ 0.7405 (the seed's ν ≈ 0.74).
  CHECK_THAT(c.rho_bulk, WithinRel(M_PI * std::sqrt(2.0) / 6 * spec.density, 1e-12));
}

TEST_CASE("seed's printed C_zzzz, C_zzxx: the difference is the volume", "[stiffness][affine]") {
  // The seed prints C_zzzz ≈ 6.6068e7 Pa and C_zzxx ≈ 3.3034e7 Pa for k = 1e5 N/m, a = 1 mm; the
  // ideal lattice (previous test, V = N d³/√2) gives √2 k/d = 7.0711e7 Pa, i.e. 7.0 % more. The ratio
  // 0.9343 is what one gets by dividing the contacts of a wall-bounded column of n_L layers by its whole
  // box volume: the top and bottom layers miss their outer neighbours, so only (n_L − 1)/n_L of the
  // inter-layer contacts per layer exist; n_L = 15 (20 × 20 × 15 = 6000 particles, the seed's N ≈ 6000)
  // gives 14/15 = 0.9333. We check that reading to 0.2 %: the printed values have 5 digits and the
  // seed's packing is under P0 ≈ 62 kPa (δ/d ≈ 4e-4 raises ℓ²/V slightly), and N is only "≈ 6000".
  LatticeSpec spec;
  spec.k_n = kK;
  spec.n_z = 15;
  spec.periodic_z = false;
  const AffineStiffness c = affine_stiffness(regular_layers_fabric(spec), {}, true);
  CHECK_THAT(c.total(kZ, kZ, kZ, kZ), WithinRel(14.0 / 15.0 * std::sqrt(2.0) * kK / kD, 1e-12));
  CHECK_THAT(c.total(kZ, kZ, kZ, kZ), WithinRel(6.6068e7, 2e-3));
  CHECK_THAT(c.total(kZ, kZ, kX, kX), WithinRel(3.3034e7, 2e-3));
}

TEST_CASE("seed regular packing with tangential springs: closed forms", "[stiffness][affine]") {
  LatticeSpec spec;
  spec.k_n = kK;
  spec.k_t = 0.2 * kK;  // the seed's k_t = 0.2 k
  const AffineStiffness c = affine_stiffness(regular_layers_fabric(spec), {});
  const double c_n = std::sqrt(2.0) * kK / kD, c_t = std::sqrt(2.0) * spec.k_t / kD;
  CHECK_THAT(c.total(kZ, kZ, kZ, kZ), WithinRel(c_n + c_t, 1e-12));
  CHECK_THAT(c.total(kX, kX, kX, kX), WithinRel(1.25 * c_n + 0.75 * c_t, 1e-12));
  CHECK_THAT(c.total(kZ, kZ, kX, kX), WithinRel(0.5 * (c_n - c_t), 1e-12));
  CHECK_THAT(c.total(kX, kZ, kX, kZ), WithinRel(0.5 * (c_n + c_t), 1e-12));
  CHECK_THAT(c.total(kX, kX, kY, kY), WithinRel(0.25 * (c_n - c_t), 1e-12));
  CHECK_THAT(c.total(kX, kY, kX, kY), WithinRel(0.25 * c_n + 0.75 * c_t, 1e-12));
  CHECK_THAT(c.tangential(kZ, kZ, kZ, kZ), WithinRel(c_t, 1e-12));
  // Minor and major symmetry of the symmetrized tangential part, for every index (round-off, 1e-12).
  double asym = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l)
          asym = std::max({asym, std::abs(c.tangential(i, j, k, l) - c.tangential(j, i, k, l)),
                           std::abs(c.tangential(i, j, k, l) - c.tangential(i, j, l, k)),
                           std::abs(c.tangential(i, j, k, l) - c.tangential(k, l, i, j))});
  CHECK(asym < 1e-12 * c_t);
  // Sliding contacts carry no tangential stiffness: all sliding = normal only.
  Fabric sliding = regular_layers_fabric(spec);
  for (auto& k : sliding.contacts) k.sliding = true;
  CHECK(max_rel_diff(affine_stiffness(sliding, {}).total, affine_stiffness(sliding, {}, true).total) < 1e-15);
}

TEST_CASE("a slab of whole layers of the regular packing gives the box tensor", "[stiffness][affine]") {
  // Branch segments crossing the slab faces are shared by their length fraction, so a homogeneous
  // lattice gives the same tensor and density in any slab bounded between layers (round-off only).
  LatticeSpec spec;
  spec.k_t = 0.2 * spec.k_n;
  spec.n_z = 8;
  const Fabric fab = regular_layers_fabric(spec);
  const double h = kD / std::sqrt(2.0);
  const std::vector<double> z{0.5 * h, 1.5 * h, 2.5 * h, 3.5 * h, 4.5 * h, 5.5 * h}, t(6, h);
  const AffineStiffness slab = affine_stiffness(fab, slab_from_layers(z, t, 2, 4));
  const AffineStiffness box = affine_stiffness(fab, {});
  CHECK_THAT(slab.volume, WithinRel(3 * h * fab.box_volume() / (8 * h), 1e-12));
  CHECK(max_rel_diff(slab.total, box.total) < 1e-12);
  CHECK_THAT(slab.rho_bulk, WithinRel(box.rho_bulk, 1e-12));
}

TEST_CASE("isotropic random fabric, k_t = 0: Cauchy relations", "[stiffness][affine]") {
  // Normal springs only: C^n ∝ Σ ℓ² n_i n_j n_k n_l is symmetric under every index permutation, so
  // C_1122 = C_1212 holds exactly for any fabric (round-off, 1e-12). With isotropic contact directions
  // the isotropic Cauchy relation λ = μ (C_1111 = 3 C_1122) also holds, but only up to sampling error:
  // D = Σ_a C_aaaa − 3 (C_1122 + C_1133 + C_2233) = (1/V) Σ_c k ℓ² g_c with g = (5/2) Σ_a n_a⁴ − 3/2,
  // E[g] = 0 for uniformly distributed n (E Σ n_a⁴ = 3/5). The contact directions of independent uniform
  // centres are independent, so |D| < 4 standard errors, √(Σ_c (kℓ²g_c/V)²), fails with probability 6e-5.
  LatticeSpec spec;
  spec.radius = 0.5e-3;
  const Fabric fab = random_fabric(spec, 3000, std::cbrt(3000 / 2.4) * 1e-3, 11);  // z ≈ 10
  const AffineStiffness c = affine_stiffness(fab, {});
  CHECK_THAT(c.total(0, 0, 1, 1), WithinRel(c.total(0, 1, 0, 1), 1e-12));
  CHECK_THAT(c.total(1, 1, 2, 2), WithinRel(c.total(1, 2, 1, 2), 1e-12));
  double var = 0;
  for (const Contact& k : fab.contacts) {
    const double g = 2.5 * k.normal.array().pow(4).sum() - 1.5;
    var += std::pow(k.k_n * k.branch.squaredNorm() * g / c.volume, 2);
  }
  const double d = c.total(0, 0, 0, 0) + c.total(1, 1, 1, 1) + c.total(2, 2, 2, 2) -
                   3 * (c.total(0, 0, 1, 1) + c.total(0, 0, 2, 2) + c.total(1, 1, 2, 2));
  INFO("D = " << d << " Pa, standard error " << std::sqrt(var) << " Pa, C_1111 = " << c.total(0, 0, 0, 0));
  CHECK(std::abs(d) < 4 * std::sqrt(var));
  // The sampling error itself is small against the moduli (≈ 1/√n_c), so the check is not vacuous.
  CHECK(std::sqrt(var) < 0.05 * c.total(0, 0, 0, 0));
  const SymmetryReport sym = symmetry_report(c.total);
  CHECK(sym.rel_dist_isotropic < 0.05);
}

TEST_CASE("rotating the packing rotates the tensor", "[stiffness][affine]") {
  // The tensor depends only on the contacts' l, n and stiffnesses and on V: rotating the contacts must
  // give C'_ijkl = Q_ia Q_jb Q_kc Q_ld C_abcd up to round-off (1e-12 of ‖C‖).
  LatticeSpec spec;
  spec.radius = 0.5e-3;
  spec.k_t = 0.3 * spec.k_n;
  const Fabric fab = random_fabric(spec, 400, std::cbrt(400 / 2.4) * 1e-3, 5);
  const Eigen::Matrix3d q = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized().toRotationMatrix();
  const Fabric rot = rotated_fabric(fab, q);
  const AffineStiffness c = affine_stiffness(fab, {}), c_rot = affine_stiffness(rot, {});
  CHECK(max_rel_diff(c_rot.total, rotate(c.total, q)) < 1e-12);
  CHECK(max_rel_diff(c_rot.tangential, rotate(c.tangential, q)) < 1e-12);
  // The rotation is not trivial: the rotated tensor differs from the original by O(1).
  CHECK(max_rel_diff(c_rot.total, c.total) > 1e-3);
}

TEST_CASE("the energy form of the relaxation code reproduces the symmetrized affine formula", "[stiffness][affine]") {
  // relaxed_stiffness() builds A = Σ L_cᵀ K_c L_c from the contact energy; affine_stiffness() sums the
  // explicit minor-symmetrized formula. Both are the same tensor (round-off, 1e-12).
  LatticeSpec spec;
  spec.radius = 0.5e-3;
  spec.k_t = 0.4 * spec.k_n;
  const Fabric fab = random_fabric(spec, 300, std::cbrt(300 / 2.4) * 1e-3, 9);
  CHECK(max_rel_diff(relaxed_stiffness(fab, {}).affine, affine_stiffness(fab, {}).total) < 1e-12);
}

TEST_CASE("Voigt, Mandel and the symmetry report", "[stiffness][tensor4]") {
  const Tensor4 iso = isotropic_tensor(2e7, 1e7);
  const Matrix6 v = to_voigt(iso), m = to_mandel(iso);
  CHECK(v(0, 0) == 4e7);
  CHECK(v(3, 3) == 1e7);  // Voigt C44 = μ
  CHECK_THAT(m(3, 3), WithinRel(2e7, 1e-15));  // Mandel 2μ
  // Eigenvalues of an isotropic tensor: 3K = 3λ + 2μ once, 2μ five times.
  const Vector6 ev = mandel_eigenvalues(iso);
  CHECK_THAT(ev[5], WithinRel(8e7, 1e-12));
  CHECK_THAT(ev[0], WithinRel(2e7, 1e-12));
  CHECK(max_rel_diff(from_mandel(m), iso) < 1e-15);
  const SymmetryReport r = symmetry_report(iso);
  CHECK(r.rel_dist_isotropic < 1e-14);
  CHECK_THAT(r.lambda, WithinRel(2e7, 1e-12));
  CHECK_THAT(r.mu, WithinRel(1e7, 1e-12));
  // The regular packing (c_n, normal only) is tetragonal: neither isotropic nor cubic about x, y, z
  // (C_xxxx = 5/4 c_n ≠ C_zzzz = c_n) nor transversely isotropic (C_xyxy = c_n/4 ≠ (C_xxxx − C_xxyy)/2 = c_n/2).
  const AffineStiffness reg = affine_stiffness(regular_layers_fabric({}), {}, true);
  const SymmetryReport rr = symmetry_report(reg.total);
  CHECK(rr.rel_dist_cubic > 0.05);
  CHECK(rr.rel_dist_transverse_z > 0.05);
  CHECK(rr.rel_dist_isotropic >= rr.rel_dist_transverse_z);
  // Rotated by 45° about z it is cubic (FCC with its cube axes): distance from cubic at round-off.
  const Eigen::Matrix3d q45 = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CHECK(symmetry_report(rotate(reg.total, q45)).rel_dist_cubic < 1e-12);
}
