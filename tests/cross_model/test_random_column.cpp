// Cross-model: waves in a random polydisperse packing through every tool (issue 7: "the relaxed tensor is
// clearly below the affine one in shear; the measured DEM long-wave speeds agree with the relaxed
// prediction within a few percent, and the report shows both"; "polydispersity acting as a low-pass
// filter: the report's spectra at sender and receiver show it").
//
// Scene: data/scenes/random_column.toml — 2000 spheres, radii uniform in [0.9, 1.1] mm, compressed
// frictionlessly to 62 kPa in a periodic 1 : 1 : 8 box (≈ 6 × 6 × 47 diameters) and relaxed to a force
// ratio of 1e-6; the wave run has friction (μ = 0.5, k_t = 0.2 k_n) and no dashpots, so every loss of the
// coherent pulse is scattering by the disorder. A Hann-weighted kick of slabs 0 ± 3 (one slab per mean
// diameter) along z (P) and along x (S). Tools: dem_run → stiffness_from_fabric → continuum_wave (relaxed
// tensor) → wave_report, as the main job runs them.
//
// Tolerances.
// - DEM long-wave speed (report: mode fit of the slab displacements at k1 = 2π/L and 2 k1, Richardson to
//   k → 0) vs the relaxed Christoffel speed of the same contact network: 3 %. A disordered column's
//   standing wave n = 1 is not an eigenmode (the disorder couples it to others) and 2000 spheres sample
//   the tensor; measured +0.3 % (P) and +0.05 % (S, against the nearer of S1, S2).
// - The affine tensor, by contrast, is off by > 10 % (measured: P 15 %, S 22 %): the relaxation is the
//   physics, not a correction. Relaxed shear moduli below 0.8 × affine (measured 0.66–0.67).
// - The continuum with the relaxed tensor times its pulse at the relaxed speed within 0.5 % (measured
//   6e-5) and passes every frequency, |H| = 1 within 0.05 (lossless, non-dispersive at 10 nodes per
//   wavelength; measured 1e-4).
// - Between walls (second case): a random packing of 1000 spheres compressed by a stress-controlled top
//   wall (the seed's protocol) carries a pulse from the bottom wall (half-sine of 100 µs: f < 10 kHz,
//   wavelengths > 8 diameters, where the scattering is weak) to the top wall; its cross-correlation speed
//   is within 10 % of the relaxed Christoffel speed over the walls' volume (measured −4.8 %: the pulse
//   has a broad band and the wall signal is bipolar, so the estimator is biased a few percent; the
//   affine speed is 16 % above).
// - Low-pass: the DEM's |H| receiver/sender of the direct arrival averages 1 within 0.15 for wavelengths
//   above 20 mean diameters (measured 0.96; the window cut of a ringing coda leaves ~10 % ripple) and below
//   0.6 for wavelengths of 5–8 diameters (measured 0.25): scattering takes the short waves out of the
//   coherent pulse.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tool_run.h"

namespace {

const std::string kScene = std::string(GW_SOURCE_DIR) + "/data/scenes/random_column.toml";
const std::string kDemRun = GW_DEM_RUN_EXE, kStiffness = GW_STIFFNESS_EXE, kContinuum = GW_CONTINUUM_WAVE_EXE,
                  kReport = GW_WAVE_REPORT_EXE;
constexpr double kDiameter = 2.0e-3;  // mean sphere diameter of the scene [m]

nlohmann::json read_json(const std::string& path) {
  nlohmann::json j;
  std::ifstream(path) >> j;
  return j;
}

/// The reports of the P and S runs (and the P run's stiffness summary), made once.
struct Chain {
  nlohmann::json p, s, stiffness;
};

const Chain& chain() {
  static const Chain c = [] {
    const std::string log = "random_column.log", s_dir = " --set 'perturbation.direction=\"x\"'";
    REQUIRE(gw::test::run_tool(kDemRun + " " + kScene + " -o rc_p.h5 -q", log) == 0);
    REQUIRE(gw::test::run_tool(kDemRun + " " + kScene + " -o rc_s.h5 -q" + s_dir, log) == 0);
    REQUIRE(gw::test::run_tool(kStiffness + " rc_p.h5 -o rc_p.st.h5 --summary rc_p.st.json", log) == 0);
    REQUIRE(gw::test::run_tool(kStiffness + " rc_s.h5 -o rc_s.st.h5", log) == 0);
    REQUIRE(gw::test::run_tool(kContinuum + " " + kScene + " --stiffness rc_p.st.h5 -o rc_p.c.h5 -q", log) == 0);
    REQUIRE(gw::test::run_tool(kReport + " rc_p.h5 --stiffness rc_p.st.h5 --continuum rc_p.c.h5 -o rc_p_report --no-figures", log) == 0);
    REQUIRE(gw::test::run_tool(kReport + " rc_s.h5 --stiffness rc_s.st.h5 -o rc_s_report --no-figures", log) == 0);
    return Chain{read_json("rc_p_report/report.json"), read_json("rc_s_report/report.json"), read_json("rc_p.st.json")};
  }();
  return c;
}

/// The speed of the row with this source, method and wave in a report (NaN when absent).
double speed(const nlohmann::json& report, const std::string& source, const std::string& method, const std::string& wave) {
  for (const auto& r : report["speeds"])
    if (r["source"] == source && r["method"] == method && r["wave"] == wave) return r["speed"].get<double>();
  return std::nan("");
}

/// Mean |H| of a report's spectra entry of `model` over wavelengths v/f in [lambda_lo, lambda_hi] [m].
double mean_transfer(const nlohmann::json& report, const std::string& model, double v, double lambda_lo, double lambda_hi) {
  for (const auto& s : report["spectra"]) {
    if (s["model"] != model) continue;
    double sum = 0;
    int n = 0;
    for (std::size_t k = 1; k < s["frequency"].size(); ++k) {
      const double lambda = v / s["frequency"][k].get<double>();
      if (lambda >= lambda_lo && lambda <= lambda_hi) sum += s["transfer_magnitude"][k].get<double>(), ++n;
    }
    REQUIRE(n >= 3);
    return sum / n;
  }
  FAIL("no spectra of " << model);
  return 0;
}

}  // namespace

// One test case: CTest runs each case in its own process, and the chain takes ~30 s.
TEST_CASE("random column: relaxed below affine, DEM long waves at the relaxed speeds, the disorder a low-pass filter",
          "[cross_model][random]") {
  const nlohmann::json& st = chain().stiffness;
  for (int a = 0; a < 6; ++a) {
    const double affine = st["C_voigt_affine"][a][a].get<double>(), relaxed = st["C_voigt_relaxed"][a][a].get<double>();
    INFO("Voigt " << a << ": affine " << affine << ", relaxed " << relaxed);
    CHECK(relaxed < affine);
    if (a >= 3) CHECK(relaxed < 0.8 * affine);
  }
  const Chain& c = chain();
  const double p_dem = speed(c.p, "DEM", "mode fit k -> 0", "P"), s_dem = speed(c.s, "DEM", "mode fit k -> 0", "S");
  const double p_rel = speed(c.p, "Christoffel (relaxed)", "sqrt(C/rho)", "P");
  const double s1 = speed(c.s, "Christoffel (relaxed)", "sqrt(C/rho)", "S1"), s2 = speed(c.s, "Christoffel (relaxed)", "sqrt(C/rho)", "S2");
  const double s_rel = std::abs(s_dem - s1) < std::abs(s_dem - s2) ? s1 : s2;
  const double p_aff = speed(c.p, "Christoffel (affine)", "sqrt(C/rho)", "P");
  const double s_aff = speed(c.s, "Christoffel (affine)", "sqrt(C/rho)", s_rel == s1 ? "S1" : "S2");
  INFO("P: DEM " << p_dem << ", relaxed " << p_rel << ", affine " << p_aff << "; S: DEM " << s_dem << ", relaxed "
                 << s_rel << " (S1 " << s1 << ", S2 " << s2 << "), affine " << s_aff);
  CHECK(std::abs(p_dem / p_rel - 1) < 0.03);
  CHECK(std::abs(s_dem / s_rel - 1) < 0.03);
  CHECK(p_aff / p_dem - 1 > 0.10);
  CHECK(s_aff / s_dem - 1 > 0.10);
  WARN("random column long-wave DEM vs relaxed: P " << p_dem / p_rel - 1 << ", S " << s_dem / s_rel - 1
                                                   << "; affine vs DEM: P " << p_aff / p_dem - 1 << ", S " << s_aff / s_dem - 1);

  const double v_c = speed(c.p, "continuum", "peak", "P");
  INFO("continuum peak " << v_c << " vs relaxed Christoffel " << p_rel);
  CHECK(std::abs(v_c / p_rel - 1) < 5e-3);

  const double v = p_rel;
  const double dem_long = mean_transfer(c.p, "DEM", v, 20 * kDiameter, 1.0);
  const double dem_short = mean_transfer(c.p, "DEM", v, 5 * kDiameter, 8 * kDiameter);
  const double cont_long = mean_transfer(c.p, "continuum", v, 20 * kDiameter, 1.0);
  const double cont_short = mean_transfer(c.p, "continuum", v, 5 * kDiameter, 8 * kDiameter);
  INFO("|H| DEM: long " << dem_long << ", short " << dem_short << "; continuum: long " << cont_long << ", short " << cont_short);
  CHECK(std::abs(dem_long - 1) < 0.15);
  CHECK(dem_short < 0.6);
  CHECK(std::abs(cont_long - 1) < 0.05);
  CHECK(std::abs(cont_short - 1) < 0.05);
  WARN("random column |H| of the direct arrival: DEM " << dem_long << " (lambda > 20 d), " << dem_short
                                                       << " (5-8 d); continuum " << cont_long << ", " << cont_short);

  // Scattering attenuation (issue 19 item 3: "the disorder's scattering attenuation in the random column
  // shown against it"). The column has no dashpots, so its continuum (the relaxed tensor, no viscosity)
  // predicts alpha = 0, and the report's continuum transmits within 0.5 Np/m (measured <= 0.02: the
  // estimate's noise, receivers downstream of the kicked slabs, windowed alike); whatever the DEM loses
  // from the coherent slab-averaged wave between the same receivers is scattering by the disorder: on the
  // band the windows resolve (11–21 kHz, wavelengths 4–7 mean diameters) its mean alpha exceeds 10 Np/m,
  // twenty times that bound (measured 13–96 Np/m, mean ~40).
  const nlohmann::json& att = c.p["attenuation"];
  REQUIRE(att["models"].size() == 2);
  double dem_sum = 0;
  int dem_n = 0;
  for (const auto& m : att["models"])
    for (std::size_t i = 0; i < m["alpha"].size(); ++i) {
      const double a = m["alpha"][i].get<double>();
      INFO(m["model"].get<std::string>() << " f = " << m["frequency"][i].get<double>() << ": alpha " << a);
      if (m["model"] == "continuum") CHECK(std::abs(a) < 0.5);
      if (m["model"] == "DEM") dem_sum += a, ++dem_n;
    }
  REQUIRE(dem_n >= 5);
  CHECK(dem_sum / dem_n > 10.0);
}

TEST_CASE("random packing between walls: the wall pulse crosses at the relaxed P speed", "[cross_model][random]") {
  const std::string scene = "random_walls.toml", log = "random_walls.log";
  std::ofstream(scene) << "[material]\ndensity = 2000.0\nk_n = 1.0e5\ngamma_n = 0.04\nk_t_ratio = 0.2\nmu = 0.5\n"
                          "[packing]\ntype = \"random\"\nn_particles = 1000\nseed = 3\naspect = [1.0, 1.0, 4.0]\n"
                          "[packing.radii]\ndistribution = \"uniform\"\nmin = 0.9e-3\nmax = 1.1e-3\n"
                          "[packing.preparation]\nboundary = \"walls\"\npressure = 62.0e3\n"
                          "[walls.bottom]\nkind = \"moving\"\n"
                          "motion = { shape = \"half_sine\", amplitude = 1.0e-7, duration = 1.0e-4 }\n"
                          "[output]\nprobe_every = 5\n[time]\nduration = 1.0e-3\n";
  REQUIRE(gw::test::run_tool(kDemRun + " " + scene + " -o rw.h5 -q --summary rw.json", log) == 0);
  REQUIRE(gw::test::run_tool(kStiffness + " rw.h5 -o rw.st.h5 --summary rw.st.json", log) == 0);
  const nlohmann::json run = read_json("rw.json"), st = read_json("rw.st.json");
  CHECK(st["volume_kind"] == "walls");
  double v = 0;
  for (const auto& w : run["wave_speeds"])
    if (w["method"] == "cross_correlation") v = w["speed"].get<double>();
  const double relaxed = st["speeds"]["relaxed"]["P"].get<double>(), affine = st["speeds"]["affine"]["P"].get<double>();
  INFO("wall to wall " << v << " m/s, relaxed P " << relaxed << ", affine P " << affine);
  CHECK(std::abs(v / relaxed - 1) < 0.10);
  CHECK(affine / relaxed - 1 > 0.10);
}
