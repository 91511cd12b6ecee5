// Benchmark (label bench, not in the default test run): what the probes cost a run as a user makes it.
// The seed's Fig. 4 scene (data/scenes/seed_fig4_periodic.toml, 6000 spheres, μ = 0.5, energies every
// 10 steps) runs `n_steps` steps through run_simulation, the time loop of dem_run, with the probes off
// (output.probe_every = 0), every 5 steps and every step; the three are interleaved and repeated so that
// a noisy shared machine affects them alike, and the medians of the thread's CPU time per particle-step
// and their ratios to the run without probes are printed.
//   bench_probes [n_steps=10000] [repeats=5] [scene=data/scenes/seed_fig4_periodic.toml]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "common/scene.h"
#include "bench_timing.h"
#include "dem/run_driver.h"
#include "dem/scene_setup.h"

namespace {

using gw::bench::median;
using gw::bench::thread_cpu_seconds;

/// CPU ns per particle-step of the run loop with probes every `probe_every` steps (0: none).
double run_ns(const std::string& scene_file, long n_steps, long probe_every) {
  gw::dem::System s;
  gw::dem::RunSettings rs;
  {
    gw::Scene scene = gw::Scene::from_file(scene_file);
    gw::dem::setup_from_scene(scene, s, rs);  // for the scene's dt
  }
  char duration[64];
  std::snprintf(duration, sizeof duration, "time.duration=%.17g", (double(n_steps) + 0.25) * rs.dt);
  gw::Scene scene = gw::Scene::from_file(scene_file, {duration, "output.probe_every=" + std::to_string(probe_every)});
  s = gw::dem::System{};
  rs = gw::dem::RunSettings{};
  gw::dem::setup_from_scene(scene, s, rs);
  gw::dem::RunRecord rec;
  const double c0 = thread_cpu_seconds();
  const gw::dem::RunResult res = gw::dem::run_simulation(s, rs, rec);
  const double cpu = thread_cpu_seconds() - c0;
  if (res.steps_done != n_steps) std::fprintf(stderr, "run stopped early: %s\n", res.message.c_str()), std::exit(1);
  return 1e9 * cpu / (double(n_steps) * double(s.particles.size()));
}

}  // namespace

int main(int argc, char** argv) {
  const long n_steps = argc > 1 ? std::atol(argv[1]) : 10000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::string scene = argc > 3 ? argv[3] : std::string(GW_SOURCE_DIR) + "/data/scenes/seed_fig4_periodic.toml";
  const long cadence[3] = {0, 5, 1};
  std::vector<double> t[3];
  for (int r = 0; r < repeats; ++r) {
    for (int c = 0; c < 3; ++c) t[c].push_back(run_ns(scene, n_steps, cadence[c]));
    std::printf("repeat %d: no probes %.1f ns, probes every 5 steps %.1f ns, every step %.1f ns (CPU per particle-step)\n",
                r, t[0].back(), t[1].back(), t[2].back());
  }
  const double m0 = median(t[0]), m5 = median(t[1]), m1 = median(t[2]);
  std::printf("median over %d repeats of %ld steps: no probes %.1f ns, every 5 steps %.1f ns (%.3f x), every step "
              "%.1f ns (%.3f x)\n",
              repeats, n_steps, m0, m5, m5 / m0, m1, m1 / m0);
  return 0;
}
