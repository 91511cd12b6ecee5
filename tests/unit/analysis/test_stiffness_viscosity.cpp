// Unit tests of the affine dashpot viscosity (analysis/stiffness_tensor.h, affine_viscosity), the
// per-contact dashpots and walls of the fabric file, and their round trip through stiffness.h5.
//
// Closed forms: the viscosity is the affine stiffness with γ in place of k (same volume, same projector
// form), so the lattice formulas of test_stiffness_affine.cpp hold with k_n → γ_n, k_t → γ_t:
//   simple cubic (spacing d):  η_xxxx = γ_n/d,  η_xxyy = 0,  η_xyxy = γ_t/(2d);
//   the seed's regular packing, g_n = √2 γ_n/d, g_t = √2 γ_t/d:  η_zzzz = g_n + g_t,
//   η_xxxx = (5/4) g_n + (3/4) g_t,  η_xxzz = (g_n − g_t)/2,  η_xzxz = (g_n + g_t)/2.
// Tolerances: lattice positions carry round-off ~1e-16 relative, so closed forms hold to 1e-12; the
// "γ in place of k" identity sums the same terms in the same order and holds to 1e-14.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <utility>

#include "analysis/fabric.h"
#include "analysis/stiffness_file.h"
#include "analysis/stiffness_tensor.h"
#include "analysis/tensor4.h"
#include "common/h5_file.h"

using namespace gw::analysis;
using Catch::Matchers::WithinRel;

namespace {

constexpr int kX = 0, kY = 1, kZ = 2;
constexpr double kGn = 0.04, kGt = 0.01;  // the seed's γ0 = 0.04 kg/s; a tangential dashpot for the test

LatticeSpec damped_spec() {
  LatticeSpec spec;
  spec.k_t = 0.2 * spec.k_n;
  spec.gamma_n = kGn;
  spec.gamma_t = kGt;
  return spec;
}

/// The same fabric with every contact's (k_n, k_t) replaced by its (γ_n, γ_t).
Fabric dashpots_as_springs(Fabric fab) {
  for (Contact& c : fab.contacts) c.k_n = c.gamma_n, c.k_t = c.gamma_t;
  for (WallContact& w : fab.wall_contacts) w.k_n = w.gamma_n, w.k_t = w.gamma_t;
  return fab;
}

/// Two wall contacts per bottom-layer particle column: the bottom layer on a lower wall, the top on an
/// upper one (arm a − δ with δ = 1e-6 m), and the walls themselves.
void add_walls(Fabric& fab) {
  const double a = fab.radius[0], delta = 1e-6;
  double z_min = fab.position[0][kZ], z_max = z_min;
  for (const auto& x : fab.position) z_min = std::min(z_min, x[kZ]), z_max = std::max(z_max, x[kZ]);
  for (std::size_t p = 0; p < fab.n_particles(); ++p) {
    const double z = fab.position[p][kZ];
    if (z != z_min && z != z_max) continue;
    WallContact w;
    w.particle = static_cast<std::int64_t>(p);
    w.wall = z == z_min ? 0 : 1;
    w.normal = Eigen::Vector3d(0, 0, z == z_min ? 1.0 : -1.0);
    w.overlap = delta;
    w.arm = a - delta;
    w.k_n = 1e5, w.k_t = 2e4, w.gamma_n = kGn, w.gamma_t = kGt;
    w.f_n = w.k_n * delta;
    fab.wall_contacts.push_back(w);
  }
  fab.walls = {{"bottom", kZ, -1, z_min - (a - delta), z_min - (a - delta)},
               {"top", kZ, +1, z_max + (a - delta), z_max + (a - delta) - 1e-9}};
}

}  // namespace

TEST_CASE("affine viscosity, simple cubic: closed-form entries", "[stiffness][viscosity]") {
  const LatticeSpec spec = damped_spec();
  const AffineStiffness eta = affine_viscosity(simple_cubic_fabric(spec), {});
  const double d = 2 * spec.radius;
  CHECK_THAT(eta.total(kX, kX, kX, kX), WithinRel(kGn / d, 1e-12));
  CHECK(std::abs(eta.total(kX, kX, kY, kY)) < 1e-12 * kGn / d);
  CHECK_THAT(eta.total(kX, kY, kX, kY), WithinRel(kGt / (2 * d), 1e-12));
  CHECK_THAT(eta.normal(kZ, kZ, kZ, kZ), WithinRel(kGn / d, 1e-12));
}

TEST_CASE("affine viscosity, the seed's regular packing: closed forms, normal-only and sliding", "[stiffness][viscosity]") {
  const LatticeSpec spec = damped_spec();
  const Fabric fab = regular_layers_fabric(spec);
  const double d = 2 * spec.radius, g_n = std::sqrt(2.0) * kGn / d, g_t = std::sqrt(2.0) * kGt / d;
  const AffineStiffness eta = affine_viscosity(fab, {});
  CHECK_THAT(eta.total(kZ, kZ, kZ, kZ), WithinRel(g_n + g_t, 1e-12));
  CHECK_THAT(eta.total(kX, kX, kX, kX), WithinRel(1.25 * g_n + 0.75 * g_t, 1e-12));
  CHECK_THAT(eta.total(kZ, kZ, kX, kX), WithinRel(0.5 * (g_n - g_t), 1e-12));
  CHECK_THAT(eta.total(kX, kZ, kX, kZ), WithinRel(0.5 * (g_n + g_t), 1e-12));
  CHECK(eta.volume == affine_stiffness(fab, {}).volume);
  // Normal only: the tangential dashpots drop out, as the tangential springs do.
  CHECK_THAT(affine_viscosity(fab, {}, true).total(kZ, kZ, kZ, kZ), WithinRel(g_n, 1e-12));
  // Sliding contacts: the Coulomb cap holds the tangential force, so no tangential dashpot response.
  Fabric sliding = fab;
  for (Contact& c : sliding.contacts) c.sliding = true;
  CHECK((affine_viscosity(sliding, {}).total - affine_viscosity(fab, {}, true).total).norm() < 1e-15 * eta.total.norm());
}

TEST_CASE("affine viscosity = affine stiffness with gamma in place of k, any fabric and volume", "[stiffness][viscosity]") {
  // A disordered packing (jittered lattice) with wall contacts, over the box, a slab and the walls.
  Fabric fab = jittered_fabric(regular_layers_fabric(damped_spec()), 5e-5, 2.05e-3, 7);
  fab.contacts[3].sliding = true;
  add_walls(fab);
  fab.wall_contacts[1].sliding = true;
  const Fabric springs = dashpots_as_springs(fab);
  AveragingVolume slab;
  slab.slab = true;
  slab.z_lo = 1e-3;
  slab.z_hi = 4e-3;
  AveragingVolume walls;
  walls.walls = true;
  for (const AveragingVolume& v : {AveragingVolume{}, slab, walls}) {
    const AffineStiffness eta = affine_viscosity(fab, v), c = affine_stiffness(springs, v);
    CHECK((eta.total - c.total).norm() <= 1e-14 * c.total.norm());
    CHECK((eta.tangential - c.tangential).norm() <= 1e-14 * c.tangential.norm());
    CHECK(eta.n_wall_contacts == c.n_wall_contacts);
  }
}

TEST_CASE("dashpots and walls round-trip through run.h5, and older files fall back to /material", "[stiffness][viscosity]") {
  Fabric fab = regular_layers_fabric(damped_spec());
  add_walls(fab);
  fab.wall_contacts[2].sliding = true;
  const std::string path = "test_viscosity_fabric.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    write_fabric(f, fab);
  }
  const Fabric back = read_fabric(path);
  REQUIRE(back.walls.size() == 2);
  CHECK(back.walls[1].name == "top");
  CHECK(back.walls[1].side == 1);
  CHECK(back.walls[1].axis == kZ);
  CHECK(back.walls[1].position0 == fab.walls[1].position0);
  CHECK(back.walls[1].position == fab.walls[1].position);
  CHECK(back.contacts[4].gamma_n == kGn);
  CHECK(back.contacts[4].gamma_t == kGt);
  REQUIRE(back.wall_contacts.size() == fab.wall_contacts.size());
  CHECK(back.wall_contacts[2].sliding);
  CHECK(back.wall_contacts[0].gamma_t == kGt);
  CHECK(back.wall_contacts[0].k_t == 2e4);
  // An older run file: no /fabric/gamma_*, no /fabric/walls/{k_*,gamma_*,sliding}, no /walls. The
  // dashpots come from /material, the tangential ones only when the run was frictional (μ > 0, k_t > 0).
  {
    gw::h5::File in(path, gw::h5::File::Mode::kRead);
    gw::h5::File out("test_viscosity_old.h5", gw::h5::File::Mode::kCreate);
    for (const char* a : {"lo", "hi", "periodic"}) out.set_attr("box", a, in.get_attr_doubles("box", a));
    for (const std::string name : {"particles/position", "particles/radius", "particles/mass", "fabric/i", "fabric/j",
                                   "fabric/branch", "fabric/normal", "fabric/overlap", "fabric/f_n", "fabric/f_t",
                                   "fabric/k_n", "fabric/k_t", "fabric/sliding", "fabric/walls/particle",
                                   "fabric/walls/wall", "fabric/walls/normal", "fabric/walls/overlap", "fabric/walls/f_n"}) {
      std::vector<std::size_t> dims;
      const std::vector<double> v = in.read_double(name, &dims);
      out.write(name, v, dims, "1");
    }
    const std::initializer_list<std::pair<const char*, double>> material = {
        {"k_n", 1e5}, {"k_t", 2e4}, {"gamma_n", 0.05}, {"gamma_t", 0.02}, {"mu", 0.5}};
    for (const auto& [key, value] : material)
      out.set_attr("material", key, value);
  }
  const Fabric old = read_fabric("test_viscosity_old.h5");
  std::remove("test_viscosity_old.h5");
  std::remove(path.c_str());
  CHECK(old.walls.empty());
  CHECK(old.contacts[0].gamma_n == 0.05);
  CHECK(old.contacts[0].gamma_t == 0.02);
  CHECK(old.wall_contacts[0].gamma_n == 0.05);
  CHECK(old.wall_contacts[0].k_t == 2e4);
  CHECK_FALSE(old.wall_contacts[2].sliding);
}

TEST_CASE("stiffness.h5 holds the affine viscosity and the column between the walls", "[stiffness][viscosity]") {
  Fabric fab = regular_layers_fabric(damped_spec());
  fab.periodic[kZ] = false;
  add_walls(fab);
  AveragingVolume walls;
  walls.walls = true;
  const StiffnessResult r = compute_stiffness(fab, walls, false);
  const std::string path = "test_viscosity_stiffness.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    write_stiffness(f, r);
  }
  gw::h5::File f(path, gw::h5::File::Mode::kRead);
  std::vector<std::size_t> dims;
  const std::vector<double> v = f.read_double("viscosity/affine/eta_voigt", &dims);
  CHECK(dims == std::vector<std::size_t>{6, 6});
  CHECK(f.get_attr_string("viscosity/affine/eta_voigt", "units") == "Pa s");
  const Matrix6 expected = to_voigt(affine_viscosity(fab, walls).total);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) CHECK(v[6 * a + b] == expected(a, b));
  const std::vector<double> eta_n = f.read_double("viscosity/affine_normal/eta", &dims);
  CHECK(dims == std::vector<std::size_t>{3, 3, 3, 3});
  CHECK(eta_n[((2 * 3 + 2) * 3 + 2) * 3 + 2] == r.viscosity.normal(kZ, kZ, kZ, kZ));
  // The column: the box across x, y; the walls' positions at t = 0 along z (not the snapshot's).
  CHECK(f.get_attr_string("column", "source") == "walls");
  const std::vector<double> lo = f.get_attr_doubles("column", "lo"), hi = f.get_attr_doubles("column", "hi");
  CHECK(lo == std::vector<double>{fab.lo[0], fab.lo[1], fab.walls[0].position0});
  CHECK(hi == std::vector<double>{fab.hi[0], fab.hi[1], fab.walls[1].position0});
  CHECK(f.get_attr_doubles("box", "hi") == std::vector<double>{fab.hi[0], fab.hi[1], fab.hi[2]});
  std::remove(path.c_str());
}
