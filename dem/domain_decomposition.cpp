#include "dem/domain_decomposition.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gw::dem {
namespace {

/// Ghost volume per rank: the subdomain widened by the halo on each side of its cut axes, less itself
/// (faces, edges and corners of the box-shaped halo).
double ghost_volume(const RankGrid& g, const Box& box, double halo) {
  double widened = 1, own = 1;
  for (int a = 0; a < 3; ++a) {
    const double l = box.length(a) / g[a];
    widened *= l + (g[a] > 1 ? 2.0 * halo : 0.0);
    own *= l;
  }
  return widened - own;
}

bool fits(const RankGrid& g, const Box& box, double halo) {
  for (int a = 0; a < 3; ++a)
    if (g[a] > 1 && box.length(a) / g[a] < halo) return false;
  return true;
}

int cut_axes(const RankGrid& g) { return (g[0] > 1) + (g[1] > 1) + (g[2] > 1); }

}  // namespace

RankGrid choose_rank_grid(int n_ranks, const Box& box, double halo) {
  if (n_ranks < 1) throw std::invalid_argument("choose_rank_grid: the number of ranks must be >= 1");
  RankGrid best{0, 0, 0};
  double best_volume = std::numeric_limits<double>::infinity();
  for (int nx = 1; nx <= n_ranks; ++nx) {
    if (n_ranks % nx) continue;
    for (int ny = 1; ny <= n_ranks / nx; ++ny) {
      if ((n_ranks / nx) % ny) continue;
      const RankGrid g{nx, ny, n_ranks / nx / ny};
      if (!fits(g, box, halo)) continue;
      const double v = ghost_volume(g, box, halo);
      // Relative tolerance: equal volumes up to round-off tie, and fewer cut axes win.
      const bool better = v < best_volume * (1 - 1e-12) ||
                          (v <= best_volume * (1 + 1e-12) && best[0] > 0 && cut_axes(g) < cut_axes(best));
      if (best[0] == 0 || better) best = g, best_volume = v;
    }
  }
  if (best[0] == 0)
    throw std::invalid_argument("choose_rank_grid: no grid of " + std::to_string(n_ranks) +
                                " subdomains at least one halo (" + std::to_string(halo) + " m) long on every cut axis");
  return best;
}

Decomposition::Decomposition(const Box& box, const RankGrid& grid, int rank, double halo)
    : box_(box), grid_(grid), rank_(rank), halo_(halo) {
  if (grid[0] < 1 || grid[1] < 1 || grid[2] < 1) throw std::invalid_argument("Decomposition: every axis needs >= 1 rank");
  if (rank < 0 || rank >= n_ranks()) throw std::invalid_argument("Decomposition: rank outside the grid");
  if (!(halo >= 0) || !fits(grid, box, halo))
    throw std::invalid_argument("Decomposition: a subdomain is shorter than the halo on a cut axis");
}

std::array<int, 3> Decomposition::coords(int r) const {
  return {r % grid_[0], (r / grid_[0]) % grid_[1], r / (grid_[0] * grid_[1])};
}

Vec3 Decomposition::lo(int r) const {
  const std::array<int, 3> c = coords(r);
  Vec3 v;
  for (int a = 0; a < 3; ++a) v[a] = box_.lo[a] + box_.length(a) * c[a] / grid_[a];
  return v;
}

Vec3 Decomposition::hi(int r) const {
  const std::array<int, 3> c = coords(r);
  Vec3 v;
  for (int a = 0; a < 3; ++a) v[a] = c[a] + 1 == grid_[a] ? box_.hi[a] : box_.lo[a] + box_.length(a) * (c[a] + 1) / grid_[a];
  return v;
}

int Decomposition::owner(const Vec3& x) const {
  const Vec3 w = box_.wrap(x);
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const int i = static_cast<int>(std::floor((w[a] - box_.lo[a]) / box_.length(a) * grid_[a]));
    c[a] = std::clamp(i, 0, grid_[a] - 1);
    // The floor of a position on a cut plane can land one cell off by round-off: the cell's own bounds decide.
    while (c[a] > 0 && w[a] < lo(rank_at(c))[a]) --c[a];
    while (c[a] + 1 < grid_[a] && w[a] >= hi(rank_at(c))[a]) ++c[a];
  }
  return rank_at(c);
}

void Decomposition::ghost_targets(const Vec3& x, std::vector<GhostTarget>& out) const {
  const std::array<int, 3> c = coords(rank_);
  const Vec3 l = lo(rank_), h = hi(rank_);
  // Per axis the neighbouring cells the particle is within a halo of: offset −1, 0, +1 and the shift.
  struct Step {
    int cell;
    double shift;
  };
  std::array<std::vector<Step>, 3> steps;
  for (int a = 0; a < 3; ++a) {
    steps[a].push_back({c[a], 0.0});
    if (grid_[a] == 1) continue;  // not cut: its images are the rank's own (minimum image)
    for (int o : {-1, 1}) {
      if (o < 0 ? x[a] - l[a] >= halo_ : h[a] - x[a] > halo_) continue;
      int j = c[a] + o;
      double shift = 0;
      if (j < 0 || j >= grid_[a]) {
        if (!box_.periodic[a]) continue;
        // Across the periodic boundary: from the top cell to the bottom one the copy sits one box
        // length lower, and the other way round.
        shift = j < 0 ? box_.length(a) : -box_.length(a);
        j = (j + grid_[a]) % grid_[a];
      }
      steps[a].push_back({j, shift});
    }
  }
  for (const Step& sx : steps[0])
    for (const Step& sy : steps[1])
      for (const Step& sz : steps[2]) {
        const std::array<int, 3> j{sx.cell, sy.cell, sz.cell};
        if (j == c && sx.shift == 0 && sy.shift == 0 && sz.shift == 0) continue;  // the particle itself
        out.push_back({rank_at(j), Vec3{sx.shift, sy.shift, sz.shift}});
      }
}

}  // namespace gw::dem
