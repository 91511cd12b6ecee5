// Unit tests of the relaxed stiffness tensor of wall-bounded columns (analysis/relaxed_stiffness.h,
// "Walls that hold no tangential spring").
//
// - The seed's regular packing between two frictionless walls (periodic in x, y, frictionless pairs).
//   Under a shear ε_tz parallel to the walls every interior particle is a centre of inversion (no net
//   force); each wall-layer particle feels a force along t from its four neighbours on one side, which
//   the wall cannot balance. Unpinned, the layers slide along the walls and C_tztz relaxes to zero
//   (checked below 1e-6 of affine: the CG accuracy ε = 1e-10 times the factor of a few hundred between
//   its estimate and the actual error, docs/benchmarks.md); pinned, that force acts on a pinned DOF, the
//   right-hand side vanishes on the fluctuation space and C_tztz = affine to round-off (1e-10 relative, as
//   for the periodic lattices of test_stiffness_relaxed.cpp). The normal components still relax at the
//   walls (the wall layer has contacts on one side only), so only the shear block is compared.
// - A disordered column between frictionless walls (jittered regular packing, contacts within d,
//   frictional pairs, z ≈ 5.5): the relaxed shear moduli parallel to the walls are positive (the periodic
//   packing of the same kind relaxes to ≈ 0.3 × affine; we require > 0.05), below 0.9 × affine, and far
//   above the unpinned, vanishing values; the correction stays positive semidefinite (−1e-10 ‖C‖ for
//   round-off); CG and LDLᵀ agree to 1e-7 (ε = 1e-10 of CG times the same factor of a few hundred).
// - Walls with tangential springs hold the column themselves: nothing is pinned.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "analysis/fabric.h"
#include "analysis/relaxed_stiffness.h"
#include "analysis/stiffness_tensor.h"

using namespace gw::analysis;

namespace {

/// Adds a lower wall below the lowest layer and an upper wall above the highest; each plane lies at
/// 0.995 a from the innermost centre of its layer, so every particle of the layer touches it.
void add_walls(Fabric& fab, double layer_height, double k_n, double k_t) {
  double z_min = 1e300, z_max = -1e300;
  for (const Eigen::Vector3d& x : fab.position) z_min = std::min(z_min, x[2]), z_max = std::max(z_max, x[2]);
  const auto in_layer = [&](double z, int side) {
    return side == 0 ? z < z_min + 0.5 * layer_height : z > z_max - 0.5 * layer_height;
  };
  const double a = fab.radius[0];
  double z_lo = -1e300, z_hi = 1e300;  // wall planes
  for (const Eigen::Vector3d& x : fab.position) {
    if (in_layer(x[2], 0)) z_lo = std::max(z_lo, x[2] - 0.995 * a);
    if (in_layer(x[2], 1)) z_hi = std::min(z_hi, x[2] + 0.995 * a);
  }
  for (std::size_t p = 0; p < fab.n_particles(); ++p) {
    for (int side = 0; side < 2; ++side) {
      const double z = fab.position[p][2];
      if (!in_layer(z, side)) continue;
      WallContact w;
      w.particle = static_cast<std::int64_t>(p);
      w.wall = side;
      w.normal = Eigen::Vector3d(0, 0, side == 0 ? 1.0 : -1.0);
      w.arm = side == 0 ? z - z_lo : z_hi - z;
      w.overlap = a - w.arm;
      w.f_n = k_n * w.overlap;
      w.k_n = k_n;
      w.k_t = k_t;
      fab.wall_contacts.push_back(w);
    }
  }
}

Fabric walled_layers(double k_t_pairs, double k_t_walls) {
  LatticeSpec spec;
  spec.n_x = spec.n_y = 4;
  spec.n_z = 6;
  spec.k_t = k_t_pairs;
  spec.periodic_z = false;
  Fabric fab = regular_layers_fabric(spec);
  add_walls(fab, 2 * spec.radius / std::sqrt(2.0), spec.k_n, k_t_walls);
  return fab;
}

Fabric walled_disordered(double k_t_walls) {
  LatticeSpec spec;
  spec.n_x = spec.n_y = 5;
  spec.n_z = 10;
  spec.k_t = 0.2 * spec.k_n;
  spec.periodic_z = false;
  const double d = 2 * spec.radius;
  Fabric fab = jittered_fabric(regular_layers_fabric(spec), 0.02 * d, d, 11);
  add_walls(fab, d / std::sqrt(2.0), spec.k_n, k_t_walls);
  return fab;
}

AveragingVolume walls_volume() {
  AveragingVolume v;
  v.walls = true;
  return v;
}

}  // namespace

TEST_CASE("regular packing between frictionless walls: relaxed shear parallel to the walls equals affine",
          "[stiffness][relaxed][walls]") {
  const Fabric fab = walled_layers(0.0, 0.0);
  REQUIRE(fab.wall_contacts.size() == 32);
  RelaxOptions free;
  free.pin_walls = false;
  const RelaxedStiffness unconstrained = relaxed_stiffness(fab, walls_volume(), free);
  for (RelaxSolver solver : {RelaxSolver::kConjugateGradient, RelaxSolver::kLdlt}) {
    RelaxOptions opt;
    opt.solver = solver;
    const RelaxedStiffness r = relaxed_stiffness(fab, walls_volume(), opt);
    CHECK(r.n_pinned == 2 * 32);
    for (int t = 0; t < 2; ++t) {
      const double g_aff = r.affine(t, 2, t, 2);
      INFO("shear " << t << "z: relaxed/affine " << r.relaxed(t, 2, t, 2) / g_aff << ", unconstrained "
                    << unconstrained.relaxed(t, 2, t, 2) / g_aff);
      CHECK(std::abs(r.relaxed(t, 2, t, 2) - g_aff) < 1e-10 * g_aff);
      CHECK(std::abs(unconstrained.relaxed(t, 2, t, 2)) < 1e-6 * g_aff);  // the layers slide along the walls
    }
    CHECK(r.relaxed(2, 2, 2, 2) < r.affine(2, 2, 2, 2));  // wall layers relax along the normal
  }
}

TEST_CASE("disordered column between frictionless walls: relaxed shear positive, below affine",
          "[stiffness][relaxed][walls]") {
  const Fabric fab = walled_disordered(0.0);
  REQUIRE(fab.wall_contacts.size() == 50);
  RelaxOptions ldlt, free;
  ldlt.solver = RelaxSolver::kLdlt;
  free.pin_walls = false;
  const RelaxedStiffness r = relaxed_stiffness(fab, walls_volume());
  const RelaxedStiffness r_ldlt = relaxed_stiffness(fab, walls_volume(), ldlt);
  const RelaxedStiffness unconstrained = relaxed_stiffness(fab, walls_volume(), free);
  CHECK(r.n_pinned == 2 * 50);
  for (int t = 0; t < 2; ++t) {
    const double g_aff = r.affine(t, 2, t, 2), g_rel = r.relaxed(t, 2, t, 2);
    INFO("shear " << t << "z: relaxed/affine " << g_rel / g_aff << ", unconstrained "
                  << unconstrained.relaxed(t, 2, t, 2) / g_aff);
    CHECK(g_rel > 0.05 * g_aff);
    CHECK(g_rel < 0.9 * g_aff);
    CHECK(std::abs(unconstrained.relaxed(t, 2, t, 2)) < 1e-3 * g_rel);
  }
  CHECK((r.relaxed - r_ldlt.relaxed).norm() < 1e-7 * r.affine.norm());
  const Eigen::SelfAdjointEigenSolver<Matrix6> es(r.correction);
  CHECK(es.eigenvalues().minCoeff() > -1e-10 * to_mandel(r.affine).norm());
  CHECK(mandel_eigenvalues(r.relaxed).minCoeff() > 0.0);
}

TEST_CASE("walls with tangential springs hold the column: nothing pinned", "[stiffness][relaxed][walls]") {
  const Fabric fab = walled_disordered(2e4);
  const RelaxedStiffness r = relaxed_stiffness(fab, walls_volume());
  CHECK(r.n_pinned == 0);
  CHECK(r.relaxed(0, 2, 0, 2) > 0.05 * r.affine(0, 2, 0, 2));
}
