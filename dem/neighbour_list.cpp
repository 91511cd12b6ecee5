#include "dem/neighbour_list.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <memory>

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

  // Counting sort of particles into cells (cell id = cx + nc0 (cy + nc1 cz)), and the particles' position
  // and radius copied in cell order, so that the candidates of a cell are read from contiguous memory.
  std::vector<int> cell_of(n);
  std::vector<std::uint32_t> cell_start(static_cast<std::size_t>(nc[0]) * nc[1] * nc[2] + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int d = 0; d < 3; ++d) c[d] = std::clamp(static_cast<int>((x[i][d] - box.lo[d]) * inv_w[d]), 0, nc[d] - 1);
    cell_of[i] = c[0] + nc[0] * (c[1] + nc[1] * c[2]);
    ++cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
  std::vector<Vec3> cell_x(n);
  std::vector<double> cell_a(n);
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = fill[cell_of[i]]++;
      order[k] = static_cast<std::uint32_t>(i), cell_x[k] = x[i], cell_a[k] = a[i];
    }
  }
  const std::vector<int> st[3] = {stencil(nc[0], box.periodic[0]), stencil(nc[1], box.periodic[1]),
                                  stencil(nc[2], box.periodic[2])};
  // The image of a neighbour cell across a periodic face is the image of every pair found in it: with
  // at least 3 cells along the axis a cell is at least one cutoff wide, so a pair within the cutoff
  // has no other image within it. With fewer cells the image is the minimum image of each pair.
  bool per_pair[3];
  for (int d = 0; d < 3; ++d) per_pair[d] = box.periodic[d] && nc[d] < 3;
  const bool any_per_pair = per_pair[0] || per_pair[1] || per_pair[2];

  // Rows are found cell by cell. The stencil of a cell is a few ranges of the cell-ordered arrays (cells
  // adjacent along x are adjacent there), each with one image shift; every particle of the cell runs
  // through them with a branch-free test (j > i and the distance decide whether the slot just written
  // is kept: the outcome is unpredictable). Each row lands in its slot of `found`, copied into CSR
  // order at the end.
  struct Range {
    std::uint32_t begin, end;
    std::uint8_t code;
  };
  std::vector<Range> ranges;
  // Slots written before they are known to be kept: a plain buffer, not zeroed as a vector would be.
  struct Slot {
    std::uint32_t j;
    std::uint8_t code;
    bool operator<(const Slot& o) const { return j != o.j ? j < o.j : code < o.code; }
  };
  std::size_t capacity = j_.size() + j_.size() / 4 + 1024, n_found = 0;
  std::unique_ptr<Slot[]> found(new Slot[capacity]);
  std::vector<std::size_t> row_at(n);
  std::vector<std::uint32_t> new_start(n + 1, 0);
  for (int cid0 = 0; cid0 < nc[0] * nc[1] * nc[2]; ++cid0) {
    if (cell_start[cid0] == cell_start[cid0 + 1]) continue;
    const int c0 = cid0 % nc[0], c1 = (cid0 / nc[0]) % nc[1], c2 = cid0 / (nc[0] * nc[1]);
    ranges.clear();
    std::size_t n_cand = 0;
    for (int oz : st[2])
      for (int oy : st[1])
        for (int ox : st[0]) {
          int c[3] = {c0 + ox, c1 + oy, c2 + oz}, sh[3] = {0, 0, 0};
          bool skip = false;
          for (int d = 0; d < 3; ++d) {
            if (c[d] < 0 || c[d] >= nc[d]) {
              if (!box.periodic[d]) skip = true;
              sh[d] = c[d] < 0 ? 1 : -1;  // j's image is x_j ∓ L: the shift added to x_i − x_j is ±L
              c[d] = (c[d] + nc[d]) % nc[d];
            }
          }
          if (skip) continue;
          const int cid = c[0] + nc[0] * (c[1] + nc[1] * c[2]);
          const Range r{cell_start[cid], cell_start[cid + 1], encode(sh[0], sh[1], sh[2])};
          n_cand += r.end - r.begin;
          if (!ranges.empty() && ranges.back().end == r.begin && ranges.back().code == r.code) ranges.back().end = r.end;
          else if (r.end > r.begin) ranges.push_back(r);
        }
    for (std::uint32_t ki = cell_start[cid0]; ki < cell_start[cid0 + 1]; ++ki) {
      const std::uint32_t i = order[ki];
      const Vec3 xi = cell_x[ki];
      const double ai = cell_a[ki];
      const std::size_t at = n_found;
      if (at + n_cand > capacity) {
        capacity = 2 * (at + n_cand);
        std::unique_ptr<Slot[]> grown(new Slot[capacity]);
        std::copy(found.get(), found.get() + at, grown.get());
        found.swap(grown);
      }
      Slot* out = found.get() + at;
      std::size_t m = 0;
      for (const Range& r : ranges) {
        const Vec3 shift = shifts_[r.code];
        for (std::uint32_t k = r.begin; k < r.end; ++k) {
          Vec3 d = xi - cell_x[k];
          std::uint8_t code = r.code;
          if (any_per_pair) {
            int sh[3] = {code % 3 - 1, (code / 3) % 3 - 1, code / 9 - 1};
            for (int ax = 0; ax < 3; ++ax)
              if (per_pair[ax]) sh[ax] = -static_cast<int>(std::nearbyint(d[ax] / box.length(ax)));
            code = encode(sh[0], sh[1], sh[2]);
            d += shifts_[code];
          } else {
            d += shift;
          }
          const double rc = ai + cell_a[k] + skin_;  // (a_i + a_j) + skin: symmetric in i and j
          out[m] = {order[k], code};
          m += static_cast<std::size_t>((order[k] > i) & (norm2(d) < rc * rc));
        }
      }
      std::sort(out, out + m);
      n_found = at + m;
      row_at[i] = at;
      new_start[i + 1] = static_cast<std::uint32_t>(m);
    }
  }
  for (std::size_t i = 0; i < n; ++i) new_start[i + 1] += new_start[i];
  std::vector<std::uint32_t> new_j(n_found);
  std::vector<std::uint8_t> new_shift(n_found);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t e = new_start[i], k = 0; e < new_start[i + 1]; ++e, ++k)
      new_j[e] = found[row_at[i] + k].j, new_shift[e] = found[row_at[i] + k].code;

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
