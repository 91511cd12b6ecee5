// Unit tests of the domain decomposition's geometry (dem/domain_decomposition.h): the grid chosen from
// the box shape, owners consistent with the subdomain bounds, and ghost targets equal to a brute-force
// search over every rank and periodic image. Exact comparisons: the geometry is a few additions and
// comparisons of box coordinates, and random positions avoid the measure-zero faces themselves.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include "dem/domain_decomposition.h"

using gw::Vec3;
using namespace gw::dem;

namespace {

Box box_of(Vec3 lo, Vec3 hi, std::array<bool, 3> periodic) {
  Box b;
  b.lo = lo, b.hi = hi, b.periodic = periodic;
  return b;
}

/// (rank, shift) of every image x + s (s from {−L, 0, L} on periodic cut axes) that lies in a rank's
/// subdomain widened by the halo on its cut axes, other than the particle itself.
std::vector<std::tuple<int, double, double, double>> brute_force(const Decomposition& d, const Box& box, const Vec3& x) {
  std::vector<std::tuple<int, double, double, double>> out;
  const auto shifts = [&](int a) {
    std::vector<double> s{0.0};
    if (d.grid()[a] > 1 && box.periodic[a]) s.push_back(box.length(a)), s.push_back(-box.length(a));
    return s;
  };
  for (int r = 0; r < d.n_ranks(); ++r)
    for (double sx : shifts(0))
      for (double sy : shifts(1))
        for (double sz : shifts(2)) {
          if (r == d.rank() && sx == 0 && sy == 0 && sz == 0) continue;
          const Vec3 y = x + Vec3{sx, sy, sz}, lo = d.lo(r), hi = d.hi(r);
          bool inside = true;
          for (int a = 0; a < 3; ++a) {
            const double h = d.grid()[a] > 1 ? d.halo() : 0.0;
            inside = inside && y[a] >= lo[a] - h && y[a] < hi[a] + h;
          }
          if (inside) out.emplace_back(r, sx, sy, sz);
        }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("the rank grid cuts a long column across its length and a cube by least ghost volume", "[unit][decomposition]") {
  // The seed's column: 4 x 4 spheres of 1 mm radius across, 0.25 m long; halo 2.2 mm (contact + skin).
  const Box column = box_of({0, 0, 0}, {8e-3, 8e-3, 0.25}, {true, true, true});
  for (int n : {1, 2, 3, 4, 8, 64}) CHECK(choose_rank_grid(n, column, 2.2e-3) == RankGrid{1, 1, n});
  const Box cube = box_of({0, 0, 0}, {1, 1, 1}, {true, true, true});
  // Ghost volumes of a unit cube with halo h = 0.01 (subdomain widened by 2h on each cut axis, less itself):
  // 64 ranks: 4 x 4 x 4 gives 0.27^3 - 0.25^3 = 4.06e-3, 2 x 4 x 8 gives 4.73e-3, 1 x 8 x 8 gives 5.40e-3;
  // 8 ranks: 1 x 2 x 4 gives 0.52 * 0.27 - 0.125 = 1.54e-2 against 2 x 2 x 2's 1.56e-2 (an uncut axis
  // exchanges nothing, so its length costs nothing).
  CHECK(choose_rank_grid(64, cube, 0.01) == RankGrid{4, 4, 4});
  RankGrid eight = choose_rank_grid(8, cube, 0.01);
  std::sort(eight.begin(), eight.end());
  CHECK(eight == RankGrid{1, 2, 4});
  // A slab too thin for one halo: the cut moves to the other axes, or the grid is refused.
  const Box slab = box_of({0, 0, 0}, {1, 1, 0.01}, {true, true, false});
  const RankGrid g = choose_rank_grid(4, slab, 0.02);
  CHECK(g[2] == 1);
  CHECK_THROWS_AS(choose_rank_grid(4, box_of({0, 0, 0}, {0.01, 0.01, 0.01}, {true, true, true}), 0.02), std::invalid_argument);
  CHECK_THROWS_AS(Decomposition(cube, {2, 2, 2}, 8, 0.01), std::invalid_argument);
}

TEST_CASE("owners match the subdomain bounds, wrapped on periodic axes", "[unit][decomposition]") {
  const Box box = box_of({-1, 0, 2}, {1, 3, 5}, {true, false, true});
  const Decomposition d(box, {2, 3, 2}, 0, 0.1);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 x{box.lo.x + u(rng) * box.length(0), box.lo.y + u(rng) * box.length(1), box.lo.z + u(rng) * box.length(2)};
    const int r = d.owner(x);
    const Vec3 w = box.wrap(x), lo = d.lo(r), hi = d.hi(r);
    for (int a : {0, 2}) CHECK((w[a] >= lo[a] && w[a] < hi[a]));
    // Along the walled axis a position outside the box belongs to the nearest subdomain.
    const double y = std::clamp(w.y, box.lo.y, std::nextafter(box.hi.y, box.lo.y));
    CHECK((y >= lo.y && y < hi.y));
  }
}

TEST_CASE("ghost targets equal a brute-force search over ranks and periodic images", "[unit][decomposition]") {
  std::mt19937_64 rng(11);
  for (const auto& [grid, periodic] : {std::pair{RankGrid{1, 1, 2}, std::array<bool, 3>{true, true, true}},
                                       std::pair{RankGrid{2, 2, 2}, std::array<bool, 3>{true, true, true}},
                                       std::pair{RankGrid{3, 1, 4}, std::array<bool, 3>{true, true, false}},
                                       std::pair{RankGrid{2, 3, 1}, std::array<bool, 3>{false, true, true}}}) {
    const Box box = box_of({0, -1, 0}, {0.3, 0.5, 0.4}, periodic);
    for (int rank = 0; rank < grid[0] * grid[1] * grid[2]; ++rank) {
      const Decomposition d(box, grid, rank, 0.04);
      const Vec3 lo = d.lo(rank), hi = d.hi(rank);
      std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y), uz(lo.z, hi.z);
      std::size_t with_ghosts = 0;
      for (int k = 0; k < 300; ++k) {
        const Vec3 x{ux(rng), uy(rng), uz(rng)};
        REQUIRE(d.owner(x) == rank);
        std::vector<GhostTarget> t;
        d.ghost_targets(x, t);
        std::vector<std::tuple<int, double, double, double>> got;
        for (const GhostTarget& g : t) got.emplace_back(g.rank, g.shift.x, g.shift.y, g.shift.z);
        std::sort(got.begin(), got.end());
        CHECK(got == brute_force(d, box, x));
        with_ghosts += !t.empty();
      }
      CHECK(with_ghosts > 0);  // the halo is a sizeable part of every subdomain here: the test saw ghosts
    }
  }
}
