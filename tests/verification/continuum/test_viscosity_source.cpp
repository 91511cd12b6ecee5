/// \file test_viscosity_source.cpp
/// Where continuum_wave's Kelvin–Voigt viscosity and its column come from: the affine dashpot viscosity
/// of stiffness.h5 (from-stiffness), the scene's [continuum.viscosity] (auto when set, scene), none (auto
/// otherwise);
/// clear errors when the chosen source has none; and the column between the walls that
/// stiffness_from_fabric records for a wall-bounded run. Values are compared exactly (the file stores
/// doubles, nothing is recomputed on the way) except where the reader symmetrizes a 6x6 matrix.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/fabric.h"
#include "analysis/stiffness_file.h"
#include "analysis/tensor4.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/scene.h"
#include "continuum/column_setup.h"

using namespace gw::continuum;
namespace an = gw::analysis;

namespace {

const std::string kPulse =
    "[perturbation.pulse]\nshape = \"raised_cosine\"\namplitude = 1.0e-9\nduration = 1.0e-4\n"
    "[time]\nduration = 1.0e-3\n[continuum]\nnodes_per_wavelength = 1\n";
const std::string kSceneEta = "[continuum.viscosity]\nlambda = 1.0\nmu = 2.0\n";

/// The seed's regular packing (4 layers) with dashpots, its tensors written to `path`; returns them.
an::StiffnessResult write_damped_stiffness(const std::string& path, double gamma_n, bool walls = false) {
  an::LatticeSpec spec;
  spec.n_x = spec.n_y = 3;
  spec.n_z = 4;
  spec.k_t = 2e4;
  spec.gamma_n = gamma_n;
  spec.gamma_t = 0.5 * gamma_n;
  an::Fabric fab = an::regular_layers_fabric(spec);
  if (walls)  // only the recorded walls matter for the column (the fabric stays periodic)
    fab.walls = {{"bottom", 2, -1, 2e-4, 2e-4}, {"top", 2, 1, fab.hi[2] - 3e-4, fab.hi[2] - 3e-4}};
  const an::StiffnessResult r = an::compute_stiffness(fab, {}, false);
  gw::h5::File f(path, gw::h5::File::Mode::kCreate);
  an::write_stiffness(f, r);
  return r;
}

ColumnRun column(const std::string& text, const std::string& stiffness, ViscositySource v) {
  gw::Scene scene = gw::Scene::from_string(text, "viscosity.toml");
  return column_from_scene(scene, stiffness, "affine", v);
}

void require_error(const std::string& text, const std::string& stiffness, ViscositySource v, const std::string& part) {
  try {
    column(text, stiffness, v);
    FAIL("no gw::InputError thrown");
  } catch (const gw::InputError& e) {
    INFO(e.what());
    CHECK(std::string(e.what()).find(part) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("the affine dashpot viscosity of stiffness.h5 is the continuum's Kelvin–Voigt tensor", "[continuum][viscosity]") {
  const std::string path = "test_viscosity_source.h5";
  const an::StiffnessResult r = write_damped_stiffness(path, 0.04);
  const an::Matrix6 eta = an::to_voigt(r.viscosity.total);
  {
    const ColumnRun run = column(kPulse, path, ViscositySource::kFromStiffness);
    REQUIRE(run.problem.viscosity);
    // VoigtStiffness::from_row_major symmetrizes, ½(V_IJ + V_JI): the file's entries differ from their
    // transposes by round-off, so 1e-15 of the largest entry (not ==).
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b)
        CHECK(std::abs(run.problem.viscosity->c[a][b] - eta(a, b)) <= 1e-15 * eta.cwiseAbs().maxCoeff());
    CHECK(run.viscosity_source.find("viscosity/affine/eta_voigt (affine estimate)") != std::string::npos);
  }
  CHECK_FALSE(column(kPulse, path, ViscositySource::kNone).problem.viscosity);
  // auto without a scene table: undamped (the dashpot viscosity is opt-in, column_setup.h).
  const ColumnRun plain = column(kPulse, path, ViscositySource::kAuto);
  CHECK_FALSE(plain.problem.viscosity);
  CHECK(plain.viscosity_source == "none");
  // The scene's table wins under auto and is what `scene` takes; from-stiffness ignores it with a warning.
  const ColumnRun scene_auto = column(kPulse + kSceneEta, path, ViscositySource::kAuto);
  CHECK(scene_auto.viscosity_source == "scene");
  CHECK(scene_auto.problem.viscosity->c[3][3] == 2.0);
  const ColumnRun forced = column(kPulse + kSceneEta, path, ViscositySource::kFromStiffness);
  CHECK(forced.problem.viscosity->c[2][2] == eta(2, 2));  // a diagonal entry: unchanged by symmetrizing
  // (the other warning is the deliberately coarse mesh, nodes_per_wavelength = 1)
  CHECK(std::any_of(forced.warnings.begin(), forced.warnings.end(),
                    [](const std::string& w) { return w.find("[continuum.viscosity] ignored") != std::string::npos; }));
  require_error(kPulse, path, ViscositySource::kScene, "the scene has no [continuum.viscosity]");
  // Zero dashpots: undamped, and the source says why.
  write_damped_stiffness(path, 0.0);
  const ColumnRun zero = column(kPulse, path, ViscositySource::kFromStiffness);
  CHECK_FALSE(zero.problem.viscosity);
  CHECK(zero.viscosity_source.find("zero") != std::string::npos);
  // A stiffness file without /viscosity (written before it was recorded): auto is undamped,
  // from-stiffness an error naming the dataset.
  {
    const an::Matrix6 c = an::to_voigt(r.affine.total);  // symmetric: storage order does not matter
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    f.write("stiffness/affine/C_voigt", std::vector<double>(c.data(), c.data() + 36), {6, 6}, "Pa");
    f.set_attr("stiffness", "rho_bulk", r.affine.rho_bulk);
  }
  const std::string box = "[continuum.box]\nlo = [0.0, 0.0, 0.0]\nhi = [0.006, 0.006, 0.0057]\n";
  CHECK(column(kPulse + box, path, ViscositySource::kAuto).viscosity_source == "none");
  require_error(kPulse + box, path, ViscositySource::kFromStiffness, "viscosity/affine/eta_voigt");
  require_error(kPulse + box + "[continuum.isotropic]\nlambda = 2.0\nmu = 1.0\nrho = 1.0\n", "",
                ViscositySource::kFromStiffness, "--stiffness");
  std::remove(path.c_str());
  CHECK(parse_viscosity_source("from-stiffness") == ViscositySource::kFromStiffness);
  CHECK_THROWS_AS(parse_viscosity_source("stiffness"), gw::InputError);
}

TEST_CASE("a wall-bounded run's stiffness.h5 gives the column between the walls", "[continuum][input]") {
  const std::string path = "test_viscosity_column.h5";
  const an::StiffnessResult r = write_damped_stiffness(path, 0.04, true);
  const ColumnRun run = column(kPulse, path, ViscositySource::kAuto);
  std::remove(path.c_str());
  CHECK(run.column_source == path + ":/column");
  CHECK(run.problem.lo[2] == 2e-4);
  CHECK(run.problem.hi[2] == r.box_hi[2] - 3e-4);
  CHECK(run.problem.hi[0] == r.box_hi[0]);
}
