#include "dem/pair_runs.h"

#include <algorithm>
#include <cassert>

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
  // The order as two packed words per pair ((j − i, code) and (i, list index)); j > i in a half list.
  // Sorting them directly instead of comparing tuples through the indices: the key is unique.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> key(rest.size());
  for (std::size_t k = 0; k < rest.size(); ++k) {
    const std::uint32_t e = rest[k];
    key[k] = {(std::uint64_t{pj[e] - pi[e]} << 8) | code[e], (std::uint64_t{pi[e]} << 32) | e};
  }
  std::sort(key.begin(), key.end());
  for (std::size_t k = 0; k < rest.size(); ++k) rest[k] = static_cast<std::uint32_t>(key[k].second);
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

/// The first run of block i0 whose lane is free, or n_runs(); block_first[b] is the first run of
/// block b (runs are ordered by i0).
std::size_t free_run(const PairRuns& out, const std::vector<std::uint32_t>& block_first, std::uint32_t i0,
                     std::uint32_t lane) {
  const std::size_t b = i0 / PairRuns::kWidth;
  for (std::size_t r = block_first[b]; r < block_first[b + 1]; ++r)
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
  const std::size_t n_blocks = list.row_start().empty() ? 0 : (list.row_start().size() - 1 + kW - 1) / kW;
  std::vector<std::uint32_t> block_first(n_blocks + 1, 0);
  for (std::uint32_t i0 : out.i0) ++block_first[i0 / kW + 1];
  for (std::size_t b = 0; b < n_blocks; ++b) block_first[b + 1] += block_first[b];
  for (std::uint32_t e : rest) {
    std::uint32_t lane = pi[e] % kW;
    std::size_t r = free_run(out, block_first, pi[e] - lane, lane);
    PairRuns::Patch p{pj[e], static_cast<std::uint8_t>(lane), code[e], 0};
    if (r == out.n_runs()) {
      lane = pj[e] % kW, r = free_run(out, block_first, pj[e] - lane, lane);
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
  // (j − i, code, lane, offset of the pair in the block) packed into one word, so that the sort
  // compares integers; the offset is below 2^24 for any block of 8 rows of a list.
  std::vector<std::uint64_t> key;
  for (std::uint32_t i0 = 0; i0 < n_rows; i0 += kW) {
    key.clear();
    const std::uint32_t e0 = row[i0];
    for (std::uint32_t i = i0; i < std::min<std::size_t>(i0 + kW, n_rows); ++i)
      for (std::uint32_t e = row[i]; e < row[i + 1]; ++e) {
        assert(e - e0 < (1u << 24));
        key.push_back((std::uint64_t{pj[e] - pi[e]} << 32) | (std::uint64_t{code[e]} << 27) |
                      (std::uint64_t{i - i0} << 24) | (e - e0));
      }
    std::sort(key.begin(), key.end());
    for (std::size_t a = 0; a < key.size();) {
      const std::uint64_t group = key[a] >> 27;  // (j − i, code)
      const auto delta = static_cast<std::uint32_t>(key[a] >> 32);
      const auto c = static_cast<std::uint8_t>(group & 31);
      std::size_t b = a + 1;
      while (b < key.size() && key[b] >> 27 == group) ++b;
      const bool fits = i0 + kW <= n_rows && i0 + delta + kW <= n_rows;
      const auto lane_of = [&](std::size_t k) { return static_cast<std::uint32_t>((key[k] >> 24) & 7); };
      const auto pair_of = [&](std::size_t k) { return e0 + static_cast<std::uint32_t>(key[k] & 0xFFFFFF); };
      if (fits && b - a >= static_cast<std::size_t>(PairRuns::kMinLanes)) {
        out.i0.push_back(i0), out.j0.push_back(i0 + delta), out.code.push_back(c);
        std::uint8_t mask = 0;
        const std::size_t base = out.pairs.size();
        out.pairs.resize(base + kW, PairRuns::kAbsent);
        for (std::size_t k = a; k < b; ++k) {
          mask = static_cast<std::uint8_t>(mask | (1u << lane_of(k)));
          out.pairs[base + lane_of(k)] = pair_of(k);
        }
        out.mask.push_back(mask), out.patch_mask.push_back(0), out.flip_mask.push_back(0);
      } else {
        for (std::size_t k = a; k < b; ++k) rest.push_back(pair_of(k));
      }
      a = b;
    }
  }
  patch_runs(list, rest, out);
  group_leftovers(list, std::move(rest), out);
  return out;
}

}  // namespace gw::dem
