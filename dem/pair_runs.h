#pragma once
/// \file pair_runs.h
/// Translation runs of a neighbour list: up to 8 pairs (i0 + k, j0 + k), k = 0 … 7, with one image
/// shift, i0 a multiple of 8. In a lattice numbered row by row most pairs fall into such runs, and a
/// run's pairs read and write 8 consecutive particles on both sides, so a vectorised kernel loads
/// their state with contiguous vector loads instead of gathering it pair by pair; lanes without a
/// pair are masked off. A pair of no run (or of a run with fewer than kMinLanes pairs) whose lane is
/// free in a run of its i block, or of its j block seen from j, fills that lane as a patch (its own
/// j and shift). The rest are leftovers, put into groups of up to 8 with no particle twice on one
/// side, so that a kernel can gather their state and scatter-add their sums lane-parallel. The seed's
/// regular packing (10 × 10 × 60): 4614 runs, 94 % of the 36 000 pairs before the patches, 99.8 %
/// with the 2116 patches; 79 pairs in 12 groups.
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
  /// A patch: a pair of no run put into a free lane of a run (lane = i − i0); its j and image code
  /// are its own, so a kernel loads that lane's j state and shift apart. A flipped patch is the pair
  /// (j, i) of the list seen from j: in the lane j − i0, partner i, the opposite code, and the spring
  /// of the list's orientation negated (the law is symmetric under i ↔ j with l, ξ → −l, −ξ). On the
  /// seed's lattice the patches are the periodic images at the row ends: the pair of a row's first
  /// sphere with its last, seen from the last, fills the lane the last leaves free in the +x run.
  struct Patch {
    std::uint32_t j;
    std::uint8_t lane, code, flip;
  };
  std::vector<std::uint8_t> patch_mask;  ///< per run: the lanes that are patches (also set in mask)
  std::vector<std::uint8_t> flip_mask;   ///< per run: the lanes that are flipped patches
  std::vector<Patch> patches;            ///< run by run, lane by lane
  std::size_t n_runs() const { return i0.size(); }
  /// Pairs in runs (the lanes present, patches included).
  std::size_t n_run_pairs() const;

  /// Leftover groups: kWidth lanes per group of particle i, particle j, image code and list index; a
  /// missing lane has i = j = 0, code 0 and list index kAbsent. Within a group the i are distinct and
  /// so are the j (an i may equal a j of another lane).
  std::vector<std::int32_t> gi, gj, gcode;
  std::vector<std::uint32_t> gpairs;
  std::vector<std::uint8_t> gmask;  ///< lanes present
  std::size_t n_groups() const { return gmask.size(); }
  /// Pairs in leftover groups.
  std::size_t n_leftovers() const;
};

/// Groups the pairs (i, j, code) by (i rounded down to a multiple of 8, j − i, code); a group is a
/// run if it has at least kMinLanes pairs and both sides' 8 particles exist. Runs are ordered by i0.
/// Leftovers fill free lanes of runs as patches where they can; the rest are grouped in the order (j − i, code, i): consecutive pairs of one (j − i, code)
/// never share a particle on a side, and for a lattice's periodic images they come at one stride.
PairRuns find_translation_runs(const NeighbourList& list);

}  // namespace gw::dem
