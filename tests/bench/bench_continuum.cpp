/// \file bench_continuum.cpp
/// Continuum solver benchmark (docs/benchmarks.md, "Continuum"); serial, one core.
///   bench_continuum [repeats] [fields]    (fields: only table 3)
/// 1. Throughput: DoF updates per second (n_dofs x steps / CPU time of the stepping) for p = 1, 2, 4 and
///    both time schemes on a column of ~1e5 DoFs.
/// 2. Work–precision: the seed's Fig. 2 geometry (10 x 10 x 60 layers of the regular packing, a = 1 mm,
///    k = 1e5 N/m, P0 = 62 kPa: h = (2a - delta)/sqrt(2), column 60 h) with an isotropic material of the
///    packing's affine c_P. C33 = 2 sqrt(2) k / d from the four 45-degree contacts per particle and layer
///    (k cos^2 45 x 4 / (d^2 h) per particle volume d^2 h, times h^2): c_P = sqrt(C33 / rho_bulk), rho_bulk
///    = m / (d^2 h). Drive: a Gaussian wall pulse of width tau = 2 t_h (t_h = h / c_P, a layer transit),
///    probes at z = 10 h and 50 h. Errors: arrival time (centroid of u_z at 50 h against t0 + 50 h/c_P)
///    relative to the travel time, and phase-velocity error at the pulse's centre frequency
///    (the phase slope between the two probes at f = 1/(2 pi tau)). Times: median CPU time over repeats.
/// 3. Field frames: the cost of one write_fields() (continuum.snapshot_every) against a step.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "continuum/elastic_wave_solver.h"

using namespace gw::continuum;

namespace {

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

const char* name(TimeScheme s) { return s == TimeScheme::kLeapfrog ? "leapfrog" : "fourth_order"; }

/// The Fig. 2 column: d, h [m], rho_bulk [kg/m^3], C33 [Pa], c_P [m/s].
struct Fig2 {
  double a = 1e-3, k = 1e5, p0 = 62e3, density = 2000.0;
  double d, h, rho, c33, c;
  Fig2() {
    const double cc = 2 * std::sqrt(2.0) * k / p0, b = 4 * a + cc;
    const double delta = 8 * a * a / (b + std::sqrt(b * b - 16 * a * a));  // dem/regular_packing.cpp
    d = 2 * a - delta;
    h = d / std::sqrt(2.0);
    rho = density * 4.0 / 3.0 * M_PI * a * a * a / (d * d * h);
    c33 = std::sqrt(2.0) * k / d;
    c = std::sqrt(c33 / rho);
  }
};

void throughput(int repeats) {
  std::printf("## DoF updates per second per core (column 4x4xN elements, ~1e5 DoFs)\n");
  std::printf("| p | scheme | n_dofs | steps | CPU s | DoF updates/s |\n|---|---|---|---|---|---|\n");
  for (unsigned p : {1u, 2u, 4u})
    for (TimeScheme s : {TimeScheme::kLeapfrog, TimeScheme::kFourthOrder}) {
      ColumnProblem pr;
      const unsigned per_plane = p * p;
      pr.n_cells = {{4, 4, 100000 / (3 * 16 * per_plane * p)}};
      pr.hi = {{0.04, 0.04, 0.01 * pr.n_cells[2]}};
      pr.degree = p;
      pr.stiffness = VoigtStiffness::isotropic(2.0, 1.0);
      pr.scheme = s;
      pr.drive = [](double t) { return 1e-6 * std::exp(-std::pow((t - 0.06) / 0.01, 2)); };
      std::vector<double> rates;
      ElasticWaveSolver solver(pr);
      const int steps = 200;
      for (int r = 0; r < repeats; ++r) {
        const double t0 = cpu_seconds();
        for (int i = 0; i < steps; ++i) solver.step();
        rates.push_back(static_cast<double>(solver.n_dofs()) * steps / (cpu_seconds() - t0));
      }
      std::printf("| %u | %s | %llu | %d | %.3f | %.3e |\n", p, name(s),
                  static_cast<unsigned long long>(solver.n_dofs()), steps,
                  static_cast<double>(solver.n_dofs()) * steps / median(rates), median(rates));
    }
}

/// What a field frame (continuum.snapshot_every) costs: write_fields() of the ~1e5-DoF 3-D column of the
/// throughput table (p = 2, 4; Lagrange cells, float32 VTU) against one step, CPU and wall time, medians.
void field_output(int repeats) {
  std::printf("## Field frames (ElasticWaveSolver::write_fields, one rank) against a step\n");
  std::printf("| p | n_dofs | step CPU ms | frame CPU ms | frame wall ms | frame / step (CPU) | frame MB |\n"
              "|---|---|---|---|---|---|---|\n");
  for (unsigned p : {2u, 4u}) {
    ColumnProblem pr;
    pr.n_cells = {{4, 4, 100000 / (3 * 16 * p * p * p)}};
    pr.hi = {{0.04, 0.04, 0.01 * pr.n_cells[2]}};
    pr.degree = p;
    pr.stiffness = VoigtStiffness::isotropic(2.0, 1.0);
    pr.drive = [](double t) { return 1e-6 * std::exp(-std::pow((t - 0.06) / 0.01, 2)); };
    ElasticWaveSolver solver(pr);
    std::vector<double> step_cpu, frame_cpu, frame_wall;
    const std::string stem = "/tmp/bench_continuum_fields";
    for (int r = 0; r < repeats; ++r) {
      double t0 = cpu_seconds();
      for (int i = 0; i < 50; ++i) solver.step();
      step_cpu.push_back((cpu_seconds() - t0) / 50);
      t0 = cpu_seconds();
      const auto w0 = std::chrono::steady_clock::now();
      solver.write_fields(stem);
      frame_cpu.push_back(cpu_seconds() - t0);
      frame_wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    }
    std::FILE* f = std::fopen((stem + ".0.vtu").c_str(), "rb");
    std::fseek(f, 0, SEEK_END);
    const double mb = static_cast<double>(std::ftell(f)) / 1e6;
    std::fclose(f);
    std::remove((stem + ".0.vtu").c_str()), std::remove((stem + ".pvtu").c_str());
    std::printf("| %u | %llu | %.2f | %.1f | %.1f | %.1f | %.2f |\n", p, static_cast<unsigned long long>(solver.n_dofs()),
                1e3 * median(step_cpu), 1e3 * median(frame_cpu), 1e3 * median(frame_wall),
                median(frame_cpu) / median(step_cpu), mb);
  }
}

struct Errors {
  double arrival, phase, cpu;
  unsigned long long n_dofs;
};

Errors fig2_run(unsigned p, double npw, TimeScheme s) {
  const Fig2 g;
  const double tau = 2 * g.h / g.c, t0 = 6 * tau, length = 60 * g.h;
  ColumnProblem pr;
  pr.hi = {{10 * g.d, 10 * g.d, length}};
  pr.degree = p;
  pr.stiffness = VoigtStiffness::isotropic(g.c33 / 3, g.c33 / 3);  // lambda = mu: C33 = lambda + 2 mu
  pr.rho = g.rho;
  pr.scheme = s;
  pr.far_end = FarEnd::kFree;
  pr.drive = [=](double t) { return 1e-7 * std::exp(-std::pow((t - t0) / tau, 2)); };
  pr.probe_z = {10 * g.h, 50 * g.h};
  // Mesh from nodes per wavelength at f_max = 3 / (2 pi tau) (Gaussian spectrum down to 1e-2).
  const double f_max = 3.0 / (2 * M_PI * tau);
  pr.n_cells = {{1, 1, static_cast<unsigned>(std::ceil(length * f_max * npw / (p * g.c)))}};
  const double t_end = t0 + (2 * length - 50 * g.h) / g.c - 6 * tau;  // before the free-end echo
  const double c0 = cpu_seconds();
  ElasticWaveSolver solver(pr);
  std::vector<ProbeSample> rec;
  while (solver.time() < t_end) {
    rec.emplace_back();
    solver.step(&rec.back());
  }
  const double cpu = cpu_seconds() - c0;
  double m0 = 0, m1 = 0;
  std::complex<double> u1 = 0, u2 = 0;
  const double omega = 1.0 / tau;
  for (std::size_t i = 1; i < rec.size(); ++i) {
    const double dt = rec[i].time - rec[i - 1].time, t = rec[i].time;
    const double f = rec[i].displacement[1][2];
    m0 += dt * f;
    m1 += dt * t * f;
    u1 += dt * rec[i].displacement[0][2] * std::exp(std::complex<double>(0, omega * t));
    u2 += dt * f * std::exp(std::complex<double>(0, omega * t));
  }
  const double travel = 50 * g.h / g.c, arrival = m1 / m0 - t0;
  // Phase delay between the probes at omega: c_phase = omega dz / dphi.
  // arg() wraps to (-pi, pi]; unwrap around the exact phase delay omega 40 h / c (valid for errors < pi).
  const double exact = omega * 40 * g.h / g.c, wrapped = std::arg(u2 / u1);  // U e^{i omega T} delay
  const double dphi = wrapped + 2 * M_PI * std::round((exact - wrapped) / (2 * M_PI));
  const double c_phase = omega * 40 * g.h / dphi;
  return {std::abs(arrival / travel - 1), std::abs(c_phase / g.c - 1), cpu, solver.n_dofs()};
}

void work_precision(int repeats) {
  const Fig2 g;
  std::printf("\n## Work-precision, seed Fig. 2 column (60 layers, h = %.4e m, c_P = %.2f m/s)\n", g.h, g.c);
  std::printf("| p | nodes/wavelength | scheme | n_dofs | CPU s (median) | arrival error | phase-velocity error |\n"
              "|---|---|---|---|---|---|---|\n");
  for (unsigned p : {1u, 2u, 4u})
    for (double npw : {6.0, 10.0, 16.0})
      for (TimeScheme s : {TimeScheme::kLeapfrog, TimeScheme::kFourthOrder}) {
        std::vector<double> cpu;
        Errors e{};
        for (int r = 0; r < repeats; ++r) {
          e = fig2_run(p, npw, s);
          cpu.push_back(e.cpu);
        }
        std::printf("| %u | %.0f | %s | %llu | %.3f | %.2e | %.2e |\n", p, npw, name(s), e.n_dofs, median(cpu),
                    e.arrival, e.phase);
      }
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  if (argc > 2 && std::string(argv[2]) == "fields") {  // only the field frames' table
    field_output(repeats);
    return 0;
  }
  throughput(repeats);
  work_precision(repeats);
  field_output(repeats);
  return 0;
}
