// Uses grainwave through its installed headers and libraries only, as another project would:
//   consumer SCENE.toml
// 1. dem: reads a shipped scene, runs 200 steps of it (the scene's own perturbation and probes), and
//    checks that the run completed with finite energies and the probes it asked for;
// 2. analysis: the Christoffel P and S speeds of an isotropic tensor against sqrt((λ+2μ)/ρ), sqrt(μ/ρ)
//    (1e-12: an exact symmetric eigenproblem, round-off only);
// 3. continuum (when installed): a 1-D periodic column started from a sine displacement conserves the
//    scheme's discrete energy over 100 steps (1e-10 relative: exact for leapfrog up to round-off).
// Exit 0 when every check holds, 1 with a message otherwise.
#include <cmath>
#include <cstdio>
#include <exception>

#include "analysis/christoffel.h"
#include "analysis/tensor4.h"
#include "common/scene.h"
#include "dem/run_driver.h"
#include "dem/scene_setup.h"
#include "dem/system.h"
#ifdef CONSUMER_WITH_CONTINUUM
#include "continuum/elastic_wave_solver.h"
#endif

namespace {

int failures = 0;

void check(bool ok, const char* what, double value) {
  std::printf("%s %s: %.9g\n", ok ? "ok  " : "FAIL", what, value);
  if (!ok) ++failures;
}

void dem_steps(const char* scene_file) {
  gw::Scene scene = gw::Scene::from_file(scene_file);
  gw::dem::System system;
  gw::dem::RunSettings settings;
  gw::dem::setup_from_scene(scene, system, settings);
  settings.n_steps = 200;
  gw::dem::RunRecord record;
  const gw::dem::RunResult r = gw::dem::run_simulation(system, settings, record);
  check(r.steps_done == 200 && !r.blew_up, "dem steps done", double(r.steps_done));
  check(std::isfinite(r.energy_final) && r.energy_final > 0, "dem final energy [J]", r.energy_final);
  const auto expected = settings.probe_every > 0 ? std::size_t(200 / settings.probe_every) : 0;
  check(record.probe_time.size() >= expected, "dem probe samples", double(record.probe_time.size()));
}

void christoffel_speeds() {
  const double lambda = 2e8, mu = 1e8, rho = 1600;
  const gw::analysis::ChristoffelWaves w =
      gw::analysis::christoffel(gw::analysis::isotropic_tensor(lambda, mu), rho, Eigen::Vector3d(0, 0, 1));
  const double vp = std::sqrt((lambda + 2 * mu) / rho), vs = std::sqrt(mu / rho);
  check(std::abs(w.waves[0].speed / vp - 1) < 1e-12, "Christoffel P speed [m/s]", w.waves[0].speed);
  check(std::abs(w.waves[2].speed / vs - 1) < 1e-12, "Christoffel S speed [m/s]", w.waves[2].speed);
}

#ifdef CONSUMER_WITH_CONTINUUM
void continuum_energy() {
  gw::continuum::ColumnProblem p;
  p.hi = {1e-2, 1e-2, 0.1};
  p.n_cells = {1, 1, 32};
  p.lateral = gw::continuum::Lateral::kUniform;
  p.periodic_z = true;
  p.stiffness = gw::continuum::VoigtStiffness::isotropic(2e8, 1e8);
  p.rho = 1600;
  p.initial.displacement = [](const std::array<double, 3>& x) {
    return std::array<double, 3>{0.0, 0.0, 1e-6 * std::sin(2 * M_PI * x[2] / 0.1)};
  };
  gw::continuum::ElasticWaveSolver solver(p);
  solver.step();
  const double e0 = solver.energy();
  for (int n = 0; n < 100; ++n) solver.step();
  check(e0 > 0 && std::abs(solver.energy() / e0 - 1) < 1e-10, "continuum energy after 100 steps / start",
        solver.energy() / e0);
}
#endif

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENE.toml\n");
    return 2;
  }
  try {
    dem_steps(argv[1]);
    christoffel_speeds();
#ifdef CONSUMER_WITH_CONTINUUM
    continuum_energy();
#endif
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
