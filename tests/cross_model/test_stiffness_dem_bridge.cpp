// Cross-model: the DEM → run.h5 → stiffness bridge. A regular packing is built with gw_dem at the seed's
// P0 = 62 kPa, written with dem's write_run (the schema dem_run writes), read back with analysis'
// read_fabric, and its tensor compared with closed forms, so that a change of the DEM writer or of the
// reader cannot silently break the bridge.
//
// Closed forms (derivation in tests/unit/analysis/test_stiffness_affine.cpp) with the DEM's equilibrium
// overlap δ (dem/regular_packing.h), centre distance d = 2a − δ, layer height h = d/√2, c = √2 k/d:
// periodic, with k_t:  C_zzzz = c_n + c_t, C_xxxx = (5/4) c_n + (3/4) c_t, C_xxzz = (c_n − c_t)/2,
//   C_xzxz = (c_n + c_t)/2; relaxed = affine (Bravais lattice, Ξ = 0); the fabric stress is P0 I.
// Between frictionless walls (δ_w = 2√2 δ, arm ℓ_w = a − δ_w, n_L layers, `walls` volume of height
// H = (n_L − 1) h + 2 ℓ_w), per particle column: n_L − 1 layer interfaces of 4 contacts (Σ n_z⁴ = 1,
// Σ n_x²n_z² = 1/2, Σ n_x⁴ = 1/4), n_L in-plane pairs (Σ n_x⁴ = 1), two wall contacts (n = ±e_z):
//   C_zzzz = k [(n_L − 1) d² + 2 ℓ_w²] / (d² H),  C_xxzz = k (n_L − 1) / (2H),
//   C_xxxx = k [n_L + (n_L − 1)/4] / H,          σ_zz = P0 (virial with the wall tractions).
// Tolerance 1e-10: the packing is built from d by exact lattice arithmetic, the forces from δ; what is
// left is round-off (~1e-15) in positions, overlaps and sums over ~10³ contacts.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

#include "analysis/contact_hessian.h"
#include "analysis/fabric.h"
#include "analysis/relaxed_stiffness.h"
#include "analysis/stiffness_file.h"
#include "analysis/stiffness_tensor.h"
#include "common/h5_file.h"
#include "dem/diagnostics.h"
#include "dem/engine.h"
#include "dem/regular_packing.h"
#include "dem/run_writer.h"
#include "tests/law_derivative.h"

namespace an = gw::analysis;
namespace dem = gw::dem;
using Catch::Matchers::WithinRel;

namespace {

constexpr double kA = 1e-3, kK = 1e5, kP0 = 62e3, kGammaN = 0.04, kGammaT = 0.01;
constexpr int kX = 0, kZ = 2;

/// s·C entry by entry.
an::Tensor4 scaled(an::Tensor4 c, double s) {
  for (double& v : c.c) v *= s;
  return c;
}

/// The regular packing at P0 built with gw_dem, its list and wall candidates built by an Engine.
dem::System dem_packing(bool periodic_z, double mu, int n_layers) {
  dem::System sys;
  sys.density = 2000;
  sys.params.k_n = kK;
  sys.params.k_t = 0.2 * kK;
  sys.params.mu = mu;
  sys.params.gamma_n = kGammaN;  // dashpots do not act on the static packing (zero relative velocities)
  sys.params.gamma_t = kGammaT;
  dem::RegularPackingSpec spec;
  spec.n_x = spec.n_y = 4;
  spec.n_layers = n_layers;
  spec.radius = kA;
  spec.density = sys.density;
  spec.pressure = kP0;
  spec.periodic_z = periodic_z;
  dem::build_regular_packing(spec, sys.params.k_n, sys);
  sys.list = dem::NeighbourList(0.2 * kA);
  dem::Engine engine(sys, 2e-7);  // builds the neighbour list (and the wall candidates)
  return sys;
}

/// Writes `sys` with dem::write_run and reads it back with an::read_fabric.
an::Fabric round_trip(const dem::System& sys, const std::string& path) {
  dem::RunSettings rs;
  rs.dt = 2e-7;
  dem::RunRecord rec;
  rec.position0 = sys.particles.position;
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    dem::write_run(f, sys, rs, rec, dem::RunResult{}, 0.0, 1.0);
  }
  an::Fabric fab = an::read_fabric(path);
  std::remove(path.c_str());
  return fab;
}

/// The packing through run.h5.
an::Fabric dem_round_trip(bool periodic_z, double mu, int n_layers, const std::string& path) {
  return round_trip(dem_packing(periodic_z, mu, n_layers), path);
}

}  // namespace

TEST_CASE("DEM periodic regular packing through run.h5: closed forms, relaxed = affine", "[cross_model][stiffness]") {
  const an::Fabric fab = dem_round_trip(true, 0.5, 8, "test_bridge_periodic.h5");
  REQUIRE(fab.n_contacts() == 6 * fab.n_particles());
  REQUIRE(fab.wall_contacts.empty());
  const double delta = dem::regular_packing_overlap(kA, kK, kP0), d = 2 * kA - delta;
  const double c_n = std::sqrt(2.0) * kK / d, c_t = 0.2 * c_n;
  const an::RelaxedStiffness r = an::relaxed_stiffness(fab, {});
  const an::Tensor4& c = r.affine;
  CHECK_THAT(c(kZ, kZ, kZ, kZ), WithinRel(c_n + c_t, 1e-10));
  CHECK_THAT(c(kX, kX, kX, kX), WithinRel(1.25 * c_n + 0.75 * c_t, 1e-10));
  CHECK_THAT(c(kX, kX, kZ, kZ), WithinRel(0.5 * (c_n - c_t), 1e-10));
  CHECK_THAT(c(kX, kZ, kX, kZ), WithinRel(0.5 * (c_n + c_t), 1e-10));
  CHECK((r.relaxed - r.affine).norm() < 1e-10 * r.affine.norm());
  const Eigen::Matrix3d sigma = an::fabric_stress(fab, {});
  CHECK((sigma - kP0 * Eigen::Matrix3d::Identity()).norm() < 1e-10 * kP0);
}

TEST_CASE("DEM regular packing between walls through run.h5: wall contacts and the enclosed volume",
          "[cross_model][stiffness]") {
  const int n_l = 6;
  const an::Fabric fab = dem_round_trip(false, 0.0, n_l, "test_bridge_walls.h5");
  const std::size_t per_layer = 16;
  REQUIRE(fab.wall_contacts.size() == 2 * per_layer);
  REQUIRE(fab.n_contacts() == per_layer * (2 * n_l + 4 * (n_l - 1)));
  CHECK(fab.wall_contacts[0].k_n == kK);  // /fabric/walls/k_n: walls reuse the pair law
  CHECK(fab.wall_contacts[0].k_t == 0.0);  // μ = 0: frictionless
  const double delta = dem::regular_packing_overlap(kA, kK, kP0), d = 2 * kA - delta, h = d / std::sqrt(2.0);
  const double arm = kA - 2 * std::sqrt(2.0) * delta, height = (n_l - 1) * h + 2 * arm;
  an::AveragingVolume walls;
  walls.walls = true;
  const an::AffineStiffness c = an::affine_stiffness(fab, walls);
  CHECK(c.n_wall_contacts == 2 * per_layer);
  CHECK_THAT(c.volume, WithinRel(16 * d * d * height, 1e-12));
  CHECK_THAT(c.total(kZ, kZ, kZ, kZ), WithinRel(kK * ((n_l - 1) * d * d + 2 * arm * arm) / (d * d * height), 1e-10));
  CHECK_THAT(c.total(kX, kX, kZ, kZ), WithinRel(kK * (n_l - 1) / (2 * height), 1e-10));
  CHECK_THAT(c.total(kX, kX, kX, kX), WithinRel(kK * (n_l + 0.25 * (n_l - 1)) / height, 1e-10));
  CHECK_THAT(an::fabric_stress(fab, walls)(kZ, kZ), WithinRel(kP0, 1e-10));
  // The /box volume of a walled run adds the gaps and a margin of one radius at each end: σ_zz < P0.
  CHECK(an::fabric_stress(fab, {})(kZ, kZ) < 0.95 * kP0);
  // Relaxation: wall springs enter H; the correction is positive semidefinite (affine = upper bound).
  const an::RelaxedStiffness r = an::relaxed_stiffness(fab, walls);
  CHECK((r.affine - c.total).norm() < 1e-12 * c.total.norm());
  CHECK(an::mandel_eigenvalues(an::from_mandel(r.correction)).minCoeff() > -1e-10 * c.total.norm());
  CHECK(r.relaxed(kZ, kZ, kZ, kZ) < c.total(kZ, kZ, kZ, kZ));  // boundary layers are not balanced
}

TEST_CASE("DEM walls and dashpots through run.h5: the column and the affine viscosity", "[cross_model][stiffness][viscosity]") {
  // Every contact of a run shares k and γ, so the affine viscosity is the stiffness scaled part by part:
  // η^n = (γ_n/k_n) C^n and η^t = (γ_t/k_t) C^t (analysis/stiffness_tensor.h); between frictionless
  // walls the tangential parts vanish. The column between the walls is the walls volume's extent:
  // a wall contact's plane x_p − (a − δ) n is the wall position (δ = a − distance), to round-off.
  // Tolerance 1e-12: the two sums differ by the round-off of γ·a_c vs (γ/k)·(k·a_c) over ~10³ contacts
  // whose terms partly cancel (measured 1.3e-14 for the tangential part).
  const an::Fabric walled = dem_round_trip(false, 0.0, 6, "test_bridge_walls_eta.h5");
  REQUIRE(walled.walls.size() == 2);
  CHECK(walled.walls[0].name == "bottom");
  CHECK(walled.walls[1].side == 1);
  CHECK(walled.wall_contacts[0].gamma_n == kGammaN);
  CHECK(walled.wall_contacts[0].gamma_t == 0.0);  // μ = 0: no tangential law
  CHECK_FALSE(walled.wall_contacts[0].sliding);
  an::AveragingVolume walls;
  walls.walls = true;
  const an::AffineStiffness c = an::affine_stiffness(walled, walls), eta = an::affine_viscosity(walled, walls);
  CHECK((eta.total - scaled(c.total, kGammaN / kK)).norm() < 1e-12 * eta.total.norm());
  const an::VolumeSelection sel = an::select_volume(walled, walls);
  Eigen::Vector3d lo, hi;
  std::string source;
  an::column_of(walled, lo, hi, source);
  CHECK(source == "walls");
  CHECK(std::abs(lo[kZ] - sel.lo[kZ]) < 1e-15);
  CHECK(std::abs(hi[kZ] - sel.hi[kZ]) < 1e-15);
  CHECK(lo[kX] == walled.lo[kX]);
  // Periodic and frictional: normal and tangential parts scale with their own γ/k.
  const an::Fabric periodic = dem_round_trip(true, 0.5, 8, "test_bridge_periodic_eta.h5");
  CHECK(periodic.walls.empty());
  const an::AffineStiffness cp = an::affine_stiffness(periodic, {}), ep = an::affine_viscosity(periodic, {});
  CHECK((ep.normal - scaled(cp.normal, kGammaN / kK)).norm() < 1e-12 * ep.normal.norm());
  CHECK((ep.tangential - scaled(cp.tangential, kGammaT / (0.2 * kK))).norm() < 1e-12 * ep.tangential.norm());
}

TEST_CASE("DEM stress = fabric stress = applied wall stress for a packing between walls", "[cross_model][stiffness]") {
  // Three routes to σ_zz of the packing between the walls: the DEM's contact stress sums (diagnostics.h
  // contact_sums, Σ_c f ⊗ (x_p − x^c) over pair and wall contacts) over the volume between the wall
  // planes, the analysis' fabric stress over the same volume (from run.h5), and the walls' own normal
  // stress F/A. In static equilibrium the virial theorem makes the first two equal to the third exactly
  // when a wall contact's point lies on the wall plane (arm a − δ, common/contact_geometry.h): the
  // pair terms cancel and the wall terms give F (z_top − z_bottom). A contact point mid-overlap
  // (a − δ/2) would give F (H − δ_w)/H, off by δ_w/H ≈ 6e-4 here. Tolerance 1e-10: the packing is
  // built by exact lattice arithmetic, so what is left is round-off over ~10³ contacts (~1e-15), and the
  // lattice is static to round-off (every particle's net force vanishes by symmetry).
  for (const double mu : {0.0, 0.5}) {
    INFO("mu = " << mu);
    const int n_l = 6;
    const dem::System sys = dem_packing(false, mu, n_l);
    REQUIRE(sys.walls.size() == 2);
    const dem::Wall &bottom = sys.walls[0], &top = sys.walls[1];
    const double area = bottom.area, volume = area * (top.position - bottom.position);
    const dem::ContactSample sums = dem::contact_sums(sys);
    double dem_zz = 0;
    for (std::size_t i = 0; i < sys.particles.size(); ++i) dem_zz += sums.stress[2][i];
    dem_zz /= volume;
    an::AveragingVolume walls;
    walls.walls = true;
    const double fabric_zz = an::fabric_stress(round_trip(sys, "test_bridge_wall_stress.h5"), walls)(kZ, kZ);
    CHECK_THAT(bottom.normal_stress(), WithinRel(kP0, 1e-10));
    CHECK_THAT(top.normal_stress(), WithinRel(kP0, 1e-10));
    CHECK_THAT(dem_zz, WithinRel(bottom.normal_stress(), 1e-10));
    CHECK_THAT(fabric_zz, WithinRel(bottom.normal_stress(), 1e-10));
    CHECK_THAT(an::select_volume(round_trip(sys, "test_bridge_wall_volume.h5"), walls).volume, WithinRel(volume, 1e-12));
  }
}

TEST_CASE("the contact Hessian of the DEM's fabric is the numerical derivative of the DEM's contact law",
          "[cross_model][stiffness]") {
  // The homogenization's stiffness matrix H (analysis/contact_hessian.h) of a frictional cluster on a
  // wall, from the fabric dem_run writes (run.h5), against the DEM's force passes differentiated
  // numerically (tests/law_derivative.h; the derivation and the tolerance as in the stability
  // operator's test, tests/unit/dem/test_law_linearisation.cpp: overlaps of δ/a ≈ 1e-2 so that a
  // wrong lever arm or stiffness shows at ≥ 1e-3, round-off ≈ 2e-9, bound 1e-7). H leaves out the
  // pre-stress term as the stability operator does; it is added from the law's f_n.
  dem::System sys = gw::test::cluster();
  dem::Engine engine(sys, gw::test::kDt);  // the list, the wall candidates, zero springs, rotations
  const an::Fabric fab = round_trip(sys, "test_bridge_hessian.h5");
  REQUIRE(fab.wall_contacts.size() == 2);
  REQUIRE(fab.n_contacts() >= 2);
  const std::size_t n = fab.n_particles();
  std::vector<std::int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  const an::ContactHessian hessian(fab, false, order);
  const std::vector<double> q = gw::test::random_direction(n);
  an::DofColumns x(n, an::DofBlock::Zero()), y;
  for (std::size_t p = 0; p < n; ++p)
    for (int d = 0; d < 6; ++d) x[p](d, 0) = q[6 * p + static_cast<std::size_t>(d)];
  hessian.apply(x, y);
  const std::vector<double> geo = gw::test::geometric_product(sys, q);
  std::vector<double> expected(q.size());
  for (std::size_t p = 0; p < n; ++p)
    for (int d = 0; d < 6; ++d) {
      const std::size_t k = 6 * p + static_cast<std::size_t>(d);
      expected[k] = y[p](d, 0) + geo[k];
    }
  const std::vector<double> numeric = gw::test::law_derivative(sys, q, 1e-10);
  CHECK(gw::test::worst(numeric, expected, 0) < 1e-7);
  CHECK(gw::test::worst(numeric, expected, 1) < 1e-7);
}
