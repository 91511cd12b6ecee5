/// \file test_bad_input.cpp
/// continuum_wave's scene and stiffness-file input: the box that stiffness_from_fabric now writes is the
/// column's box; a missing tensor, a non-positive-definite tensor, a probe outside the column and a
/// missing material are clear gw::InputErrors naming the key; a mesh too coarse for the pulse is a
/// warning carrying its nodes-per-wavelength figure.
#include <catch2/catch.hpp>

#include <cstdio>
#include <sstream>
#include <string>

#include "analysis/fabric.h"
#include "analysis/stiffness_file.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/scene.h"
#include "continuum/column_setup.h"

using namespace gw::continuum;

namespace {

const std::string kPulse =
    "[perturbation.pulse]\nshape = \"raised_cosine\"\namplitude = 1.0e-3\nduration = 0.1\n"
    "[time]\nduration = 0.6\n";
const std::string kProbes = "[probes]\npositions = [0.25, 0.5]\n";
const std::string kIsotropic = "[continuum.isotropic]\nlambda = 2.0\nmu = 1.0\nrho = 1.0\n";
const std::string kBox = "[continuum.box]\nlo = [0.0, 0.0, 0.0]\nhi = [0.1, 0.1, 1.0]\n";

/// Expects column_from_scene to throw gw::InputError whose message contains every entry of `parts`.
void require_error(const std::string& text, const std::string& stiffness, const std::vector<std::string>& parts) {
  gw::Scene scene = gw::Scene::from_string(text, "bad.toml");
  try {
    column_from_scene(scene, stiffness, "relaxed");
    FAIL("no gw::InputError thrown");
  } catch (const gw::InputError& e) {
    INFO(e.what());
    for (const auto& p : parts) CHECK(std::string(e.what()).find(p) != std::string::npos);
  }
}

/// A stiffness.h5 holding only /stiffness/<tensor>/C_voigt and rho_bulk.
void write_minimal_stiffness(const std::string& path, const std::string& tensor, const std::vector<double>& c) {
  gw::h5::File f(path, gw::h5::File::Mode::kCreate);
  f.write("stiffness/" + tensor + "/C_voigt", c, {6, 6}, "Pa");
  f.set_attr("stiffness", "rho_bulk", 1.0);
}

std::vector<double> isotropic_voigt(double lambda, double mu) {
  const VoigtStiffness s = VoigtStiffness::isotropic(lambda, mu);
  std::vector<double> v;
  for (const auto& row : s.c) v.insert(v.end(), row.begin(), row.end());
  return v;
}

}  // namespace

TEST_CASE("stiffness.h5 carries the run's box and continuum_wave takes its column from it", "[continuum][input]") {
  gw::analysis::LatticeSpec spec;
  spec.n_x = spec.n_y = 3;
  spec.n_z = 4;
  const gw::analysis::Fabric fab = gw::analysis::regular_layers_fabric(spec);
  const std::string path = "test_bad_input_stiffness.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    gw::analysis::write_stiffness(f, gw::analysis::compute_stiffness(fab, {}, false));
  }
  {
    gw::h5::File f(path, gw::h5::File::Mode::kRead);
    CHECK(f.get_attr_doubles("box", "periodic") == std::vector<double>{1.0, 1.0, 1.0});
    CHECK(f.get_attr_doubles("box", "hi") == std::vector<double>{fab.hi[0], fab.hi[1], fab.hi[2]});
  }
  // No [continuum.box]: the column is the fabric's box, exactly (doubles stored as doubles).
  gw::Scene scene = gw::Scene::from_string(
      kPulse + "[probes]\npositions = [0.001, 0.004]\n[continuum]\nnodes_per_wavelength = 1\n", "box.toml");
  const ColumnRun run = column_from_scene(scene, path, "relaxed");
  std::remove(path.c_str());
  for (int a = 0; a < 3; ++a) {
    CHECK(run.problem.lo[a] == fab.lo[a]);
    CHECK(run.problem.hi[a] == fab.hi[a]);
  }
}

TEST_CASE("bad continuum input: clear errors naming the key", "[continuum][input]") {
  const std::string path = "test_bad_input_minimal.h5";
  // Missing tensor: the file has /stiffness/affine only, the run asks for relaxed.
  write_minimal_stiffness(path, "affine", isotropic_voigt(2.0, 1.0));
  require_error(kPulse + kProbes + kBox, path, {"stiffness/relaxed/C_voigt", "tensor not found"});
  // Non-positive-definite: lambda = -1, mu = 1 has bulk modulus lambda + 2 mu / 3 < 0.
  write_minimal_stiffness(path, "relaxed", isotropic_voigt(-1.0, 1.0));
  require_error(kPulse + kProbes + kBox, path, {"C_voigt", "not positive definite"});
  std::remove(path.c_str());
  require_error(kPulse + kProbes + kBox + "[continuum.isotropic]\nlambda = -1.0\nmu = 1.0\nrho = 1.0\n", "",
                {"not positive definite"});
  // A scene density whose P wave (sqrt(4 Pa / rho)) outruns 1e5 m/s: the bound is 4e-10 kg/m^3.
  require_error(kPulse + kProbes + kBox + "[continuum.isotropic]\nlambda = 2.0\nmu = 1.0\nrho = 1e-12\n", "",
                {"bad.toml: key 'continuum.isotropic.rho'", "2e+06 m/s", "allowed: 4e-10 kg/m^3 <= density"});
  // Probe outside the column [0, 1]: the message names the entry and the column.
  require_error(kIsotropic + kBox + kPulse + "[probes]\npositions = [0.5, 1.5]\n", "",
                {"probes.positions[1]", "outside the column [0, 1]"});
  // No material at all.
  require_error(kPulse + kProbes + kBox, "", {"continuum.isotropic", "no material"});
  // A viscosity that is not positive semidefinite (bulk viscosity lambda + 2 mu / 3 < 0 creates energy).
  require_error(kPulse + kProbes + kBox + kIsotropic + "[continuum.viscosity]\nlambda = -1.0\nmu = 0.3\n", "",
                {"continuum.viscosity", "not positive semidefinite"});
  // A periodic column without a layer perturbation, and a spin (no continuum rotations).
  require_error(kIsotropic + kBox + "[boundary]\nz = \"periodic\"\n[time]\nduration = 1.0\n", "",
                {"perturbation.type", "layer_shift or layer_kick"});
  require_error(kIsotropic + kBox + "[boundary]\nz = \"periodic\"\n[time]\nduration = 1.0\n"
                "[perturbation]\ntype = \"layer_spin\"\namplitude = 1.0\n", "", {"layer_spin"});
  // continuum.probe_layers is a boolean.
  require_error(kIsotropic + kBox + "[boundary]\nz = \"periodic\"\n[time]\nduration = 1.0\n"
                "[perturbation]\ntype = \"layer_shift\"\namplitude = 1.0e-6\n[continuum]\nprobe_layers = \"yes\"\n", "",
                {"continuum.probe_layers"});
}

TEST_CASE("a mesh too coarse for the pulse is a warning with its nodes per wavelength", "[continuum][input]") {
  // N = p c_S / (f_max dz): p = 2, c_S = 1 m/s, 10 elements on 1 m, f_max of the raised cosine of
  // 0.1 s. Asking for 3 nodes per wavelength gives ceil(3 f_max / 2) elements; the warning must carry
  // the resulting figure (>= 3, < 5) and the 5-node threshold.
  gw::Scene scene = gw::Scene::from_string(kIsotropic + kBox + kPulse + kProbes +
                                           "[continuum]\ndegree = 2\nnodes_per_wavelength = 3\n", "coarse.toml");
  const ColumnRun run = column_from_scene(scene, "", "relaxed");
  REQUIRE(run.warnings.size() == 1);
  const double n_expected = 2 * 1.0 / (run.max_frequency * 1.0 / run.problem.n_cells[2]);
  CHECK(run.nodes_per_wavelength == Approx(n_expected).epsilon(1e-14));
  CHECK(run.nodes_per_wavelength >= 3.0);
  CHECK(run.nodes_per_wavelength < 5.0);
  std::ostringstream fig;
  fig << run.nodes_per_wavelength << " nodes per wavelength";
  const std::string figure = fig.str();
  INFO(run.warnings[0]);
  CHECK(run.warnings[0].find(figure) != std::string::npos);
  CHECK(run.warnings[0].find(">= 5") != std::string::npos);
  // The default (10 nodes per wavelength) gives no warning.
  gw::Scene fine = gw::Scene::from_string(kIsotropic + kBox + kPulse + kProbes, "fine.toml");
  CHECK(column_from_scene(fine, "", "relaxed").warnings.empty());
}
