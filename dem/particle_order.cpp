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
  std::vector<PairSpring> moved;
  const bool springs = s.has_list_springs();
  if (springs) {
    const std::vector<Vec3>& xi = s.pair_spring.list();
    moved.reserve(xi.size());
    for (std::size_t e = 0; e < xi.size(); ++e) {
      const std::uint32_t i = new_index[s.list.first()[e]], j = new_index[s.list.partner()[e]];
      moved.push_back(i < j ? PairSpring{i, j, xi[e]} : PairSpring{j, i, -xi[e]});
    }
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
  if (springs) assign_springs_by_pair(s, std::move(moved));
}

void assign_springs_by_pair(System& s, std::vector<PairSpring> springs) {
  std::sort(springs.begin(), springs.end());
  std::vector<Vec3>& xi = s.pair_spring.edit();
  xi.assign(s.list.n_pairs(), Vec3{});
  for (std::size_t e = 0; e < xi.size(); ++e) {
    const std::uint32_t i = s.list.first()[e], j = s.list.partner()[e];
    const PairSpring key{std::min(i, j), std::max(i, j), {}};
    const auto it = std::lower_bound(springs.begin(), springs.end(), key);
    if (it != springs.end() && !(key < *it)) xi[e] = i < j ? it->xi : -it->xi;
  }
}

}  // namespace gw::dem
