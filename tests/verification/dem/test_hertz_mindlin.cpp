// Verification of the Hertz–Mindlin law (dem/hertz_mindlin_law.h) against closed forms.
//
// Glass beads (E = 70 GPa, ν = 0.2, ρ = 2500 kg/m³, a = 0.1 mm): E* = E/(2(1 − ν²)) = 36.46 GPa, m =
// 1.0472e-8 kg. A head-on collision at relative speed v of two such grains (R* = a/2, m* = m/2) or of one
// on a wall (R* = a, m* = m) reaches δ_max = (15 m* v² / (16 E* √R*))^{2/5} and lasts, undamped,
// t_c = 2 (δ_max/v) ∫₀¹ (1 − x^{5/2})^{−1/2} dx = 2.9432 δ_max/v (Johnson 1985, §11.1); at v = 0.1 m/s
// δ_max = 3.25e-8 m and t_c = 0.96 µs for the pair. The dashpot of the law gives a restitution that does
// not depend on v (hertz_restitution.h), asserted at three speeds over two decades.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "analysis/effective_medium.h"
#include "common/errors.h"
#include "common/scene.h"
#include "dem/diagnostics.h"
#include "dem/engine.h"
#include "dem/hertz_restitution.h"
#include "dem/run_driver.h"
#include "dem/scene_setup.h"
#include "dem/stability.h"

using namespace gw;
using namespace gw::dem;

namespace {

constexpr double kE = 70e9, kNu = 0.2, kRho = 2500, kA = 1e-4;

/// ∫₀¹ (1 − x^p)^{−1/2} dx = Γ(1/p) Γ(1/2) / (p Γ(1/p + 1/2)) with p = 5/2.
double hertz_time_integral() {
  const double p = 2.5;
  return std::tgamma(1.0 / p) * std::sqrt(M_PI) / (p * std::tgamma(1.0 / p + 0.5));
}

std::string material(double restitution, double mu = 0.0) {
  return "[material]\nlaw = \"hertz_mindlin\"\ndensity = 2500.0\nyoungs_modulus = 70e9\npoisson_ratio = 0.2\n"
         "restitution = " + std::to_string(restitution) + "\nmu = " + std::to_string(mu) + "\n";
}

/// Two grains approaching head-on at relative speed `v`, a few steps apart (list packings have no walls:
/// the wall case takes the scene's law and replaces the particles, collide()).
std::string collision_scene(double v, double restitution, double dt) {
  const double gap = 3.37 * v * dt;
  std::string s = "[scene]\nname = \"hertz collision\"\n" + material(restitution) +
                  "[packing]\ntype = \"list\"\nbox_lo = [-0.002, -0.002, -0.002]\nbox_hi = [0.002, 0.002, 0.002]\n";
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "[[packing.particles]]\nposition = [0, 0, %.17g]\nradius = 1e-4\nvelocity = [0, 0, %.17g]\n"
                "[[packing.particles]]\nposition = [0, 0, %.17g]\nradius = 1e-4\nvelocity = [0, 0, %.17g]\n",
                -(kA + 0.5 * gap), 0.5 * v, kA + 0.5 * gap, -0.5 * v);
  s += buf;
  s += "[boundary]\nx = \"open\"\ny = \"open\"\nz = \"open\"\n";
  std::snprintf(buf, sizeof buf, "[time]\ndt = %.17g\nn_steps = 10\n", dt);
  return s + buf;
}

struct Collision {
  double t_c = 0, delta_max = 0, e = 0;
};

Collision collide(bool wall, double v, double restitution, double dt) {
  Scene sc = Scene::from_string(collision_scene(v, restitution, dt), "collision.toml");
  System s;
  RunSettings rs;
  setup_from_scene(sc, s, rs);
  REQUIRE(s.params.hertz_mindlin());
  if (wall) {  // one grain falling onto the plane z = 0 with the scene's law
    s.particles = Particles{};
    s.particles.add({0, 0, kA + 3.37 * v * dt}, kA, kRho);
    s.particles.velocity[0] = {0, 0, -v};
    Wall w;
    w.name = "floor", w.axis = 2, w.side = -1, w.area = 1.0;
    s.walls = {w};
    s.list = NeighbourList(0.2 * kA);
  }
  Engine e(s, dt);
  const auto overlap = [&] {
    return wall ? kA - s.particles.position[0].z : 2 * kA - (s.particles.position[1].z - s.particles.position[0].z);
  };
  const auto approach = [&] {
    return wall ? -s.particles.velocity[0].z : s.particles.velocity[0].z - s.particles.velocity[1].z;
  };
  const double v_in = approach();
  Collision c;
  double t_start = -1, t_end = -1, d_prev = overlap(), t_prev = s.time;
  for (int k = 0; k < 1000000 && t_end < 0; ++k) {
    e.step();
    const double d = overlap();
    c.delta_max = std::max(c.delta_max, d);
    if (t_start < 0 && d_prev <= 0 && d > 0) t_start = t_prev + (s.time - t_prev) * (-d_prev) / (d - d_prev);
    if (t_start >= 0 && d_prev > 0 && d <= 0) t_end = t_prev + (s.time - t_prev) * d_prev / (d_prev - d);
    d_prev = d, t_prev = s.time;
  }
  REQUIRE(t_end > t_start);
  REQUIRE(t_start >= 0);
  e.run(3);
  c.t_c = t_end - t_start;
  c.e = -approach() / v_in;
  return c;
}

/// Hertz's peak overlap and duration of an undamped collision.
Collision hertz(bool wall, double v) {
  const double m = kRho * 4.0 / 3.0 * M_PI * kA * kA * kA;
  const double e_star = kE / (2 * (1 - kNu * kNu)), r_star = wall ? kA : 0.5 * kA, m_star = wall ? m : 0.5 * m;
  Collision c;
  c.delta_max = std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  c.t_c = 2.0 * hertz_time_integral() * c.delta_max / v;
  c.e = 1.0;
  return c;
}

}  // namespace

TEST_CASE("Hertz collision: duration and peak overlap follow Hertz's closed forms, pair and wall", "[dem][hertz]") {
  CHECK(2.0 * hertz_time_integral() == Approx(2.9432).epsilon(1e-4));  // Johnson's constant
  for (bool wall : {false, true}) {
    const double v = 0.1;
    const Collision ref = hertz(wall, v);
    // 400 steps per contact: velocity Verlet's phase error (ω dt)²/24 ≈ 3e-6 and the peak's sampling error
    // (π/400)²/2 ≈ 3e-5 stay far below the 1e-3 asserted; the linear interpolation of the crossings is
    // exact to O(dt² δ̈), and δ̈ = 0 at δ = 0 for the undamped Hertz force.
    const Collision c = collide(wall, v, 1.0, ref.t_c / 400);
    INFO((wall ? "wall" : "pair") << ": t_c " << c.t_c << " vs " << ref.t_c << ", delta_max " << c.delta_max << " vs "
                                  << ref.delta_max << ", e " << c.e);
    CHECK(c.t_c == Approx(ref.t_c).epsilon(1e-3));
    CHECK(c.delta_max == Approx(ref.delta_max).epsilon(1e-4));
    CHECK(c.e == Approx(1.0).epsilon(1e-5));  // elastic: Verlet is time-reversible, the energy returns
  }
}

TEST_CASE("Hertz collision: the restitution asked for, independent of the impact speed", "[dem][hertz]") {
  for (double e_asked : {0.9, 0.5}) {
    for (bool wall : {false, true}) {
      for (double v : {0.01, 0.1, 1.0}) {
        const Collision ref = hertz(wall, v);
        const Collision c = collide(wall, v, e_asked, ref.t_c / 400);
        INFO((wall ? "wall" : "pair") << " v = " << v << ": e = " << c.e << " asked " << e_asked);
        // hertz_damping() inverts e(c) to ~1e-7 (its RK4 step); the DEM's dashpot sees the predicted
        // end-of-step velocity, a second-order scheme: measured +2.6e-5 (e = 0.9) and +5.3e-5 (e = 0.5) at
        // 400 steps per contact, the same at every speed to 1e-6. 2e-4 allows for it and fails a
        // velocity-dependent dashpot (γ_n constant would change e by tens of % over two decades of v).
        CHECK(c.e == Approx(e_asked).margin(2e-4));
      }
    }
  }
  // The mapping itself: e(c) inverts hertz_damping and falls with c.
  for (double e : {0.1, 0.3, 0.7, 0.95}) CHECK(hertz_restitution(hertz_damping(e, false), false) == Approx(e).margin(1e-9));
  CHECK(hertz_restitution(0.5, false) < hertz_restitution(0.2, false));
}

TEST_CASE("Hertz-Mindlin fcc under pressure: at rest, its stress the pressure, its contacts Hertz's", "[dem][hertz]") {
  for (const char* bz : {"periodic", "walls"}) {
    for (double pressure : {1e3, 1e6}) {
      std::string text = "[scene]\nname = \"hertz fcc\"\n" + material(0.5, 0.5) +
                         "[packing]\ntype = \"regular\"\nradius = 1e-4\nn_x = 4\nn_y = 4\nn_layers = 6\npressure = " +
                         std::to_string(pressure) + "\n[boundary]\nz = \"" + bz + "\"\n[time]\nn_steps = 10\n";
      Scene sc = Scene::from_string(text, "fcc.toml");
      System s;
      RunSettings rs;
      setup_from_scene(sc, s, rs);
      Engine e(s, rs.dt);
      e.run(200);
      double v_max = 0;
      for (const Vec3& v : s.particles.velocity) v_max = std::max(v_max, norm(v));
      // At rest: the forces balance to round-off (f_n·dt/m ≈ 1e-9 m/s per step at 1 MPa would show).
      INFO(bz << " P = " << pressure << ": v_max " << v_max << " m/s");
      CHECK(v_max < 1e-12);
      // Every contact is Hertz's at the overlap the packing was built with (analysis/effective_medium.h, an
      // independent statement of E*, G*, R*), pairs and walls alike.
      const analysis::ElasticGrain glass{kE, kNu};
      const Fabric fab = extract_fabric(s);
      // 12 contacts per grain; between walls the outer layers (4 × 4 grains each) have a wall for their
      // 4 outer neighbours.
      const bool walls = std::string(bz) == "walls";
      REQUIRE(fab.contacts.size() == 6 * s.particles.size() - (walls ? 4 * 16 : 0));
      REQUIRE(fab.wall_contacts.size() == (walls ? 2 * 16u : 0u));
      const auto hertz_like = [&](double r_partner, double overlap, double f_n, double k_n, double k_t) {
        const analysis::HertzContact h = analysis::hertz_contact(analysis::hertz_pair(glass, kA, glass, r_partner), overlap);
        // f_n holds the dashpot's γ_n δ̇ too: γ_n ≈ 5e-3 kg/s at 1 kPa on the residual v < 1e-12 m/s
        // (checked above) against F ≈ 1.4e-5 N is below 4e-10 relative.
        REQUIRE(f_n == Approx(h.force).epsilon(1e-9));
        REQUIRE(k_n == Approx(h.k_n).epsilon(1e-12));
        REQUIRE(k_t == Approx(h.k_t).epsilon(1e-12));
      };
      for (const auto& c : fab.contacts) hertz_like(kA, c.overlap, c.f_n, c.k_n, c.k_t);
      // A wall: a partner of the grains' material and infinite radius (R* = a; 1e300 m gives it in double).
      for (const auto& c : fab.wall_contacts) hertz_like(1e300, c.overlap, c.f_n, c.k_n, c.k_t);
      // The static stress σ = (1/V) Σ f ⊗ l over the periodic box is −P I; a wall carries P × area.
      if (std::string(bz) == "periodic") {
        const ContactSample sums = contact_sums(s);
        double trace = 0;
        for (std::size_t i = 0; i < s.particles.size(); ++i) trace += sums.stress[0][i] + sums.stress[1][i] + sums.stress[2][i];
        const double volume = s.box.length(0) * s.box.length(1) * s.box.length(2);
        CHECK(trace / (3.0 * volume) == Approx(pressure).epsilon(1e-10));
      } else {
        REQUIRE(s.walls.size() == 2);
        for (const Wall& w : s.walls) CHECK(std::abs(w.force) / w.area == Approx(pressure).epsilon(1e-10));
      }
    }
  }
}

TEST_CASE("Hertz-Mindlin scenes refuse the linear law's keys and a pressureless regular packing", "[dem][hertz]") {
  const auto fcc = [](const std::string& pressure) {
    return "[packing]\ntype = \"regular\"\nradius = 1e-4\nn_x = 4\nn_y = 4\nn_layers = 6\n" + pressure +
           "[boundary]\nz = \"periodic\"\n[time]\nn_steps = 10\n";
  };
  const auto error = [&](const std::string& text) -> std::string {
    try {
      Scene sc = Scene::from_string(text, "bad.toml");
      System s;
      RunSettings rs;
      setup_from_scene(sc, s, rs);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string p = "pressure = 1e4\n";
  CHECK(error(material(0.5) + "k_n = 1e5\n" + fcc(p)).find("material.k_n") != std::string::npos);
  CHECK(error(material(0.5) + fcc("")).find("packing.pressure") != std::string::npos);
  CHECK(error(material(0.05) + fcc(p)).find("material.restitution") != std::string::npos);
  std::string no_nu = material(0.5);
  no_nu.replace(no_nu.find("poisson_ratio = 0.2"), 19, "poisson_ratio = 0.5");
  CHECK(error(no_nu + fcc(p)).find("material.poisson_ratio") != std::string::npos);
}

// The stable dt of a Hertz–Mindlin packing falls as it is compressed (ω ∝ k_n^{1/2} ∝ δ^{1/4}): a column at
// 1 kPa run at 0.8 of its initial limit, squeezed slowly by a heavy top wall at 100 kPa (the limit falls
// by up to 100^{1/12} = 1.47), is stopped (blow-up, output kept) once its stiffest contact needs a
// smaller dt, checked every 10 steps, before the integrator has gone unstable; the same run with the top
// wall fixed goes to its end.
TEST_CASE("Hertz-Mindlin: dt is rechecked as the packing stiffens", "[dem][hertz]") {
  for (bool squeeze : {false, true}) {
    std::string text = "[scene]\nname = \"squeezed\"\n" + material(0.5, 0.5) +
                       "[packing]\ntype = \"regular\"\nradius = 1e-4\nn_x = 4\nn_y = 4\nn_layers = 6\npressure = 1e3\n"
                       "[boundary]\nz = \"walls\"\n[time]\nn_steps = 4000\n";
    if (squeeze) text += "[walls.top]\nkind = \"stress\"\nstress = 1e5\nmass = 1e-4\n";
    Scene sc = Scene::from_string(text, "squeeze.toml");
    System s;
    RunSettings rs;
    setup_from_scene(sc, s, rs);
    { Engine prepare(s, rs.dt); }
    const StabilityReport st = estimate_stability(s);
    rs.dt = 0.8 * st.dt_critical;
    rs.dt_critical = st.dt_critical;
    rs.check_every = 10;
    RunRecord rec;
    const RunResult res = run_simulation(s, rs, rec, RunHooks{});
    INFO((squeeze ? "squeezed: " : "fixed: ") << res.message);
    CHECK(res.blew_up == squeeze);
    if (squeeze) CHECK(res.message.find("stiffened") != std::string::npos);
    if (squeeze) CHECK(res.steps_done < rs.n_steps);
  }
}
