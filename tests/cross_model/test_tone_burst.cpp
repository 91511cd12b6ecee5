// Cross-model: attenuation and dispersion of a tone burst (issue 19 item 3: "a tone burst (5–30 kHz)
// through the DEM and through the continuum with the homogenized Kelvin–Voigt viscosity, alpha(f) and
// v(f) agreeing within a stated tolerance where the continuum applies").
//
// Scene: data/scenes/tone_burst_walls.toml — the seed's frictional regular column (gamma_n = 0.04 kg/s)
// between walls, 180 layers; the bottom wall moves by a 4-cycle tone burst; receivers are every layer
// from 20 to 100 (DEM) or the two probe planes at layers 20 and 100 (continuum), windowed alike between
// the first possible arrival and the echo (analysis/wall_burst.h).
//
// References: the layer chain of the DEM's own contacts (analysis/damped_waves.h: exact for the lattice
// along z, dashpots included) and the Kelvin–Voigt continuum with C_zzzz and eta_zzzz of
// stiffness_from_fabric (affine: exact for this Bravais lattice's long waves) and rho_bulk.
//
// Tolerances (measured values at 8–36 kHz in brackets).
// - DEM vs the chain, every carrier (5, 10, 30 kHz) at 0.8, 1 and 1.2 f0: the DEM integrates the chain
//   with velocity Verlet at dt = 4e-7 s, whose phase error is (w dt)^2 / 24 and whose dashpot sees the
//   predicted velocity; both leave relative errors O((w dt)^2) (w dt = 0.09 at 36 kHz). alpha within
//   (w dt)^2 / 2 relative + 1e-3 Np/m [1.5e-4 at 10 kHz, 1.4e-3 at 30 kHz, against a bound of 2.8e-3
//   there], v_p within (w dt)^2 / 12 + 1e-4 [2.8e-4 at 30 kHz], v_g within 2e-3 (the group delay is a
//   difference of phases 2e-3 f apart: its noise is larger) [8e-4].
// - The undamped continuum transmits every frequency: |alpha| <= 1e-3 Np/m, i.e. |H| = 1 within 1.1e-4
//   over the 0.113 m between receivers [<= 3e-4 Np/m]: the estimate's noise floor, which makes the
//   test's claim that the windowing creates no attenuation of its own.
// - The Kelvin–Voigt continuum vs its exact alpha = Im k, k = w sqrt(rho / (C - i w eta)), with its own
//   C, eta and rho: within 1 % + 1e-3 Np/m and v_p within 1e-3 (10 nodes per wavelength at degree 4 and
//   the fourth-order scheme; the mesh is fitted to the burst's highest frequency).
// - DEM vs the Kelvin–Voigt continuum "where the continuum applies": for kh <= 0.4 (k h the wave number
//   times the layer spacing: f <= 10.8 kHz) the chain departs from the continuum as
//   k(chain) = k(KV) (1 + (kh)^2 / 24 + ...), i.e. alpha by (kh)^2 / 8 and v_p by (kh)^2 / 24. Checked
//   within (kh)^2 / 4 (alpha) and (kh)^2 / 12 (v_p) [2.0 % and 0.6 % at 10 kHz]. Above, the continuum
//   does not apply: at 30 kHz the DEM's alpha is 1.2 times the continuum's and v_p 5.7 % lower, which
//   the test asserts as well (the chain, not the continuum, is the reference there).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/damped_waves.h"
#include "analysis/fabric.h"
#include "analysis/probe_series.h"
#include "analysis/stiffness_reader.h"
#include "analysis/wall_burst.h"
#include "common/h5_file.h"
#include "tool_run.h"

using namespace gw::analysis;

namespace {

const std::string kScene = std::string(GW_SOURCE_DIR) + "/data/scenes/tone_burst_walls.toml";
const std::string kDemRun = GW_DEM_RUN_EXE, kStiffness = GW_STIFFNESS_EXE, kContinuum = GW_CONTINUUM_WAVE_EXE;

std::string burst_set(double f0) {
  char s[128];
  std::snprintf(s, sizeof s, " --set walls.bottom.motion.duration=%.17g", 4.0 / f0);
  return s;
}

}  // namespace

TEST_CASE("tone bursts through the DEM, the layer chain and the Kelvin–Voigt continuum", "[cross_model][attenuation]") {
  const std::string dir = "tone_burst_out";
  REQUIRE(gw::test::run_tool("mkdir -p " + dir) == 0);
  const std::vector<double> carriers{5e3, 1e4, 3e4};
  for (double f0 : carriers) {
    const std::string tag = dir + "/f" + std::to_string(static_cast<int>(f0));
    REQUIRE(gw::test::run_tool(kDemRun + " " + kScene + " -o " + tag + ".h5 -q" + burst_set(f0), tag + ".dem.log") == 0);
    if (f0 == carriers.front())
      REQUIRE(gw::test::run_tool(kStiffness + " " + tag + ".h5 -o " + dir + "/stiffness.h5 --volume layers:20..160",
                                 dir + "/stiffness.log") == 0);
    for (const std::string visc : {"from-stiffness", "none"})
      REQUIRE(gw::test::run_tool(kContinuum + " " + kScene + " --stiffness " + dir + "/stiffness.h5 --tensor affine --viscosity " +
                                     visc + " -o " + tag + "." + visc + ".h5 -q" + burst_set(f0),
                                 tag + ".continuum.log") == 0);
  }
  const Fabric fabric = read_fabric(dir + "/f10000.h5");
  // A particle in the middle of the column (layer 90 of 180, 16 per layer: index 90 * 16 in layer order).
  const LayerChain chain = layer_chain(fabric, 90 * 16, 2);
  const double c_ref = chain.long_wave_speed();
  WallBurstSetup setup;
  setup.position0 = 0.02899;
  setup.position1 = 0.14213;
  setup.reference_speed = c_ref;
  setup.margin = 2e-5;
  // The continuum's own C_zzzz, eta_zzzz and rho (read back from its file: what it ran with).
  const gw::h5::File cf(dir + "/f10000.from-stiffness.h5", gw::h5::File::Mode::kRead);
  const double C33 = cf.read_double("continuum/C_voigt")[2 * 6 + 2], eta33 = cf.read_double("continuum/eta_voigt")[2 * 6 + 2];
  const double rho = cf.get_attr_double("continuum", "rho");
  const double dt = 4e-7;
  for (double f0 : carriers) {
    const std::string tag = dir + "/f" + std::to_string(static_cast<int>(f0));
    const std::vector<double> freqs{0.8 * f0, f0, 1.2 * f0};
    const WallBurstResult dem = measure_wall_burst(read_probe_series(tag + ".h5"), setup, freqs);
    const WallBurstResult kv = measure_wall_burst(read_probe_series(tag + ".from-stiffness.h5"), setup, freqs);
    const WallBurstResult el = measure_wall_burst(read_probe_series(tag + ".none.h5"), setup, freqs);
    CHECK_FALSE(dem.record_limited);
    CHECK(dem.receivers.size() == 81);  // every layer from 20 to 100
    CHECK(kv.receivers.size() == 2);    // the continuum's two probe planes
    for (std::size_t i = 0; i < freqs.size(); ++i) {
      const double w = 2 * M_PI * freqs[i];
      const DampedWave ref = chain_wave(chain, w), cont = kelvin_voigt_wave(C33, eta33, rho, w);
      const AttenuationPoint &d = dem.points[i], &c = kv.points[i], &e = el.points[i];
      INFO("f = " << freqs[i] << " Hz: DEM alpha " << d.alpha << " v_p " << d.phase_velocity << " v_g " << d.group_velocity
                  << "; chain " << ref.alpha << ", " << ref.phase_velocity << ", " << ref.group_velocity << "; KV continuum "
                  << c.alpha << ", " << c.phase_velocity << " (exact " << cont.alpha << ", " << cont.phase_velocity
                  << "); undamped continuum alpha " << e.alpha);
      const double wdt2 = (w * dt) * (w * dt);
      CHECK(std::abs(d.alpha - ref.alpha) <= 0.5 * wdt2 * ref.alpha + 1e-3);
      CHECK(std::abs(d.phase_velocity / ref.phase_velocity - 1) <= wdt2 / 12 + 1e-4);
      CHECK(std::abs(d.group_velocity / ref.group_velocity - 1) <= 2e-3);
      CHECK(std::abs(e.alpha) <= 1e-3);
      CHECK(std::abs(c.alpha - cont.alpha) <= 1e-2 * cont.alpha + 1e-3);
      CHECK(std::abs(c.phase_velocity / cont.phase_velocity - 1) <= 1e-3);
      const double kh = ref.wavenumber * chain.spacing;
      if (kh <= 0.4) {
        CHECK(std::abs(d.alpha / c.alpha - 1) <= kh * kh / 4);
        CHECK(std::abs(d.phase_velocity / c.phase_velocity - 1) <= kh * kh / 12);
      }
    }
    if (f0 == 3e4) {  // beyond the continuum: the lattice's dispersion and its stronger damping show
      CHECK(dem.points[1].alpha > 1.1 * kv.points[1].alpha);
      CHECK(dem.points[1].phase_velocity < 0.96 * kv.points[1].phase_velocity);
    }
  }
}
