// Unit test of the sampled force pass (dem/contact_sample.h): the per-particle contact stress sums and
// the elastic energies that a step's force pass accumulates equal the read-only evaluation of the same
// state (diagnostics.h, contact_sums: a separate loop over the contacts from the formulas, Luding 2004
// Eq. (8)) with the velocities the pass's dashpots saw (the predicted ones, engine.h).
//
// Both sum the same terms in another order, so they agree to round-off relative to the largest value:
// the overlaps carry a few ulps of r (contact forces ~1 N to ~4e-14 N), the sums have ≤ 14 terms per
// particle; 1e-12 leaves a factor ≥ 20 over the observed 5e-14, while a wrong lever arm (a instead of
// a − δ/2: δ/a ≈ 1e-3) or a missing wall or patch term is off by ≥ 1e-4.
// Cases: frictional with γ_t = 0 (the AVX-512 run kernel where the CPU has it: runs, patched and flipped
// lanes, gathered groups), with γ_t > 0 (the batched kernel), frictionless, and with walls.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "common/scene.h"
#include "dem/contact_sample.h"
#include "dem/diagnostics.h"
#include "dem/engine.h"
#include "dem/perturbation.h"
#include "dem/regular_packing.h"
#include "dem/run_driver.h"
#include "dem/scene_setup.h"

using namespace gw;
using namespace gw::dem;

namespace {

/// A 10 × 9 × 8 regular packing with radii varied by ±5 % (runs straddle rows, some contacts open), a
/// random velocity and spin field of 1e-3 m/s so that springs load and some contacts slide.
System make_system(double mu, double gamma_t, bool walls) {
  System s;
  s.params = {1e5, 0.04, 2e4, gamma_t, mu, DashpotTension::kAllow, ContactLawKind::kLinear, {}};
  RegularPackingSpec spec;
  spec.n_x = 10, spec.n_y = 9, spec.n_layers = 8, spec.pressure = 62e3, spec.periodic_z = !walls;
  build_regular_packing(spec, s.params.k_n, s);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> f(0.95, 1.05);
  for (double& a : s.particles.radius) a *= f(rng);
  std::normal_distribution<double> g(0.0, 1e-3);
  for (auto& v : s.particles.velocity) v = {g(rng), g(rng), g(rng)};
  s.list = NeighbourList(0.2e-3);
  return s;
}

double max_abs(const std::array<std::vector<double>, 6>& a) {
  double m = 0;
  for (const auto& v : a)
    for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

void check_sampled_pass(double mu, double gamma_t, bool walls) {
  System s = make_system(mu, gamma_t, walls);
  Engine engine(s, 4e-7);
  if (mu > 0) {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 2.0);  // rad/s
    for (auto& w : s.particles.omega) w = {g(rng), g(rng), g(rng)};
  }
  engine.run(30);  // springs loaded
  ContactSample smp;
  smp.level = kSampleStress;
  engine.step(smp);
  // The reference: the same state with the velocities the pass's dashpots used.
  System ref = s;
  Particles& P = ref.particles;
  if (P.velocity_pred.size() == P.size()) P.velocity = P.velocity_pred;
  if (P.omega_pred.size() == P.size()) P.omega = P.omega_pred;
  for (Wall& w : ref.walls) w.velocity = w.velocity_pred;
  const ContactSample expect = contact_sums(ref);
  const double scale = max_abs(expect.stress);
  REQUIRE(scale > 0);
  double err = 0;
  for (std::size_t q = 0; q < 6; ++q) {
    REQUIRE(smp.has_stress(P.size()));
    for (std::size_t i = 0; i < P.size(); ++i) err = std::max(err, std::abs(smp.stress[q][i] - expect.stress[q][i]));
  }
  CHECK(err <= 1e-12 * scale);
  CHECK(smp.elastic_normal == Approx(expect.elastic_normal).epsilon(1e-12));
  if (mu > 0) {
    REQUIRE(expect.elastic_tangential > 0);
    CHECK(smp.elastic_tangential == Approx(expect.elastic_tangential).epsilon(1e-12));
    CHECK(s.counters.n_sliding > 0);  // the Coulomb branch is exercised
  }
  if (walls) CHECK(s.counters.n_wall_contacts > 0);
  // The energy level gives the same energies and no stresses; the state after it is the same as after a
  // plain step (sampling is read-only).
  // So does the dissipation-only level (the one a run keeping the energy series steps at), with the
  // same dashpot power and sliding loss as the energy level.
  System a = s, b = s, c = s;
  Engine ea(a, 4e-7), eb(b, 4e-7), ec(c, 4e-7);
  ContactSample e_only, d_only;
  e_only.level = kSampleEnergy;
  d_only.level = kSampleDissipation;
  ea.step(e_only);
  eb.step();
  ec.step(d_only);
  CHECK(e_only.stress[0].empty());
  CHECK(e_only.elastic_normal > 0);
  CHECK(d_only.elastic_normal == 0.0);
  CHECK(d_only.dashpot_power > 0);
  CHECK(d_only.dashpot_power == Approx(e_only.dashpot_power).epsilon(1e-12));
  CHECK(d_only.sliding_loss == Approx(e_only.sliding_loss).epsilon(1e-12));
  if (mu > 0) CHECK(d_only.sliding_loss != 0.0);  // the Coulomb cut is exercised (its sign: contact_law.h)
  std::size_t n_differ = 0;
  for (std::size_t i = 0; i < a.particles.size(); ++i)
    for (int d = 0; d < 3; ++d)
      for (const System* x : {&a, &c})
        n_differ += x->particles.position[i][d] != b.particles.position[i][d] ||
                    x->particles.velocity[i][d] != b.particles.velocity[i][d] ||
                    x->particles.force[i][d] != b.particles.force[i][d];
  CHECK(n_differ == 0);
}

}  // namespace

TEST_CASE("sampled force pass equals the read-only contact sums, frictional without tangential dashpot",
          "[unit][dem][probes]") {
  check_sampled_pass(0.3, 0.0, false);
}

TEST_CASE("sampled force pass equals the read-only contact sums, frictional with tangential dashpot",
          "[unit][dem][probes]") {
  check_sampled_pass(0.3, 0.02, false);
}

TEST_CASE("sampled force pass equals the read-only contact sums, frictionless", "[unit][dem][probes]") {
  check_sampled_pass(0.0, 0.0, false);
}

TEST_CASE("sampled force pass equals the read-only contact sums, frictional with walls", "[unit][dem][probes]") {
  check_sampled_pass(0.3, 0.0, true);
}

TEST_CASE("Slabs::find puts NaN and out-of-range coordinates outside", "[unit][dem][probes]") {
  Slabs sl;
  sl.edges = {0.0, 1.0, 2.0};
  CHECK(sl.find(std::nan("")) == -1);
  CHECK(sl.find(std::nan(""), 1) == -1);
  CHECK(sl.find(-0.5) == -1);
  CHECK(sl.find(2.0) == -1);
  CHECK(sl.find(1.5) == 1);
  CHECK(sl.find(1.5, 0) == 1);  // a wrong hint falls back to the search
  CHECK(sl.find(0.5, 0) == 0);
}

namespace {

/// The probe series of run_simulation (slab stresses from the sampled force passes) against the same run
/// stepped by hand with the read-only slab_averages after every probe step (a second pass over the
/// contacts with the end-of-step velocities), on a 6 × 6 × 20 periodic column with a P pulse.
struct SeriesDiff {
  double max_diff = 0, wave_peak = 0;
};

SeriesDiff compare_series(double gamma_n) {
  const std::vector<std::string> sets = {"packing.n_x=6", "packing.n_y=6", "packing.n_layers=20", "probes.positions=[0.00768, 0.0190]",
                                         "time.duration=1.2e-4", "material.gamma_n=" + std::to_string(gamma_n)};
  const std::string file = std::string(GW_SOURCE_DIR) + "/data/scenes/seed_fig4_periodic.toml";
  Scene sc_a = Scene::from_file(file, sets), sc_b = Scene::from_file(file, sets);
  System a, b;
  RunSettings ra, rb;
  setup_from_scene(sc_a, a, ra);
  setup_from_scene(sc_b, b, rb);
  RunRecord rec;
  REQUIRE(run_simulation(a, ra, rec).steps_done == ra.n_steps);
  // By hand: the perturbation as run_simulation applies it, then plain steps.
  Engine engine(b, rb.dt);
  const std::vector<Vec3> x0 = b.particles.position;
  apply_perturbation(b, rb.slabs, rb.perturbation);
  evaluate_forces_readonly(b, 0.0);
  std::vector<double> by_hand;
  auto sample = [&] {
    const SlabAverages av = slab_averages(b, rb.slabs, x0);
    for (const auto& st : av.stress) by_hand.insert(by_hand.end(), st.begin(), st.end());
  };
  sample();
  for (std::int64_t k = 1; k <= rb.n_steps; ++k) {
    engine.step();
    if (k % rb.probe_every == 0) sample();
  }
  REQUIRE(by_hand.size() == rec.layer_stress.size());
  SeriesDiff d;
  const std::size_t n0 = rb.slabs.size() * 6;  // the first sample is the static state
  for (std::size_t k = 0; k < by_hand.size(); ++k) {
    d.max_diff = std::max(d.max_diff, std::abs(by_hand[k] - rec.layer_stress[k]));
    d.wave_peak = std::max(d.wave_peak, std::abs(by_hand[k] - by_hand[k % n0]));
  }
  return d;
}

}  // namespace

TEST_CASE("probe series from the force pass equal the read-only probes of the same run", "[unit][dem][probes]") {
  // Without dashpots both evaluate the same forces: round-off. The overlap δ = a_i + a_j − r carries a
  // few ulps of r, ~5e-13 of δ, so ~3e-8 Pa of the static 62 kPa (observed 2.4e-8 Pa against a wave
  // peak of 4.2e3 Pa, 6e-12); the bound 1e-10 of the peak leaves a factor 18.
  const SeriesDiff undamped = compare_series(0.0);
  REQUIRE(undamped.wave_peak > 100.0);
  CHECK(undamped.max_diff <= 1e-10 * undamped.wave_peak);
  // With the seed's γ_n the force pass's dashpots see the predicted velocity v(t+dt/2) + (dt/2) F(t)/m
  // (engine.h), the read-only pass v(t+dt): they differ by γ_n (dt/2) ΔF/m, ≈ 2e-4 of the wave peak
  // at dt = t_c/40 (one step's ΔF ≈ ω dt F ≈ 0.09 F; γ_n dt/(2m) = 1e-3). Bounded at 1e-3: a wrong arm
  // or a missing term would be ≥ 1e-2.
  const SeriesDiff damped = compare_series(0.04);
  CHECK(damped.max_diff <= 1e-3 * damped.wave_peak);
}

TEST_CASE("output.probe_every = 0 switches the probes off in a perturbed scene", "[unit][dem][probes]") {
  const std::string file = std::string(GW_SOURCE_DIR) + "/data/scenes/seed_fig4_periodic.toml";
  for (const std::string every : {"0", "3"}) {
    Scene sc = Scene::from_file(file, {"packing.n_layers=20", "probes.positions=[0.00768, 0.0190]",
                                       "time.duration=4e-6", "output.probe_every=" + every});
    System s;
    RunSettings rs;
    setup_from_scene(sc, s, rs);
    CHECK(rs.probe_every == std::stoll(every));
    RunRecord rec;
    REQUIRE(run_simulation(s, rs, rec).steps_done == 10);
    CHECK(rec.probe_time.size() == (every == "0" ? 0u : 4u));  // t = 0 and steps 3, 6, 9
    CHECK(rec.layer_stress.size() == rec.probe_time.size() * rs.slabs.size() * 6);
  }
}

TEST_CASE("slab stress kinetic part is the velocity fluctuation about the slab mean", "[unit][dem][probes]") {
  // Four spheres far apart (no contacts) in two slabs of a periodic box: σ_k = (1/V_k) Σ m (v − v̄_k) ⊗ (v − v̄_k),
  // written out here per component; the one-pass sums must give it to round-off (the fluctuations are
  // a tenth of the mean, so Σ m v ⊗ v − M v̄ ⊗ v̄ cancels one digit: 1e-13 relative).
  System s;
  s.box.lo = {0, 0, 0}, s.box.hi = {0.1, 0.1, 0.2}, s.box.periodic = {true, true, true};
  const Vec3 x[4] = {{0.01, 0.01, 0.05}, {0.06, 0.06, 0.05}, {0.01, 0.06, 0.15}, {0.06, 0.01, 0.15}};
  const Vec3 v[4] = {{1.0, 2.0, 3.0}, {1.2, 1.7, 3.1}, {-2.0, 0.5, 1.0}, {-2.3, 0.4, 1.2}};
  for (int p = 0; p < 4; ++p) s.particles.add(x[p], 1e-3 * (1 + 0.1 * p), 2000), s.particles.velocity[p] = v[p];
  Slabs sl;
  sl.edges = {0.0, 0.1, 0.2};
  sl.cross_section = 0.01;
  ContactSample none;
  none.level = kSampleEnergy;
  const SlabAverages av = slab_averages(s, sl, s.particles.position, none);
  for (int k = 0; k < 2; ++k) {
    const int p = 2 * k, q = 2 * k + 1;
    const Vec3 vbar = 0.5 * (v[p] + v[q]);
    CHECK(av.velocity[k].x == Approx(vbar.x).epsilon(1e-14));
    std::array<double, 6> want{0, 0, 0, 0, 0, 0};
    for (int r : {p, q}) {
      const Vec3 d = v[r] - vbar;
      const double m = s.particles.mass[r] / (0.1 * 0.01);
      want[0] += m * d.x * d.x, want[1] += m * d.y * d.y, want[2] += m * d.z * d.z;
      want[3] += m * d.y * d.z, want[4] += m * d.x * d.z, want[5] += m * d.x * d.y;
    }
    for (std::size_t c = 0; c < 6; ++c) CHECK(av.stress[k][c] == Approx(want[c]).epsilon(1e-12).margin(1e-15 * std::abs(want[0])));
  }
}

TEST_CASE("a state that turns non-finite between blow-up checks is caught, with the probes in bounds",
          "[unit][dem][probes]") {
  // γ_t = 1e300 makes the velocities non-finite within a few steps, long before the check at step 100;
  // the probe steps in between must not index a slab from a NaN position (the sanitizer tier reads this).
  const std::string file = std::string(GW_SOURCE_DIR) + "/data/scenes/seed_fig4_periodic.toml";
  Scene sc = Scene::from_file(file, {"packing.n_layers=20", "probes.positions=[0.00768, 0.0190]",
                                     "material.gamma_t=1e300", "time.duration=4e-5"});
  System s;
  RunSettings rs;
  setup_from_scene(sc, s, rs);
  RunRecord rec;
  const RunResult res = run_simulation(s, rs, rec);
  CHECK(res.blew_up);
  CHECK(res.steps_done == 100);
  CHECK(rec.probe_time.size() == 25);  // t = 0 and steps 4 … 96: the check at step 100 stops before its sample
}
