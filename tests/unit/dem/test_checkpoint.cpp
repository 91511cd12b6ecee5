// Unit test of dem/checkpoint.h and resume_simulation (run_driver.h), in one process (so that the
// sanitizer pass of the unit tier covers the writer, the validating reader and the resumed loop): a run
// checkpointed at a step that is a multiple of neither cadence, read back into a System set up afresh
// from the scene and continued, gives the uninterrupted run's records and final state exactly (==: the
// same operations in the same order). Frictional with walls and a 2 nm skin, so that pair springs, wall
// springs, wall motion and list rebuilds are all carried across the checkpoint.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

#include "common/errors.h"
#include "common/scene.h"
#include "dem/checkpoint.h"
#include "dem/engine.h"
#include "dem/run_driver.h"
#include "dem/scene_setup.h"

using namespace gw;
using namespace gw::dem;

namespace {

const std::string kScene = std::string(GW_SOURCE_DIR) + "/data/scenes/seed_fig3_friction.toml";
const std::vector<std::string> kSets{"packing.n_x=3", "packing.n_y=3", "packing.n_layers=10", "time.duration=2.4e-5",
                                     "material.mu=0.5", "neighbour.skin=2e-9", "output.energy_every=7"};

/// The scene set up and prepared as dem_run does before a run.
void set_up(const CheckpointScene& cs, System& s, RunSettings& rs) {
  Scene sc = Scene::from_string(cs.text, cs.file, cs.overrides);
  setup_from_scene(sc, s, rs);
  Engine prepare(s, rs.dt);
}

/// Bit-for-bit equality of two vector arrays.
bool same(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i].x == b[i].x && a[i].y == b[i].y && a[i].z == b[i].z)) return false;
  return true;
}

}  // namespace

TEST_CASE("a run continued from a checkpoint equals the uninterrupted run exactly", "[unit][dem][checkpoint]") {
  const CheckpointScene cs{kScene, Scene::from_file(kScene).text(), kSets};
  System full;
  RunSettings rs;
  set_up(cs, full, rs);
  REQUIRE(rs.n_steps == 60);
  RunRecord r_full;
  const RunResult res_full = run_simulation(full, rs, r_full);
  REQUIRE(res_full.completed());
  REQUIRE(res_full.n_rebuilds > 5);

  // The same run, checkpointed after step 38 (probes every 5, energies every 7), then stopped at 40.
  const std::string ck = "unit_checkpoint_ck.h5";
  System part;
  RunSettings rs_part;
  set_up(cs, part, rs_part);
  RunRecord r_part;
  RunHooks hooks;
  hooks.checkpoint_every = 19;
  hooks.checkpoint = [&](const RunResult& res) { write_checkpoint(ck, cs, part, r_part, res, StabilityReport{1, 2, 3, 4, 5, 6}); };
  hooks.stop_requested = [&] { return part.step == 40 ? 15 : 0; };
  const RunResult res_part = run_simulation(part, rs_part, r_part, hooks);
  CHECK(res_part.stop_signal == 15);
  CHECK_FALSE(res_part.completed());
  CHECK(res_part.steps_done == 40);

  REQUIRE(read_checkpoint_scene(ck).overrides == kSets);
  System rest;
  RunSettings rs_rest;
  set_up(read_checkpoint_scene(ck), rest, rs_rest);
  RunRecord r_rest;
  RunResult so_far;
  StabilityReport st;
  read_checkpoint(ck, rest, rs_rest, r_rest, so_far, st);
  CHECK(so_far.steps_done == 38);
  CHECK(st.dt_critical == 4);
  const RunResult res_rest = resume_simulation(rest, rs_rest, r_rest, so_far, {});
  CHECK(res_rest.completed());
  CHECK(res_rest.steps_done == 60);
  CHECK(res_rest.n_rebuilds == res_full.n_rebuilds);
  CHECK(res_rest.n_contacts_min == res_full.n_contacts_min);
  CHECK(res_rest.n_sliding_max == res_full.n_sliding_max);
  CHECK(res_rest.energy_final == res_full.energy_final);
  CHECK(r_rest.energy_time == r_full.energy_time);
  CHECK(r_rest.kinetic == r_full.kinetic);
  CHECK(r_rest.elastic_tangential == r_full.elastic_tangential);
  CHECK(r_rest.wall_work == r_full.wall_work);
  CHECK(r_rest.probe_time == r_full.probe_time);
  CHECK(r_rest.wall_stress == r_full.wall_stress);
  CHECK(r_rest.wall_position == r_full.wall_position);
  CHECK(r_rest.layer_stress == r_full.layer_stress);
  CHECK(r_rest.layer_velocity == r_full.layer_velocity);
  CHECK(same(rest.particles.position, full.particles.position));
  CHECK(same(rest.particles.omega, full.particles.omega));
  CHECK(same(rest.pair_spring.list(), full.pair_spring.list()));
  REQUIRE(rest.wall_spring.size() == 2);
  for (std::size_t w = 0; w < 2; ++w) CHECK(same(rest.wall_spring[w], full.wall_spring[w]));
  CHECK(rest.time == full.time);

  // A checkpoint of another scene does not fit: the radii are compared with the scene's.
  System other;
  CheckpointScene bigger = cs;
  bigger.overrides.push_back("packing.radius=1.1e-3");
  RunSettings rs_other;
  set_up(bigger, other, rs_other);
  RunRecord r_other;
  RunResult res_other;
  CHECK_THROWS_AS(read_checkpoint(ck, other, rs_other, r_other, res_other, st), InputError);
  std::remove(ck.c_str());
}
