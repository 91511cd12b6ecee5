/// The files beside a run file that the particle snapshots own (dem/snapshots.h): an earlier run's XDMF
/// files that the new run did not write are removed, and only those: the names snapshot_xdmf_path() gives
/// for this run file, referring to this run file.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "dem/snapshots.h"

namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

}  // namespace

TEST_CASE("stale snapshot XDMF files of the same run file are removed and no other file", "[unit][dem]") {
  const std::string d = "stale_xdmf/";
  ::mkdir(d.c_str(), 0755);
  const std::vector<double> t{0.0, 1e-6};
  write(d + "run.xdmf", gw::dem::snapshot_xdmf("run.h5", "", 2, t));                     // single run: stale
  write(d + "run_sweep_000.xdmf", gw::dem::snapshot_xdmf("run.h5", "sweep/000/", 2, t));  // written anew: kept
  write(d + "run_sweep_001.xdmf", gw::dem::snapshot_xdmf("run.h5", "sweep/001/", 2, t));  // stale
  write(d + "run_sweep_1234.xdmf", gw::dem::snapshot_xdmf("run.h5", "sweep/1234/", 2, t));  // stale
  // Not this run file's: another run file "run_sweep_002.h5"'s own XDMF, names outside the pattern, another
  // stem, and a file under the pattern that is not an XDMF of the snapshots.
  write(d + "run_sweep_002.xdmf", gw::dem::snapshot_xdmf("run_sweep_002.h5", "", 2, t));
  write(d + "run_sweep_0x1.xdmf", gw::dem::snapshot_xdmf("run.h5", "sweep/001/", 2, t));
  write(d + "run_sweep_.xdmf", gw::dem::snapshot_xdmf("run.h5", "sweep/001/", 2, t));
  write(d + "runs.xdmf", gw::dem::snapshot_xdmf("runs.h5", "", 2, t));
  write(d + "rerun.xdmf", gw::dem::snapshot_xdmf("run.h5", "", 2, t));
  write(d + "run_sweep_003.xdmf", "notes of mine, not an XDMF file\n");
  const std::vector<std::string> removed =
      gw::dem::remove_stale_snapshot_xdmf(d + "run.h5", {gw::dem::snapshot_xdmf_path(d + "run.h5", "sweep_000")});
  CHECK(removed.size() == 3);
  CHECK_FALSE(exists(d + "run.xdmf"));
  CHECK_FALSE(exists(d + "run_sweep_001.xdmf"));
  CHECK_FALSE(exists(d + "run_sweep_1234.xdmf"));
  for (const char* kept : {"run_sweep_000.xdmf", "run_sweep_002.xdmf", "run_sweep_0x1.xdmf", "run_sweep_.xdmf",
                           "runs.xdmf", "rerun.xdmf", "run_sweep_003.xdmf"}) {
    INFO(kept);
    CHECK(exists(d + kept));
  }
}

TEST_CASE("a run file whose name needs XML escaping is recognised in its XDMF files", "[unit][dem]") {
  const std::string d = "stale_xdmf_escaped/";
  ::mkdir(d.c_str(), 0755);
  write(d + "a&b.xdmf", gw::dem::snapshot_xdmf("a&b.h5", "", 1, {0.0}));
  CHECK(gw::dem::remove_stale_snapshot_xdmf(d + "a&b.h5", {}).size() == 1);
  CHECK_FALSE(exists(d + "a&b.xdmf"));
  // A run file in the working directory (no directory part): nothing of its name there, nothing removed.
  CHECK(gw::dem::remove_stale_snapshot_xdmf("no_such_run_here.h5", {}).empty());
}
