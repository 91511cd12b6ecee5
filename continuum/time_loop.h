#pragma once
/// \file time_loop.h
/// The time loop of a column run: steps, probe samples every probe interval, and the stop at a
/// numerical blow-up (a non-finite sample or state) with the samples taken before it kept, so that the
/// app writes them (README: exit 4, the output up to that step kept). No deal.II types.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "common/step_count.h"
#include "continuum/column_setup.h"
#include "continuum/field_series.h"
#include "continuum/probe_writer.h"

namespace gw::continuum {

/// The most DoF-steps (DoFs x steps) a run may take: 1e11, about 7 h at the 4e6 DoF-steps/s of the
/// largest run measured (the 3-D fig2 column, 210 000 DoFs x 28 000 steps in 1400 s on the loaded
/// machine, docs/benchmarks.md), 17 times that run. A longer run is refused before it starts: a
/// duration, a mesh or a dt far off would make it run for days or years.
constexpr double kMaxDofSteps = 1e11;

/// The step bound of a run on `n_dofs` DoFs: min(2^40, kMaxDofSteps / n_dofs), for gw::check_step_count.
StepBound step_bound(std::uint64_t n_dofs);

/// Refuses, before the time loop, a run of `solver` over run.duration that takes fewer than one or more
/// than step_bound(n_dofs) steps (gw::check_step_count: naming continuum.dt when the scene sets it, else
/// time.duration), or whose probe series cannot fit the machine's memory (8 B per number of every sample;
/// naming continuum.probe_interval). gw::InputError naming the scene file.
void check_run_length(const Scene& scene, const ColumnRun& run, const ElasticWaveSolver& solver);

/// How the time loop ended: every step run, or a stop at a non-finite state after `steps_done` steps.
struct LoopOutcome {
  std::size_t n_steps = 0;     ///< the steps the run asked for: ceil(duration / dt)
  std::size_t steps_done = 0;  ///< the steps taken
  std::string stop_reason;     ///< why it stopped early (empty when it completed)
  bool completed() const { return stop_reason.empty(); }
};

/// The state is checked every kStateCheckEvery steps and after the last, by its mass moment int rho u dV
/// (ElasticWaveSolver::mass_moment): linear in u, so it overflows no sooner than u itself (an energy
/// would at the square root of the largest double), and a sum over every DoF, so a non-finite value
/// anywhere makes it non-finite. Why 100: the moment is one pass over the mesh, about a step's cost.
constexpr std::size_t kStateCheckEvery = 100;

/// Runs `run.duration` in steps of solver.dt() from the solver's present state, adding a probe sample
/// to `rec` every run.probe_interval (every step when 0), until the last step or the first non-finite
/// probe sample or state; the samples before it are kept in `rec`. Every rank takes the same decisions
/// (each holds the whole sample, the moment is a global sum). `progress(k, n, t)` is called every 200
/// steps and after the last (when set). With `fields` and run.snapshot_every = N > 0, the fields at t_n
/// for n = 0, N, 2N, ... < n_steps are added to `fields` (after step n + 1, which knows their velocity).
LoopOutcome run_time_loop(ElasticWaveSolver& solver, const ColumnRun& run, ProbeRecorder& rec,
                          const std::function<void(std::size_t, std::size_t, double)>& progress = {},
                          FieldSeries* fields = nullptr);

}  // namespace gw::continuum
