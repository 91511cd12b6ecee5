// stiffness_from_fabric end to end: the summary JSON of a walled run (default volume `walls`, the seed's
// comparison with --vp/--vs) and the exit codes for bad input (2: input error, 3: I/O error).
// The fabric is the analysis lattice builder's regular packing (touching spheres, k = 1e5 N/m, a = 1 mm,
// normal springs): c_n = √2 k/(2a) = 7.0711e7 Pa, C_zzzz/C_zzxx = 2 exactly; tolerances are round-off.
// --prestress on the fabric of analysis/hertz_fcc.h (glass at 1 MPa): the file's initial stress is −P I and
// its speeds along z are the closed form's wave speeds, round-off (1e-12 for the affine, whose sums are the
// closed form's in another order; 1e-10 for the relaxed, the CG tolerance; nothing relaxes in FCC), while
// the default run keeps the plain speeds, which differ by 1e-4 (P) and 3e-4 (S).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/fabric.h"
#include "analysis/hertz_fcc.h"
#include "analysis/stiffness_reader.h"
#include "common/h5_file.h"
#include "tool_run.h"

namespace an = gw::analysis;
using Catch::Matchers::WithinRel;

namespace {

const std::string kExe = GW_STIFFNESS_EXE;

int run(const std::string& args, const std::string& log = "/dev/null") { return gw::test::run_tool(kExe + " " + args, log); }

using gw::test::slurp;

void write_run_file(const std::string& path, const an::Fabric& fab) {
  gw::h5::File f(path, gw::h5::File::Mode::kCreate);
  an::write_fabric(f, fab);
}

}  // namespace

TEST_CASE("stiffness_from_fabric: summary of a run, default volume and the seed's comparison", "[cross_model][app]") {
  an::LatticeSpec spec;
  spec.n_z = 4;
  an::Fabric fab = an::regular_layers_fabric(spec);
  write_run_file("app_periodic.h5", fab);
  REQUIRE(run("app_periodic.h5 -o app_stiffness.h5 --summary app_summary.json --vp 300 --vs 200") == 0);
  nlohmann::json j;
  std::ifstream("app_summary.json") >> j;
  CHECK(j["volume_kind"] == "box");  // auto: no wall contacts
  const double c_n = std::sqrt(2.0) * spec.k_n / (2 * spec.radius);
  CHECK_THAT(j["C_voigt_affine"][2][2].get<double>(), WithinRel(c_n, 1e-12));
  CHECK_THAT(j["C_voigt_relaxed"][2][2].get<double>(), WithinRel(c_n, 1e-10));
  CHECK_THAT(j["seed_comparison"]["Czzzz_over_Czzxx_normal"].get<double>(), WithinRel(2.0, 1e-12));
  CHECK_THAT(j["seed_comparison"]["vP_over_vS_squared"].get<double>(), WithinRel(2.25, 1e-15));
  // v_P along z = √(C_zzzz/ρ) for this tetragonal tensor (z is a symmetry axis).
  CHECK_THAT(j["speeds"]["affine"]["P"].get<double>(), WithinRel(std::sqrt(c_n / j["rho_bulk"].get<double>()), 1e-12));
  CHECK(j["speeds"]["relaxed"].contains("S2"));
  gw::h5::File out("app_stiffness.h5", gw::h5::File::Mode::kRead);
  CHECK(out.get_attr_string("/", "volume_spec") == "auto:box");
  std::remove("app_periodic.h5");
  std::remove("app_stiffness.h5");
  std::remove("app_summary.json");
}

TEST_CASE("stiffness_from_fabric --prestress: the initial stress and the wave tensor's speeds", "[cross_model][app]") {
  an::ElasticGrain glass;
  glass.youngs_modulus = 70e9;
  glass.poisson_ratio = 0.2;
  const an::HertzFcc hz = an::hertz_fcc(glass, 2500, 1e-4, 1e6);
  write_run_file("app_hertz.h5", an::hertz_fcc_fabric(hz, 3));
  for (bool prestress : {false, true}) {
    const std::string args = std::string("app_hertz.h5 -o app_hertz_c.h5 --summary app_hertz.json") +
                             (prestress ? " --prestress" : "");
    REQUIRE(run(args) == 0);
    nlohmann::json j;
    std::ifstream("app_hertz.json") >> j;
    const an::AxisSpeeds& v = prestress ? hz.z_prestress : hz.z_plain;
    INFO("prestress " << prestress);
    CHECK(j["prestress"].get<bool>() == prestress);
    CHECK_THAT(j["speeds"]["affine"]["P"].get<double>(), WithinRel(v.p, 1e-12));
    CHECK_THAT(j["speeds"]["affine"]["S1"].get<double>(), WithinRel(v.s, 1e-12));
    CHECK_THAT(j["speeds"]["relaxed"]["P"].get<double>(), WithinRel(v.p, 1e-10));
    CHECK_THAT(j["speeds"]["relaxed"]["S2"].get<double>(), WithinRel(v.s, 1e-10));
    gw::h5::File out("app_hertz_c.h5", gw::h5::File::Mode::kRead);
    CHECK(out.get_attr_double("stiffness", "prestress") == (prestress ? 1.0 : 0.0));
    const std::vector<double> s0 = out.read_double("stiffness/initial_stress");
    REQUIRE(s0.size() == 9);
    for (int k = 0; k < 9; ++k) CHECK(s0[k] == Approx(prestress && k % 4 == 0 ? -1e6 : 0.0).margin(1e-6));
    const std::vector<double> scene = out.read_double("christoffel/scene_relaxed/speed");
    CHECK_THAT(scene.at(0), WithinRel(v.p, 1e-10));
    const an::StiffnessSummary summary = an::read_stiffness_summary(out);  // the report's reader
    CHECK(summary.prestress == prestress);
    CHECK((summary.initial_stress + (prestress ? 1e6 : 0.0) * Eigen::Matrix3d::Identity()).norm() < 1e-6);
  }
  CHECK(std::abs(hz.z_prestress.s / hz.z_plain.s - 1) > 1e-4);  // the two runs differ by far more than the tolerances
  std::remove("app_hertz.h5");
  std::remove("app_hertz_c.h5");
  std::remove("app_hertz.json");
}

TEST_CASE("stiffness_from_fabric: clear errors and exit codes for bad input", "[cross_model][app]") {
  const an::Fabric fab = an::regular_layers_fabric({});
  const std::string log = "app_error.log";
  SECTION("a run file without /fabric: input error (2)") {
    {
      gw::h5::File f("app_bad.h5", gw::h5::File::Mode::kCreate);
      f.write("particles/radius", fab.radius, "m");
    }
    CHECK(run("app_bad.h5 -o app_out.h5", log) == 2);
    CHECK(slurp(log).find("no /fabric group") != std::string::npos);
  }
  SECTION("a packing with no contacts: input error (2)") {
    an::Fabric none = fab;
    none.contacts.clear();
    write_run_file("app_bad.h5", none);
    CHECK(run("app_bad.h5 -o app_out.h5", log) == 2);
    CHECK(slurp(log).find("no contacts") != std::string::npos);
  }
  SECTION("an empty volume: input error (2)") {
    write_run_file("app_bad.h5", fab);
    {
      gw::h5::File f("app_bad.h5", gw::h5::File::Mode::kAppend);
      f.write("probes/layers/z", std::vector<double>{1.0, 2.0}, "m");  // layers far above the box
      f.write("probes/layers/thickness", std::vector<double>{0.1, 0.1}, "m");
    }
    CHECK(run("app_bad.h5 -o app_out.h5 --volume layers:0..1", log) == 2);
    CHECK(slurp(log).find("empty slab") != std::string::npos);
    CHECK(run("app_bad.h5 -o app_out.h5 --volume walls", log) == 2);  // a periodic run has no walls
    CHECK(slurp(log).find("no wall contacts") != std::string::npos);
  }
  SECTION("a missing file: I/O error (3)") {
    CHECK(run("/nonexistent/run.h5 -o app_out.h5", log) == 3);
  }
  std::ifstream probe("app_out.h5");
  CHECK_FALSE(probe.good());  // no output is left behind on failure
  std::remove("app_bad.h5");
  std::remove(log.c_str());
}
