/// \file time_loop.cpp
/// See time_loop.h.
#include "continuum/time_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/memory_limit.h"
#include "common/scene.h"

namespace gw::continuum {
namespace {

bool finite(const std::array<double, 3>& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

/// Every value of a probe sample is finite.
bool finite(const ProbeSample& s) {
  bool ok = std::isfinite(s.time);
  for (const auto* v : {&s.wall_sigma_n, &s.wall_position})
    for (double x : *v) ok = ok && std::isfinite(x);
  for (const auto& a : s.stress)
    for (double x : a) ok = ok && std::isfinite(x);
  for (const auto* v : {&s.displacement, &s.velocity})
    for (const auto& a : *v) ok = ok && finite(a);
  return ok;
}

}  // namespace

StepBound step_bound(std::uint64_t n_dofs) {
  const double n = kMaxDofSteps / static_cast<double>(std::max<std::uint64_t>(n_dofs, 1));
  if (n >= kMaxSteps) return {};
  char why[120];
  std::snprintf(why, sizeof why, "%.4g (%.0e DoF-steps over %llu DoFs)", n, kMaxDofSteps,
                static_cast<unsigned long long>(n_dofs));
  return {n, why};
}

void check_run_length(const Scene& scene, const ColumnRun& run, const ElasticWaveSolver& solver) {
  check_step_count(scene, run.duration, solver.dt(), "continuum.dt", solver.dt_critical(), step_bound(solver.n_dofs()));
  // One sample: its time, a stress and a position per wall, 6 + 3 + 3 numbers per plane (ProbeRecorder).
  const double n_steps = std::ceil(run.duration / solver.dt());
  const double n_samples = run.probe_interval > 0.0 ? std::min(n_steps, run.duration / run.probe_interval + 1.0) : n_steps;
  const double numbers = 1.0 + 2.0 * double(solver.wall_names().size()) + 12.0 * double(run.problem.probe_z.size());
  char what[160];
  std::snprintf(what, sizeof what, "%.4g probe samples of %.0f numbers x 8 B, a lower bound", n_samples, numbers);
  check_memory(scene.file(), "continuum.probe_interval", 8.0 * numbers * n_samples, machine_memory_bytes(), what);
}

LoopOutcome run_time_loop(ElasticWaveSolver& solver, const ColumnRun& run, ProbeRecorder& rec,
                          const std::function<void(std::size_t, std::size_t, double)>& progress, FieldSeries* fields) {
  LoopOutcome out;
  out.n_steps = static_cast<std::size_t>(std::ceil(run.duration / solver.dt() - 1e-9));
  double next_probe = 0.0;
  ProbeSample sample;
  char why[200];
  for (std::size_t k = 1; k <= out.n_steps; ++k) {
    const double t = solver.time();
    const bool probe = t >= next_probe - 0.5 * solver.dt();
    solver.step(probe ? &sample : nullptr);
    out.steps_done = k;
    if (probe && !finite(sample)) {
      std::snprintf(why, sizeof why, "non-finite probe values at t = %.6e s (step %zu of %zu)", t, k, out.n_steps);
      out.stop_reason = why;
      break;
    }
    if (probe) {
      rec.add(sample);
      next_probe += run.probe_interval;
    }
    if (fields && run.snapshot_every > 0 && (k - 1) % run.snapshot_every == 0) fields->add(solver);
    if ((k % kStateCheckEvery == 0 || k == out.n_steps) && !finite(solver.mass_moment())) {
      std::snprintf(why, sizeof why, "non-finite state at t = %.6e s (after step %zu of %zu)", solver.time(), k, out.n_steps);
      out.stop_reason = why;
      break;
    }
    if (progress && (k % 200 == 1 || k == out.n_steps)) progress(k, out.n_steps, solver.time());
  }
  return out;
}

}  // namespace gw::continuum
