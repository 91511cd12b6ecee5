/// \file test_continuum_wave_app.cpp
/// The continuum_wave app end to end: the /probes schema of its output, exit codes for bad input,
/// and `mpirun -np 2` reproducing the serial probe series (1e-12 relative: the two runs differ only in
/// the order of the MPI sums, i.e. roundoff ~1e-16 per operation, amplified by at most a few thousand
/// steps of a stable, non-chaotic linear scheme), for the distributed 3-D column and the laterally
/// uniform one (which every rank runs whole).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/fabric.h"
#include "analysis/stiffness_file.h"
#include "common/h5_file.h"

namespace {

const std::string kExe = GW_CONTINUUM_WAVE_EXE;
const std::string kScene = std::string(GW_SOURCE_DIR) + "/tests/verification/continuum/column_isotropic.toml";
const std::string kFast = " --set continuum.degree=2 --set time.duration=0.3 -q";

int run(const std::string& cmd) {
  const int status = std::system((cmd + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(a[i]));
    diff = std::max(diff, std::abs(a[i] - b[i]));
  }
  return diff / scale;
}

}  // namespace

TEST_CASE("continuum_wave writes the shared probe schema and rejects bad input", "[continuum][app]") {
  REQUIRE(run(kExe + " " + kScene + " -o serial.h5" + kFast) == 0);
  gw::h5::File f("serial.h5", gw::h5::File::Mode::kRead);
  std::vector<std::size_t> dims;
  const auto time = f.read_double("probes/time", &dims);
  const std::size_t n_t = dims[0];
  CHECK(n_t > 100);
  f.read_double("probes/layers/stress", &dims);
  CHECK(dims == std::vector<std::size_t>{n_t, 3, 6});
  f.read_double("probes/walls/sigma_n", &dims);
  CHECK(dims == std::vector<std::size_t>{n_t, 2});
  CHECK(f.get_attr_string("probes/walls/sigma_n", "names") == "z_lo,z_hi");
  CHECK(f.get_attr_string("probes/layers/stress", "units") == "Pa");
  CHECK(f.get_attr_string("probes", "axis") == "z");
  CHECK(f.get_attr_string("/", "tool") == "continuum_wave");
  CHECK(run(kExe + " " + kScene + " -o bad.h5 --set continuum.degre=2") == 2);      // unknown key in [continuum]
  CHECK(run(kExe + " " + kScene + " -o bad.h5 --set 'probes.positions=[2.0]'") == 2);  // probe outside the box
  CHECK(run(kExe + " " + kScene + " -o bad.h5 --stiffness missing.h5") == 3);        // unreadable file
}

TEST_CASE("continuum_wave runs with the stiffness file's dashpot viscosity and reports it", "[continuum][app][viscosity]") {
  // The seed's regular packing with γ_n = 0.04 kg/s, γ_t = 0.01 kg/s as the material of a wall-driven
  // column (the scene's [continuum.box] sets the column over the file's box). The output
  // and the summary must carry exactly the file's affine viscosity with --viscosity from-stiffness, and the
  // default (auto, no scene table) must run undamped.
  gw::analysis::LatticeSpec spec;
  spec.n_x = spec.n_y = 3;
  spec.n_z = 4;
  spec.k_t = 2e4;
  spec.gamma_n = 0.04;
  spec.gamma_t = 0.01;
  {
    gw::h5::File f("app_eta_stiffness.h5", gw::h5::File::Mode::kCreate);
    gw::analysis::write_stiffness(f, gw::analysis::compute_stiffness(gw::analysis::regular_layers_fabric(spec), {}, false));
  }
  std::ofstream("app_eta.toml") << "[perturbation.pulse]\nshape = \"raised_cosine\"\namplitude = 1.0e-9\n"
                                   "duration = 5.0e-4\n[probes]\npositions = [0.25]\n[time]\nduration = 2.0e-3\n"
                                   "[continuum.box]\nlo = [0.0, 0.0, 0.0]\nhi = [0.1, 0.1, 1.0]\n";
  const std::string lattice = " app_eta.toml --stiffness app_eta_stiffness.h5 --tensor affine -q";
  REQUIRE(run(kExe + lattice + " -o eta.h5 --summary eta.json --viscosity from-stiffness") == 0);
  gw::h5::File in("app_eta_stiffness.h5", gw::h5::File::Mode::kRead);
  const std::vector<double> eta = in.read_double("viscosity/affine/eta_voigt");
  gw::h5::File out("eta.h5", gw::h5::File::Mode::kRead);
  // continuum_wave symmetrizes the 6x6 it reads, ½(V_IJ + V_JI): equal to round-off of the largest entry.
  const std::vector<double> used = out.read_double("continuum/eta_voigt");
  REQUIRE(used.size() == 36);
  CHECK(max_rel_diff(used, eta) < 1e-15);
  CHECK(out.get_attr_string("continuum", "viscosity").find("affine estimate") != std::string::npos);
  nlohmann::json j;
  std::ifstream("eta.json") >> j;
  CHECK(j["eta_voigt"][2][2].get<double>() == eta[2 * 6 + 2]);  // a diagonal entry: unchanged by symmetrizing
  CHECK(j["damping_max"].get<double>() > 0.0);
  REQUIRE(run(kExe + lattice + " -o eta_none.h5 --summary eta_none.json") == 0);  // default auto: undamped
  gw::h5::File none("eta_none.h5", gw::h5::File::Mode::kRead);
  CHECK_FALSE(none.exists("continuum/eta_voigt"));
  CHECK(none.get_attr_string("continuum", "viscosity") == "none");
  CHECK(run(kExe + lattice + " -o bad.h5 --viscosity scene") == 2);  // the scene has no table
  for (const char* f : {"app_eta.toml", "app_eta_stiffness.h5", "eta.h5", "eta.json", "eta_none.h5", "eta_none.json"}) std::remove(f);
}

TEST_CASE("continuum_wave under mpirun -np 2 equals the serial run", "[continuum][app][mpi]") {
  if (run("command -v mpirun") != 0) {
    WARN("mpirun not found: parallel equality not checked");
    return;
  }
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);  // CI runs as root (design.md §7)
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  // The wall-driven column, and the same column made periodic in z with a layer shift (the lumped
  // projection of the initial box assembles across the rank boundary). The periodic case fixes dt:
  // the power iteration's lambda_max differs between 1 and 2 ranks by a few 1e-14 there (it converges
  // slowly with the rigid-translation mode present), which alone would move the series by ~1e-12.
  const std::string periodic = " --set boundary.z=periodic --set perturbation.type=layer_shift"
                               " --set perturbation.layer=10 --set perturbation.amplitude=1e-6 --set packing.n_layers=60"
                               " --set continuum.dt=9e-4";
  // A clean environment: when an earlier test case of this process has initialized MPI (a singleton),
  // the inherited OMPI_* / PMIX_* variables make the child mpirun fail.
  const char* path = std::getenv("PATH");
  const std::string mpirun = "env -i PATH='" + std::string(path ? path : "/usr/bin:/bin") +
                             "' OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 ";
  const std::string resolved = " --set continuum.lateral=resolved";
  for (const std::string& extra : {resolved, resolved + periodic, std::string(), periodic}) {
    REQUIRE(run(kExe + " " + kScene + " -o serial.h5" + kFast + extra) == 0);
    REQUIRE(run(mpirun + kExe + " " + kScene + " -o parallel.h5" + kFast + extra) == 0);
    gw::h5::File a("serial.h5", gw::h5::File::Mode::kRead), b("parallel.h5", gw::h5::File::Mode::kRead);
    const bool has_walls = extra.find("periodic") == std::string::npos;
    const std::string label = std::string(has_walls ? " (walls, " : " (periodic, ") +
                              (extra.find("resolved") == std::string::npos ? "uniform)" : "resolved)");
    CHECK(a.exists("probes/walls") == has_walls);
    for (const char* name : {"probes/walls/sigma_n", "probes/layers/stress", "probes/layers/displacement",
                             "probes/layers/velocity"}) {
      if (!a.exists(name)) continue;
      const auto x = a.read_double(name), y = b.read_double(name);
      REQUIRE(x.size() == y.size());
      const double d = max_rel_diff(x, y);
      INFO(name << label << ": max relative difference " << d);
      // Periodic: the projected box carries lattice-scale content, whose gradients and velocities
      // amplify the reordered sums' roundoff (measured 1.3e-12 for stress and velocity, 1e-14 for u);
      // 1e-11 still fails any missing or doubled ghost contribution (an O(1) difference).
      CHECK(d < (has_walls ? 1e-12 : 1e-11));
    }
    CHECK(a.get_attr_double("continuum", "dt") == Approx(b.get_attr_double("continuum", "dt")).epsilon(1e-14));
  }
}
