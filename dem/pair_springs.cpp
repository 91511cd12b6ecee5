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
  held_ = false;
  return list_;
}

void PairSprings::set_runs(std::shared_ptr<const PairRuns> runs, std::uint64_t serial) {
  if (newer_)
    throw std::logic_error("PairSprings::set_runs: the run-order springs were not written back before the list changed");
  runs_ = std::move(runs), serial_ = serial, held_ = false;
}

double* PairSprings::run_order(bool will_write) {
  const PairRuns& R = *runs_;
  if (!held_) {
    run_.assign(static_cast<std::size_t>(3 * kW) * R.n_runs(), 0.0);
    for (std::size_t r = 0; r < R.n_runs(); ++r)
      for (int k = 0; k < kW; ++k) {
        if (!((R.mask[r] >> k) & 1)) continue;
        const Vec3 xi = lane_sign(R, r, k) * list_[R.pairs[kW * r + k]];
        for (int d = 0; d < 3; ++d) run_[3 * kW * r + kW * d + k] = xi[d];
      }
    held_ = true;
  }
  newer_ = newer_ || will_write;
  return run_.data();
}

void PairSprings::write_back() const {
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
