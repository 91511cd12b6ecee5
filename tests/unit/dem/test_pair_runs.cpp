// Unit test of the translation runs of a neighbour list (dem/pair_runs.h), which the vectorised pair
// kernel relies on to load 8 consecutive particles per side: every pair of the list is either in
// exactly one run lane or a leftover, and lane k of a run is the pair (i0 + k, j0 + k) with the run's
// image code. A wrong lane would make the kernel compute the force of a different pair, so the
// structure is checked exactly (integers, no tolerance).
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "dem/pair_runs.h"
#include "dem/regular_packing.h"
#include "dem/system.h"

using namespace gw;
using namespace gw::dem;

namespace {

void check_runs(const NeighbourList& list, const PairRuns& R) {
  std::vector<int> seen(list.n_pairs(), 0);
  for (std::size_t r = 0; r < R.n_runs(); ++r) {
    REQUIRE(R.i0[r] % PairRuns::kWidth == 0);
    int lanes = 0;
    for (int k = 0; k < PairRuns::kWidth; ++k) {
      const std::uint32_t e = R.pairs[PairRuns::kWidth * r + k];
      const bool present = (R.mask[r] >> k) & 1;
      CHECK(present == (e != PairRuns::kAbsent));
      if (!present) continue;
      ++lanes, ++seen[e];
      CHECK(list.first()[e] == R.i0[r] + k);
      CHECK(list.partner()[e] == R.j0[r] + k);
      CHECK(list.shift_code()[e] == R.code[r]);
    }
    CHECK(lanes >= PairRuns::kMinLanes);
  }
  for (std::uint32_t e : R.leftovers) ++seen[e];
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
  CHECK(R.n_run_pairs() + R.leftovers.size() == list.n_pairs());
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
