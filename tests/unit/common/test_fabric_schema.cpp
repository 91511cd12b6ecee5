/// \file test_fabric_schema.cpp
/// run.h5's contact fabric `/fabric`, `/fabric/walls`, its walls `/walls` and its packing `/box`,
/// `/particles` (common/fabric_schema.h): what the writers write reads back exactly, and each hostile
/// file written here — an index out of range or equal to its partner, a NaN, a wrong shape, a non-unit
/// normal, k_n <= 0, a negative dashpot, a sliding flag of 2, a wall count that disagrees with the names,
/// a box with hi <= lo, a radius of 0 — is a one-line gw::InputError naming the file and the dataset and
/// what is allowed.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <unistd.h>
#include <tuple>
#include <vector>

#include "common/errors.h"
#include "common/fabric_schema.h"
#include "common/h5_file.h"
#include "tests/unit/common/schema_error.h"

namespace fh = gw::fabric_h5;

namespace {

// One file per process: CTest runs each test case in its own process, side by side (-j).
const std::string kPath = "test_fabric_schema." + std::to_string(getpid()) + ".h5";
constexpr std::size_t kNParticles = 3, kNWalls = 2;

/// Two pair contacts (0-1 along x, 1-2 along z) and one wall contact (particle 2 on wall 1, normal -z).
fh::Contacts contacts() {
  fh::Contacts c;
  c.i = {0, 1};
  c.j = {1, 2};
  c.branch = {2e-3, 0, 0, 0, 0, -2e-3};
  c.normal = {1, 0, 0, 0, 0, -1};
  c.f_t = {0, 0.25, 0, 0.5, 0, 0};
  c.overlap = {1e-6, 2e-6};
  c.f_n = {0.1, 0.2};
  c.k_n = {1e5, 1e5};
  c.k_t = {0, 5e4};
  c.gamma_n = {0.5, 0.5};
  c.gamma_t = {0, 0.25};
  c.sliding = {0, 1};
  return c;
}

fh::WallContacts wall_contacts() {
  fh::WallContacts w;
  w.particle = {2};
  w.wall = {1};
  w.normal = {0, 0, -1};
  w.overlap = {3e-6};
  w.f_n = {0.3};
  w.k_n = {1e5};
  w.k_t = {5e4};
  w.gamma_n = {0.5};
  w.gamma_t = {0.25};
  w.sliding = {0};
  return w;
}

void write_file(const std::function<void(gw::h5::File&)>& edit = {}) {
  gw::h5::File f(kPath, gw::h5::File::Mode::kCreate);
  fh::write_contacts(f, contacts());
  fh::write_wall_contacts(f, wall_contacts());
  if (edit) edit(f);
  f.close();
}

/// Expects reading the pair and wall contacts to fail naming `key`, with `part` in the message.
void require_error(const std::string& key, const std::string& part) {
  gw::test::require_schema_error(kPath, [](const gw::h5::File& f) {
    fh::read_contacts(f, kNParticles);
    fh::read_wall_contacts(f, kNParticles, kNWalls);
  }, key, part);
}

/// A hostile one-column dataset `name` of doubles.
std::function<void(gw::h5::File&)> replace(const char* name, std::vector<double> v) {
  return [name, v](gw::h5::File& f) { f.write(name, v, {v.size()}, "1"); };
}

}  // namespace

TEST_CASE("fabric: what the writers write reads back exactly", "[common][fabric_h5]") {
  write_file();
  const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
  const fh::Contacts c = fh::read_contacts(f, kNParticles), want = contacts();
  CHECK(c.i == want.i);
  CHECK(c.j == want.j);
  CHECK(c.branch == want.branch);
  CHECK(c.normal == want.normal);
  CHECK(c.f_t == want.f_t);
  CHECK(c.k_t == want.k_t);
  CHECK(c.gamma_t == want.gamma_t);
  CHECK(c.sliding == want.sliding);
  CHECK(c.has_gamma);
  const fh::WallContacts w = fh::read_wall_contacts(f, kNParticles, kNWalls);
  CHECK(w.particle == std::vector<std::int64_t>{2});
  CHECK(w.wall == std::vector<std::int64_t>{1});
  CHECK(w.normal == wall_contacts().normal);
  CHECK(w.has_k);
  CHECK(w.has_gamma);
  std::remove(kPath.c_str());
}

TEST_CASE("fabric: an older file without dashpots or wall contacts reads with the optional columns empty", "[common][fabric_h5]") {
  {
    gw::h5::File f(kPath, gw::h5::File::Mode::kCreate);
    fh::Contacts c = contacts();
    fh::write_contacts(f, c);
    f.close();
  }
  {  // drop the dashpots: copy every column but them
    const gw::h5::File in(kPath, gw::h5::File::Mode::kRead);
    const fh::Contacts c = fh::read_contacts(in, kNParticles);
    gw::h5::File f("test_fabric_schema_old." + std::to_string(getpid()) + ".h5", gw::h5::File::Mode::kCreate);
    f.write(fh::kI, c.i, {2});
    f.write(fh::kJ, c.j, {2});
    for (const auto& [name, v, w] : {std::tuple{fh::kBranch, c.branch, 3}, std::tuple{fh::kNormal, c.normal, 3},
                                     std::tuple{fh::kFT, c.f_t, 3}, std::tuple{fh::kOverlap, c.overlap, 0},
                                     std::tuple{fh::kFN, c.f_n, 0}, std::tuple{fh::kKN, c.k_n, 0}, std::tuple{fh::kKT, c.k_t, 0}})
      f.write(name, v, w ? std::vector<std::size_t>{2, 3} : std::vector<std::size_t>{2}, "1");
    f.write(fh::kSliding, c.sliding, {2});
    f.close();
  }
  const gw::h5::File f("test_fabric_schema_old." + std::to_string(getpid()) + ".h5", gw::h5::File::Mode::kRead);
  const fh::Contacts c = fh::read_contacts(f, kNParticles);
  CHECK_FALSE(c.has_gamma);
  CHECK(c.gamma_n.empty());
  const fh::WallContacts w = fh::read_wall_contacts(f, kNParticles, kNWalls);
  CHECK(w.size() == 0);
  std::remove(("test_fabric_schema_old." + std::to_string(getpid()) + ".h5").c_str());
  std::remove(kPath.c_str());
}

TEST_CASE("fabric: hostile files name the file and the dataset", "[common][fabric_h5]") {
  const double nan = std::nan("");
  write_file(replace(fh::kI, {0, 3}));
  require_error(fh::kI, "row 1: particle index 3 not an integer in 0..2");
  write_file(replace(fh::kJ, {1, -1}));
  require_error(fh::kJ, "row 1: particle index -1 not an integer");
  write_file(replace(fh::kJ, {1, 1e300}));
  require_error(fh::kJ, "not an integer in 0..2");
  write_file(replace(fh::kJ, {0.5, 2}));
  require_error(fh::kJ, "row 0: particle index 0.5");
  write_file(replace(fh::kJ, {1, 1}));
  require_error(fh::kJ, "row 1: particle 1 in contact with itself (allowed: j != i)");
  write_file(replace(fh::kJ, {1, nan}));
  require_error(fh::kJ, "entry 1 is not finite");
  write_file([&](gw::h5::File& f) { f.write(fh::kBranch, std::vector<double>{2e-3, 0, 0, 0, nan, -2e-3}, {2, 3}, "m"); });
  require_error(fh::kBranch, "entry 4 is not finite");
  write_file([&](gw::h5::File& f) { f.write(fh::kBranch, std::vector<double>{2e-3, 0, 0, 0, 0, 0}, {2, 3}, "m"); });
  require_error(fh::kBranch, "row 1: zero branch vector");
  write_file([&](gw::h5::File& f) { f.write(fh::kBranch, std::vector<double>(6, 1e-3), {3, 2}, "m"); });
  require_error(fh::kBranch, "expected 2 x 3, found 3 x 2");
  write_file(replace(fh::kOverlap, {1e-6}));
  require_error(fh::kOverlap, "expected 2, found 1");  // one row per contact of /fabric/i
  write_file([&](gw::h5::File& f) { f.write(fh::kNormal, std::vector<double>{1, 0, 0, 0, 0, -2}, {2, 3}, "1"); });
  require_error(fh::kNormal, "row 1: not a unit vector");
  write_file(replace(fh::kKN, {1e5, 0}));
  require_error(fh::kKN, "row 1: 0 (allowed: > 0 N/m)");
  write_file(replace(fh::kKT, {-1, 0}));
  require_error(fh::kKT, "row 0: -1 (allowed: >= 0 N/m)");
  write_file(replace(fh::kGammaT, {0, -0.5}));
  require_error(fh::kGammaT, "allowed: >= 0 kg/s");
  write_file(replace(fh::kSliding, {0, 2}));
  require_error(fh::kSliding, "row 1: 2 (allowed: 0 or 1)");
  write_file(replace(fh::kWallWall, {2}));
  require_error(fh::kWallWall, "row 0: wall index 2 not an integer in 0..1");
  write_file(replace(fh::kWallParticle, {-1}));
  require_error(fh::kWallParticle, "particle index -1");
  write_file([&](gw::h5::File& f) { f.write(fh::kWallNormal, std::vector<double>{0, 0.6, -0.8}, {1, 3}, "1"); });
  require_error(fh::kWallNormal, "not a unit vector along a box axis");
  write_file(replace(fh::kWallKN, {nan}));
  require_error(fh::kWallKN, "entry 0 is not finite");
  write_file(replace(fh::kWallGammaN, {1.0, 1.0}));
  require_error(fh::kWallGammaN, "expected 1, found 2");
  std::remove(kPath.c_str());
}

TEST_CASE("fabric: the run's walls read back, and hostile ones name the file and the dataset", "[common][fabric_h5]") {
  fh::WallPlanes planes;
  planes.position0 = {0.0, 0.02};
  planes.position = {0.0, 0.019};
  planes.normal = {0, 0, 1, 0, 0, -1};
  planes.names = {"bottom", "top"};
  const auto write_planes = [&](const std::function<void(gw::h5::File&)>& edit) {
    write_file([&](gw::h5::File& f) {
      fh::write_wall_planes(f, planes);
      if (edit) edit(f);
    });
  };
  const auto read_planes = [](const gw::h5::File& f) { fh::read_wall_planes(f); };
  write_planes({});
  {
    const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
    const fh::WallPlanes w = fh::read_wall_planes(f);
    CHECK(w.position0 == planes.position0);
    CHECK(w.position == planes.position);
    CHECK(w.normal == planes.normal);
    CHECK(w.names == planes.names);
  }
  write_planes([](gw::h5::File& f) { f.write(fh::kRunWallPosition, std::vector<double>{0.0, std::nan("")}, "m"); });
  gw::test::require_schema_error(kPath, read_planes, fh::kRunWallPosition, "entry 1 is not finite");
  write_planes([](gw::h5::File& f) { f.write(fh::kRunWallPosition, std::vector<double>{0.0}, "m"); });
  gw::test::require_schema_error(kPath, read_planes, fh::kRunWallPosition, "expected 2, found 1");
  write_planes([](gw::h5::File& f) { f.write(fh::kRunWallNormal, std::vector<double>{0, 0, 1, 0, 0.6, -0.8}, {2, 3}, "1"); });
  gw::test::require_schema_error(kPath, read_planes, fh::kRunWallNormal, "row 1: not a unit vector along a box axis");
  write_planes([](gw::h5::File& f) { f.set_attr(fh::kRunWalls, fh::kNames, std::string("bottom")); });
  gw::test::require_schema_error(kPath, read_planes, "walls.names", "1 names for 2 walls");
  std::remove(kPath.c_str());
}

TEST_CASE("fabric: the packing's box and particles read back, and hostile ones name the file and the dataset", "[common][fabric_h5]") {
  const auto write_packing = [](const std::function<void(gw::h5::File&)>& edit) {
    write_file([&](gw::h5::File& f) {
      fh::write_box(f, {{{0.0, 0.0, 0.0}}, {{0.01, 0.01, 0.02}}, {{true, true, false}}});
      f.write(fh::kRadius, std::vector<double>{1e-3, 1e-3, 1.5e-3}, "m");
      f.write(fh::kMass, std::vector<double>{8e-6, 8e-6, 2.7e-5}, "kg");
      f.write(fh::kPosition, std::vector<double>{1e-3, 1e-3, 1e-3, 3e-3, 1e-3, 1e-3, 3e-3, 1e-3, 3e-3}, {3, 3}, "m");
      if (edit) edit(f);
    });
  };
  const auto read_packing = [](const gw::h5::File& f) {
    fh::read_box(f);
    fh::read_particles(f);
  };
  write_packing({});
  {
    const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
    const fh::Box b = fh::read_box(f);
    CHECK(b.hi[2] == 0.02);
    CHECK(b.periodic == std::array<bool, 3>{{true, true, false}});
    const fh::Particles p = fh::read_particles(f);
    CHECK(p.size() == kNParticles);
    CHECK(p.radius[2] == 1.5e-3);
    CHECK(p.position[7] == 1e-3);
  }
  write_packing([](gw::h5::File& f) { f.set_attr(fh::kBox, fh::kHi, std::vector<double>{0.01, 0.0, 0.02}); });
  gw::test::require_schema_error(kPath, read_packing, "box.hi", "must exceed lo on every axis (axis 1)");
  write_packing([](gw::h5::File& f) { f.set_attr(fh::kBox, fh::kLo, std::vector<double>{0.0, std::nan(""), 0.0}); });
  gw::test::require_schema_error(kPath, read_packing, "box.lo", "expected 3 finite coordinates");
  write_packing([](gw::h5::File& f) { f.set_attr(fh::kBox, fh::kPeriodic, std::vector<double>{1, 1, 2}); });
  gw::test::require_schema_error(kPath, read_packing, "box.periodic", "each 0 or 1");
  write_packing([](gw::h5::File& f) { f.write(fh::kRadius, std::vector<double>{1e-3, 0.0, 1e-3}, "m"); });
  gw::test::require_schema_error(kPath, read_packing, fh::kRadius, "row 1: 0 (allowed: > 0 m)");
  write_packing([](gw::h5::File& f) { f.write(fh::kMass, std::vector<double>{8e-6, 8e-6}, "kg"); });
  gw::test::require_schema_error(kPath, read_packing, fh::kMass, "expected 3, found 2");
  write_packing([](gw::h5::File& f) { f.write(fh::kPosition, std::vector<double>(9, std::nan("")), {3, 3}, "m"); });
  gw::test::require_schema_error(kPath, read_packing, fh::kPosition, "entry 0 is not finite");
  write_packing([](gw::h5::File& f) { f.write(fh::kRadius, std::vector<double>{}, "m"); });
  gw::test::require_schema_error(kPath, read_packing, fh::kRadius, "no particles");
  std::remove(kPath.c_str());
}

TEST_CASE("fabric: the material's pair law, the fallback of older files, is read validated", "[common][fabric_h5]") {
  const auto write_material = [](double mu, double k_t) {
    write_file([&](gw::h5::File& f) {
      f.set_attr(fh::kMaterial, fh::kMaterialKN, 1e5);
      f.set_attr(fh::kMaterial, fh::kMaterialKT, k_t);
      f.set_attr(fh::kMaterial, fh::kMaterialGammaN, 0.5);
      f.set_attr(fh::kMaterial, fh::kMaterialGammaT, 0.25);
      f.set_attr(fh::kMaterial, fh::kMu, mu);
    });
  };
  write_material(0.5, 5e4);
  {
    const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
    const fh::PairLaw law = fh::read_material_law(f);
    CHECK(law.k_n == 1e5);
    CHECK(law.k_t == 5e4);
    CHECK(law.gamma_t == 0.25);
  }
  write_material(0.0, 5e4);  // frictionless: no tangential law
  {
    const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
    const fh::PairLaw law = fh::read_material_law(f);
    CHECK(law.k_t == 0);
    CHECK(law.gamma_t == 0);
    CHECK(law.gamma_n == 0.5);
  }
  const auto read_law = [](const gw::h5::File& f) { fh::read_material_law(f); };
  write_material(std::nan(""), 5e4);
  gw::test::require_schema_error(kPath, read_law, "material.mu", "nan (allowed: 0 <= mu < inf)");
  write_material(0.5, -5e4);
  gw::test::require_schema_error(kPath, read_law, "material.k_t", "-50000 N/m (allowed: 0 <= k_t < inf)");
  std::remove(kPath.c_str());
}
