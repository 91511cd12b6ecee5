// Unit tests of the numbering of the spheres (dem/particle_order.h).
//
// What is checked:
//  * strip_order is a permutation, and on a shuffled, jittered lattice with vacancies (disorder of
//    the kind a random packing has) it puts at least 85 % of the pairs back into translation runs
//    (pair_runs.h), against < 20 % shuffled.
//  * renumber keeps everything with its sphere. A frictional column between walls, 200 steps in
//    (tangential springs on pairs and walls, some sliding), renumbered by a random permutation: the
//    pair springs sit on the same pairs (exactly, up to the sign of a flipped pair), the wall springs
//    too, the forces and torques on each sphere equal those before to 1e-12 of the largest (the sums
//    run in another order: round-off), and 300 further steps of both systems end with the same
//    positions to 1e-12 of a radius (round-off, grown over 300 steps of a static packing).
//  * The probes of a run do not depend on the numbering: a periodic column kicked at one layer, run
//    once as built and once renumbered at random, gives the same layer stress, velocity and
//    displacement series and energies to 1e-7 of their largest value. The bound is round-off: each
//    contact force carries an error of k_n times a few ulps of r (δ = a_i + a_j − r cancels),
//    ≈ 1e-13 N, and the two numberings round differently (here they even take different kernels:
//    the lattice's runs, the shuffled list's batched one); against the wave's net forces that gives
//    velocity differences of ≈ 4e-13 m/s on the kick's 1e-4 m/s after 400 steps (observed relative
//    differences up to 7e-9). A sphere's state or spring landing on another sphere would show at
//    order one.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "common/scene.h"
#include "dem/engine.h"
#include "dem/pair_runs.h"
#include "dem/particle_order.h"
#include "dem/regular_packing.h"
#include "dem/run_driver.h"
#include "dem/scene_setup.h"
#include "dem/system.h"

using namespace gw;
using namespace gw::dem;

namespace {

std::vector<std::uint32_t> random_permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> p(n);
  std::iota(p.begin(), p.end(), 0u);
  std::mt19937_64 rng(seed);
  std::shuffle(p.begin(), p.end(), rng);
  return p;
}

double run_fraction(const System& s) {
  NeighbourList list(0.2e-3);
  list.build(s.particles.position, s.particles.radius, s.box);
  return double(find_translation_runs(list).n_run_pairs()) / double(list.n_pairs());
}

double largest(const std::vector<Vec3>& v) {
  double m = 0;
  for (const Vec3& x : v) m = std::max(m, norm(x));
  return m;
}

}  // namespace

TEST_CASE("strip order puts a disordered lattice's pairs back into translation runs", "[unit][dem]") {
  System lattice;
  RegularPackingSpec spec;  // 10 × 10 × 60, fully periodic
  spec.pressure = 62e3, spec.periodic_z = true;
  build_regular_packing(spec, 1e5, lattice);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  System s;
  s.box = lattice.box;
  for (std::size_t i = 0; i < lattice.particles.size(); ++i) {
    if (u(rng) < -0.9) continue;  // 5 % vacancies
    const Vec3 jitter{0.05e-3 * u(rng), 0.05e-3 * u(rng), 0.05e-3 * u(rng)};
    s.particles.add(s.box.wrap(lattice.particles.position[i] + jitter), lattice.particles.radius[i] * (1 + 0.05 * u(rng)), 2000);
  }
  s.particles.reorder(random_permutation(s.particles.size(), 9));
  const double shuffled = run_fraction(s);
  const std::vector<std::uint32_t> order = strip_order(s.particles, s.box);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t k = 0; k < sorted.size(); ++k) REQUIRE(sorted[k] == k);
  s.particles.reorder(order);
  const double strips = run_fraction(s);
  INFO("pairs in runs: shuffled " << shuffled << ", strip order " << strips);
  CHECK(shuffled < 0.2);
  CHECK(strips > 0.85);
}

TEST_CASE("renumbering keeps the springs and the forces with their spheres", "[unit][dem]") {
  auto make = [] {
    System s;
    s.params.k_n = 1e5, s.params.k_t = 0.2e5, s.params.gamma_n = 0.04, s.params.mu = 0.3;
    RegularPackingSpec spec;  // walls at both ends of z
    spec.n_x = 6, spec.n_y = 6, spec.n_layers = 12, spec.pressure = 62e3;
    build_regular_packing(spec, s.params.k_n, s);
    s.list = NeighbourList(0.2e-3);
    std::mt19937_64 rng(17);
    std::normal_distribution<double> g(0.0, 0.3);
    for (auto& v : s.particles.velocity) v = {g(rng), g(rng), g(rng)};
    return s;
  };
  System a = make(), b = make();
  Engine ea(a, 2e-7), eb(b, 2e-7);
  for (int k = 0; k < 200; ++k) ea.step(), eb.step();
  REQUIRE(b.counters.n_sliding > 0);
  const std::vector<std::uint32_t> order = random_permutation(b.particles.size(), 23);
  renumber(b, order);
  std::vector<std::uint32_t> new_index(order.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) new_index[order[k]] = k;
  // Pair springs: on the same pairs, odd under i <-> j.
  std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3> by_pair;
  const std::vector<Vec3>& xa = a.pair_spring.list();
  std::size_t n_loaded = 0;
  for (std::size_t e = 0; e < xa.size(); ++e) {
    by_pair[{a.list.first()[e], a.list.partner()[e]}] = xa[e];
    n_loaded += norm2(xa[e]) > 0;
  }
  REQUIRE(n_loaded > 100);
  const std::vector<Vec3>& xb = b.pair_spring.list();
  REQUIRE(xb.size() == xa.size());
  bool springs_follow = true;
  for (std::size_t e = 0; e < xb.size(); ++e) {
    const std::uint32_t i = order[b.list.first()[e]], j = order[b.list.partner()[e]];
    const auto it = by_pair.find({std::min(i, j), std::max(i, j)});
    REQUIRE(it != by_pair.end());
    const Vec3 want = i < j ? it->second : -it->second;
    springs_follow = springs_follow && want.x == xb[e].x && want.y == xb[e].y && want.z == xb[e].z;
  }
  CHECK(springs_follow);
  // Wall springs.
  REQUIRE(a.wall_spring.size() == 2);
  bool walls_follow = true;
  double wall_loaded = 0;
  for (std::size_t w = 0; w < 2; ++w)
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Vec3 &p = b.wall_spring[w][k], &q = a.wall_spring[w][order[k]];
      walls_follow = walls_follow && p.x == q.x && p.y == q.y && p.z == q.z;
      wall_loaded = std::max(wall_loaded, norm(q));
    }
  CHECK(wall_loaded > 0);
  CHECK(walls_follow);
  // Forces and torques, then the trajectory.
  evaluate_forces_readonly(a, 0.0);
  evaluate_forces_readonly(b, 0.0);
  double df = 0, dt = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    df = std::max(df, norm(b.particles.force[k] - a.particles.force[order[k]]));
    dt = std::max(dt, norm(b.particles.torque[k] - a.particles.torque[order[k]]));
  }
  CHECK(df <= 1e-12 * largest(a.particles.force));
  CHECK(dt <= 1e-12 * largest(a.particles.torque));
  for (int k = 0; k < 300; ++k) ea.step(), eb.step();
  double dx = 0;
  for (std::size_t k = 0; k < order.size(); ++k)
    dx = std::max(dx, norm(b.box.minimum_image(b.particles.position[k] - a.particles.position[order[k]])));
  CHECK(dx <= 1e-12 * 1e-3);
  CHECK(new_index[order[0]] == 0);
}

TEST_CASE("the probes of a run do not depend on the numbering of the spheres", "[unit][dem]") {
  const std::string text = R"(
[scene]
name = "order"
[material]
density = 2000.0
k_n = 1.0e5
k_t_ratio = 0.2
gamma_n = 0.04
mu = 0.5
[packing]
type = "regular"
radius = 1.0e-3
n_x = 4
n_y = 4
n_layers = 20
pressure = 62.0e3
[boundary]
z = "periodic"
[perturbation]
type = "layer_kick"
layer = 0
direction = "x"
amplitude = 1.0e-4
[output]
probe_every = 5
[time]
dt = 4.0e-7
n_steps = 400
)";
  auto run = [&](bool shuffle, RunRecord& rec) {
    Scene sc = Scene::from_string(text, "order.toml");
    System s;
    RunSettings rs;
    setup_from_scene(sc, s, rs);
    if (shuffle) renumber(s, random_permutation(s.particles.size(), 41));
    return run_simulation(s, rs, rec);
  };
  RunRecord a, b;
  REQUIRE_FALSE(run(false, a).blew_up);
  REQUIRE_FALSE(run(true, b).blew_up);
  auto close = [](const std::vector<double>& p, const std::vector<double>& q) {
    REQUIRE(p.size() == q.size());
    REQUIRE(!p.empty());
    double scale = 0, diff = 0;
    for (std::size_t k = 0; k < p.size(); ++k) scale = std::max(scale, std::abs(p[k])), diff = std::max(diff, std::abs(p[k] - q[k]));
    INFO("largest difference " << diff << ", largest value " << scale);
    return diff <= 1e-7 * scale;
  };
  CHECK(close(a.layer_stress, b.layer_stress));
  CHECK(close(a.layer_velocity, b.layer_velocity));
  CHECK(close(a.layer_displacement, b.layer_displacement));
  CHECK(close(a.kinetic, b.kinetic));
  CHECK(close(a.elastic_normal, b.elastic_normal));
  CHECK(close(a.elastic_tangential, b.elastic_tangential));
}
