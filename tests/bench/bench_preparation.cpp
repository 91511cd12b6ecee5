// Benchmark (label bench, not in the default test run): preparing and relaxing a random polydisperse
// packing to P0 = 62 kPa with the seed's parameters (Mouraille & Luding §2.2: a ≈ 1 mm, ρ = 2000 kg/m³,
// k = 1e5 N/m, γ0 = 0.04 kg/s, k_t = 0.2 k), radii uniform in [0.9, 1.1] mm, fully periodic, loose RSA at
// φ0 = 0.3, frictionless preparation (μ_prep = 0 unless given), MD step dt = 4e-7 s (t_c/50), skin 0.2 mm
// (0.4 mm during the preparation, twice the list's, as the scene's default). Damped
// dynamics and FIRE are interleaved and repeated; the medians of the wall-clock times, their ratio and
// the packing statistics are printed, single thread. The CPU time of the thread is printed beside the
// wall-clock time: on a shared machine it leaves out the time spent waiting for a core.
//   bench_preparation [n=6000] [repeats=3] [mu_prep=0] [method=both|fire|damped] [seed=2024]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "dem/packing_preparation.h"
#include "dem/random_packing.h"

namespace {

gw::dem::PreparationReport prepare(std::size_t n, double mu, gw::dem::PreparationSpec::Method method,
                                   unsigned long seed) {
  gw::dem::System s;
  s.density = 2000;
  s.params.k_n = 1e5;
  s.params.k_t = 0.2e5;
  s.params.gamma_n = 0.04;
  s.list = gw::dem::NeighbourList(0.2e-3);
  gw::dem::RadiusDistribution d;
  d.a_min = 0.9e-3;
  d.a_max = 1.1e-3;
  gw::dem::PackingRng rng(seed);
  gw::dem::PlacementSpec place;
  gw::dem::place_random(gw::dem::sample_radii(d, n, rng), place, s.density, rng, s);
  gw::dem::PreparationSpec spec;
  spec.method = method;
  spec.pressure = 62e3;
  spec.mu = mu;
  spec.dt = 4e-7;
  spec.skin = 0.4e-3;  // twice the list's, as the scene's default
  spec.strain_rate = 500;
  spec.background_damping = 2e4;
  return gw::dem::prepare_packing(s, spec);
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void print(const char* name, const gw::dem::PreparationReport& r, double cpu) {
  const auto& st = r.stats;
  std::printf("  %-6s %s %7.2f s (CPU %.2f s)  steps %lld (compression %lld)  cycles %d  restarts %lld  phi %.4f  Z %.3f  "
              "Z' %.3f  rattlers %zu  p %.1f Pa  q/p %.4f  Ekin %.1e  Fmax %.1e  dP %.1e\n",
              name, r.converged ? "ok " : "NOT", r.seconds, cpu, static_cast<long long>(r.n_steps),
              static_cast<long long>(r.n_compression_steps), r.n_cycles, static_cast<long long>(r.n_fire_restarts),
              st.volume_fraction, st.coordination, st.coordination_no_rattlers, st.n_rattlers, st.pressure,
              st.stress_anisotropy, r.kinetic_ratio, r.force_ratio, r.pressure_error);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 6000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const double mu = argc > 3 ? std::atof(argv[3]) : 0.0;
  const std::string which = argc > 4 ? argv[4] : "both";
  const unsigned long seed = argc > 5 ? std::strtoul(argv[5], nullptr, 10) : 2024;
  using Method = gw::dem::PreparationSpec::Method;
  std::vector<double> t_fire, t_damped;
  for (int r = 0; r < repeats; ++r) {
    std::printf("repeat %d (N = %zu, mu_prep = %g, seed %lu):\n", r, n, mu, seed);
    if (which != "damped") {
      const double c0 = thread_cpu_seconds();
      const auto f = prepare(n, mu, Method::kFire, seed);
      print("fire", f, thread_cpu_seconds() - c0);
      t_fire.push_back(f.seconds);
    }
    if (which != "fire") {
      const double c0 = thread_cpu_seconds();
      const auto d = prepare(n, mu, Method::kDamped, seed);
      print("damped", d, thread_cpu_seconds() - c0);
      t_damped.push_back(d.seconds);
    }
  }
  if (!t_fire.empty() && !t_damped.empty())
    std::printf("median: fire %.2f s, damped %.2f s, speed-up %.2f\n", median(t_fire), median(t_damped),
                median(t_damped) / median(t_fire));
  return 0;
}
