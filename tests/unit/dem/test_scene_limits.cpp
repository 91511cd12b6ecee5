// Unit tests of the checks setup_from_scene makes before any work (dem/scene_setup.h SetupLimits):
// - sizes: a regular packing of n_x = n_y = 1e5, a random one of 1e8 spheres, probe records over
//   2^40 steps and particle snapshots of every one of 10^9 steps are refused with the memory estimate and the limit, naming the key, before anything is
//   allocated (an allocation of that size would throw std::bad_alloc or exhaust the machine);
// - blame: a radius whose sphere volume underflows (1e-120 m) or overflows (1e120 m) is the radius key's
//   fault, not material.density's or gamma_n's;
// - order: an unknown key in a random scene is reported before the preparation, which would otherwise
//   have prepared and saved the packing (packing.save) first;
// - one line: a multi-line TOML string in an error message is escaped, and the file is named.
// No numerical tolerances: each case checks which error is raised and what it names.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "common/scene.h"
#include "dem/scene_setup.h"

using namespace gw;
using namespace gw::dem;

namespace {

const char* kFile = "limits.toml";

std::string regular(const std::string& packing_extra, const std::string& radius = "1.0e-3",
                    const std::string& tail = "[time]\nduration = 1.0e-5\n") {
  return "[material]\ndensity = 2000.0\nk_n = 1.0e5\ngamma_n = 0.04\n[packing]\ntype = \"regular\"\nradius = " +
         radius + "\nn_x = 3\nn_y = 3\nn_layers = 4\n" + packing_extra + tail;
}

std::string random_scene(const std::string& n, const std::string& extra) {
  return "[material]\ndensity = 2000.0\nk_n = 1.0e5\ngamma_n = 0.04\n[packing]\ntype = \"random\"\nn_particles = " + n +
         "\nseed = 3\n" + extra + "[packing.radii]\nmin = 0.9e-3\nmax = 1.1e-3\n[packing.preparation]\npressure = 1.0e3\n"
         "[time]\nduration = 1.0e-5\n";
}

/// The InputError of setup_from_scene on `text` (fails the test when there is none).
InputError error_of(const std::string& text, const SetupLimits& limits = {}) {
  Scene sc = Scene::from_string(text, kFile);
  System s;
  RunSettings rs;
  try {
    setup_from_scene(sc, s, rs, limits);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError");
  return InputError("", "", "");
}

}  // namespace

TEST_CASE("sizes beyond the memory limit are refused before allocating, naming the key", "[unit][dem][scene]") {
  const std::string huge = "[material]\ndensity = 2000.0\nk_n = 1.0e5\n[packing]\ntype = \"regular\"\nradius = 1e-3\n"
                           "n_x = 100000\nn_y = 100000\nn_layers = 2\n[time]\nduration = 1e-5\n";
  const InputError e = error_of(huge);
  CHECK(e.key() == "packing.n_x");
  CHECK(e.file() == kFile);
  CHECK_THAT(e.what(), Catch::Contains("GB of memory") && Catch::Contains("MemTotal"));

  const InputError r = error_of(random_scene("100000000", ""));
  CHECK(r.key() == "packing.n_particles");
  CHECK_THAT(r.what(), Catch::Contains("GB of memory"));

  // 2^40 steps sampled every step: the records alone need ~10^5 GB.
  const InputError rec = error_of(regular("", "1.0e-3", "[time]\nn_steps = 1099511627776\n[output]\nprobe_every = 1\n"));
  CHECK(rec.key() == "output.probe_every");

  // The caller's limit: 36 spheres at 3 kB each do not fit in 10 kB.
  SetupLimits small;
  small.memory_bytes = 1e4;
  const InputError l = error_of(regular(""), small);
  CHECK(l.key() == "packing.n_x");
  CHECK_THAT(l.what(), Catch::Contains("the caller's limit"));
}

TEST_CASE("particle snapshots beyond memory, or a negative cadence, are refused naming output.snapshot_every",
          "[unit][dem][scene]") {
  // 36 spheres over 10^9 steps with a snapshot every step: ~6e12 B of snapshots, the records without
  // probes a few kB: only the snapshots exceed the machine's memory.
  const InputError e = error_of(regular("", "1.0e-3", "[time]\nn_steps = 1000000000\n[output]\nenergy_every = 0\n"
                                                        "snapshot_every = 1\n"));
  CHECK(e.key() == "output.snapshot_every");
  CHECK(e.file() == kFile);
  CHECK_THAT(e.what(), Catch::Contains("GB of memory") && Catch::Contains("snapshots of 36 spheres"));
  // The same scene with a snapshot every 10^6 steps (1001 snapshots, 6 MB) is accepted.
  Scene sc = Scene::from_string(regular("", "1.0e-3", "[time]\nn_steps = 1000000000\n[output]\nenergy_every = 0\n"
                                                      "snapshot_every = 1000000\n"), kFile);
  System s;
  RunSettings rs;
  setup_from_scene(sc, s, rs);
  CHECK(rs.snapshot_every == 1000000);
  const InputError neg = error_of(regular("", "1.0e-3", "[time]\nduration = 1.0e-5\n[output]\nsnapshot_every = -1\n"));
  CHECK(neg.key() == "output.snapshot_every");
  CHECK_THAT(neg.what(), Catch::Contains("outside the allowed range [0, "));
}

TEST_CASE("a radius without a finite sphere volume blames the radius key", "[unit][dem][scene]") {
  CHECK(error_of(regular("", "1.0e-120")).key() == "packing.radius");
  CHECK(error_of(regular("", "1.0e120")).key() == "packing.radius");
  const std::string list = "[material]\ndensity = 2000.0\nk_n = 1.0e5\n[packing]\ntype = \"list\"\n"
                           "box_lo = [0.0, 0.0, 0.0]\nbox_hi = [0.01, 0.01, 0.01]\n"
                           "[[packing.particles]]\nposition = [0.005, 0.005, 0.005]\nradius = 1e-120\n"
                           "[time]\nn_steps = 10\n";
  CHECK(error_of(list).key() == "packing.particles[0].radius");
}

TEST_CASE("an unknown key of a random scene is reported before the preparation", "[unit][dem][scene]") {
  const std::string saved = "scene_limits_unprepared.h5";
  std::remove(saved.c_str());
  const InputError e = error_of(random_scene("200", "save = \"" + saved + "\"\n") + "[output]\nprobe_evry = 5\n");
  CHECK(e.key() == "output.probe_evry");
  CHECK_THAT(e.what(), Catch::Contains("did you mean 'output.probe_every'"));
  CHECK_FALSE(std::ifstream(saved).good());  // nothing was prepared, so nothing was saved
}

TEST_CASE("a multi-line string is escaped in the one-line error", "[unit][dem][scene]") {
  const InputError e = error_of(regular("", "1.0e-3", "[time]\nduration = 1.0e-5\n[boundary]\nz = \"\"\"walls\nand more\"\"\"\n"));
  CHECK(e.key() == "boundary.z");
  const std::string what = e.what();
  CHECK(what.find('\n') == std::string::npos);
  CHECK_THAT(what, Catch::Contains("walls\\nand more") && Catch::StartsWith(kFile));
}
