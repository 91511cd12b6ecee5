// Unit tests of scene validation through gw::dem::setup_from_scene (dem/scene_setup.h).
//
// What is checked: every bad input of the foundation issue's "Bad input" list is a gw::InputError whose
// message names the scene file and the offending key (and says what is wrong): an unknown key (with the
// closest valid name), a negative stiffness, a zero radius (regular and list packings), particles
// overlapping beyond packing.max_initial_overlap, a box too small for the neighbour cutoff, a missing
// duration, an unknown pulse shape; and the wave keys of issue 3: a layer perturbation between walls, a
// spin without friction, a perturbation profile wider than the column, a probe outside the box, and an
// amplitude (of either sign) that would open contacts in a linear run. Each bad scene is a one-line edit
// of a valid base scene, and the base scenes themselves are checked to pass, so a failure is attributable
// to the edit. No numerical
// tolerances are involved; overlaps are placed well away from the threshold (0.2 radii vs 0.05
// allowed, and 0.01 radii accepted).
#include <catch2/catch.hpp>

#include <string>

#include "common/errors.h"
#include "common/scene.h"
#include "dem/run_driver.h"
#include "dem/scene_setup.h"

using namespace gw;
using namespace gw::dem;

namespace {

const char* kFile = "bad_scene.toml";

std::string regular_scene(const std::string& material_extra = "k_n = 1.0e5\ngamma_n = 0.04\n",
                          const std::string& radius = "1.0e-3", const std::string& time = "[time]\nduration = 1.0e-5\n",
                          const std::string& walls = "") {
  return "[scene]\nname = \"t\"\n[material]\ndensity = 2000.0\n" + material_extra +
         "[packing]\ntype = \"regular\"\nradius = " + radius + "\nn_x = 3\nn_y = 3\nn_layers = 2\npressure = 1.0e3\n" +
         "[boundary]\nz = \"walls\"\n" + walls + time;
}

std::string list_scene(const std::string& particles, const std::string& box_hi = "[0.01, 0.01, 0.01]",
                       const std::string& boundary = "x = \"periodic\"\ny = \"periodic\"\nz = \"open\"\n") {
  return "[material]\ndensity = 2000.0\nk_n = 1.0e5\n[packing]\ntype = \"list\"\nbox_lo = [0.0, 0.0, 0.0]\nbox_hi = " +
         box_hi + "\n" + particles + "[boundary]\n" + boundary + "[time]\nn_steps = 10\n";
}

std::string particle(double x, double y, double z, double a) {
  return "[[packing.particles]]\nposition = [" + std::to_string(x) + ", " + std::to_string(y) + ", " +
         std::to_string(z) + "]\nradius = " + std::to_string(a) + "\n";
}

void setup(const std::string& text) {
  Scene sc = Scene::from_string(text, kFile);
  System s;
  RunSettings rs;
  setup_from_scene(sc, s, rs);
}

/// Expects an InputError naming kFile and `key`, with `what` in the message.
void expect_error(const std::string& text, const std::string& key, const std::string& what) {
  try {
    setup(text);
    FAIL("no InputError for key " << key);
  } catch (const InputError& e) {
    const std::string m = e.what();
    INFO("message: " << m);
    CHECK(e.file() == kFile);
    CHECK(e.key() == key);
    CHECK(m.find(kFile) != std::string::npos);
    CHECK(m.find("'" + key + "'") != std::string::npos);
    CHECK(m.find(what) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("valid base scenes are accepted", "[unit][dem][scene]") {
  CHECK_NOTHROW(setup(regular_scene()));
  CHECK_NOTHROW(setup(regular_scene("k_n = 1.0e5\n", "1.0e-3", "[time]\nduration = 1.0e-5\n",
                                    "[walls.bottom]\nkind = \"moving\"\nmotion = { shape = \"step\", amplitude = 1.0e-7, "
                                    "duration = 1.0e-5 }\n")));
  // Two spheres overlapping by 0.01 radii: below the default threshold of 0.05.
  CHECK_NOTHROW(setup(list_scene(particle(0.003, 0.005, 0.005, 1e-3) + particle(0.00499, 0.005, 0.005, 1e-3))));
}

TEST_CASE("unknown key is reported with the closest valid name", "[unit][dem][scene]") {
  expect_error(regular_scene("k_n = 1.0e5\ngama_n = 0.04\n"), "material.gama_n", "did you mean 'material.gamma_n'");
  expect_error(regular_scene() + "[output]\nenergy_evry = 10\n", "output.energy_evry",
               "did you mean 'output.energy_every'");
}

TEST_CASE("negative stiffness is rejected", "[unit][dem][scene]") {
  expect_error(regular_scene("k_n = -1.0e5\n"), "material.k_n", "outside the allowed range");
  expect_error(regular_scene("k_n = 1.0e5\nk_t = -5.0\nmu = 0.5\n"), "material.k_t", "outside the allowed range");
}

TEST_CASE("zero radius is rejected", "[unit][dem][scene]") {
  expect_error(regular_scene("k_n = 1.0e5\n", "0.0"), "packing.radius", "outside the allowed range");
  expect_error(list_scene(particle(0.003, 0.005, 0.005, 0.0)), "packing.particles[0].radius",
               "outside the allowed range");
}

TEST_CASE("particles overlapping beyond the threshold are rejected", "[unit][dem][scene]") {
  // Centres 1.8 a apart: overlap 0.2 radii > 0.05.
  expect_error(list_scene(particle(0.003, 0.005, 0.005, 1e-3) + particle(0.0048, 0.005, 0.005, 1e-3)), "packing",
               "overlap by");
  // The same across the periodic x boundary (minimum image).
  expect_error(list_scene(particle(0.0004, 0.005, 0.005, 1e-3) + particle(0.0086, 0.005, 0.005, 1e-3)), "packing",
               "overlap by");
}

TEST_CASE("a box too small for the particles is rejected", "[unit][dem][scene]") {
  // Periodic x: 4 mm ≤ 2 (2 a + skin) = 4.4 mm.
  expect_error(list_scene(particle(0.002, 0.005, 0.005, 1e-3), "[0.004, 0.01, 0.01]"), "packing",
               "box length along x");
  // Open z: 1.5 mm ≤ 2 a.
  expect_error(list_scene(particle(0.002, 0.005, 0.0007, 1e-3), "[0.01, 0.01, 0.0015]"), "packing",
               "box length along z");
}

TEST_CASE("missing duration is rejected", "[unit][dem][scene]") {
  expect_error(regular_scene("k_n = 1.0e5\n", "1.0e-3", "[time]\ndt = 4.0e-7\n"), "time.duration",
               "required key is missing");
}

TEST_CASE("unknown pulse shape is rejected with the allowed names", "[unit][dem][scene]") {
  expect_error(regular_scene("k_n = 1.0e5\n", "1.0e-3", "[time]\nduration = 1.0e-5\n",
                             "[walls.bottom]\nkind = \"moving\"\nmotion = { shape = \"sqaure\", amplitude = 1.0e-7, "
                             "duration = 1.0e-5 }\n"),
               "walls.bottom.motion.shape", "allowed: ");
}

namespace {

/// A periodic regular column (3 × 3 × 4 layers at 62 kPa: overlaps δ0 = 8.8e-7 m) with `extra` appended.
std::string column_scene(const std::string& extra, const std::string& mu = "0.5") {
  return "[material]\ndensity = 2000.0\nk_n = 1.0e5\nmu = " + mu +
         "\n[packing]\ntype = \"regular\"\nradius = 1.0e-3\nn_x = 3\nn_y = 3\nn_layers = 4\npressure = 62.0e3\n"
         "[boundary]\nz = \"periodic\"\n[time]\nn_steps = 2\n" + extra;
}

std::string shift(const std::string& amplitude, const std::string& more = "") {
  return "[perturbation]\ntype = \"layer_shift\"\nlayer = 1\ndirection = \"z\"\namplitude = " + amplitude + "\n" + more;
}

/// setup_from_scene and run_simulation; the linearity check happens at t = 0 of the run.
void setup_and_run(const std::string& text) {
  Scene sc = Scene::from_string(text, kFile);
  System s;
  RunSettings rs;
  setup_from_scene(sc, s, rs);
  RunRecord rec;
  run_simulation(s, rs, rec);
}

}  // namespace

TEST_CASE("layer perturbation keys are validated", "[unit][dem][scene]") {
  CHECK_NOTHROW(setup_and_run(column_scene(shift("1.0e-7"))));
  CHECK_NOTHROW(setup_and_run(column_scene(shift("1.0e-7", "half_width = 1\n"))));
  // Between walls there is no layer to shift: the wall is moved instead.
  expect_error(regular_scene() + shift("1.0e-7"), "perturbation.type", "periodic column");
  // A spin without friction is not transmitted.
  expect_error(column_scene("[perturbation]\ntype = \"layer_spin\"\namplitude = 1.0\n", "0.0"), "perturbation.type",
               "layer_spin needs friction");
  // The Hann profile must fit the column (2W + 1 ≤ n_layers = 4).
  expect_error(column_scene(shift("1.0e-7", "half_width = 2\n")), "perturbation.half_width",
               "outside the allowed range");
  expect_error(column_scene(shift("1.0e-7") + "[probes]\npositions = [0.001, 0.02]\n"), "probes.positions[1]",
               "lies outside the box");
}

TEST_CASE("an amplitude that would open contacts is refused in a linear run", "[unit][dem][scene]") {
  // A z-shift A changes the overlaps of the tilted contacts (n_z = 1/√2) by A/√2: 2e-6 m gives 1.4e-6 m,
  // 1.6 δ0 (opens); 1e-6 m gives 0.8 δ0 (does not). Run-time check: the InputError names the key.
  for (const char* amp : {"2.0e-6", "-2.0e-6"}) {
    try {
      setup_and_run(column_scene(shift(amp)));
      FAIL("no InputError for amplitude " << amp);
    } catch (const InputError& e) {
      CHECK(e.key() == "perturbation.amplitude");
      CHECK(std::string(e.what()).find("would open contacts") != std::string::npos);
    }
  }
  CHECK_NOTHROW(setup_and_run(column_scene(shift("1.0e-6"))));
  CHECK_NOTHROW(setup_and_run(column_scene(shift("2.0e-6", "linear = false\n"))));
}
