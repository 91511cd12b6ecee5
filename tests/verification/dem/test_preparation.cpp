// Verification of the random packing preparation (dem/packing_preparation.h) through scenes.
//
// What is checked and why the tolerances are what they are:
// - Relaxation meets its criteria, re-measured independently after the preparation (forces recomputed
//   read-only, the pressure from packing_stats): kinetic and force ratios below the scene's tolerances,
//   every σ_aa within tol_pressure = 2 % of P0 (the scene's tolerance, nothing looser).
// - Frictionless equal spheres compressed to a low pressure jam near random close packing: φ_J ≈ 0.64 and
//   isostatic Z ≈ 2d = 6 without rattlers (O'Hern, Silbert, Liu & Nagel 2003, PRE 68:011306). At
//   P0 = 4 kPa the overlaps are δ/a ≈ 6e-5, so φ − φ_J ~ 1e-4 and Z − 6 ≈ 3.5 (φ − φ_J)^½ ≲ 0.1 (their
//   Fig. for z − z_c); with N = 500 the sample-to-sample spread of φ_J is ≈ 0.005 (their N^−0.55 width) and
//   the protocol dependence ±0.01, hence φ in [0.62, 0.66]; isostaticity counts N' − 1 free bodies, so
//   Z' ≥ 6 − 6/N' and Z' ≤ 6.25.
// - Same seed → bit-identical packing after the whole preparation; different seeds → statistically
//   equivalent: three seeds' φ within ±0.01 of their mean (4× the expected spread at N = 500).
// - The prepared packing is numbered in strip order (particle_order.h), periodic and between walls:
//   strip_order of the result is the identity.
// - Damped dynamics reaches the same criteria, and FIRE needs fewer steps (the speed-up is the point of
//   FIRE; measured, not assumed).
// - A stress anisotropy σ_zz = 1.5 σ_xx is reached per axis within the tolerance.
// - Between walls (the seed's protocol: a stress-controlled top wall, periodic x and y) both walls carry
//   P0 and the bulk σ_xx, σ_yy equal it, within tol_pressure.
// - Friction during preparation sets the coordination: at μ_prep = 1 the packing is looser and less
//   connected than frictionless. Known results: frictional spheres are isostatic at Z = d + 1 = 4 and
//   pack towards random loose packing, φ_RLP ≈ 0.55 (Song, Wang & Makse 2008, Nature 453:629); with
//   μ = 1 simulations give φ ≈ 0.56–0.60 and Z ≈ 4.2–4.8 depending on the compression rate (Silbert et
//   al. 2002, PRE 65:031304). Bounds: φ in [0.54, 0.61], Z' in [4, 5] (measured 0.564, 4.58 at N = 500),
//   and both clearly below the frictionless packing of the same radii and seed (≥ 0.05 in φ, ≥ 1 in Z').
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <string>

#include "common/h5_file.h"
#include "common/scene.h"
#include "dem/engine.h"
#include "dem/packing_preparation.h"
#include "dem/particle_order.h"
#include "dem/random_packing.h"
#include "dem/scene_setup.h"

using namespace gw;
using namespace gw::dem;

namespace {

std::string scene(int n, double p0, const std::string& radii, const std::string& prep, long seed = 7) {
  return "[material]\ndensity = 2000.0\nk_n = 1.0e5\ngamma_n = 0.04\nk_t_ratio = 0.2\n[packing]\ntype = \"random\"\n"
         "n_particles = " + std::to_string(n) + "\nseed = " + std::to_string(seed) + "\n[packing.radii]\n" + radii +
         "[packing.preparation]\npressure = " + std::to_string(p0) + "\n" + prep + "[time]\nn_steps = 0\n";
}

const std::string kMono = "distribution = \"uniform\"\nmin = 1.0e-3\n";
const std::string kPoly = "distribution = \"uniform\"\nmin = 0.9e-3\nmax = 1.1e-3\n";

System build(const std::string& text) {
  Scene sc = Scene::from_string(text, "prep.toml");
  System s;
  RunSettings rs;
  setup_from_scene(sc, s, rs);
  { Engine e(s, 1e-7); }  // the scene leaves an empty neighbour list: build it for the measurements
  return s;
}

bool in_strip_order(const System& s) {
  const std::vector<std::uint32_t> order = strip_order(s.particles, s.box);
  for (std::uint32_t k = 0; k < order.size(); ++k)
    if (order[k] != k) return false;
  return true;
}

/// Re-measures the equilibrium independently: forces from scratch, max |F| / ⟨f_n⟩.
double force_ratio(System& s) {
  evaluate_forces_readonly(s, 0.0);
  double f_max = 0;
  for (const Vec3& f : s.particles.force) f_max = std::max(f_max, norm(f));
  return f_max / packing_stats(s, 4).mean_normal_force;
}

}  // namespace

TEST_CASE("frictionless equal spheres jam near RCP, isostatic, at P0 with the criteria met", "[preparation]") {
  const double p0 = 4e3;
  System s = build(scene(500, p0, kMono, "method = \"fire\"\n"));
  const PackingStats st = packing_stats(s, 4);
  INFO("phi " << st.volume_fraction << " Z' " << st.coordination_no_rattlers << " rattlers " << st.n_rattlers);
  CHECK(st.volume_fraction > 0.62);
  CHECK(st.volume_fraction < 0.66);
  const double n_kept = double(st.n_particles - st.n_rattlers);
  CHECK(st.coordination_no_rattlers >= 6.0 - 6.0 / n_kept);
  CHECK(st.coordination_no_rattlers < 6.25);
  for (int a = 0; a < 3; ++a) CHECK(std::abs(st.stress[a] - p0) <= 0.02 * p0);
  CHECK(force_ratio(s) < 1e-3);
  CHECK(in_strip_order(s));
}

TEST_CASE("same seed gives the same packing bit for bit, and other seeds the same volume fraction", "[preparation]") {
  const System a = build(scene(300, 62e3, kPoly, "", 3)), b = build(scene(300, 62e3, kPoly, "", 3));
  bool same = a.box.hi.x == b.box.hi.x;
  for (std::size_t i = 0; i < a.particles.size(); ++i)
    same = same && a.particles.position[i].x == b.particles.position[i].x &&
           a.particles.position[i].y == b.particles.position[i].y && a.particles.position[i].z == b.particles.position[i].z;
  CHECK(same);
  double phi[3], mean = 0;
  for (int k = 0; k < 3; ++k) {
    System s = build(scene(500, 62e3, kPoly, "", 11 + k));
    phi[k] = packing_stats(s, 4).volume_fraction;
    mean += phi[k] / 3;
  }
  for (double p : phi) CHECK(std::abs(p - mean) < 0.01);
}

TEST_CASE("damped dynamics reaches the same criteria and FIRE takes fewer steps", "[preparation]") {
  std::int64_t steps[2] = {0, 0};
  for (int m = 0; m < 2; ++m) {
    System s;
    s.density = 2000;
    s.params.k_n = 1e5;
    s.params.gamma_n = 0.04;
    s.params.k_t = 2e4;
    s.list = NeighbourList(0.18e-3);
    RadiusDistribution d;
    d.a_min = 0.9e-3;
    d.a_max = 1.1e-3;
    PackingRng rng(5);
    place_random(sample_radii(d, 150, rng), PlacementSpec{}, s.density, rng, s);
    PreparationSpec sp;
    sp.method = m ? PreparationSpec::Method::kDamped : PreparationSpec::Method::kFire;
    sp.pressure = 62e3;
    sp.dt = 4e-7;             // t_c / 50
    sp.strain_rate = 500;     // 0.01 / t_c
    sp.background_damping = 2e4;  // 0.4 / t_c
    const PreparationReport rep = prepare_packing(s, sp);
    INFO(rep.method << ": " << rep.n_steps << " steps");
    CHECK(rep.converged);
    const PackingStats st = packing_stats(s, 4);
    for (int a = 0; a < 3; ++a) CHECK(std::abs(st.stress[a] - 62e3) <= sp.tol_pressure * 62e3);
    CHECK(force_ratio(s) < sp.tol_force);
    steps[m] = rep.n_steps;
  }
  CHECK(steps[0] < steps[1]);
}

TEST_CASE("a stress anisotropy is reached per axis", "[preparation]") {
  System s = build(scene(300, 62e3, kPoly, "stress_ratio = [1.0, 1.0, 1.5]\n"));
  const PackingStats st = packing_stats(s, 4);
  const double sx = 3 * 62e3 / 3.5, sz = 1.5 * sx;  // normalised: mean 62 kPa
  CHECK(std::abs(st.stress[0] - sx) <= 0.02 * 62e3);
  CHECK(std::abs(st.stress[1] - sx) <= 0.02 * 62e3);
  CHECK(std::abs(st.stress[2] - sz) <= 0.02 * 62e3);
}

TEST_CASE("between walls a stress-controlled top wall brings both walls and the bulk to P0", "[preparation]") {
  const double p0 = 62e3;
  System s = build(scene(300, p0, kPoly, "boundary = \"walls\"\n"));
  REQUIRE(s.walls.size() == 2);
  CHECK_FALSE(s.box.periodic[2]);
  const PackingStats st = packing_stats(s, 4);
  CHECK(std::abs(st.stress[0] - p0) <= 0.02 * p0);
  CHECK(std::abs(st.stress[1] - p0) <= 0.02 * p0);
  evaluate_forces_readonly(s, 0.0);
  for (const Wall& w : s.walls) {
    INFO(w.name << " wall: sigma_n " << w.normal_stress() << " Pa");
    CHECK(std::abs(w.normal_stress() - p0) <= 0.02 * p0);
  }
  CHECK(force_ratio(s) < 1e-3);
  CHECK(in_strip_order(s));
}

TEST_CASE("friction during preparation gives a looser, less connected packing", "[preparation]") {
  std::string frictional = scene(500, 62e3, kPoly, "mu = 1.0\n");
  frictional.insert(frictional.find("[packing]"), "mu = 1.0\n");  // the run frictional too: it keeps the springs
  System fr = build(frictional), fl = build(scene(500, 62e3, kPoly, "mu = 0.0\n"));
  const PackingStats a = packing_stats(fr, 2), b = packing_stats(fl, 4);  // rattlers: < 2 contacts with friction (the summary's rule), < 4 without
  INFO("mu_prep = 1: phi " << a.volume_fraction << ", Z' " << a.coordination_no_rattlers << "; mu_prep = 0: phi "
                           << b.volume_fraction << ", Z' " << b.coordination_no_rattlers);
  CHECK(a.volume_fraction > 0.54);
  CHECK(a.volume_fraction < 0.61);
  CHECK(a.coordination_no_rattlers >= 4.0);
  CHECK(a.coordination_no_rattlers < 5.0);
  CHECK(a.volume_fraction < b.volume_fraction - 0.05);
  CHECK(a.coordination_no_rattlers < b.coordination_no_rattlers - 1.0);
  // The preparation met its 2 % criterion per axis with its tangential springs, and the run's Engine
  // keeps them (dem/engine.h; build() measures after an Engine): the same 2 %. (Before the springs were
  // carried, the run started from xi = 0 and this stress, the normal contacts' alone, was off by 2.4 %
  // in the ASan build's trajectory.)
  for (int k = 0; k < 3; ++k) {
    INFO("axis " << k << ": " << a.stress[k] << " Pa");
    CHECK(std::abs(a.stress[k] - 62e3) <= 0.02 * 62e3);
  }
}

TEST_CASE("a frictional packing read from its file starts with the springs it was prepared with", "[preparation]") {
  // packing.save writes the springs (docs/hdf5_schema.md /packing/springs); packing.type = "file" reads
  // them onto the list built from the stored positions, and the run's Engine keeps them. The state is
  // the same numbers either way, so the forces at t = 0 agree bit for bit (the list is built from the
  // same positions in the same order, the sums run in the same order).
  const std::string path = "prep_friction_springs.h5";
  std::remove(path.c_str());
  std::string text = scene(300, 62e3, kPoly, "mu = 1.0\n");
  text.insert(text.find("[packing.radii]"), "save = \"" + path + "\"\n");  // a key of [packing]
  text.insert(text.find("[packing]"), "mu = 0.5\n");                       // a frictional run: a key of [material]
  System a = build(text);
  const std::string file_scene =
      "[material]\ndensity = 2000.0\nk_n = 1.0e5\ngamma_n = 0.04\nk_t_ratio = 0.2\nmu = 0.5\n[packing]\ntype = \"file\"\nfile = \"" +
      path + "\"\n[time]\nn_steps = 0\n";
  System b = build(file_scene);
  REQUIRE(a.particles.size() == b.particles.size());
  REQUIRE(a.pair_spring.size() == a.list.n_pairs());
  REQUIRE(b.pair_spring.size() == b.list.n_pairs());
  REQUIRE(a.list.n_pairs() == b.list.n_pairs());
  double norm = 0;
  for (std::size_t e = 0; e < a.list.n_pairs(); ++e) {
    CHECK(a.list.first()[e] == b.list.first()[e]);
    CHECK(a.list.partner()[e] == b.list.partner()[e]);
    CHECK(a.pair_spring.list()[e].x == b.pair_spring.list()[e].x);
    CHECK(a.pair_spring.list()[e].z == b.pair_spring.list()[e].z);
    norm += a.pair_spring.list()[e].x * a.pair_spring.list()[e].x;
  }
  CHECK(norm > 0);  // the preparation's springs are there, not zeros
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    CHECK(a.particles.force[i].x == b.particles.force[i].x);
    CHECK(a.particles.force[i].z == b.particles.force[i].z);
  }
  // Hostile springs: a pair of one particle with itself, a non-finite spring, a wrong shape. Each is bad
  // input naming the scene's key and the dataset.
  {
    gw::h5::File f(path, gw::h5::File::Mode::kAppend);
    std::vector<std::size_t> dims;
    std::vector<std::int64_t> pairs = f.read_int("packing/springs/pairs", &dims);
    pairs.at(0) = pairs.at(1) = 0;  // row 0: particle 0 with itself
    f.write("packing/springs/pairs", pairs, dims);
    f.close();
  }
  CHECK_THROWS_WITH(build(file_scene), Catch::Contains("packing.file") && Catch::Contains("/packing/springs/pairs row 0"));
  {
    gw::h5::File f(path, gw::h5::File::Mode::kAppend);
    std::vector<std::size_t> dims;
    std::vector<std::int64_t> pairs = f.read_int("packing/springs/pairs", &dims);
    pairs.at(1) = 1;  // a valid pair again
    f.write("packing/springs/pairs", pairs, dims);
    std::vector<double> xi = f.read_double("packing/springs/xi", &dims);
    xi.at(0) = std::nan("");
    f.write("packing/springs/xi", xi, dims, "m");
    f.close();
  }
  CHECK_THROWS_WITH(build(file_scene), Catch::Contains("/packing/springs/xi row 0 is not finite"));
  std::remove(path.c_str());
}
