#include "dem/particle_order.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "dem/engine.h"

namespace gw::dem {

std::vector<std::uint32_t> strip_order(const Particles& p, const Box& box) {
  const std::size_t n = p.size();
  std::vector<std::uint32_t> order(n);
  if (n == 0) return order;
  double a_mean = 0;
  for (double a : p.radius) a_mean += a / double(n);
  const double width = kStripWidth * 2.0 * a_mean;
  long n_strips[3];
  for (int d = 1; d < 3; ++d) n_strips[d] = std::max(1L, static_cast<long>(std::floor(box.length(d) / width)));
  std::vector<std::tuple<long, double, std::uint32_t>> key(n);  // (strip, x, former index)
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3 x = box.wrap(p.position[i]);
    long q[3] = {0, 0, 0};
    for (int d = 1; d < 3; ++d)
      q[d] = std::clamp(static_cast<long>((x[d] - box.lo[d]) / box.length(d) * double(n_strips[d])), 0L, n_strips[d] - 1);
    key[i] = {q[1] + n_strips[1] * q[2], x.x, i};
  }
  std::sort(key.begin(), key.end());
  for (std::size_t k = 0; k < n; ++k) order[k] = std::get<2>(key[k]);
  return order;
}

namespace {

/// A pair spring under the new numbering: (i, j) with i < j and ξ for that orientation.
struct MovedSpring {
  std::uint32_t i, j;
  Vec3 xi;
  bool operator<(const MovedSpring& o) const { return i != o.i ? i < o.i : j < o.j; }
};

}  // namespace

void renumber(System& s, const std::vector<std::uint32_t>& order, double new_skin) {
  const std::size_t n = s.particles.size();
  if (order.size() != n) throw std::invalid_argument("renumber: the order must have one entry per sphere");
  std::vector<std::uint32_t> new_index(n, ~std::uint32_t{0});
  for (std::uint32_t k = 0; k < n; ++k) {
    if (order[k] >= n || new_index[order[k]] != ~std::uint32_t{0})
      throw std::invalid_argument("renumber: the order is not a permutation");
    new_index[order[k]] = k;
  }
  // The pair springs by their pairs' new numbers (the list's pairs are unique, so (i, j) identifies one).
  std::vector<MovedSpring> moved;
  const bool springs = !s.pair_spring.empty() && s.pair_spring.size() == s.list.n_pairs();
  if (springs) {
    const std::vector<Vec3>& xi = s.pair_spring.list();
    moved.reserve(xi.size());
    for (std::size_t e = 0; e < xi.size(); ++e) {
      const std::uint32_t i = new_index[s.list.first()[e]], j = new_index[s.list.partner()[e]];
      moved.push_back(i < j ? MovedSpring{i, j, xi[e]} : MovedSpring{j, i, -xi[e]});
    }
    std::sort(moved.begin(), moved.end());
  }
  s.particles.reorder(order);
  for (auto& w : s.wall_spring)
    if (w.size() == n) {
      std::vector<Vec3> out(n);
      for (std::size_t k = 0; k < n; ++k) out[k] = w[order[k]];
      w.swap(out);
    }
  s.pair_spring.edit().clear();  // nothing to carry by the old numbers
  if (new_skin > 0) s.list = NeighbourList(new_skin);
  rebuild_lists(s);
  if (!springs) return;
  // The new list's pairs come in (i, j) order too: one merge puts each spring back on its pair.
  std::vector<Vec3>& xi = s.pair_spring.edit();
  xi.assign(s.list.n_pairs(), Vec3{});
  std::size_t m = 0;
  for (std::size_t e = 0; e < xi.size(); ++e) {
    const MovedSpring key{s.list.first()[e], s.list.partner()[e], {}};
    while (m < moved.size() && moved[m] < key) ++m;
    if (m < moved.size() && !(key < moved[m])) xi[e] = moved[m].xi;
  }
}

}  // namespace gw::dem
