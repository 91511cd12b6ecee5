// Benchmark (label bench, not in the default test run): CPU time of the relaxed stiffness tensor
// (analysis/relaxed_stiffness.h, default solver) of a frictional disordered packing: the seed's regular
// packing (FCC along [001], a = 1 mm, k_n = 1e5 N/m, k_t = 0.2 k_n) with 5 % random vacancies and
// every centre jittered by up to ±1 % of d, contacts = pairs closer than d (so ~1/3 of the lattice
// contacts open and the network is disordered, z ≈ 5.7: the relaxation is non-trivial, C_xzxz ≈ 0.24
// affine; a regular packing would relax trivially). Fully periodic. Targets (issue 4): < 5 s for 6000
// particles, < 2 min for 100 000. Prints the CPU time of building the packing and the median CPU time of
// `repeats` runs (std::clock: the process's CPU time, less sensitive to other jobs on a shared machine).
// With check = 1 it also solves with ε = 1e-14 and prints the actual error of C against the estimate.
// Sizes: 10 × 10 × 60 (5700 particles after vacancies) and 26 × 26 × 160 (≈ 102 700).
//   bench_stiffness [n_layers_small=60] [n_xy_large=26] [n_layers_large=160] [repeats=3]
//                   [cluster_particles=64] [omega=0.9] [tolerance=1e-10] [check=0]
//   bench_stiffness RUN.h5 [repeats=3] [cluster_particles]   the fabric of a run file instead
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "analysis/fabric.h"
#include "analysis/relaxed_stiffness.h"

namespace an = gw::analysis;

namespace {

/// Regular packing n_xy × n_xy × n_layers with vacancies and jitter; contacts by a cell list.
an::Fabric disordered_packing(int n_xy, int n_layers, std::uint64_t seed) {
  const double a = 1e-3, d = 2 * a, h = d / std::sqrt(2.0), k_n = 1e5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.01 * d, 0.01 * d), keep(0.0, 1.0);
  an::Fabric fab;
  fab.hi = Eigen::Vector3d(n_xy * d, n_xy * d, n_layers * h);
  fab.periodic = {{true, true, true}};
  for (int l = 0; l < n_layers; ++l)
    for (int iy = 0; iy < n_xy; ++iy)
      for (int ix = 0; ix < n_xy; ++ix) {
        const double off = (l % 2) * 0.5 * d;
        if (keep(rng) < 0.05) continue;  // vacancy
        Eigen::Vector3d x((ix + 0.25) * d + off + u(rng), (iy + 0.25) * d + off + u(rng), (l + 0.5) * h + u(rng));
        fab.position.push_back(x);
      }
  const std::size_t n = fab.position.size();
  fab.radius.assign(n, a);
  fab.mass.assign(n, 2000 * 4.0 / 3.0 * M_PI * a * a * a);
  // Cell list with cells ≥ d along each axis.
  std::array<int, 3> nc{};
  for (int k = 0; k < 3; ++k) nc[static_cast<std::size_t>(k)] = std::max(3, static_cast<int>(fab.hi[k] / d));
  auto cell = [&](const Eigen::Vector3d& x, int k) {
    return std::min(nc[static_cast<std::size_t>(k)] - 1, static_cast<int>(x[k] / fab.hi[k] * nc[static_cast<std::size_t>(k)]));
  };
  std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(nc[0] * nc[1] * nc[2]));
  auto index = [&](int cx, int cy, int cz) {
    cx = (cx + nc[0]) % nc[0], cy = (cy + nc[1]) % nc[1], cz = (cz + nc[2]) % nc[2];
    return static_cast<std::size_t>((cz * nc[1] + cy) * nc[0] + cx);
  };
  for (std::size_t p = 0; p < n; ++p) cells[index(cell(fab.position[p], 0), cell(fab.position[p], 1), cell(fab.position[p], 2))].push_back(p);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& xi = fab.position[i];
    const int cx = cell(xi, 0), cy = cell(xi, 1), cz = cell(xi, 2);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          for (std::size_t j : cells[index(cx + dx, cy + dy, cz + dz)]) {
            if (j <= i) continue;
            Eigen::Vector3d l = xi - fab.position[j];
            for (int k = 0; k < 3; ++k) l[k] -= fab.hi[k] * std::round(l[k] / fab.hi[k]);  // minimum image
            const double len = l.norm();
            if (len >= d) continue;
            an::Contact c;
            c.i = static_cast<std::int64_t>(i);
            c.j = static_cast<std::int64_t>(j);
            c.branch = l;
            c.normal = l / len;
            c.overlap = d - len;
            c.f_n = k_n * c.overlap;
            c.f_t = Eigen::Vector3d::Zero();
            c.k_n = k_n;
            c.k_t = 0.2 * k_n;
            fab.contacts.push_back(c);
          }
  }
  return fab;
}

/// Largest |ΔC| of the Mandel matrices relative to the largest Mandel diagonal entry of C_affine.
double mandel_error(const an::RelaxedStiffness& r, const an::RelaxedStiffness& ref) {
  const an::Matrix6 a = an::to_mandel(ref.affine);
  return (an::to_mandel(r.relaxed) - an::to_mandel(ref.relaxed)).cwiseAbs().maxCoeff() / a.diagonal().maxCoeff();
}

void bench(const char* label, const an::Fabric& fab, int repeats, const an::RelaxOptions& opt, bool check) {
  std::vector<double> cpu;
  an::RelaxedStiffness r;
  for (int k = 0; k < repeats; ++k) {
    const std::clock_t t0 = std::clock();
    r = an::relaxed_stiffness(fab, {}, opt);
    cpu.push_back(static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC);
  }
  std::sort(cpu.begin(), cpu.end());
  std::printf("%s: %zu particles, %zu contacts (z = %.2f): relaxed stiffness median CPU %.3f s (min %.3f, max %.3f, "
              "%d runs), %zu clusters, %d CG iterations, residual %.2e, error estimate %.1e, "
              "C_xzxz relaxed/affine = %.4f\n",
              label, fab.n_particles(), fab.n_contacts(), 2.0 * fab.n_contacts() / fab.n_particles(),
              cpu[cpu.size() / 2], cpu.front(), cpu.back(), repeats, r.n_clusters, r.iterations, r.residual,
              r.error_estimate, r.relaxed(0, 2, 0, 2) / r.affine(0, 2, 0, 2));
  if (check) {  // the same tensor with ε = 1e-14: the actual error of C against the estimate
    an::RelaxOptions tight = opt;
    tight.tolerance = 1e-14;
    const an::RelaxedStiffness ref = an::relaxed_stiffness(fab, {}, tight);
    std::printf("%s: reference (tolerance 1e-14, %d iterations): max |dC| / max C_affine,cc = %.2e\n", label,
                ref.iterations, mandel_error(r, ref));
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]).size() > 3 && std::string(argv[1]).substr(std::string(argv[1]).size() - 3) == ".h5") {
    // A run file's fabric (e.g. a prepared random packing, dem_run with time.n_steps = 0): the relaxed
    // tensor of what the tool would be given, timed the same way.
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    an::RelaxOptions opt;
    if (argc > 3) opt.preconditioner.cluster_particles = std::atoi(argv[3]);
    bench(argv[1], an::read_fabric(argv[1]), repeats, opt, false);
    return 0;
  }
  const int n_layers_small = argc > 1 ? std::atoi(argv[1]) : 60;
  const int n_xy_large = argc > 2 ? std::atoi(argv[2]) : 26;
  const int n_layers_large = argc > 3 ? std::atoi(argv[3]) : 160;
  const int repeats = argc > 4 ? std::atoi(argv[4]) : 3;
  an::RelaxOptions opt;
  if (argc > 5) opt.preconditioner.cluster_particles = std::atoi(argv[5]);
  if (argc > 6) opt.preconditioner.omega = std::atof(argv[6]);
  if (argc > 7) opt.tolerance = std::atof(argv[7]);
  const bool check = argc > 8 && std::atoi(argv[8]) != 0;

  for (int k = 0; k < 2; ++k) {
    const std::clock_t t0 = std::clock();
    const an::Fabric fab = k == 0 ? disordered_packing(10, n_layers_small, 1) : disordered_packing(n_xy_large, n_layers_large, 2);
    std::printf("%s: packing built in %.2f s CPU\n", k == 0 ? "small" : "large",
                static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC);
    bench(k == 0 ? "small" : "large", fab, repeats, opt, check);
  }
  return 0;
}
