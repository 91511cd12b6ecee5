// Unit tests of the disk-space refusal (common/memory_limit.h): an output estimate above the free space
// is an InputError naming the scene file, the key and the output, at or below it none; the free space of
// the working directory is a positive, finite number of bytes (statvfs). No tolerances: exact comparisons.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "common/errors.h"
#include "common/memory_limit.h"

TEST_CASE("check_disk refuses an output larger than the free space, naming file, key and output", "[unit][common]") {
  CHECK_NOTHROW(gw::check_disk("s.toml", "output.snapshot_every", 1e9, 1e9, "out/run.h5", "snapshots"));
  CHECK_NOTHROW(gw::check_disk("s.toml", "output.snapshot_every", 0.0, 0.0, "out/run.h5", "snapshots"));
  try {
    gw::check_disk("s.toml", "output.snapshot_every", 3e9, 1e9, "out/run.h5", "100 snapshots");
    FAIL("no InputError");
  } catch (const gw::InputError& e) {
    CHECK(e.file() == "s.toml");
    CHECK(e.key() == "output.snapshot_every");
    CHECK_THAT(e.what(), Catch::Contains("3 GB of disk") && Catch::Contains("out/run.h5") &&
                             Catch::Contains("100 snapshots") && Catch::Contains("1 GB free"));
  }
}

TEST_CASE("available_disk_bytes of an output in the working directory is finite and positive", "[unit][common]") {
  const double here = gw::available_disk_bytes("run.h5");
  CHECK(std::isfinite(here));
  CHECK(here > 0);
  CHECK(std::isinf(gw::available_disk_bytes("/no/such/directory/run.h5")));
}
