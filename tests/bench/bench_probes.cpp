// Benchmark (label bench, not in the default test run): what the probes, or the particle snapshots, cost
// a run as a user makes it. The seed's Fig. 4 scene (data/scenes/seed_fig4_periodic.toml, 6000 spheres,
// μ = 0.5, energies every 10 steps) runs `n_steps` steps through run_simulation, the time loop of dem_run,
// once per cadence of the sampling key (default output.probe_every at 0 = off, every 5 steps and every
// step; output.snapshot_every for the snapshots); the cadences are interleaved and repeated so that a
// noisy shared machine affects them alike, and the medians of the thread's CPU time per particle-step and
// their ratios to the first cadence are printed, with the wall time of writing the run file (write_run,
// what dem_run writes at the end, snapshots included) into a file under /tmp.
//   bench_probes [n_steps=10000] [repeats=5] [scene=data/scenes/seed_fig4_periodic.toml]
//                [key=output.probe_every] [cadences=0,5,1]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "bench_timing.h"
#include "common/h5_file.h"
#include "common/scene.h"
#include "dem/run_driver.h"
#include "dem/run_writer.h"
#include "dem/scene_setup.h"

namespace {

using gw::bench::median;
using gw::bench::thread_cpu_seconds;

struct Cost {
  double ns = 0;       ///< CPU ns per particle-step of the time loop
  double write_s = 0;  ///< wall seconds of write_run
};

/// The cost of a run with `key` = `every` (0: none).
Cost run_cost(const std::string& scene_file, long n_steps, const std::string& key, long every) {
  gw::dem::System s;
  gw::dem::RunSettings rs;
  {
    gw::Scene scene = gw::Scene::from_file(scene_file);
    gw::dem::setup_from_scene(scene, s, rs);  // for the scene's dt
  }
  char duration[64];
  std::snprintf(duration, sizeof duration, "time.duration=%.17g", (double(n_steps) + 0.25) * rs.dt);
  gw::Scene scene = gw::Scene::from_file(scene_file, {duration, key + "=" + std::to_string(every)});
  s = gw::dem::System{};
  rs = gw::dem::RunSettings{};
  gw::dem::setup_from_scene(scene, s, rs);
  gw::dem::RunRecord rec;
  const double c0 = thread_cpu_seconds();
  const gw::dem::RunResult res = gw::dem::run_simulation(s, rs, rec);
  const double cpu = thread_cpu_seconds() - c0;
  if (res.steps_done != n_steps) std::fprintf(stderr, "run stopped early: %s\n", res.message.c_str()), std::exit(1);
  const std::string out = "/tmp/bench_probes_" + std::to_string(getpid()) + ".h5";
  const auto w0 = std::chrono::steady_clock::now();
  {
    gw::h5::File f(out, gw::h5::File::Mode::kCreate);
    gw::dem::write_run(f, s, rs, rec, res, 0.0, 0.0);
    f.close();
  }
  const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  std::remove(out.c_str());
  return {1e9 * cpu / (double(n_steps) * double(s.particles.size())), write_s};
}

std::vector<long> parse_list(const std::string& text) {
  std::vector<long> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::atol(item.c_str()));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const long n_steps = argc > 1 ? std::atol(argv[1]) : 10000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::string scene = argc > 3 ? argv[3] : std::string(GW_SOURCE_DIR) + "/data/scenes/seed_fig4_periodic.toml";
  const std::string key = argc > 4 ? argv[4] : "output.probe_every";
  const std::vector<long> cadence = parse_list(argc > 5 ? argv[5] : "0,5,1");
  const std::size_t n_c = cadence.size();
  std::vector<std::vector<double>> ns(n_c), write_s(n_c), ratio(n_c);
  for (int r = 0; r < repeats; ++r) {
    std::printf("repeat %d:", r);
    for (std::size_t c = 0; c < n_c; ++c) {
      const Cost cost = run_cost(scene, n_steps, key, cadence[c]);
      ns[c].push_back(cost.ns), write_s[c].push_back(cost.write_s), ratio[c].push_back(cost.ns / ns[0].back());
      std::printf("  %s=%ld %.1f ns (write %.3f s)", key.c_str(), cadence[c], cost.ns, cost.write_s);
    }
    std::printf("  (CPU per particle-step)\n");
  }
  std::printf("median over %d repeats of %ld steps:", repeats, n_steps);
  for (std::size_t c = 0; c < n_c; ++c)
    std::printf("  %s=%ld %.1f ns (%.3f x, per-round ratio median), write %.3f s", key.c_str(), cadence[c],
                median(ns[c]), median(ratio[c]), median(write_s[c]));
  std::printf("\n");
  return 0;
}
