#include "dem/pair_runs.h"

#include <algorithm>
#include <tuple>

namespace gw::dem {

std::size_t PairRuns::n_run_pairs() const {
  std::size_t n = 0;
  for (std::uint8_t m : mask) n += static_cast<std::size_t>(__builtin_popcount(m));
  return n;
}

PairRuns find_translation_runs(const NeighbourList& list) {
  const auto& pi = list.first();
  const auto& pj = list.partner();
  const auto& code = list.shift_code();
  const std::size_t n_rows = list.row_start().empty() ? 0 : list.row_start().size() - 1;
  constexpr std::uint32_t kW = PairRuns::kWidth;
  // (i0, j − i, code, lane, pair) sorted: the pairs of a run are adjacent.
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint8_t, std::uint32_t, std::uint32_t>> key(pj.size());
  for (std::uint32_t e = 0; e < pj.size(); ++e)
    key[e] = {pi[e] / kW * kW, pj[e] - pi[e], code[e], pi[e] % kW, e};
  std::sort(key.begin(), key.end());
  PairRuns out;
  for (std::size_t a = 0; a < key.size();) {
    const std::uint32_t i0 = std::get<0>(key[a]), delta = std::get<1>(key[a]);
    const std::uint8_t c = std::get<2>(key[a]);
    std::size_t b = a + 1;
    while (b < key.size() && std::get<0>(key[b]) == i0 && std::get<1>(key[b]) == delta && std::get<2>(key[b]) == c) ++b;
    const bool fits = i0 + kW <= n_rows && i0 + delta + kW <= n_rows;
    if (fits && b - a >= static_cast<std::size_t>(PairRuns::kMinLanes)) {
      out.i0.push_back(i0), out.j0.push_back(i0 + delta), out.code.push_back(c);
      std::uint8_t mask = 0;
      const std::size_t base = out.pairs.size();
      out.pairs.resize(base + kW, PairRuns::kAbsent);
      for (std::size_t k = a; k < b; ++k) {
        const std::uint32_t lane = std::get<3>(key[k]);
        mask = static_cast<std::uint8_t>(mask | (1u << lane));
        out.pairs[base + lane] = std::get<4>(key[k]);
      }
      out.mask.push_back(mask);
    } else {
      for (std::size_t k = a; k < b; ++k) out.leftovers.push_back(std::get<4>(key[k]));
    }
    a = b;
  }
  std::sort(out.leftovers.begin(), out.leftovers.end());
  return out;
}

}  // namespace gw::dem
