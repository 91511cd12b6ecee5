// stiffness_from_fabric end to end: the summary JSON of a walled run (default volume `walls`, the seed's
// comparison with --vp/--vs) and the exit codes for bad input (2: input error, 3: I/O error).
// The fabric is the analysis lattice builder's regular packing (touching spheres, k = 1e5 N/m, a = 1 mm,
// normal springs): c_n = √2 k/(2a) = 7.0711e7 Pa, C_zzzz/C_zzxx = 2 exactly; tolerances are round-off.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/fabric.h"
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
