// Cross-model: the speeds dem_run reports are bounded by the lattice and need an arrival
// (analysis/probe_speeds.h, analysis/group_velocity.h). Two of the seed's scenes, shortened to the
// window that matters:
// - seed_rotational (record 3.3e-4 s, past the window's end t_u = 3.26e-4 s, when the pulse running
//   the other way round the periodic column can first arrive at the largest group velocity of the
//   branches ω_x sees): the receiver's |ω_x| stays below 1 % of the sender's there, so no estimator
//   reports a speed and each says why (the full record's "speed" times the wrapped-round wave);
// - seed_fig4_periodic P (record 2.5e-4 s, past t_u = 2.3e-4 s): the 10 % threshold times the
//   precursor of the dispersed pulse at 289 m/s, above the P branch's largest group velocity, so it is
//   labelled a precursor and carries no "speed"; the peak and cross-correlation speeds (214–217 m/s)
//   are reported and lie below the bound.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

#include "tool_run.h"

namespace {

const std::string kScenes = std::string(GW_SOURCE_DIR) + "/data/scenes/";

nlohmann::json summary_of(const std::string& scene, const std::string& duration) {
  const std::string out = "reported_speeds_" + scene;
  const std::string cmd = std::string(GW_DEM_RUN_EXE) + " " + kScenes + scene + ".toml -q -o " + out + ".h5 --summary " +
                          out + ".json --set time.duration=" + duration;
  REQUIRE(gw::test::run_tool(cmd, out + ".log") == 0);
  const nlohmann::json j = nlohmann::json::parse(gw::test::slurp(out + ".json"));
  std::remove((out + ".h5").c_str());
  return j;
}

}  // namespace

TEST_CASE("dem_run reports no rotational speed without an arrival before the wrap-around", "[cross_model][speeds]") {
  const nlohmann::json j = summary_of("seed_rotational", "3.3e-4");
  REQUIRE(j["wave_speeds"].size() == 3);
  for (const auto& w : j["wave_speeds"]) {
    CHECK_FALSE(w.contains("speed"));
    CHECK(w.value("arrival", true) == false);
    CHECK(w.value("reason", std::string()).find("no arrival") != std::string::npos);
  }
}

TEST_CASE("dem_run labels the Fig. 4 threshold estimate a precursor, not a speed", "[cross_model][speeds]") {
  const nlohmann::json j = summary_of("seed_fig4_periodic", "2.5e-4");
  std::size_t n_speeds = 0;
  for (const auto& w : j["wave_speeds"]) {
    REQUIRE(w.contains("v_group_max"));
    const double v_max = w["v_group_max"].get<double>();
    if (w["method"] == "threshold") {
      CHECK(w.value("kind", std::string()) == "precursor");
      CHECK_FALSE(w.contains("speed"));
      CHECK(w["precursor_speed"].get<double>() > v_max);
    } else {
      REQUIRE(w.contains("speed"));
      CHECK(w["speed"].get<double>() < v_max);
      ++n_speeds;
    }
  }
  CHECK(n_speeds == 2);
}
