// The tools as a hostile user or a failing machine meets them (README: exit 2 for bad input, 3 for I/O;
// outputs written atomically): file names reach child processes as arguments and never a shell, a
// failed write is an I/O error that leaves neither a corrupt output nor a temporary file behind, and a
// stopped run leaves no temporary file. Every case runs the real executables on tiny inputs.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tool_run.h"

namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(GW_SOURCE_DIR) + "/data/scenes/";
const std::string kDemRun = GW_DEM_RUN_EXE, kStiffness = GW_STIFFNESS_EXE, kContinuum = GW_CONTINUUM_WAVE_EXE,
                  kReport = GW_WAVE_REPORT_EXE;

/// A fresh empty folder for one test case (removed first if a previous run left it).
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::absolute("faults_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("wave_report: a folder name reaches the plotting script as one argument, never a shell", "[cross_model][faults]") {
  const fs::path dir = scratch("spawn");
  const std::string hostile = "g';touch PWNED;'";
  fs::create_directories(dir / hostile);
  // A stand-in for python that records its arguments, one per line.
  const fs::path fake = dir / "fake_python.sh";
  std::ofstream(fake) << "#!/bin/sh\nprintf '%s\\n' \"$@\" > \"" << (dir / "args.txt").string() << "\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  const std::string log = (dir / "log").string();
  CHECK(gw::test::run_tool("cd " + dir.string() + " && GW_PYTHON=" + fake.string() + " " + kReport + " --gallery \"" +
                               hostile + "\"", log) == 0);
  INFO(gw::test::slurp(log));
  CHECK_FALSE(fs::exists(dir / "PWNED"));
  const std::string args = gw::test::slurp((dir / "args.txt").string());
  CHECK(args.find("\ngallery\n" + hostile + "\n") != std::string::npos);
  fs::remove_all(dir);
}
