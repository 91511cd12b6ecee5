// Unit tests of layer perturbations on packings without layers (dem/perturbation.h, dem/scene_setup.cpp):
// probes.n_slabs cuts the periodic box into equal slabs along z, the Hann-weighted kick reaches the
// particles of the perturbed slabs that touch something, and a particle without any contact (a rattler)
// is left at rest; the column's net momentum is taken out. Comparisons to 1e-14 (a few roundings of the
// amplitude), and the slab edges are k L / n.
#include <catch2/catch.hpp>

#include <string>

#include "common/errors.h"
#include "common/scene.h"
#include "dem/run_driver.h"
#include "dem/scene_setup.h"

using namespace gw;
using namespace gw::dem;

namespace {

std::string particle(double x, double y, double z) {
  return "[[packing.particles]]\nposition = [" + std::to_string(x) + ", " + std::to_string(y) + ", " +
         std::to_string(z) + "]\nradius = 1.0e-3\n";
}

/// A fully periodic 10 × 10 × 20 mm box: a touching pair (overlap 0.01 mm) and a free sphere in the
/// slab [0, 5) mm, another touching pair in [10, 15) mm.
std::string scene(const std::string& probes) {
  return "[material]\ndensity = 2000.0\nk_n = 1.0e5\n[packing]\ntype = \"list\"\nbox_lo = [0.0, 0.0, 0.0]\n"
         "box_hi = [0.01, 0.01, 0.02]\n" +
         particle(0.004, 0.005, 0.0025) + particle(0.00599, 0.005, 0.0025) + particle(0.001, 0.001, 0.0025) +
         particle(0.005, 0.005, 0.0125) + particle(0.00699, 0.005, 0.0125) +
         "[boundary]\nx = \"periodic\"\ny = \"periodic\"\nz = \"periodic\"\n[time]\nn_steps = 0\n" + probes +
         "[perturbation]\ntype = \"layer_kick\"\nlayer = 0\ndirection = \"z\"\namplitude = 0.001\n";
}

}  // namespace

TEST_CASE("slabs of a list packing, and a kick that skips free particles", "[unit][dem][perturbation]") {
  Scene sc = Scene::from_string(scene("[probes]\nn_slabs = 4\n"), "slabs.toml");
  System s;
  RunSettings rs;
  setup_from_scene(sc, s, rs);
  REQUIRE(rs.slabs.size() == 4);
  for (std::size_t k = 0; k <= 4; ++k) CHECK(rs.slabs.edges[k] == Approx(0.005 * double(k)).margin(1e-18));
  RunRecord rec;
  run_simulation(s, rs, rec);
  // The slab-0 pair gets A, then all four touching spheres (equal masses) −A/2: zero net momentum.
  CHECK(s.particles.velocity[0].z == Approx(0.0005).epsilon(1e-14));  // the touching pair in slab 0
  CHECK(s.particles.velocity[1].z == Approx(0.0005).epsilon(1e-14));
  CHECK(s.particles.velocity[2].z == 0.0);  // free: left at rest
  CHECK(s.particles.velocity[3].z == Approx(-0.0005).epsilon(1e-14));  // slab 2: the counter-velocity only
  CHECK(s.particles.velocity[4].z == Approx(-0.0005).epsilon(1e-14));
  CHECK(s.particles.velocity[0].x == 0.0);
}

TEST_CASE("a list packing needs probes.n_slabs for a layer perturbation", "[unit][dem][perturbation]") {
  const auto fails = [](const std::string& text, const std::string& key) {
    Scene sc = Scene::from_string(text, "slabs.toml");
    System s;
    RunSettings rs;
    try {
      setup_from_scene(sc, s, rs);
      FAIL("no InputError");
    } catch (const InputError& e) {
      const std::string m = e.what();
      CHECK(m.find("slabs.toml") != std::string::npos);
      CHECK(m.find(key) != std::string::npos);
    }
  };
  fails(scene(""), "perturbation.type");
  fails(scene("[probes]\nn_slabs = 1\n"), "probes.n_slabs");    // below 2
  fails(scene("[probes]\nn_slabs = 100\n"), "probes.n_slabs");  // slabs thinner than half a radius
  // A regular packing's slabs are its layers.
  fails("[material]\ndensity = 2000.0\nk_n = 1.0e5\n[packing]\ntype = \"regular\"\nradius = 1.0e-3\nn_x = 3\nn_y = 3\n"
        "n_layers = 4\npressure = 62.0e3\n[boundary]\nz = \"periodic\"\n[time]\nn_steps = 0\n[probes]\nn_slabs = 4\n",
        "probes.n_slabs");
}
