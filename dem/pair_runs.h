#pragma once
/// \file pair_runs.h
/// Translation runs of a neighbour list: up to 8 pairs (i0 + k, j0 + k), k = 0 … 7, with one image
/// shift, i0 a multiple of 8. In a lattice numbered row by row most pairs fall into such runs (the
/// seed's regular packing: 94 %, in 4614 runs of which 2459 are full), and a run's pairs read and write 8 consecutive
/// particles on both sides, so a vectorised kernel loads their state with contiguous vector loads
/// instead of gathering it pair by pair; lanes without a pair are masked off. The pairs of no run
/// (and of runs with fewer than kMinLanes pairs) are listed as leftovers.
#include <cstdint>
#include <vector>

#include "dem/neighbour_list.h"

namespace gw::dem {

/// Pairs of a list grouped into runs and leftovers (list indices).
struct PairRuns {
  static constexpr int kWidth = 8;
  /// A run of fewer pairs costs as much as a full one; below 3 the pairs are cheaper one by one.
  static constexpr int kMinLanes = 3;
  static constexpr std::uint32_t kAbsent = ~std::uint32_t{0};
  std::vector<std::uint32_t> i0, j0;     ///< first particle of each side, per run
  std::vector<std::uint8_t> code, mask;  ///< image code, lanes present (bit k: pair i0 + k)
  std::vector<std::uint32_t> pairs;      ///< kWidth list indices per run, kAbsent for a missing lane
  std::vector<std::uint32_t> leftovers;  ///< list indices of the pairs in no run, in list order
  std::size_t n_runs() const { return i0.size(); }
  /// Pairs in runs (the lanes present).
  std::size_t n_run_pairs() const;
};

/// Groups the pairs (i, j, code) by (i rounded down to a multiple of 8, j − i, code); a group is a
/// run if it has at least kMinLanes pairs and both sides' 8 particles exist. Runs are ordered by i0.
PairRuns find_translation_runs(const NeighbourList& list);

}  // namespace gw::dem
