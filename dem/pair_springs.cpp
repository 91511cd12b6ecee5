#include "dem/pair_springs.h"

#include <stdexcept>
#include <utility>

namespace gw::dem {
namespace {

constexpr int kW = PairRuns::kWidth;

/// Lane k of run r in the copy: x at 24 r + k, y at + 8, z at + 16; sign −1 for a flipped patch.
double lane_sign(const PairRuns& R, std::size_t r, int k) { return (R.flip_mask[r] >> k) & 1 ? -1.0 : 1.0; }

}  // namespace

const std::vector<Vec3>& PairSprings::list() const {
  if (newer_) write_back();
  return list_;
}

std::vector<Vec3>& PairSprings::edit() {
  if (newer_) write_back();
  held_ = Held::kNone;
  return list_;
}

void PairSprings::set_runs(std::shared_ptr<const PairRuns> runs, std::uint64_t serial) {
  if (newer_)
    throw std::logic_error("PairSprings::set_runs: the run-order springs were not written back before the list changed");
  runs_ = std::move(runs), serial_ = serial;
  if (held_ == Held::kRuns) held_ = Held::kNone;
}

double* PairSprings::run_order(bool will_write) {
  const PairRuns& R = *runs_;
  if (held_ == Held::kBatch) {
    if (newer_) write_back();
    held_ = Held::kNone;
  }
  if (held_ != Held::kRuns) {
    run_.assign(static_cast<std::size_t>(3 * kW) * R.n_runs(), 0.0);
    for (std::size_t r = 0; r < R.n_runs(); ++r)
      for (int k = 0; k < kW; ++k) {
        if (!((R.mask[r] >> k) & 1)) continue;
        const Vec3 xi = lane_sign(R, r, k) * list_[R.pairs[kW * r + k]];
        for (int d = 0; d < 3; ++d) run_[3 * kW * r + kW * d + k] = xi[d];
      }
    held_ = Held::kRuns;
  }
  newer_ = newer_ || will_write;
  return run_.data();
}

double* PairSprings::batch_order(bool will_write) {
  constexpr std::size_t kB = kBatchWidth;
  if (held_ == Held::kRuns) {
    if (newer_) write_back();
    held_ = Held::kNone;
  }
  if (held_ != Held::kBatch) {
    batch_.assign(3 * kB * ((list_.size() + kB - 1) / kB), 0.0);
    for (std::size_t e = 0; e < list_.size(); ++e) {
      double* p = batch_.data() + 3 * kB * (e / kB) + e % kB;
      p[0] = list_[e].x, p[kB] = list_[e].y, p[2 * kB] = list_[e].z;
    }
    held_ = Held::kBatch;
  }
  newer_ = newer_ || will_write;
  return batch_.data();
}

void PairSprings::write_back() const {
  if (held_ == Held::kBatch) {
    constexpr std::size_t kB = kBatchWidth;
    for (std::size_t e = 0; e < list_.size(); ++e) {
      const double* p = batch_.data() + 3 * kB * (e / kB) + e % kB;
      list_[e] = Vec3{p[0], p[kB], p[2 * kB]};
    }
    newer_ = false;
    return;
  }
  const PairRuns& R = *runs_;
  for (std::size_t r = 0; r < R.n_runs(); ++r)
    for (int k = 0; k < kW; ++k) {
      if (!((R.mask[r] >> k) & 1)) continue;
      const double* p = run_.data() + 3 * kW * r + k;
      list_[R.pairs[kW * r + k]] = lane_sign(R, r, k) * Vec3{p[0], p[kW], p[2 * kW]};
    }
  newer_ = false;
}

}  // namespace gw::dem
