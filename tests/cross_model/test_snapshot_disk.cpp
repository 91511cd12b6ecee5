// dem_run's disk check of the particle snapshots (output.snapshot_every) as the tool applies it: with the
// free space on the output's file system set by a preloaded statvfs() (free_space_shim.cpp), a single run
// whose snapshots fit runs, and a sweep of two such runs into the one output is refused before its first
// run when their sum does not fit, and runs when it does. The free space is set between one run's and two
// runs' snapshots (1.5 and 2.5 times one run's), so that a check of each run alone and a check of the sum
// give opposite answers: the exact byte count is the tool's own constant (176 B per particle and snapshot).
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>

#include "common/h5_file.h"
#include "tool_run.h"

namespace {

const std::string kDemRun = GW_DEM_RUN_EXE, kShim = GW_FREE_SPACE_SHIM;
const std::string kScene = std::string(GW_SOURCE_DIR) + "/data/scenes/seed_fig4_periodic.toml";

}  // namespace

TEST_CASE("a sweep's snapshots are checked against the free disk space as a whole", "[cross_model][snapshots]") {
  const std::string base = kDemRun + " " + kScene + " -q --set packing.n_x=3 --set packing.n_y=3 --set packing.n_layers=12 "
                           "--set time.duration=2e-5 --set probes.positions=[0.005,0.01] --set output.snapshot_every=20";
  REQUIRE(gw::test::run_tool(base + " -o xdisk.h5", "xdisk_0.log") == 0);
  double one_run = 0;
  {
    const gw::h5::File h5("xdisk.h5", gw::h5::File::Mode::kRead);
    one_run = double(h5.read_double("snapshots/time").size()) * double(h5.read_double("snapshots/radius").size()) * 176.0;
  }
  REQUIRE(one_run > 0);
  auto with_free = [&](double bytes) {
    return "env LD_PRELOAD=" + kShim + " GW_TEST_FREE_BYTES=" + std::to_string(static_cast<long long>(bytes)) + " ";
  };
  std::remove("xdisk_sweep.h5");
  CHECK(gw::test::run_tool(with_free(1.5 * one_run) + base + " -o xdisk_single.h5", "xdisk_1.log") == 0);
  CHECK(gw::test::run_tool(with_free(1.5 * one_run) + base + " --sweep material.mu=0,0.5 -o xdisk_sweep.h5",
                           "xdisk_2.log") == 2);
  const std::string refused = gw::test::slurp("xdisk_2.log");
  INFO(refused);
  CHECK(refused.find("output.snapshot_every") != std::string::npos);
  CHECK(refused.find("the sweep's 2 runs") != std::string::npos);
  CHECK_FALSE(std::ifstream("xdisk_sweep.h5").good());  // refused before the first run: no output
  CHECK(gw::test::run_tool(with_free(2.5 * one_run) + base + " --sweep material.mu=0,0.5 -o xdisk_sweep.h5",
                           "xdisk_3.log") == 0);
}
