// Unit test of continuum_wave's mesh-size check (continuum/column_setup.cpp check_mesh_memory), built in
// every configuration: column_setup.cpp holds no deal.II code and is compiled here with the fuzz targets.
// What is checked: continuum.elements_per_length = 1e12 (1e11 elements along a 0.1 m column, beyond even
// the 32-bit element count the mesh takes) and continuum.n_lateral = 1024 (3 (4 x 1024)^2 (4 n_z + 1)
// DoFs) are refused with an InputError naming the key and the file, before a mesh is built; a normal
// column passes. No tolerance: the estimates are orders of magnitude beyond any machine's memory.
#include <catch2/catch.hpp>

#include <string>

#include "common/errors.h"
#include "common/scene.h"
#include "continuum/column_setup.h"

namespace {

std::string column(const std::string& continuum) {
  return "[packing]\nradius = 1e-3\nn_layers = 20\n[boundary]\nz = \"periodic\"\n"
         "[perturbation]\ntype = \"layer_shift\"\namplitude = 1e-8\n[time]\nduration = 1e-5\n"
         "[continuum]\n" + continuum +
         "[continuum.isotropic]\nlambda = 1e8\nmu = 1e8\nrho = 2000.0\n"
         "[continuum.box]\nlo = [0.0, 0.0, 0.0]\nhi = [0.003, 0.003, 0.1]\n";
}

std::string key_refused(const std::string& continuum) {
  gw::Scene sc = gw::Scene::from_string(column(continuum), "column.toml");
  try {
    gw::continuum::column_from_scene(sc, "", "relaxed");
  } catch (const gw::InputError& e) {
    CHECK(e.file() == "column.toml");
    CHECK_THAT(e.what(), Catch::Contains("GB of memory"));
    return e.key();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("continuum meshes beyond the machine's memory are refused before they are built", "[unit][continuum]") {
  CHECK(key_refused("elements_per_length = 1e12\n") == "continuum.elements_per_length");
  CHECK(key_refused("n_lateral = 1024\n") == "continuum.n_lateral");
  gw::Scene ok = gw::Scene::from_string(column("elements_per_length = 2000\n"), "column.toml");
  CHECK(gw::continuum::column_from_scene(ok, "", "relaxed").problem.n_cells[2] == 200);
}
