// Benchmark (label bench, not in the default test run): ns per particle-step of the DEM engine on the
// seed's regular packing (Mouraille & Luding §2.2): 10 × 10 × 60 = 6000 particles, fully periodic,
// a = 1 mm, ρ = 2000 kg/m³, k = 1e5 N/m, γ0 = 0.04 kg/s, P0 = 62 kPa, dt = 4e-7 s, single thread.
// Frictional (μ = 0.5, k_t = 0.2 k) and frictionless runs are interleaved, each repeated, and the
// medians and their ratio are printed, so that a noisy shared machine affects both alike.
//   bench_dem [n_steps=10000] [repeats=5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "dem/engine.h"
#include "dem/regular_packing.h"

namespace {

gw::dem::System make_system(double mu) {
  gw::dem::System s;
  s.params.k_n = 1e5;
  s.params.k_t = 0.2e5;
  s.params.gamma_n = 0.04;
  s.params.mu = mu;
  gw::dem::RegularPackingSpec spec;
  spec.pressure = 62e3;
  spec.periodic_z = true;
  gw::dem::build_regular_packing(spec, s.params.k_n, s);
  s.list = gw::dem::NeighbourList(0.2e-3);
  // A small random velocity field (1e-4 m/s) so the springs and rotations do real work.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1e-4);
  for (auto& v : s.particles.velocity) v = {g(rng), g(rng), g(rng)};
  return s;
}

double ns_per_particle_step(double mu, long n_steps) {
  gw::dem::System s = make_system(mu);
  gw::dem::Engine engine(s, 4e-7);
  const auto t0 = std::chrono::steady_clock::now();
  engine.run(n_steps);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return 1e9 * sec / (double(n_steps) * double(s.particles.size()));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const long n_steps = argc > 1 ? std::atol(argv[1]) : 10000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  std::vector<double> fr, fl;
  for (int r = 0; r < repeats; ++r) {
    fr.push_back(ns_per_particle_step(0.5, n_steps));
    fl.push_back(ns_per_particle_step(0.0, n_steps));
    std::printf("repeat %d: frictional %.1f ns, frictionless %.1f ns per particle-step\n", r, fr.back(), fl.back());
  }
  std::printf("median over %d repeats of %ld steps, 6000 particles: frictional %.1f ns, frictionless %.1f ns, "
              "ratio %.2f\n",
              repeats, n_steps, median(fr), median(fl), median(fr) / median(fl));
  return 0;
}
