#include "dem/random_packing.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/errors.h"

namespace gw::dem {

double PackingRng::normal() {
  for (;;) {
    const double u = uniform(-1.0, 1.0), v = uniform(-1.0, 1.0);
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);  // Marsaglia polar method
  }
}

std::uint64_t PackingRng::below(std::uint64_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);  // largest multiple of n
  for (;;) {
    const std::uint64_t x = engine_();
    if (x < limit) return x % n;
  }
}

void RadiusDistribution::validate() const {
  auto fail = [&](const std::string& sub, const std::string& what) { throw InputError(file, key + "." + sub, what); };
  switch (kind) {
    case Kind::kUniform:
      if (!(a_min > 0)) fail("min", "the smallest radius must be > 0 m");
      if (!(a_max >= a_min)) fail("max", "must be >= packing.radii.min");
      break;
    case Kind::kGaussian:
      if (!(mean > 0)) fail("mean", "the mean radius must be > 0 m");
      if (!(width >= 0)) fail("width", "the width (standard deviation) must be >= 0 m, got " + std::to_string(width));
      if (!(cutoff > 0)) fail("cutoff", "the truncation (in widths) must be > 0");
      if (!(mean - cutoff * width > 0))
        fail("width", "mean - cutoff * width = " + std::to_string(mean - cutoff * width) +
                          " m: the truncated Gaussian would produce radii <= 0; reduce width or cutoff");
      break;
    case Kind::kList:
      if (values.empty()) fail("values", "the radius list is empty: give at least one radius");
      if (fractions.size() != values.size())
        fail("fractions", "needs one number fraction per radius (" + std::to_string(values.size()) + ")");
      for (double a : values)
        if (!(a > 0)) fail("values", "radii must be > 0 m");
      double sum = 0;
      for (double f : fractions) {
        if (!(f >= 0)) fail("fractions", "fractions must be >= 0");
        sum += f;
      }
      if (!(sum > 0)) fail("fractions", "the fractions sum to zero: the distribution is empty");
      break;
  }
}

double RadiusDistribution::smallest() const {
  if (kind == Kind::kUniform) return a_min;
  if (kind == Kind::kGaussian) return mean - cutoff * width;
  return *std::min_element(values.begin(), values.end());
}

double RadiusDistribution::largest() const {
  if (kind == Kind::kUniform) return a_max;
  if (kind == Kind::kGaussian) return mean + cutoff * width;
  return *std::max_element(values.begin(), values.end());
}

namespace {

/// Exact counts round(f_k n) by the largest-remainder method, then a Fisher–Yates shuffle.
std::vector<double> list_radii(const RadiusDistribution& d, std::size_t n, PackingRng& rng) {
  const double sum = std::accumulate(d.fractions.begin(), d.fractions.end(), 0.0);
  const std::size_t m = d.values.size();
  std::vector<std::size_t> count(m);
  std::vector<std::pair<double, std::size_t>> rest(m);
  std::size_t used = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const double want = d.fractions[k] / sum * static_cast<double>(n);
    count[k] = static_cast<std::size_t>(std::floor(want));
    used += count[k];
    rest[k] = {want - std::floor(want), k};
  }
  std::stable_sort(rest.begin(), rest.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  for (std::size_t k = 0; used < n; ++k, ++used) ++count[rest[k % m].second];
  std::vector<double> a;
  for (std::size_t k = 0; k < m; ++k) a.insert(a.end(), count[k], d.values[k]);
  for (std::size_t i = a.size(); i > 1; --i) std::swap(a[i - 1], a[rng.below(i)]);
  return a;
}

}  // namespace

std::vector<double> sample_radii(const RadiusDistribution& d, std::size_t n, PackingRng& rng) {
  d.validate();
  if (d.kind == RadiusDistribution::Kind::kList) return list_radii(d, n, rng);
  std::vector<double> a(n);
  for (double& r : a) {
    if (d.kind == RadiusDistribution::Kind::kUniform) {
      r = d.a_min + (d.a_max - d.a_min) * rng.uniform();
      continue;
    }
    do r = d.mean + d.width * rng.normal();  // truncation by resampling keeps the Gaussian shape inside
    while (std::abs(r - d.mean) > d.cutoff * d.width);
  }
  return a;
}

namespace {

/// A cell grid over the box for the overlap test of RSA (linked lists: head per cell, next per sphere).
struct PlacementGrid {
  std::array<int, 3> n{};
  Vec3 cell;
  std::vector<int> head, next;
  const Box* box = nullptr;

  int index(const Vec3& x, std::array<int, 3>* c) const {
    for (int d = 0; d < 3; ++d)
      (*c)[d] = std::min(n[d] - 1, std::max(0, static_cast<int>((x[d] - box->lo[d]) / cell[d])));
    return ((*c)[2] * n[1] + (*c)[1]) * n[0] + (*c)[0];
  }
  /// True when a sphere of radius `a` at `x` overlaps a placed one.
  bool overlaps(const Vec3& x, double a, const std::vector<Vec3>& pos, const std::vector<double>& rad) const {
    std::array<int, 3> c{};
    index(x, &c);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          std::array<int, 3> q{c[0] + dx, c[1] + dy, c[2] + dz};
          bool skip = false;
          for (int d = 0; d < 3; ++d) {
            if (q[d] >= 0 && q[d] < n[d]) continue;
            if (!box->periodic[d]) skip = true;
            q[d] = (q[d] + n[d]) % n[d];
          }
          if (skip) continue;
          for (int j = head[(q[2] * n[1] + q[1]) * n[0] + q[0]]; j >= 0; j = next[j]) {
            const double sum = a + rad[j];
            if (norm2(box->minimum_image(x - pos[j])) < sum * sum) return true;
          }
        }
    return false;
  }
};

}  // namespace

void place_random(const std::vector<double>& radii, const PlacementSpec& spec, double density, PackingRng& rng,
                  System& s) {
  if (radii.empty()) throw InputError(spec.file, "packing.n_particles", "a random packing needs at least one sphere");
  if (!(spec.volume_fraction > 0 && spec.volume_fraction < 1))
    throw InputError(spec.file, spec.key, "the loose volume fraction must lie in (0, 1)");
  double v_solid = 0, a_max = 0;
  for (double a : radii) v_solid += (4.0 / 3.0) * M_PI * a * a * a, a_max = std::max(a_max, a);
  const double unit = std::cbrt(v_solid / spec.volume_fraction / (spec.aspect.x * spec.aspect.y * spec.aspect.z));
  s.box.lo = {0, 0, 0};
  s.box.hi = unit * spec.aspect;
  s.box.periodic = spec.periodic;
  PlacementGrid g;
  g.box = &s.box;
  for (int d = 0; d < 3; ++d) {
    if (!spec.periodic[d] && s.box.length(d) <= 2.0 * a_max)
      throw InputError(spec.file, spec.key, "the box is thinner than the largest sphere: too few spheres");
    g.n[d] = std::max(1, static_cast<int>(s.box.length(d) / (2.0 * a_max)));
    g.cell[d] = s.box.length(d) / g.n[d];
  }
  g.head.assign(static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2], -1);
  std::vector<std::size_t> order(radii.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return radii[x] > radii[y]; });
  std::vector<Vec3> pos;
  std::vector<double> rad;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double a = radii[order[k]];
    bool placed = false;
    for (std::size_t t = 0; t < spec.max_attempts && !placed; ++t) {
      Vec3 x;
      for (int d = 0; d < 3; ++d)
        x[d] = spec.periodic[d] ? rng.uniform(s.box.lo[d], s.box.hi[d]) : rng.uniform(s.box.lo[d] + a, s.box.hi[d] - a);
      if (g.overlaps(x, a, pos, rad)) continue;
      std::array<int, 3> c{};
      const int cell = g.index(x, &c);
      g.next.push_back(g.head[cell]);
      g.head[cell] = static_cast<int>(pos.size());
      pos.push_back(x);
      rad.push_back(a);
      placed = true;
    }
    if (!placed)
      throw InputError(spec.file, spec.key,
                       "volume fraction " + std::to_string(spec.volume_fraction) + " is not reachable by random "
                       "sequential addition: sphere " + std::to_string(k + 1) + " of " + std::to_string(radii.size()) +
                       " found no free place in " + std::to_string(spec.max_attempts) + " trials (RSA saturates near "
                       "0.38 for equal spheres); start looser (e.g. 0.3) and let the compression densify");
  }
  for (std::size_t k = 0; k < pos.size(); ++k) s.particles.add(pos[k], rad[k], density);
}

}  // namespace gw::dem
