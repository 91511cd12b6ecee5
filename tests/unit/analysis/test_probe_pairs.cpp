// Unit tests of the probe-pair choice shared by dem_run and wave_report (analysis/probe_pairs.h) and of
// the speed-table helpers (analysis/speed_table.h). Hand-built probe series: which walls and layers are
// paired, the signal, the window's extra path (exact arithmetic, so compared exactly), bad signal names.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/probe_pairs.h"
#include "analysis/speed_table.h"
#include "common/errors.h"

using namespace gw::analysis;

namespace {

/// 40 samples every 1 µs; walls "bottom" (moving when `moving`) at 0 and "top" at 0.1 m; layers at
/// z = 0.005 + 0.01 l, l < 10, with v_z of layer l equal to l (to tell the layers apart).
ProbeSeries series(bool moving) {
  ProbeSeries p;
  for (int i = 0; i < 40; ++i) p.time.push_back(1e-6 * i);
  p.walls.names = {"bottom", "top"};
  for (int i = 0; i < 40; ++i) {
    p.walls.sigma_n.insert(p.walls.sigma_n.end(), {100.0 + i, 100.0});
    p.walls.position.insert(p.walls.position.end(), {moving ? 1e-9 * i : 0.0, 0.1});
  }
  for (int l = 0; l < 10; ++l) {
    p.z.push_back(0.005 + 0.01 * l);
    p.thickness.push_back(0.01);
  }
  p.stress.assign(40 * 10 * 6, 0.0);
  p.displacement.assign(40 * 10 * 3, 0.0);
  p.velocity.assign(40 * 10 * 3, 0.0);
  for (int i = 0; i < 40; ++i)
    for (int l = 0; l < 10; ++l) p.velocity[(i * 10 + l) * 3 + 2] = l;
  return p;
}

}  // namespace

TEST_CASE("probe pairs: signals by name and from the perturbation", "[probes]") {
  CHECK(parse_layer_signal("sigma_xz").field == ProbeField::kStress);
  CHECK(parse_layer_signal("sigma_xz").component == 4);  // Voigt xx, yy, zz, yz, xz, xy
  CHECK(parse_layer_signal("sigma_zz").component == 2);
  CHECK(parse_layer_signal("omega_y").field == ProbeField::kAngularVelocity);
  CHECK(parse_layer_signal("v_x").component == 0);
  CHECK_THROWS_AS(parse_layer_signal("v_w"), gw::InputError);
  CHECK_THROWS_AS(parse_layer_signal("sigma_xx"), gw::InputError);
  CHECK_THROWS_WITH(parse_layer_signal("speed", "probes.signal"), Catch::Contains("probes.signal"));
  CHECK(resolve_signal("auto", false, 2) == "v_z");
  CHECK(resolve_signal("auto", true, 0) == "omega_x");
  CHECK(resolve_signal("sigma_zz", true, 0) == "sigma_zz");
  CHECK(wave_of(parse_layer_signal("v_z"), 2) == "P");
  CHECK(wave_of(parse_layer_signal("sigma_xz"), 2) == "S");
  CHECK(wave_of(parse_layer_signal("omega_x"), 2) == "rotational");
}

TEST_CASE("probe pairs: the driven wall to the other, and the layers nearest the probes", "[probes]") {
  PairSpec spec;
  spec.wall_drive = true;
  spec.positions = {0.021, 0.052};  // nearest layers 2 (0.025) and 5 (0.055)
  spec.signal = parse_layer_signal("v_z");
  spec.periodic = true;
  spec.period = 0.1;
  const std::vector<ProbePair> pairs = probe_pairs(series(true), spec);
  REQUIRE(pairs.size() == 2);
  CHECK(pairs[0].signal == "wall sigma_n (bottom -> top)");
  CHECK(pairs[0].s0[3] == 103.0);  // the driven wall's stress is the sender
  CHECK(pairs[0].extra_path == 2 * 0.1);
  CHECK(pairs[1].s0[0] == 2.0);
  CHECK(pairs[1].s1[0] == 5.0);
  CHECK(pairs[1].position0 == 0.025);
  CHECK(std::abs(pairs[1].extra_path - (0.1 - 2 * 0.03)) < 1e-15);  // the other way round the column

  spec.wall_drive = false;  // e.g. stress-controlled walls during a layer-perturbation run
  CHECK(probe_pairs(series(true), spec).size() == 1);
  // A recorded source (the perturbed layer's centre) before the sender: the other-way pulse travels
  // L − d_r to the receiver instead of d_r (source to receiver), extra = L − 2 d_r.
  ProbeSeries sourced = series(true);
  sourced.source = 0.015;  // d_r = 0.04: extra = 0.1 − 0.08
  REQUIRE(probe_pairs(sourced, spec).size() == 1);
  CHECK(std::abs(probe_pairs(sourced, spec)[0].extra_path - 0.02) < 1e-15);
  sourced.source = 0.095;  // the image below the sender: d_r = 0.06 > L/2, the other way is shorter
  CHECK(probe_pairs(sourced, spec).empty());
  sourced.source = 0.035;  // between sender and receiver: the sender is not on the way
  CHECK(probe_pairs(sourced, spec).empty());
  spec.period = 0.05;  // the other-way pulse would arrive first: no layer pair
  CHECK(probe_pairs(series(true), spec).empty());
  spec.periodic = false;  // between walls: the echo, 2 d later
  REQUIRE(probe_pairs(series(true), spec).size() == 1);
  CHECK(std::abs(probe_pairs(series(true), spec)[0].extra_path - 2 * 0.03) < 1e-15);

  ProbeSeries short_series = series(true);
  short_series.time.resize(10);
  CHECK(probe_pairs(short_series, spec).empty());  // fewer than 16 samples
  spec.signal = parse_layer_signal("omega_x");  // a continuum file has no angular velocities
  CHECK(probe_pairs(series(false), spec).empty());
}
