#pragma once
/// \file time_loop.h
/// The time loop of a column run: steps, probe samples every probe interval, and the stop at a
/// numerical blow-up (a non-finite sample or state) with the samples taken before it kept, so that the
/// app writes them (README: exit 4, the output up to that step kept). No deal.II types.
#include <cstddef>
#include <functional>
#include <string>

#include "continuum/column_setup.h"
#include "continuum/probe_writer.h"

namespace gw::continuum {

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
/// steps and after the last (when set).
LoopOutcome run_time_loop(ElasticWaveSolver& solver, const ColumnRun& run, ProbeRecorder& rec,
                          const std::function<void(std::size_t, std::size_t, double)>& progress = {});

}  // namespace gw::continuum
