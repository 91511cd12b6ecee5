// wave_report end to end (issue 6: "the report tool on a small run produces every figure and the table;
// the test checks the files and the numbers in the table, not pixels").
//
// Two small scenes go through the tools: the seed's periodic column (4 × 4 × 60, one layer shifted along z)
// through dem_run → stiffness_from_fabric → continuum_wave → wave_report, and the seed's wall scene
// (4 × 4 × 30) through dem_run → wave_report. Checked: every figure the inputs call for is a PNG, the
// speeds table of report.json carries the numbers the other tools and the analysis compute (dem_run's own
// summary, stiffness_from_fabric's Christoffel speeds: the same code on the same files, so equal to
// round-off of the JSON text, 1e-12), index.html prints them, and bad input gets a clear error.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/h5_file.h"
#include "tool_run.h"

namespace {

const std::string kScenes = std::string(GW_SOURCE_DIR) + "/data/scenes/";
const std::string kDemRun = GW_DEM_RUN_EXE, kStiffness = GW_STIFFNESS_EXE, kContinuum = GW_CONTINUUM_WAVE_EXE,
                  kReport = GW_WAVE_REPORT_EXE;

nlohmann::json read_json(const std::string& path) {
  nlohmann::json j;
  std::ifstream(path) >> j;
  return j;
}

/// True when `path` starts with the PNG signature.
bool is_png(const std::string& path) {
  const std::string head = gw::test::slurp(path).substr(0, 8);
  return head == "\x89PNG\r\n\x1a\n";
}

/// The row of `rows` with this source, method and wave (null when absent).
nlohmann::json row(const nlohmann::json& rows, const std::string& source, const std::string& method, const std::string& wave) {
  for (const auto& r : rows)
    if (r["source"] == source && r["method"] == method && r["wave"] == wave) return r;
  return nullptr;
}

/// The speed of `method` in a dem_run summary's wave_speeds.
double dem_summary_speed(const nlohmann::json& summary, const std::string& method) {
  for (const auto& w : summary["wave_speeds"])
    if (w["method"] == method) return w["speed"].get<double>();
  return 0;
}

/// printf("%.6g"), the table's format (Python's "{:.6g}" is the same rule).
std::string six(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

TEST_CASE("wave_report: a periodic column through every tool, figures and the speeds table", "[cross_model][report]") {
  const std::string log = "report_periodic.log";
  const std::string sets = " --set packing.n_x=4 --set packing.n_y=4 --set 'perturbation.direction=\"z\"'";
  const std::string scene = kScenes + "seed_fig4_periodic.toml";
  REQUIRE(gw::test::run_tool(kDemRun + " " + scene + " -o rp.h5 -q --summary rp.json" + sets, log) == 0);
  REQUIRE(gw::test::run_tool(kStiffness + " rp.h5 -o rp.st.h5 --summary rp.st.json", log) == 0);
  REQUIRE(gw::test::run_tool(kContinuum + " " + scene + " --stiffness rp.st.h5 -o rp.c.h5 -q" + sets, log) == 0);
  REQUIRE(gw::test::run_tool(kReport + " rp.h5 --stiffness rp.st.h5 --continuum rp.c.h5 -o rp_report", log) == 0);
  for (const char* png : {"layers.png", "spectra.png", "attenuation.png", "space_time.png", "dispersion.png", "energy.png"}) {
    INFO(png);
    CHECK(is_png(std::string("rp_report/") + png));
  }
  std::ifstream walls("rp_report/walls.png");
  CHECK_FALSE(walls.good());  // a periodic column has no walls: no wall figure

  const nlohmann::json report = read_json("rp_report/report.json"), summary = read_json("rp.json"),
                       st = read_json("rp.st.json");
  const nlohmann::json& rows = report["speeds"];
  const std::string html = gw::test::slurp("rp_report/index.html");
  const auto dem_peak = row(rows, "DEM", "peak", "P");
  REQUIRE(dem_peak != nullptr);
  CHECK_THAT(dem_peak["speed"].get<double>(), Catch::Matchers::WithinRel(dem_summary_speed(summary, "peak"), 1e-12));
  CHECK(html.find(six(dem_peak["speed"].get<double>())) != std::string::npos);
  for (const char* tensor : {"affine", "relaxed"}) {
    const auto chr = row(rows, std::string("Christoffel (") + tensor + ")", "sqrt(C/rho)", "P");
    REQUIRE(chr != nullptr);
    CHECK_THAT(chr["speed"].get<double>(), Catch::Matchers::WithinRel(st["speeds"][tensor]["P"].get<double>(), 1e-12));
    CHECK(html.find(six(chr["speed"].get<double>())) != std::string::npos);
  }
  // The long-wave estimates of DEM, lattice and tensor describe one limit: the DEM fit and the lattice
  // slope agree with the relaxed Christoffel speed to the prestress stiffness the latter two neglect
  // (≤ 1e-3 here, tests/cross_model/test_dem_lattice_dispersion.cpp); the continuum, driven by the
  // broadband one-layer shift, is timed but its pulse is the lattice-free one, so only its presence is checked.
  const double v_relaxed = st["speeds"]["relaxed"]["P"].get<double>();
  const auto fit = row(rows, "DEM", "mode fit k -> 0", "P"), lattice = row(rows, "lattice", "long-wave slope", "P");
  REQUIRE(fit != nullptr);
  REQUIRE(lattice != nullptr);
  CHECK_THAT(fit["speed"].get<double>(), Catch::Matchers::WithinRel(v_relaxed, 1e-3));
  CHECK_THAT(lattice["speed"].get<double>(), Catch::Matchers::WithinRel(v_relaxed, 1e-6));
  CHECK(row(rows, "continuum", "peak", "P") != nullptr);
  CHECK(report["dispersion"]["lattice"]["bands"].size() == 6);  // 6 DOF per particle
  CHECK(report["stiffness"]["voigt"]["relaxed"].size() == 6);
  // The energy balance is the summary's (the same run file): its residual over the input to 1e-12, and
  // small, the integrator's second-order error (2.9e-3 of the input for the full scene at the seed's
  // dt, docs/hdf5_schema.md; 1e-2 leaves room for the narrower column).
  const nlohmann::json& energy = report["energy"];
  REQUIRE(energy.is_object());
  CHECK_THAT(energy["residual_relative"].get<double>(),
             Catch::Matchers::WithinRel(summary["energy_balance"]["residual_relative"].get<double>(), 1e-12));
  CHECK(energy["residual_relative"].get<double>() < 1e-2);
  CHECK(energy["series"].size() == 3);

  // Attenuation (issue 19 item 3: the undamped continuum showed 112 Np/m at 2.6 kHz when the sender was the
  // perturbed layer). Receivers downstream of it, windowed alike up to the other-way pulse: the undamped
  // continuum's |alpha| stays within 0.5 Np/m, |H| = 1 within 1 % over the 0.02 m between receivers
  // (measured 0.08 Np/m: leakage of the mesh's unresolved ringing through the 10 % tapers); the DEM follows
  // the exact layer chain (dashpots gamma_n) within 12 % from 15 to 35 kHz (measured -8 % .. +2 %: the
  // 0.13 ms windows of a 60-layer column end while the dispersed pulse's slow tail still passes; the
  // precise check is the tone burst's, tests/cross_model/test_tone_burst.cpp, 1e-3).
  // The space–time picture (issue 18 item 5): both models' maps over every layer plane (the continuum
  // samples the DEM's layer centres too), the timed field, and a front per model at its measured speed.
  const nlohmann::json& map = report["space_time"];
  REQUIRE(map["maps"].size() == 2);
  CHECK(map["maps"][0]["z"].size() == 60);
  CHECK(map["maps"][1]["z"].size() >= 60);
  CHECK(map["field"] == "v_z");
  REQUIRE(map["fronts"].size() == 2);
  CHECK_THAT(map["fronts"][0]["speed"].get<double>(),
             Catch::Matchers::WithinRel(row(rows, "DEM", "cross_correlation", "P")["speed"].get<double>(), 1e-12));
  const nlohmann::json& att = report["attenuation"];
  REQUIRE(att["models"].size() == 2);
  const nlohmann::json* chain = nullptr;
  for (const auto& r : att["references"])
    if (r["label"].get<std::string>().rfind("layer chain", 0) == 0) chain = &r;
  REQUIRE(chain != nullptr);
  const auto chain_alpha = [&](double f) {  // linear interpolation of the reference
    const auto& fr = (*chain)["frequency"];
    for (std::size_t i = 1; i < fr.size(); ++i)
      if (fr[i].get<double>() >= f) {
        const double t = (f - fr[i - 1].get<double>()) / (fr[i].get<double>() - fr[i - 1].get<double>());
        return (1 - t) * (*chain)["alpha"][i - 1].get<double>() + t * (*chain)["alpha"][i].get<double>();
      }
    return std::nan("");
  };
  int n_dem = 0;
  for (const auto& m : att["models"]) {
    REQUIRE(m["receivers"].get<int>() >= 10);
    for (std::size_t i = 0; i < m["frequency"].size(); ++i) {
      const double f = m["frequency"][i].get<double>(), a = m["alpha"][i].get<double>();
      INFO(m["model"].get<std::string>() << " f = " << f << ": alpha " << a << ", chain " << chain_alpha(f));
      if (m["model"] == "continuum") CHECK(std::abs(a) < 0.5);
      if (m["model"] == "DEM" && f >= 15e3 && f <= 35e3) {
        CHECK(std::abs(a / chain_alpha(f) - 1) < 0.12);
        ++n_dem;
      }
    }
  }
  CHECK(n_dem >= 20);

  REQUIRE(gw::test::run_tool(kReport + " --gallery .", log) == 0);
  CHECK(gw::test::slurp("index.html").find("rp_report/index.html") != std::string::npos);
  // A continuum file whose material is not a 6 x 6 tensor, or whose density is not positive: bad input (2)
  // naming the file and the dataset, not a read past the data.
  for (int k = 0; k < 2; ++k) {
    std::filesystem::copy_file("rp.c.h5", "rp_bad.c.h5", std::filesystem::copy_options::overwrite_existing);
    {
      gw::h5::File f("rp_bad.c.h5", gw::h5::File::Mode::kAppend);
      if (k == 0) f.write("continuum/C_voigt", std::vector<double>{1.0}, "Pa");
      else f.set_attr("continuum", "rho", -1.0);
      f.close();
    }
    CHECK(gw::test::run_tool(kReport + " rp.h5 --stiffness rp.st.h5 --continuum rp_bad.c.h5 -o rp_bad_report", log) == 2);
    const std::string text = gw::test::slurp(log);
    INFO(text);
    CHECK(text.find("rp_bad.c.h5") != std::string::npos);
    CHECK(text.find(k == 0 ? "continuum/C_voigt" : "continuum.rho") != std::string::npos);
  }
  std::filesystem::remove_all("rp_bad_report");
  for (const char* f : {"rp.h5", "rp.json", "rp.st.h5", "rp.st.json", "rp.c.h5", "rp_bad.c.h5", "index.html"}) std::remove(f);
  std::remove(log.c_str());
}

TEST_CASE("wave_report: a wall scene and bad input", "[cross_model][report]") {
  const std::string log = "report_walls.log";
  const std::string scene = kScenes + "seed_fig2_walls.toml";
  REQUIRE(gw::test::run_tool(kDemRun + " " + scene + " -o rw.h5 -q --summary rw.json --set packing.n_x=4 --set packing.n_y=4 "
                                 "--set packing.n_layers=30 --set time.duration=8e-4", log) == 0);
  REQUIRE(gw::test::run_tool(kReport + " rw.h5 -o rw_report --summary rw_report.json", log) == 0);
  CHECK(is_png("rw_report/walls.png"));
  const nlohmann::json summary = read_json("rw.json"), rs = read_json("rw_report.json");
  const auto peak = row(rs["speeds"], "DEM", "peak", "P");
  REQUIRE(peak != nullptr);
  CHECK_THAT(peak["speed"].get<double>(), Catch::Matchers::WithinRel(dem_summary_speed(summary, "peak"), 1e-12));

  SECTION("a missing run file: input error (2) naming it") {
    CHECK(gw::test::run_tool(kReport + " missing.h5 -o bad_report", log) == 2);
    CHECK(gw::test::slurp(log).find("missing.h5") != std::string::npos);
  }
  SECTION("a missing stiffness file: input error (2) naming the option") {
    CHECK(gw::test::run_tool(kReport + " rw.h5 --stiffness none.h5 -o bad_report", log) == 2);
    CHECK(gw::test::slurp(log).find("--stiffness") != std::string::npos);
  }
  SECTION("a file that is not a run: an error, not a crash") {
    CHECK(gw::test::run_tool(kReport + " rw_report.json -o bad_report", log) == 3);
  }
  std::ifstream bad("bad_report/report.json");
  CHECK_FALSE(bad.good());  // nothing is written on failure
  for (const char* f : {"rw.h5", "rw.json", "rw_report.json"}) std::remove(f);
  std::remove(log.c_str());
}

TEST_CASE("every tool answers --version with its name and version, exit 0", "[cross_model][report]") {
  const std::pair<std::string, std::string> tools[] = {
      {kDemRun, "dem_run "}, {kStiffness, "stiffness_from_fabric "}, {kContinuum, "continuum_wave "}, {kReport, "wave_report "}};
  for (const auto& [exe, name] : tools) {
    const std::string log = "version.log";
    CHECK(gw::test::run_tool(exe + " --version", log) == 0);
    CHECK(gw::test::slurp(log).rfind(name, 0) == 0);  // the output starts with the tool's name
  }
}

TEST_CASE("wave_report: the rotational branch's group velocity from the mode fits", "[cross_model][report]") {
  // Issue 19 item 1: the rotational wave has a cut-off and a near-zero group velocity at long waves, so
  // no time of flight (dem_run says so); what is measurable is the branch's omega(k) from the mode fits
  // and d omega / dk between neighbouring modes. Against the Bloch branch of the same contacts: the
  // lattice neglects the prestress stiffness, which shifts the branch by ~6e-4 in omega almost uniformly
  // (measured 308 848 vs 308 651 rad/s at k1) and so v_g, a difference of frequencies, much less
  // (measured 0.2 % at k h = 0.16): tolerance 2 %. The branch falls from its cut-off: v_g < 0, and at the
  // longest waves |v_g| is below a tenth of the S speed (169 m/s).
  const std::string log = "report_rotational.log";
  const std::string scene = kScenes + "seed_rotational.toml";
  REQUIRE(gw::test::run_tool(kDemRun + " " + scene + " -o rr.h5 -q --set packing.n_x=4 --set packing.n_y=4 --set time.duration=1.6e-3",
                             log) == 0);
  REQUIRE(gw::test::run_tool(kStiffness + " rr.h5 -o rr.st.h5", log) == 0);
  REQUIRE(gw::test::run_tool(kReport + " rr.h5 --stiffness rr.st.h5 -o rr_report", log) == 0);
  const nlohmann::json report = read_json("rr_report/report.json");
  const auto dem = row(report["speeds"], "DEM", "group velocity (mode fits)", "rotational");
  const auto lat = row(report["speeds"], "lattice", "group velocity (branch)", "rotational");
  REQUIRE(dem != nullptr);
  REQUIRE(lat != nullptr);
  const double v = dem["speed"].get<double>(), v_lat = lat["speed"].get<double>();
  INFO("rotational v_g: DEM " << v << ", lattice " << v_lat << " m/s (" << dem["detail"].get<std::string>() << ")");
  CHECK(v < 0);
  CHECK(std::abs(v) < 0.1 * 169.0);
  CHECK(std::abs(v / v_lat - 1) < 0.02);
  // The whole measured part of the branch.
  const nlohmann::json& rb = report["dispersion"]["rotational_branch"];
  int n = 0;
  for (std::size_t i = 0; i < rb["group_velocity_dem"].size() && i < 8; ++i) {
    if (rb["group_velocity_dem"][i].is_null()) continue;
    const double d = rb["group_velocity_dem"][i].get<double>(), l = rb["group_velocity_lattice"][i].get<double>();
    INFO("pair " << i << ": DEM " << d << ", lattice " << l);
    CHECK(std::abs(d / l - 1) < 0.02);
    ++n;
  }
  CHECK(n >= 4);
  for (const char* f : {"rr.h5", "rr.st.h5"}) std::remove(f);
  std::remove(log.c_str());
}
