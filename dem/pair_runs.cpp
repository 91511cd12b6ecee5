#include "dem/pair_runs.h"

#include <algorithm>
#include <tuple>

namespace gw::dem {

namespace {

std::size_t popcount_sum(const std::vector<std::uint8_t>& mask) {
  std::size_t n = 0;
  for (std::uint8_t m : mask) n += static_cast<std::size_t>(__builtin_popcount(m));
  return n;
}

/// Appends the leftover pairs `rest` as groups (see PairRuns::gi): in the order (j − i, code, i), a
/// group closed when it is full or the next pair's i or j is already in it.
void group_leftovers(const NeighbourList& list, std::vector<std::uint32_t> rest, PairRuns& out) {
  const auto& pi = list.first();
  const auto& pj = list.partner();
  const auto& code = list.shift_code();
  std::sort(rest.begin(), rest.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto key = [&](std::uint32_t e) {
      return std::make_tuple(std::int64_t{pj[e]} - std::int64_t{pi[e]}, code[e], pi[e]);
    };
    return key(a) < key(b);
  });
  constexpr int kW = PairRuns::kWidth;
  int lane = kW;  // lanes used in the open group (none open)
  for (std::uint32_t e : rest) {
    const auto i = static_cast<std::int32_t>(pi[e]), j = static_cast<std::int32_t>(pj[e]);
    bool clash = false;
    for (int k = 0; k < lane && lane < kW; ++k) {
      const std::size_t at = out.gi.size() - kW + k;
      clash = clash || out.gi[at] == i || out.gj[at] == j;
    }
    if (lane == kW || clash) {
      out.gi.resize(out.gi.size() + kW, 0), out.gj.resize(out.gj.size() + kW, 0);
      out.gcode.resize(out.gcode.size() + kW, 0), out.gpairs.resize(out.gpairs.size() + kW, PairRuns::kAbsent);
      out.gmask.push_back(0), lane = 0;
    }
    const std::size_t at = out.gi.size() - kW + lane;
    out.gi[at] = i, out.gj[at] = j, out.gcode[at] = code[e], out.gpairs[at] = e;
    out.gmask.back() = static_cast<std::uint8_t>(out.gmask.back() | (1u << lane));
    ++lane;
  }
}

/// The first run of block i0 whose lane is free, or n_runs().
std::size_t free_run(const PairRuns& out, std::uint32_t i0, std::uint32_t lane) {
  auto r = static_cast<std::size_t>(std::lower_bound(out.i0.begin(), out.i0.end(), i0) - out.i0.begin());
  for (; r < out.n_runs() && out.i0[r] == i0; ++r)
    if (!((out.mask[r] >> lane) & 1)) return r;
  return out.n_runs();
}

/// Moves each pair of `rest` into a free lane of a run as a patch where it can: the lane i − i0 of a
/// run of i's block, else flipped, the lane j − j0 of a run of j's block; the others stay in `rest`.
void patch_runs(const NeighbourList& list, std::vector<std::uint32_t>& rest, PairRuns& out) {
  const auto& pi = list.first();
  const auto& pj = list.partner();
  const auto& code = list.shift_code();
  constexpr std::uint32_t kW = PairRuns::kWidth;
  std::vector<std::pair<std::size_t, PairRuns::Patch>> found;  // (run, patch)
  std::vector<std::uint32_t> kept;
  for (std::uint32_t e : rest) {
    std::uint32_t lane = pi[e] % kW;
    std::size_t r = free_run(out, pi[e] - lane, lane);
    PairRuns::Patch p{pj[e], static_cast<std::uint8_t>(lane), code[e], 0};
    if (r == out.n_runs()) {
      lane = pj[e] % kW, r = free_run(out, pj[e] - lane, lane);
      p = {pi[e], static_cast<std::uint8_t>(lane), NeighbourList::opposite(code[e]), 1};
    }
    if (r == out.n_runs()) {
      kept.push_back(e);
      continue;
    }
    out.mask[r] = static_cast<std::uint8_t>(out.mask[r] | (1u << lane));
    out.patch_mask[r] = static_cast<std::uint8_t>(out.patch_mask[r] | (1u << lane));
    out.flip_mask[r] = static_cast<std::uint8_t>(out.flip_mask[r] | (p.flip << lane));
    out.pairs[kW * r + lane] = e;
    found.emplace_back(r, p);
  }
  // In run and lane order: placed by a counting sort on the run, then each run's few by lane.
  std::vector<std::size_t> start(out.n_runs() + 1, 0);
  for (const auto& f : found) ++start[f.first + 1];
  for (std::size_t r = 0; r < out.n_runs(); ++r) start[r + 1] += start[r];
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  out.patches.assign(found.size(), PairRuns::Patch{});
  for (const auto& f : found) out.patches[next[f.first]++] = f.second;
  const auto by_lane = [](const PairRuns::Patch& x, const PairRuns::Patch& y) { return x.lane < y.lane; };
  for (std::size_t r = 0; r < out.n_runs(); ++r)
    if (start[r + 1] - start[r] > 1)
      std::sort(out.patches.begin() + static_cast<std::ptrdiff_t>(start[r]),
                out.patches.begin() + static_cast<std::ptrdiff_t>(start[r + 1]), by_lane);
  rest = std::move(kept);
}

}  // namespace

std::size_t PairRuns::n_run_pairs() const { return popcount_sum(mask); }
std::size_t PairRuns::n_leftovers() const { return popcount_sum(gmask); }

PairRuns find_translation_runs(const NeighbourList& list) {
  const auto& pi = list.first();
  const auto& pj = list.partner();
  const auto& code = list.shift_code();
  const auto& row = list.row_start();
  const std::size_t n_rows = row.empty() ? 0 : row.size() - 1;
  constexpr std::uint32_t kW = PairRuns::kWidth;
  PairRuns out;
  std::vector<std::uint32_t> rest;
  // Block by block (the rows i0 … i0 + 7 of the CSR list; a lattice has ≈ 50 pairs there), the pairs
  // sorted by (j − i, code, lane): the pairs of a run are adjacent. Sorting within a block, not the
  // whole list, keeps this linear in the pairs (a list that is rebuilt often pays it each time).
  std::vector<std::tuple<std::uint32_t, std::uint8_t, std::uint32_t, std::uint32_t>> key;  // (j − i, code, lane, pair)
  for (std::uint32_t i0 = 0; i0 < n_rows; i0 += kW) {
    key.clear();
    for (std::uint32_t i = i0; i < std::min<std::size_t>(i0 + kW, n_rows); ++i)
      for (std::uint32_t e = row[i]; e < row[i + 1]; ++e) key.emplace_back(pj[e] - pi[e], code[e], i - i0, e);
    std::sort(key.begin(), key.end());
    for (std::size_t a = 0; a < key.size();) {
      const std::uint32_t delta = std::get<0>(key[a]);
      const std::uint8_t c = std::get<1>(key[a]);
      std::size_t b = a + 1;
      while (b < key.size() && std::get<0>(key[b]) == delta && std::get<1>(key[b]) == c) ++b;
      const bool fits = i0 + kW <= n_rows && i0 + delta + kW <= n_rows;  // delta wraps for j < i
      if (fits && b - a >= static_cast<std::size_t>(PairRuns::kMinLanes)) {
        out.i0.push_back(i0), out.j0.push_back(i0 + delta), out.code.push_back(c);
        std::uint8_t mask = 0;
        const std::size_t base = out.pairs.size();
        out.pairs.resize(base + kW, PairRuns::kAbsent);
        for (std::size_t k = a; k < b; ++k) {
          const std::uint32_t lane = std::get<2>(key[k]);
          mask = static_cast<std::uint8_t>(mask | (1u << lane));
          out.pairs[base + lane] = std::get<3>(key[k]);
        }
        out.mask.push_back(mask), out.patch_mask.push_back(0), out.flip_mask.push_back(0);
      } else {
        for (std::size_t k = a; k < b; ++k) rest.push_back(std::get<3>(key[k]));
      }
      a = b;
    }
  }
  patch_runs(list, rest, out);
  group_leftovers(list, std::move(rest), out);
  return out;
}

}  // namespace gw::dem
