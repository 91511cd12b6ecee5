// Unit tests of the neighbour search (dem/neighbour_list.h) and of the minimum-image convention
// (dem/box.h).
//
// What is checked:
//  * The cell list + Verlet list finds exactly the pair set of the O(N²) brute-force search (same
//    cutoff a_i + a_j + skin, minimum image) on random polydisperse configurations, for all 8
//    combinations of periodic/open axes, including boxes only just longer than two cells along a
//    periodic axis (2-cell stencil) and a long thin box (1 cell across on an open axis). Pair sets
//    are compared exactly; a pair whose distance lies within 1e-12 of the cutoff could be classified
//    differently by the two codes' roundings, so such configurations are rejected (never observed).
//  * Each row holds partners j > i in increasing order (the history merge across rebuilds and the
//    run search of pair_runs.h rely on it).
//  * The image shift stored with each pair gives the minimum-image separation: |x_i − x_j + shift|
//    equals |minimum_image(x_i − x_j)| to 1e-15 relative (one addition of a box length, exact up to
//    a rounding of the coordinates).
//  * Minimum image across every face, edge and corner (all 26 directions) of a fully periodic box:
//    two touching spheres straddling the boundary interact along the short vector — the force on each
//    is repulsive, along the short separation, of magnitude k δ to 1e-9 relative (δ ≈ 1e-6 m is the
//    difference of coordinates of order 1e-2 m, so it carries ~1e-18/1e-6 = 1e-12 relative round-off;
//    1e-9 leaves room) — and Box::wrap puts positions inside [lo, hi).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "dem/box.h"
#include "dem/engine.h"
#include "dem/neighbour_list.h"
#include "dem/system.h"

using namespace gw;
using namespace gw::dem;

namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

PairSet list_pairs(const NeighbourList& nl) {
  PairSet out;
  for (std::uint32_t i = 0; i + 1 < nl.row_start().size(); ++i)
    for (std::uint32_t e = nl.row_start()[i]; e < nl.row_start()[i + 1]; ++e) out.insert({i, nl.partner()[e]});
  return out;
}

/// Random positions in the box and radii in [0.5, 1] a_max.
void random_config(std::mt19937_64& rng, const Box& box, std::size_t n, double a_max, std::vector<Vec3>& x,
                   std::vector<double>& a) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  x.clear();
  a.clear();
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p;
    for (int d = 0; d < 3; ++d) p[d] = box.lo[d] + u(rng) * box.length(d);
    x.push_back(p);
    a.push_back(a_max * (0.5 + 0.5 * u(rng)));
  }
}

}  // namespace

TEST_CASE("cell list equals brute force on random configurations, periodic images on every axis",
          "[unit][dem][neighbour]") {
  std::mt19937_64 rng(20240611);
  const double a_max = 1e-3, skin = 0.2e-3;
  const double cell = 2 * a_max + skin;
  struct Shape {
    Vec3 length;
    std::size_t n;
  };
  // Generic box; 2-cell periodic stencil along x (L just above 2 cells, and above 2 cutoffs); thin in z.
  const Shape shapes[] = {{{9.3 * cell, 7.1 * cell, 8.2 * cell}, 600},
                          {{2.05 * cell, 6.3 * cell, 5.5 * cell}, 150},
                          {{5.2 * cell, 4.4 * cell, 1.2 * cell}, 100}};
  std::size_t total_pairs = 0, periodic_pairs = 0;
  for (const Shape& sh : shapes)
    for (int mask = 0; mask < 8; ++mask) {
      Box box;
      box.lo = {-0.003, 0.001, 0.0};
      box.hi = box.lo + sh.length;
      box.periodic = {(mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
      bool ok_periodic = true;  // minimum image is unique only for L > 2 × cutoff
      for (int d = 0; d < 3; ++d)
        if (box.periodic[d] && box.length(d) <= 2 * cell) ok_periodic = false;
      if (!ok_periodic) continue;
      for (int trial = 0; trial < 3; ++trial) {
        std::vector<Vec3> x;
        std::vector<double> a;
        random_config(rng, box, sh.n, a_max, x, a);
        NeighbourList nl(skin);
        nl.build(x, a, box);
        const PairSet got = list_pairs(nl);
        const auto bf = brute_force_pairs(x, a, box, skin);
        const PairSet expect(bf.begin(), bf.end());
        // No pair within round-off of the cutoff (would make the comparison ill-posed).
        for (std::uint32_t i = 0; i < x.size(); ++i)
          for (std::uint32_t j = i + 1; j < x.size(); ++j) {
            const double r = norm(box.minimum_image(x[i] - x[j])), rc = a[i] + a[j] + skin;
            REQUIRE(std::abs(r - rc) > 1e-12 * rc);
          }
        INFO("box " << sh.length.x << " x " << sh.length.y << " x " << sh.length.z << ", periodic mask " << mask);
        REQUIRE(got.size() == expect.size());
        CHECK(got == expect);
        total_pairs += got.size();
        // Rows sorted, partners above the row; shifts give the minimum image.
        for (std::uint32_t i = 0; i < x.size(); ++i)
          for (std::uint32_t e = nl.row_start()[i]; e < nl.row_start()[i + 1]; ++e) {
            const std::uint32_t j = nl.partner()[e];
            REQUIRE(j > i);
            if (e > nl.row_start()[i]) REQUIRE(nl.partner()[e - 1] < j);
            REQUIRE(nl.first()[e] == i);
            const Vec3 shift = nl.shift(nl.shift_code()[e]);
            const Vec3 via_list = x[i] - x[j] + shift;
            const Vec3 mi = box.minimum_image(x[i] - x[j]);
            REQUIRE(norm(via_list - mi) <= 1e-15 * norm(box.hi - box.lo));
            if (norm2(shift) > 0) ++periodic_pairs;
          }
      }
    }
  // The test exercised periodic images at all.
  CHECK(total_pairs > 1000);
  CHECK(periodic_pairs > 100);
}

TEST_CASE("minimum image across every face, edge and corner", "[unit][dem][neighbour][box]") {
  const double a = 1e-3, L = 12e-3, delta = 1e-6;
  int n_dirs = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        ++n_dirs;
        const Vec3 dir = (1.0 / std::sqrt(double(dx * dx + dy * dy + dz * dz))) * Vec3{double(dx), double(dy), double(dz)};
        System s;
        s.params.k_n = 1e5;
        s.density = 2000;
        s.box.lo = {0.01, -0.02, 0.005};
        s.box.hi = s.box.lo + Vec3{L, L * 1.1, L * 0.9};
        s.box.periodic = {true, true, true};
        // Particle 0 just inside the face(s) in direction `dir`, particle 1 just outside: the short
        // vector from 0 to 1 points along `dir`; particle 1 is wrapped to the opposite side.
        Vec3 corner;
        for (int d = 0; d < 3; ++d) {
          const int o = d == 0 ? dx : (d == 1 ? dy : dz);
          corner[d] = o > 0 ? s.box.hi[d] : (o < 0 ? s.box.lo[d] : 0.5 * (s.box.lo[d] + s.box.hi[d]));
        }
        const double r = 2 * a - delta;
        const Vec3 x0 = corner - (0.37 * r) * dir, x1 = corner + (0.63 * r) * dir;
        s.particles.add(x0, a, 2000);
        s.particles.add(x1, a, 2000);
        // Naive separation is ~a box length; the minimum image is the short vector.
        const Vec3 mi = s.box.minimum_image(s.box.wrap(x1) - s.box.wrap(x0));
        CHECK(norm(mi - r * dir) <= 1e-12);
        s.list = NeighbourList(0.2 * a);
        Engine engine(s, 1e-7);
        for (const Vec3& p : s.particles.position)
          for (int d = 0; d < 3; ++d) {
            CHECK(p[d] >= s.box.lo[d]);
            CHECK(p[d] < s.box.hi[d]);
          }
        INFO("direction " << dx << " " << dy << " " << dz);
        REQUIRE(s.counters.n_contacts == 1);
        const Vec3 f0 = s.particles.force[0], f1 = s.particles.force[1];
        // Repulsive along the short vector: particle 0 is pushed along −dir, particle 1 along +dir.
        CHECK(norm(f0 + (s.params.k_n * delta) * dir) <= 1e-9 * s.params.k_n * delta);
        CHECK(norm(f1 - (s.params.k_n * delta) * dir) <= 1e-9 * s.params.k_n * delta);
        // The pair's image code and its opposite (the pair seen from particle 1) negate the shift
        // exactly (both are ± box lengths).
        REQUIRE(s.list.n_pairs() == 1);
        const std::uint8_t c = s.list.shift_code()[0];
        CHECK(norm(s.list.shift(c)) >= 0.9 * L);  // an image: at least the shortest box length
        CHECK(norm(s.list.shift(NeighbourList::opposite(c)) + s.list.shift(c)) == 0.0);
      }
  CHECK(n_dirs == 26);
}

TEST_CASE("minimum image and wrap on mixed periodic/open axes", "[unit][dem][box]") {
  Box b;
  b.lo = {0, 0, 0};
  b.hi = {1, 2, 3};
  b.periodic = {true, false, true};
  const Vec3 d = b.minimum_image({0.9, 1.9, -2.8});
  CHECK(d.x == Approx(-0.1).epsilon(1e-14));
  CHECK(d.y == 1.9);  // open axis untouched
  CHECK(d.z == Approx(0.2).epsilon(1e-14));
  const Vec3 w = b.wrap({-0.25, -0.5, 7.5});
  CHECK(w.x == Approx(0.75).epsilon(1e-14));
  CHECK(w.y == -0.5);
  CHECK(w.z == Approx(1.5).epsilon(1e-14));
}
