#include "dem/neighbour_list.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>

namespace gw::dem {
namespace {

/// Code of an image shift with components in {-1, 0, 1} (units of box lengths).
std::uint8_t encode(int sx, int sy, int sz) { return static_cast<std::uint8_t>((sx + 1) + 3 * (sy + 1) + 9 * (sz + 1)); }

/// Cell offsets to scan along one axis: with fewer than 3 cells a periodic stencil would visit a cell twice.
std::vector<int> stencil(int n_cells, bool periodic) {
  if (!periodic || n_cells >= 3) return {-1, 0, 1};
  if (n_cells == 2) return {0, 1};
  return {0};
}

}  // namespace

void NeighbourList::build(const std::vector<Vec3>& x, const std::vector<double>& a, const Box& box,
                          std::vector<Vec3>* history) {
  const std::size_t n = x.size();
  for (int sz = -1; sz <= 1; ++sz)
    for (int sy = -1; sy <= 1; ++sy)
      for (int sx = -1; sx <= 1; ++sx)
        shifts_[encode(sx, sy, sz)] = {sx * box.length(0), sy * box.length(1), sz * box.length(2)};

  const double a_max = n ? *std::max_element(a.begin(), a.end()) : 0.0;
  const double cell = std::max(2 * a_max + skin_, 1e-300);
  int nc[3];
  for (int d = 0; d < 3; ++d) nc[d] = std::max(1, static_cast<int>(std::floor(box.length(d) / cell)));
  const double inv_w[3] = {nc[0] / box.length(0), nc[1] / box.length(1), nc[2] / box.length(2)};

  // Counting sort of particles into cells (cell id = cx + nc0 (cy + nc1 cz)).
  std::vector<int> cell_of(n);
  std::vector<std::uint32_t> cell_start(static_cast<std::size_t>(nc[0]) * nc[1] * nc[2] + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int d = 0; d < 3; ++d) c[d] = std::clamp(static_cast<int>((x[i][d] - box.lo[d]) * inv_w[d]), 0, nc[d] - 1);
    cell_of[i] = c[0] + nc[0] * (c[1] + nc[1] * c[2]);
    ++cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  const std::vector<int> st[3] = {stencil(nc[0], box.periodic[0]), stencil(nc[1], box.periodic[1]),
                                  stencil(nc[2], box.periodic[2])};

  std::vector<std::uint32_t> new_start(n + 1, 0), new_j;
  std::vector<std::uint8_t> new_shift;
  std::vector<std::pair<std::uint32_t, std::uint8_t>> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    const int c0 = cell_of[i] % nc[0], c1 = (cell_of[i] / nc[0]) % nc[1], c2 = cell_of[i] / (nc[0] * nc[1]);
    for (int oz : st[2])
      for (int oy : st[1])
        for (int ox : st[0]) {
          int c[3] = {c0 + ox, c1 + oy, c2 + oz};
          bool skip = false;
          for (int d = 0; d < 3; ++d) {
            if (c[d] < 0 || c[d] >= nc[d]) {
              if (!box.periodic[d]) skip = true;
              c[d] = (c[d] + nc[d]) % nc[d];
            }
          }
          if (skip) continue;
          const int cid = c[0] + nc[0] * (c[1] + nc[1] * c[2]);
          for (std::uint32_t k = cell_start[cid]; k < cell_start[cid + 1]; ++k) {
            const std::uint32_t j = order[k];
            if (j <= i) continue;
            Vec3 d = x[i] - x[j];
            int s[3] = {0, 0, 0};
            for (int ax = 0; ax < 3; ++ax)
              if (box.periodic[ax]) s[ax] = -static_cast<int>(std::nearbyint(d[ax] / box.length(ax)));
            const std::uint8_t code = encode(s[0], s[1], s[2]);
            d += shifts_[code];
            const double rc = a[i] + a[j] + skin_;
            if (norm2(d) < rc * rc) row.emplace_back(j, code);
          }
        }
    std::sort(row.begin(), row.end());
    for (const auto& [j, code] : row) {
      new_j.push_back(j);
      new_shift.push_back(code);
    }
    new_start[i + 1] = static_cast<std::uint32_t>(new_j.size());
  }

  if (history) {
    // Merge old and new sorted rows: a pair keeps its history; new pairs start from zero.
    std::vector<Vec3> new_hist(new_j.size());
    if (history->size() == j_.size() && row_start_.size() == n + 1) {
      for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t p = row_start_[i];
        for (std::uint32_t q = new_start[i]; q < new_start[i + 1]; ++q) {
          while (p < row_start_[i + 1] && j_[p] < new_j[q]) ++p;
          if (p < row_start_[i + 1] && j_[p] == new_j[q]) new_hist[q] = (*history)[p];
        }
      }
    }
    history->swap(new_hist);
  }
  row_start_.swap(new_start);
  j_.swap(new_j);
  i_.resize(j_.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t e = row_start_[i]; e < row_start_[i + 1]; ++e) i_[e] = static_cast<std::uint32_t>(i);
  shift_.swap(new_shift);
  reference_ = x;
  ++n_builds_;
  static std::atomic<std::uint64_t> serial{0};
  build_serial_ = ++serial;
}

double NeighbourList::rebuild_limit2(double extra) const {
  const double limit = 0.5 * skin_ - extra;
  return limit > 0 ? limit * limit : -1.0;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const std::vector<Vec3>& x,
                                                                       const std::vector<double>& a,
                                                                       const Box& box, double cutoff_extra) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t i = 0; i < x.size(); ++i)
    for (std::uint32_t j = i + 1; j < x.size(); ++j) {
      const double rc = a[i] + a[j] + cutoff_extra;
      if (norm2(box.minimum_image(x[i] - x[j])) < rc * rc) out.emplace_back(i, j);
    }
  return out;
}

}  // namespace gw::dem
