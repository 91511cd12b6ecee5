// Verification of the wave experiments (issue 3): lattice dispersion, polarization of the layer
// perturbations, and time-step convergence of the measured wave speeds.
//
// 1. Linear chain. Equal spheres on a periodic line with spacing d < 2a, frictionless and undamped, are
//    the textbook monatomic chain: ω(q) = 2 √(k/m) |sin(q d / 2)| (e.g. Kittel, Introduction to Solid State
//    Physics, ch. 4). One particle is displaced at t = 0; its projection on the Bloch mode q_j = 2πj/(N d)
//    is U_j(t) = u0 cos(ω_j t), so each mode's frequency is measured from its zero crossings. Velocity
//    Verlet has the exact discrete frequency (2/dt) asin(ω dt/2) = ω (1 + (ω dt)²/24 + …), a relative excess
//    of 3.3e-4 for the top mode at dt = t_c/50; crossing times are linearly interpolated at the inflection
//    of a cosine, an error of O((ω dt)³) per crossing, < 1e-6 here. The tolerance is the Verlet excess
//    (ω dt)²/24 plus 2e-5 (measured: the excess is reproduced to < 1e-5 in every mode); a wrong stiffness,
//    mass, spacing or periodic image is off by far more.
// 2. Polarization (regular packing, seed Fig. 1). The packing is mapped onto itself by the mirrors
//    x → −x and y → −y through a particle of the perturbed layer (square layers, next layer offset by
//    (d/2, d/2)). Under x → −x, σ_xz and the axial components ω_y, ω_z change sign; σ_zz, ω_x do not; an
//    x-shift/kick changes sign; a z-shift and an x-spin do not. Hence:
//      - z-shift (P): σ_xz is odd, the perturbation even → σ_xz = 0 exactly (at every order);
//      - x-spin: ω_z is odd, the perturbation even → ω_z = 0 exactly;
//      - x-shift or x-kick (S): σ_zz is even, the perturbation odd → σ_zz has no linear part; what remains is
//        second order in A (σ_zz/σ_xz ∝ A, measured 3.5e-5 at A = 1e-7 m), checked by halving A.
//    "Exactly zero" is bounded by round-off: the mirror holds to ε |x| ≈ 1e-17 m in the positions against
//    overlap changes of ~1e-8 m, so 1e-6 of the allowed signal leaves four decades of margin while a
//    linear leak would be O(1).
// 3. Convergence. The Fig. 4 scene (data/scenes/seed_fig4_periodic.toml) on a 4 × 4 cross-section instead
//    of 10 × 10: every particle of a layer moves alike in a plane wave of a periodic regular column, so the
//    layer signals and speeds are the same quantity (docs/seed_experiments.md shows them equal). The peak
//    speeds at dt = t_c/50 and t_c/100 (same probe times) must agree within 0.2 % (issue 3).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/probe_speeds.h"
#include "common/scene.h"
#include "dem/contact_params.h"
#include "dem/engine.h"
#include "dem/run_driver.h"
#include "dem/scene_setup.h"
#include "dem_verification.h"

using namespace gw;
using namespace gw::dem;

namespace {

/// Times of the sign changes of u (sampled every dt from 0), by linear interpolation.
std::vector<double> zero_crossings(const std::vector<double>& u, double dt) {
  std::vector<double> t;
  for (std::size_t i = 0; i + 1 < u.size(); ++i)
    if ((u[i] < 0) != (u[i + 1] < 0)) t.push_back(dt * (double(i) + u[i] / (u[i] - u[i + 1])));
  return t;
}

/// A frictionless periodic column scene (the seed's material, small cross-section) with a perturbation.
struct ColumnRun {
  System sys;
  RunSettings rs;
  RunRecord rec;
};

ColumnRun run_column(const std::vector<std::string>& sets) {
  ColumnRun c;
  Scene sc = Scene::from_file(std::string(GW_SOURCE_DIR) + "/data/scenes/seed_fig4_periodic.toml", sets);
  setup_from_scene(sc, c.sys, c.rs);
  const RunResult res = run_simulation(c.sys, c.rs, c.rec);
  REQUIRE_FALSE(res.blew_up);
  REQUIRE(res.n_contacts_min == res.n_contacts_initial);  // linear: no contact opened
  return c;
}

/// Largest |change| of a layer series over all times and layers, from the value of a layer far from the
/// perturbation at t = 0 (all layers are alike at rest). `kind`: 0 stress (Voigt index), 1 angular velocity.
double max_change(const ColumnRun& c, int kind, int component) {
  const std::size_t n_l = c.rs.slabs.size(), n_t = c.rec.probe_time.size();
  const std::size_t far = (static_cast<std::size_t>(c.rs.perturbation.layer) + n_l / 2) % n_l;
  auto at = [&](std::size_t t, std::size_t l) {
    return kind == 0 ? c.rec.layer_stress[(t * n_l + l) * 6 + std::size_t(component)]
                     : c.rec.layer_angular_velocity[(t * n_l + l) * 3 + std::size_t(component)];
  };
  const double base = at(0, far);
  double m = 0;
  for (std::size_t t = 0; t < n_t; ++t)
    for (std::size_t l = 0; l < n_l; ++l) m = std::max(m, std::abs(at(t, l) - base));
  return m;
}

/// The short polarization column: 4 × 4 × 20 layers, layer 5 perturbed, 60 µs (the pulse crosses ~9 layers).
std::vector<std::string> short_column(const std::string& type, const std::string& dir, const std::string& amp) {
  return {"packing.n_x=4", "packing.n_y=4", "packing.n_layers=20", "perturbation.layer=5",
          "perturbation.type=\"" + type + "\"", "perturbation.direction=\"" + dir + "\"",
          "perturbation.amplitude=" + amp, "probes.positions=[0.0078, 0.0205]", "time.duration=6.0e-5",
          "output.probe_every=2"};
}

/// Peak speed of the Fig. 4 column (4 × 4 cross-section) for direction `dir` at dt = t_c / n.
double fig4_peak_speed(const std::string& dir, int n) {
  const double m = test::sphere_mass();
  const double t_c = contact_time(test::kStiffness, test::kGamma, 0.5 * m);
  char dt[64];
  std::snprintf(dt, sizeof dt, "time.dt=%.17g", t_c / n);
  // Probes every t_c/12.5 in both runs, so the estimator sees the same sampling and only dt differs.
  ColumnRun c = run_column({"packing.n_x=4", "packing.n_y=4", "perturbation.direction=\"" + dir + "\"", dt,
                            "output.probe_every=" + std::to_string(n / 50 * 4)});
  const std::size_t n_l = c.rs.slabs.size(), n_t = c.rec.probe_time.size();
  const int axis = dir[0] - 'x';
  auto layer_of = [&](double z) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < n_l; ++k)
      if (std::abs(c.rs.slabs.centre(k) - z) < std::abs(c.rs.slabs.centre(best) - z)) best = k;
    return best;
  };
  analysis::ProbePair p;
  const std::size_t l0 = layer_of(c.rs.probe_positions[0]), l1 = layer_of(c.rs.probe_positions[1]);
  for (std::size_t t = 0; t < n_t; ++t) {
    p.s0.push_back(c.rec.layer_velocity[(t * n_l + l0) * 3 + std::size_t(axis)]);
    p.s1.push_back(c.rec.layer_velocity[(t * n_l + l1) * 3 + std::size_t(axis)]);
  }
  p.sampling = {c.rec.probe_time[0], c.rec.probe_time[1] - c.rec.probe_time[0]};
  p.position0 = c.rs.slabs.centre(l0);
  p.position1 = c.rs.slabs.centre(l1);
  p.extra_path = c.sys.box.length(2) - 2.0 * std::abs(p.position1 - p.position0);  // the wrapped-around pulse
  for (const auto& r : analysis::probe_wave_speeds(p))
    if (r.tof.method == analysis::TofMethod::kPeak) {
      REQUIRE(r.ok);
      return r.tof.speed;
    }
  FAIL("no peak estimate");
  return 0;
}

}  // namespace

TEST_CASE("a chain of equal spheres has the monatomic dispersion 2 sqrt(k/m) |sin(qd/2)|", "[verification][dem][waves]") {
  const int n = 32;
  const double a = test::kRadius, m = test::sphere_mass(), k = test::kStiffness;
  const double delta0 = 1e-6, d = 2 * a - delta0;  // pre-compressed: every contact closed
  System s;
  s.params.k_n = k;  // frictionless, undamped
  for (int i = 0; i < n; ++i) s.particles.add({2.5e-3, 2.5e-3, (i + 0.5) * d}, a, test::kDensity);
  s.box.lo = {0, 0, 0};
  s.box.hi = {5e-3, 5e-3, n * d};  // lateral images 5 mm > 2a apart: no lateral contact
  s.box.periodic = {true, true, true};
  s.list = NeighbourList(0.2 * a);
  const double u0 = 0.1 * delta0;  // the pulse: closes/opens overlaps by 10 %, never a contact
  s.particles.position[0].z += u0;
  const double dt = contact_time(k, 0.0, 0.5 * m) / 50, omega_top = 2 * std::sqrt(k / m);
  const double omega_1 = omega_top * std::sin(M_PI / n);
  const auto n_steps = static_cast<std::int64_t>(std::ceil(6.0 * 2 * M_PI / omega_1 / dt));  // 6 periods of q_1
  std::vector<Vec3> x0 = s.particles.position;
  x0[0].z -= u0;
  Engine e(s, dt);
  std::vector<std::vector<double>> modes(n / 2 + 1);
  for (std::int64_t step = 0; step <= n_steps; ++step) {
    if (step > 0) e.step();
    for (int j = 1; j <= n / 2; ++j) {
      double u_j = 0;  // U_j = Σ_i u_i cos(q_j z_i), z_i = i d
      for (int i = 0; i < n; ++i)
        u_j += s.box.minimum_image(s.particles.position[i] - x0[i]).z * std::cos(2 * M_PI * j * i / n);
      modes[j].push_back(u_j);
    }
  }
  for (int j = 1; j <= n / 2; ++j) {
    const std::vector<double> tz = zero_crossings(modes[j], dt);
    REQUIRE(tz.size() >= 10);
    const double omega = M_PI * double(tz.size() - 1) / (tz.back() - tz.front());  // half-periods between
    const double q = 2 * M_PI * j / (n * d);
    const double exact = omega_top * std::abs(std::sin(q * d / 2));
    const double tol = std::pow(exact * dt, 2) / 24 + 2e-5;
    const double verlet = 2 / dt * std::asin(exact * dt / 2);  // the integrator's exact discrete frequency
    INFO("mode " << j << ": omega " << omega << " rad/s, exact " << exact << ", relative " << omega / exact - 1);
    CHECK(std::abs(omega / exact - 1) < tol);
    CHECK(std::abs(omega / verlet - 1) < 2e-5);  // what remains is the crossing measurement
  }
}

TEST_CASE("a P shift gives sigma_zz and no sigma_xz", "[verification][dem][waves]") {
  const ColumnRun c = run_column(short_column("layer_shift", "z", "1.0e-7"));
  const double zz = max_change(c, 0, 2), xz = max_change(c, 0, 4);
  INFO("max |d sigma_zz| = " << zz << " Pa, max |d sigma_xz| = " << xz << " Pa");
  CHECK(zz > 0.01 * test::kSeedP0);  // the pulse is a few % of P0 (k A n_z² per contact vs k δ0)
  CHECK(xz < 1e-6 * zz);
}

TEST_CASE("an S shift or kick gives sigma_xz and sigma_zz only at second order", "[verification][dem][waves]") {
  for (const char* type : {"layer_shift", "layer_kick"}) {
    // Kick amplitude with the same displacement scale as the shift: v = ω_c A, ω_c = sqrt(k / m_ij).
    const double a = 1e-7, v = a * std::sqrt(test::kStiffness / (0.5 * test::sphere_mass()));
    const double amp = std::string(type) == "layer_kick" ? v : a;
    auto ratio = [&](double scale) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", scale * amp);
      const ColumnRun c = run_column(short_column(type, "x", text));
      const double zz = max_change(c, 0, 2), xz = max_change(c, 0, 4);
      INFO(type << " x " << scale << ": max |d sigma_xz| = " << xz << " Pa, max |d sigma_zz| = " << zz << " Pa");
      CHECK(xz > 0.005 * test::kSeedP0 * scale);
      return zz / xz;
    };
    const double r1 = ratio(1.0), r2 = ratio(0.5);
    INFO(type << ": sigma_zz / sigma_xz = " << r1 << " at A, " << r2 << " at A/2");
    // No linear part: a linear coupling would be O(1); the second-order (geometric) one is of order A/d = 5e-5.
    CHECK(r1 < 1e-3);
    CHECK(r2 / r1 == Approx(0.5).epsilon(0.1));  // second order: the ratio scales with A (10 %: third order)
  }
}

TEST_CASE("a spin about x gives omega_x and no omega_z", "[verification][dem][waves]") {
  const ColumnRun c = run_column(short_column("layer_spin", "x", "1.0"));
  const double wx = max_change(c, 1, 0), wz = max_change(c, 1, 2);
  INFO("max |omega_x| = " << wx << " rad/s, max |omega_z| = " << wz << " rad/s");
  CHECK(wx >= 1.0);  // the spun layer itself (1 rad/s)
  CHECK(wz < 1e-6 * wx);
}

TEST_CASE("Fig. 4 peak speeds change by < 0.2 % between dt = t_c/50 and t_c/100", "[verification][dem][waves]") {
  for (const char* dir : {"z", "x"}) {
    const double v50 = fig4_peak_speed(dir, 50), v100 = fig4_peak_speed(dir, 100);
    INFO("direction " << dir << ": v = " << v50 << " m/s (t_c/50), " << v100 << " m/s (t_c/100)");
    CHECK(std::abs(v50 / v100 - 1) < 2e-3);  // issue 3's requirement (measured 2e-4 for P, 7e-5 for S)
  }
}
