// Unit tests of the Christoffel solver (analysis/christoffel.h).
// - Isotropic tensor: in every direction ρ v_P² = λ + 2μ with p ∥ n and ρ v_S² = μ twice with p ⊥ n
//   (Auld 1973); a 3×3 symmetric eigenproblem, so 1e-12 relative.
// - The seed's regular packing along z: Γ = diag(C_xzxz, C_yzyz, C_zzzz), so v_P = √(C_zzzz/ρ) and
//   v_S = √(C_xzxz/ρ) with the closed forms of test_stiffness_affine.cpp and ρ = (π√2/6) ρ_p; with normal
//   springs only (v_P/v_S)² = 2 — the seed measured ≈ 2.07.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/christoffel.h"
#include "analysis/fabric.h"
#include "analysis/stiffness_tensor.h"
#include "common/errors.h"

using namespace gw::analysis;
using Catch::Matchers::WithinRel;

TEST_CASE("Christoffel speeds of an isotropic tensor", "[stiffness][christoffel]") {
  const double lambda = 3e7, mu = 1.2e7, rho = 1500;
  const Tensor4 c = isotropic_tensor(lambda, mu);
  for (const Eigen::Vector3d& d : quarter_sphere_directions(4, 3)) {
    const ChristoffelWaves w = christoffel(c, rho, d);
    CHECK_THAT(w.waves[0].speed, WithinRel(std::sqrt((lambda + 2 * mu) / rho), 1e-12));
    CHECK_THAT(w.waves[1].speed, WithinRel(std::sqrt(mu / rho), 1e-12));
    CHECK_THAT(w.waves[2].speed, WithinRel(std::sqrt(mu / rho), 1e-12));
    CHECK_THAT(w.waves[0].longitudinality, WithinRel(1.0, 1e-12));
    CHECK(w.waves[1].longitudinality < 1e-12);
  }
  CHECK(quarter_sphere_directions(4, 3).size() == 10);
}

TEST_CASE("Christoffel speeds of the seed's regular packing along z", "[stiffness][christoffel]") {
  LatticeSpec spec;
  const AffineStiffness c = affine_stiffness(regular_layers_fabric(spec), {}, true);
  const double c_n = std::sqrt(2.0) * spec.k_n / (2 * spec.radius);
  const double rho = M_PI * std::sqrt(2.0) / 6 * spec.density;
  const ChristoffelWaves w = christoffel(c.total, c.rho_bulk, Eigen::Vector3d::UnitZ());
  CHECK_THAT(w.waves[0].speed, WithinRel(std::sqrt(c_n / rho), 1e-12));        // ≈ 218.5 m/s
  CHECK_THAT(w.waves[1].speed, WithinRel(std::sqrt(0.5 * c_n / rho), 1e-12));  // ≈ 154.5 m/s
  CHECK_THAT(std::pow(w.waves[0].speed / w.waves[2].speed, 2), WithinRel(2.0, 1e-12));
  CHECK_THAT(w.waves[0].polarization.cwiseAbs().z(), WithinRel(1.0, 1e-12));
}

TEST_CASE("Christoffel rejects a zero direction and a non-positive density", "[stiffness][christoffel]") {
  const Tensor4 c = isotropic_tensor(1, 1);
  CHECK_THROWS_AS(christoffel(c, 1.0, Eigen::Vector3d::Zero()), gw::InputError);
  CHECK_THROWS_AS(christoffel(c, 0.0, Eigen::Vector3d::UnitX()), gw::InputError);
}
