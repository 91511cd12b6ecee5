#pragma once
/// \file pair_springs.h
/// The tangential springs ξ of the neighbour-list pairs (frictional scenes), one Vec3 per pair in
/// list order, as everyone outside the pair kernel sees them. The vectorised kernel
/// (pair_kernel_avx512.cpp) may hold the springs of its translation runs in its own order between
/// steps (per run the 8 lanes' x, then y, then z: 3 vector loads and stores, where list order costs
/// 8 scattered loads and stores and two 8 × 4 transposes per run, ≈ 11 % of the step,
/// docs/benchmarks.md). The batched kernel (contact_forces.cpp) may likewise hold them in batch order
/// (per batch of kBatchWidth pairs the x, then y, then z: vector loads and stores instead of 3 scalar
/// copies per pair in and out). One copy at a time; list() and edit() write it back first, so no
/// reader ever sees a stale spring; edit() also drops the copy, since the caller may change the
/// list-order springs.
#include <cstdint>
#include <memory>
#include <vector>

#include "common/vec3.h"
#include "dem/pair_runs.h"

namespace gw::dem {

class PairSprings {
public:
  /// The springs in list order, up to date.
  const std::vector<Vec3>& list() const;
  /// The same for changing them (a kernel's run-order copy is written back and dropped).
  std::vector<Vec3>& edit();
  std::size_t size() const { return list_.size(); }
  bool empty() const { return list_.empty(); }

  // For the pair kernel.
  /// The runs of the list build `serial` that the run-order copy refers to (0: none yet).
  std::uint64_t runs_serial() const { return serial_; }
  const PairRuns& runs() const { return *runs_; }
  /// New runs for a new list build; requires the copy to be written back already (edit() before
  /// the list's rebuild remaps the springs), and throws std::logic_error otherwise.
  void set_runs(std::shared_ptr<const PairRuns> runs, std::uint64_t serial);
  /// The run lanes' springs in run order (24 doubles per run, lanes without a pair 0), made from the
  /// list if not held; with will_write the list-order values of those lanes become stale until the
  /// next list() or edit(). A flipped patch holds −ξ (the pair seen from j, pair_runs.h).
  double* run_order(bool will_write);
  /// The list-order array without writing back: only for pairs in no run (never in the copy).
  Vec3* outside_runs() { return list_.data(); }

  /// Pairs per block of the batch-order copy.
  static constexpr std::size_t kBatchWidth = 64;
  /// The springs in batch order: pair e at 3 kBatchWidth (e / kBatchWidth) + e % kBatchWidth for x,
  /// + kBatchWidth for y, + 2 kBatchWidth for z (the last block padded with zeros); made from the list
  /// if not held. With will_write the list-order values become stale until the next list() or edit().
  double* batch_order(bool will_write);

private:
  void write_back() const;

  enum class Held { kNone, kRuns, kBatch };
  mutable std::vector<Vec3> list_;
  std::vector<double> run_, batch_;
  std::shared_ptr<const PairRuns> runs_;
  std::uint64_t serial_ = 0;
  Held held_ = Held::kNone;     // which copy holds the springs (run_ or batch_)
  mutable bool newer_ = false;  // and whether it is newer than list_
};

}  // namespace gw::dem
