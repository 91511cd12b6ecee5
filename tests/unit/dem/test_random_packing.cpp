// Unit tests of the random packing's first stage (dem/random_packing.h), its scene keys and its file.
//
// What is checked: the generator and the radius sampling are bit-reproducible for a seed and differ
// between seeds; sampled radii respect their distribution (bounds exactly; means within 4 standard
// errors, a 6e-5 chance of a false alarm); list fractions are met exactly (largest remainder); the RSA
// placement has no overlap (brute-force pair search) and exactly the requested volume fraction (the box
// is sized from it, so only rounding enters: 1e-12); rattlers are found iteratively; the packing file
// round-trips bit for bit; and every bad input of the issue is an InputError naming file and key.
// packing.reuse: the first run prepares and writes the packing, a second run of the same inputs
// (another perturbation) reads it, and both start from exactly the state of a run without the key
// (positions, radii, box, walls, bit for bit; periodic and between walls), so their results are those
// of preparing each time; other inputs (another seed) prepare again and rewrite the file; a file that
// is not a packing, or packing.save beside packing.reuse, is an InputError naming the key.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <string>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/scene.h"
#include "dem/engine.h"
#include "dem/packing_file.h"
#include "dem/random_packing.h"
#include "dem/scene_setup.h"

using namespace gw;
using namespace gw::dem;

namespace {

std::vector<double> uniform_radii(std::uint64_t seed, std::size_t n) {
  RadiusDistribution d;
  d.a_min = 0.8e-3;
  d.a_max = 1.2e-3;
  PackingRng rng(seed);
  return sample_radii(d, n, rng);
}

System placed(std::uint64_t seed, std::size_t n, double phi) {
  System s;
  PackingRng rng(seed);
  PlacementSpec spec;
  spec.volume_fraction = phi;
  place_random(uniform_radii(seed, n), spec, 2000, rng, s);
  return s;
}

const char* kFile = "random_scene.toml";

std::string scene(const std::string& radii, const std::string& extra = "") {
  return "[material]\ndensity = 2000.0\nk_n = 1.0e5\ngamma_n = 0.04\n[packing]\ntype = \"random\"\nn_particles = 60\n" +
         extra + "[packing.radii]\n" + radii + "[packing.preparation]\npressure = 6.2e4\n[time]\nn_steps = 0\n";
}

void expect_error(const std::string& text, const std::string& key, const std::string& what) {
  Scene sc = Scene::from_string(text, kFile);
  System s;
  RunSettings rs;
  try {
    setup_from_scene(sc, s, rs);
    FAIL("no InputError for " << key);
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.file() == kFile);
    CHECK(e.key() == key);
    CHECK(std::string(e.what()).find(what) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("mt19937_64 is the standard sequence and uniform() maps its top 53 bits", "[random_packing]") {
  std::mt19937_64 ref(5489u);
  for (int k = 0; k < 9999; ++k) ref();
  CHECK(ref() == 9981545732273789042ULL);  // [rand.predef]: the standard fixes this value
  PackingRng a(3), b(3);
  std::mt19937_64 raw(3);
  for (int k = 0; k < 100; ++k) {
    const double u = a.uniform();
    CHECK(u == static_cast<double>(raw() >> 11) * 0x1.0p-53);
    CHECK(u == b.uniform());
    CHECK((u >= 0.0 && u < 1.0));
  }
}

TEST_CASE("uniform radii: same seed identical, other seed different, bounds and mean", "[random_packing]") {
  const auto a = uniform_radii(11, 4000), b = uniform_radii(11, 4000), c = uniform_radii(12, 4000);
  CHECK(a == b);
  CHECK(a != c);
  double mean = 0;
  for (double r : a) {
    CHECK((r >= 0.8e-3 && r <= 1.2e-3));
    mean += r / a.size();
  }
  const double sd = 0.4e-3 / std::sqrt(12.0);  // uniform on a width w: σ = w / √12
  CHECK(std::abs(mean - 1.0e-3) < 4 * sd / std::sqrt(4000.0));
}

TEST_CASE("Gaussian radii are truncated at mean ± cutoff width with the right mean", "[random_packing]") {
  RadiusDistribution d;
  d.kind = RadiusDistribution::Kind::kGaussian;
  d.mean = 1e-3;
  d.width = 0.1e-3;
  d.cutoff = 1.5;
  PackingRng rng(4);
  const auto a = sample_radii(d, 4000, rng);
  double mean = 0;
  for (double r : a) {
    CHECK(std::abs(r - d.mean) <= d.cutoff * d.width);
    mean += r / a.size();
  }
  CHECK(std::abs(mean - d.mean) < 4 * d.width / std::sqrt(4000.0));  // symmetric truncation keeps the mean
}

TEST_CASE("list radii meet their fractions exactly", "[random_packing]") {
  RadiusDistribution d;
  d.kind = RadiusDistribution::Kind::kList;
  d.values = {1e-3, 1.4e-3};
  d.fractions = {2, 1};  // normalised: 2/3, 1/3
  PackingRng rng(9);
  const auto a = sample_radii(d, 301, rng);
  CHECK(std::count(a.begin(), a.end(), 1e-3) == 201);  // 200.67 rounds up by the largest remainder
  CHECK(std::count(a.begin(), a.end(), 1.4e-3) == 100);
}

TEST_CASE("RSA placement: no overlaps, exact volume fraction, reproducible", "[random_packing]") {
  const System s = placed(21, 800, 0.3), t = placed(21, 800, 0.3), u = placed(22, 800, 0.3);
  CHECK(brute_force_pairs(s.particles.position, s.particles.radius, s.box, 0.0).empty());
  double v = 0;
  for (double a : s.particles.radius) v += (4.0 / 3.0) * M_PI * a * a * a;
  CHECK(v / s.box.volume() == Approx(0.3).epsilon(1e-12));
  CHECK(s.particles.position.size() == 800);
  bool same = true, differ = false;
  for (std::size_t i = 0; i < 800; ++i) {
    same = same && s.particles.position[i].x == t.particles.position[i].x && s.particles.position[i].z == t.particles.position[i].z;
    differ = differ || s.particles.position[i].x != u.particles.position[i].x;
  }
  CHECK(same);
  CHECK(differ);
}

TEST_CASE("rattlers are removed iteratively", "[random_packing]") {
  // A chain of three touching spheres: the middle one has 2 contacts, the ends 1; with a threshold of 2
  // the ends are rattlers, and removing them leaves the middle one with 0: all three are rattlers.
  System s;
  s.box.hi = {0.1, 0.1, 0.1};
  s.params.k_n = 1e5;
  for (int k = 0; k < 3; ++k) s.particles.add({0.02 + k * 1.99e-3, 0.05, 0.05}, 1e-3, 2000);
  s.list = NeighbourList(1e-4);
  s.list.build(s.particles.position, s.particles.radius, s.box);
  const auto r = find_rattlers(s, 2);
  CHECK(std::count(r.begin(), r.end(), true) == 3);
  const auto r1 = find_rattlers(s, 1);
  CHECK(std::count(r1.begin(), r1.end(), true) == 0);
}

TEST_CASE("packing file round trip, and packing.type = file loads it", "[random_packing]") {
  System s = placed(5, 200, 0.25);
  s.list = NeighbourList(1e-4);
  s.list.build(s.particles.position, s.particles.radius, s.box);
  const std::string path = "test_random_packing_roundtrip.h5";
  write_packing_file(path, s, packing_stats(s, 4), "x.toml", "");
  Scene sc = Scene::from_string("[material]\ndensity = 2000.0\nk_n = 1.0e5\n[packing]\ntype = \"file\"\nfile = \"" + path +
                                "\"\n[time]\nn_steps = 0\n", kFile);
  System t;
  RunSettings rs;
  setup_from_scene(sc, t, rs);
  REQUIRE(t.particles.size() == 200);
  for (std::size_t i = 0; i < 200; ++i) {
    CHECK(t.particles.radius[i] == s.particles.radius[i]);
    CHECK(t.particles.position[i].y == s.particles.position[i].y);
  }
  CHECK(t.box.hi.x == s.box.hi.x);
  CHECK(t.box.fully_periodic());
  std::remove(path.c_str());
}

TEST_CASE("bad random packings are InputErrors naming file and key", "[random_packing]") {
  expect_error(scene("distribution = \"uniform\"\nmin = 1.0e-3\n", "volume_fraction0 = 0.6\n"), "packing.volume_fraction0",
               "not reachable");
  expect_error(scene("distribution = \"gaussian\"\nmean = 1.0e-3\nwidth = -1.0e-4\n"), "packing.radii.width", ">= 0");
  expect_error(scene("distribution = \"list\"\nvalues = []\n"), "packing.radii.values", "empty");
  expect_error(scene("distribution = \"list\"\nvalues = [1.0e-3]\nfractions = [0.0]\n"), "packing.radii.fractions",
               "empty");
  expect_error(scene("distribution = \"uniform\"\nmin = 1.0e-3\nmax = 0.5e-3\n"), "packing.radii.max", ">=");
  expect_error(scene("distribution = \"gaussian\"\nmean = 1.0e-3\nwidth = 6.0e-4\n"), "packing.radii.width", "<= 0");
}

namespace {

struct Prepared {
  System s;
  RunSettings rs;
};

Prepared setup(const std::string& text) {
  Scene sc = Scene::from_string(text, kFile);
  Prepared p;
  setup_from_scene(sc, p.s, p.rs);
  return p;
}

bool same_state(const System& a, const System& b) {
  auto same = [](const Vec3& p, const Vec3& q) { return p.x == q.x && p.y == q.y && p.z == q.z; };
  bool ok = a.particles.size() == b.particles.size() && same(a.box.lo, b.box.lo) && same(a.box.hi, b.box.hi) &&
            a.box.periodic == b.box.periodic && a.walls.size() == b.walls.size();
  for (std::size_t i = 0; ok && i < a.particles.size(); ++i)
    ok = same(a.particles.position[i], b.particles.position[i]) && a.particles.radius[i] == b.particles.radius[i] &&
         a.particles.mass[i] == b.particles.mass[i];
  for (std::size_t w = 0; ok && w < a.walls.size(); ++w)
    ok = a.walls[w].name == b.walls[w].name && a.walls[w].position == b.walls[w].position;
  return ok;
}

}  // namespace

TEST_CASE("packing.reuse prepares once and later runs start from the same numbers", "[random_packing]") {
  const std::string radii = "distribution = \"uniform\"\nmin = 0.9e-3\nmax = 1.1e-3\n";
  const std::string path = "test_random_packing_reuse.h5";
  for (const std::string boundary : {"periodic", "walls"}) {
    INFO("boundary " << boundary);
    std::remove(path.c_str());
    // The scene with extra [packing] keys and the boundary added to its [packing.preparation].
    auto with = [&](const std::string& packing_keys) {
      std::string t = scene(radii, packing_keys);
      const std::string prep = "[packing.preparation]\n";
      t.insert(t.find(prep) + prep.size(), "boundary = \"" + boundary + "\"\n");
      return t;
    };
    const Prepared fresh = setup(with(""));
    const Prepared first = setup(with("reuse = \"" + path + "\"\n"));
    REQUIRE(std::ifstream(path).good());
    const Prepared second = setup(with("reuse = \"" + path + "\"\n"));
    CHECK(first.rs.preparation.find("read from") == std::string::npos);
    CHECK(second.rs.preparation.find("read from " + path) != std::string::npos);
    CHECK(second.rs.preparation.find(first.rs.preparation) == 0);  // the stored summary, then the note
    CHECK(second.rs.pressure == fresh.rs.pressure);
    CHECK(same_state(fresh.s, first.s));
    CHECK(same_state(fresh.s, second.s));
    CHECK(fresh.s.walls.size() == (boundary == "walls" ? 2u : 0u));
    {  // and the runs from them are the same
      Prepared a = fresh, b = second;
      Engine ea(a.s, a.rs.dt), eb(b.s, b.rs.dt);
      ea.run(100), eb.run(100);
      CHECK(same_state(a.s, b.s));
    }
    // Other inputs: prepared again, and the file now holds that packing.
    const Prepared other = setup(with("seed = 2\nreuse = \"" + path + "\"\n"));
    CHECK(other.rs.preparation.find("read from") == std::string::npos);
    CHECK_FALSE(same_state(fresh.s, other.s));
    const Prepared other_again = setup(with("seed = 2\nreuse = \"" + path + "\"\n"));
    CHECK(other_again.rs.preparation.find("read from") != std::string::npos);
    CHECK(same_state(other.s, other_again.s));
  }
  std::remove(path.c_str());
  const std::string other_file = "test_random_packing_not_a_packing.h5";
  {
    h5::File f(other_file, h5::File::Mode::kCreate);
    f.write("x", std::vector<double>{1.0}, "1");
  }
  expect_error(scene(radii, "reuse = \"" + other_file + "\"\n"), "packing.reuse", "not a grainwave packing");
  std::remove(other_file.c_str());
  expect_error(scene(radii, "save = \"a.h5\"\nreuse = \"b.h5\"\n"), "packing.reuse", "not both");
}
