// Benchmark (label bench, not in the default test run): ns per particle-step of the DEM engine on the
// seed's regular packing (Mouraille & Luding §2.2): 10 × 10 × 60 = 6000 particles, fully periodic,
// a = 1 mm, ρ = 2000 kg/m³, k = 1e5 N/m, γ0 = 0.04 kg/s, P0 = 62 kPa, dt = 4e-7 s, single thread.
// Frictional (μ = 0.5, k_t = 0.2 k) and frictionless runs are interleaved, each repeated, and the
// medians and their ratio are printed, so that a noisy shared machine affects both alike. Both the wall
// time and the CPU time of the thread are reported: on a machine shared with other jobs the CPU time
// leaves out the time the thread waited for a core.
// With a packing file (packing.h5, e.g. from data/scenes/random_periodic_p0.toml) each repeat also runs
// the frictional scene on that packing (same material, skin 0.2 a_min as dem_run, the same random
// velocities), and the ratio of its CPU-time median to the lattice's is printed.
// Each repeat also runs the frictional lattice with Hertz–Mindlin contacts (dem/hertz_mindlin_law.h;
// glass-like E* = 36.5 GPa, G* = 8.1 GPa, no dashpots: k_n ≈ 7e5 N/m at the lattice's 62 kPa overlap, dt
// 4e-7 s still stable), and the ratio of its CPU-time median to the linear law's is printed.
//   bench_dem [n_steps=10000] [repeats=5] [packing.h5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "bench_timing.h"
#include "dem/engine.h"
#include "dem/packing_file.h"
#include "dem/regular_packing.h"

namespace {

using gw::bench::median;
using gw::bench::thread_cpu_seconds;

/// The lattice, or the packing of `file` when given.
gw::dem::System make_system(double mu, const std::string& file = "", bool hertz = false) {
  gw::dem::System s;
  s.params.k_n = 1e5;
  s.params.k_t = 0.2e5;
  s.params.gamma_n = 0.04;
  s.params.mu = mu;
  if (hertz) {
    s.params.law = gw::dem::ContactLawKind::kHertzMindlin;
    s.params.hm.e_star = 3.646e10, s.params.hm.g_star = 8.1e9, s.params.hm.density = 2000;
  }
  if (file.empty()) {
    gw::dem::RegularPackingSpec spec;
    spec.pressure = 62e3;
    spec.periodic_z = true;
    gw::dem::build_regular_packing(spec, s.params, s);
    s.list = gw::dem::NeighbourList(0.2e-3);
  } else {
    gw::dem::read_packing_file(file, 2000.0, s, file, "packing");
    s.list = gw::dem::NeighbourList(0.2 * *std::min_element(s.particles.radius.begin(), s.particles.radius.end()));
  }
  // A small random velocity field (1e-4 m/s) so the springs and rotations do real work.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1e-4);
  for (auto& v : s.particles.velocity) v = {g(rng), g(rng), g(rng)};
  return s;
}

/// Wall and CPU time of n_steps [ns per particle-step].
struct Timing {
  double wall = 0, cpu = 0;
};

Timing ns_per_particle_step(double mu, long n_steps, const std::string& file = "", bool hertz = false) {
  gw::dem::System s = make_system(mu, file, hertz);
  gw::dem::Engine engine(s, 4e-7);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  engine.run(n_steps);
  const double cpu = thread_cpu_seconds() - c0;
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double per = 1e9 / (double(n_steps) * double(s.particles.size()));
  return {per * sec, per * cpu};
}

}  // namespace

int main(int argc, char** argv) {
  const long n_steps = argc > 1 ? std::atol(argv[1]) : 10000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  const std::string packing = argc > 3 ? argv[3] : "";
  std::vector<double> fr, fl, fr_cpu, fl_cpu, rp_cpu, hm_cpu;
  for (int r = 0; r < repeats; ++r) {
    const Timing a = ns_per_particle_step(0.5, n_steps), b = ns_per_particle_step(0.0, n_steps);
    fr.push_back(a.wall), fr_cpu.push_back(a.cpu), fl.push_back(b.wall), fl_cpu.push_back(b.cpu);
    std::printf("repeat %d: frictional %.1f ns (CPU %.1f), frictionless %.1f ns (CPU %.1f) per particle-step", r,
                a.wall, a.cpu, b.wall, b.cpu);
    const Timing h = ns_per_particle_step(0.5, n_steps, "", true);
    hm_cpu.push_back(h.cpu);
    std::printf("; Hertz-Mindlin frictional %.1f ns (CPU %.1f)", h.wall, h.cpu);
    if (!packing.empty()) {
      const Timing c = ns_per_particle_step(0.5, n_steps, packing);
      rp_cpu.push_back(c.cpu);
      std::printf("; packing, frictional %.1f ns (CPU %.1f)", c.wall, c.cpu);
    }
    std::printf("\n");
  }
  std::printf("median over %d repeats of %ld steps, 6000 particles: frictional %.1f ns, frictionless %.1f ns, "
              "ratio %.2f\n",
              repeats, n_steps, median(fr), median(fl), median(fr) / median(fl));
  std::printf("CPU time medians: frictional %.1f ns, frictionless %.1f ns\n", median(fr_cpu), median(fl_cpu));
  std::printf("Hertz-Mindlin frictional: CPU time median %.1f ns, %.2f x the linear law's\n", median(hm_cpu),
              median(hm_cpu) / median(fr_cpu));
  if (!packing.empty())
    std::printf("packing %s, frictional: CPU time median %.1f ns, %.2f x the lattice's\n", packing.c_str(),
                median(rp_cpu), median(rp_cpu) / median(fr_cpu));
  return 0;
}
