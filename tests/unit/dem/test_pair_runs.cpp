// Unit test of the translation runs of a neighbour list (dem/pair_runs.h), which the vectorised pair
// kernel relies on to load 8 consecutive particles per side: every pair of the list is either in
// exactly one run lane or a leftover, and lane k of a run is the pair (i0 + k, j0 + k) with the run's
// image code, or for a patched lane (i0 + k, j, code) of its patch. A wrong lane would make the kernel compute the force of a different pair, so the
// structure is checked exactly (integers, no tolerance).
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dem/pair_runs.h"
#include "dem/pair_springs.h"
#include "dem/regular_packing.h"
#include "dem/system.h"

using namespace gw;
using namespace gw::dem;

namespace {

void check_runs(const NeighbourList& list, const PairRuns& R) {
  std::vector<int> seen(list.n_pairs(), 0);
  std::size_t next_patch = 0;
  for (std::size_t r = 0; r < R.n_runs(); ++r) {
    REQUIRE(R.i0[r] % PairRuns::kWidth == 0);
    int lanes = 0;
    for (int k = 0; k < PairRuns::kWidth; ++k) {
      const std::uint32_t e = R.pairs[PairRuns::kWidth * r + k];
      const bool present = (R.mask[r] >> k) & 1;
      CHECK(present == (e != PairRuns::kAbsent));
      if (!present) continue;
      ++lanes, ++seen[e];
      std::uint32_t i = list.first()[e], j = list.partner()[e];
      std::uint8_t code = list.shift_code()[e];
      if ((R.patch_mask[r] >> k) & 1) {  // a patch: its own j and code, the patches in run and lane order
        REQUIRE(next_patch < R.patches.size());
        const PairRuns::Patch& p = R.patches[next_patch++];
        CHECK(p.lane == k);
        if (p.flip) std::swap(i, j), code = NeighbourList::opposite(code);  // seen from j
        CHECK(j == p.j);
        CHECK(code == p.code);
      } else {
        CHECK(j == R.j0[r] + k);
        CHECK(code == R.code[r]);
      }
      CHECK(i == R.i0[r] + k);
    }
    CHECK(lanes >= PairRuns::kMinLanes);
  }
  CHECK(next_patch == R.patches.size());
  // Leftover groups: lane k names its pair's particles and code, and no particle is twice on a side
  // (two lanes scatter-adding into one sum would lose one of them).
  for (std::size_t g = 0; g < R.n_groups(); ++g) {
    REQUIRE(R.gmask[g] != 0);
    for (int k = 0; k < PairRuns::kWidth; ++k) {
      const std::size_t at = PairRuns::kWidth * g + k;
      const std::uint32_t e = R.gpairs[at];
      const bool present = (R.gmask[g] >> k) & 1;
      CHECK(present == (e != PairRuns::kAbsent));
      if (!present) continue;
      ++seen[e];
      CHECK(list.first()[e] == static_cast<std::uint32_t>(R.gi[at]));
      CHECK(list.partner()[e] == static_cast<std::uint32_t>(R.gj[at]));
      CHECK(list.shift_code()[e] == R.gcode[at]);
      for (int m = 0; m < k; ++m) {
        if (!((R.gmask[g] >> m) & 1)) continue;
        CHECK(R.gi[PairRuns::kWidth * g + m] != R.gi[at]);
        CHECK(R.gj[PairRuns::kWidth * g + m] != R.gj[at]);
      }
    }
  }
  for (int n : seen) REQUIRE(n == 1);  // every pair exactly once
}

}  // namespace

TEST_CASE("translation runs cover the seed's lattice and account for every pair once", "[unit][dem]") {
  System s;
  RegularPackingSpec spec;  // 10 × 10 × 60, fully periodic, at 62 kPa
  spec.pressure = 62e3, spec.periodic_z = true;
  build_regular_packing(spec, 1e5, s);
  NeighbourList list(0.2e-3);
  list.build(s.particles.position, s.particles.radius, s.box);
  const PairRuns R = find_translation_runs(list);
  check_runs(list, R);
  // 12 neighbours per sphere, 6 per sphere in the half list. Rows of 10 do not divide into runs of
  // 8 and the periodic images of a row's ends come one per row: 33 805 of the 36 000 pairs lie in
  // runs (94 %), which is what makes the kernel pay off here.
  CHECK(list.n_pairs() == 36000);
  CHECK(R.n_run_pairs() > 0.9 * list.n_pairs());
  CHECK(R.n_run_pairs() + R.n_leftovers() == list.n_pairs());
  // The row ends' images fill the lanes their rows leave free in the runs: nearly all pairs are
  // in runs then, and the few left over fill their groups.
  CHECK(R.patches.size() > 1500);
  CHECK(R.n_leftovers() < 0.01 * list.n_pairs());
}

TEST_CASE("translation runs of a random packing are consistent too", "[unit][dem]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  System s;
  s.box.hi = {0.02, 0.02, 0.02};
  s.box.periodic = {true, true, true};
  for (int k = 0; k < 800; ++k)
    s.particles.add({0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng)}, 0.9e-3 + 0.2e-3 * u(rng), 2000);
  NeighbourList list(0.2e-3);
  list.build(s.particles.position, s.particles.radius, s.box);
  REQUIRE(list.n_pairs() > 1000);
  check_runs(list, find_translation_runs(list));
}

TEST_CASE("springs held in run order are written back before anyone reads or changes them",
          "[unit][dem]") {
  // The pair kernel keeps the run lanes' springs in its own order between steps (pair_springs.h);
  // every list-order reader must see them, with the sign of a flipped patch undone. Exact values
  // (no arithmetic but negation), so any lane mix-up shows.
  System s;
  RegularPackingSpec spec;  // rows of 10: runs straddle rows, patches and flipped patches occur
  spec.n_x = 10, spec.n_y = 9, spec.n_layers = 8, spec.pressure = 62e3, spec.periodic_z = true;
  build_regular_packing(spec, 1e5, s);
  NeighbourList list(0.2e-3);
  list.build(s.particles.position, s.particles.radius, s.box);
  auto runs = std::make_shared<const PairRuns>(find_translation_runs(list));
  REQUIRE(std::count(runs->flip_mask.begin(), runs->flip_mask.end(), 0) < static_cast<long>(runs->n_runs()));
  PairSprings sp;
  auto xi_of = [](std::size_t e) { return Vec3{1e-9 * double(e), 2e-9 * double(e), -3e-9 * double(e)}; };
  sp.edit().resize(list.n_pairs());
  for (std::size_t e = 0; e < list.n_pairs(); ++e) sp.edit()[e] = xi_of(e);
  sp.set_runs(runs, list.build_serial());
  double* p = sp.run_order(true);
  for (std::size_t r = 0; r < runs->n_runs(); ++r)
    for (int k = 0; k < PairRuns::kWidth; ++k) {
      double* lane = p + 24 * r + k;
      if (!((runs->mask[r] >> k) & 1)) {
        CHECK(lane[0] == 0.0);
        continue;
      }
      const double sign = (runs->flip_mask[r] >> k) & 1 ? -1.0 : 1.0;
      const Vec3 xi = xi_of(runs->pairs[PairRuns::kWidth * r + k]);
      CHECK(lane[0] == sign * xi.x);
      CHECK(lane[8] == sign * xi.y);
      CHECK(lane[16] == sign * xi.z);
      lane[0] += 1.0, lane[8] += 2.0, lane[16] += 3.0;  // a kernel's new springs, in lane orientation
    }
  // New runs while the copy is newer than the list would lose it.
  CHECK_THROWS_AS(sp.set_runs(runs, list.build_serial()), std::logic_error);
  const std::vector<Vec3>& out = sp.list();  // written back
  std::vector<int> in_run(list.n_pairs(), 0);
  for (std::size_t r = 0; r < runs->n_runs(); ++r)
    for (int k = 0; k < PairRuns::kWidth; ++k)
      if ((runs->mask[r] >> k) & 1) {
        const std::uint32_t e = runs->pairs[PairRuns::kWidth * r + k];
        const double sign = (runs->flip_mask[r] >> k) & 1 ? -1.0 : 1.0;
        in_run[e] = 1;
        CHECK(out[e].x == sign * (sign * xi_of(e).x + 1.0));
        CHECK(out[e].y == sign * (sign * xi_of(e).y + 2.0));
        CHECK(out[e].z == sign * (sign * xi_of(e).z + 3.0));
      }
  for (std::size_t e = 0; e < list.n_pairs(); ++e)
    if (!in_run[e]) CHECK(out[e].x == xi_of(e).x);  // pairs in no run: untouched
  // An edit drops the copy: the next run-order view is made from the edited list.
  REQUIRE((runs->mask[0] & 1) != 0);
  sp.edit()[runs->pairs[0]] = Vec3{7.0, 8.0, 9.0};
  CHECK(sp.run_order(false)[0] == ((runs->flip_mask[0] & 1) ? -7.0 : 7.0));
  sp.set_runs(runs, list.build_serial());  // nothing newer: allowed
}
