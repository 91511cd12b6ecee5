#pragma once
/// \file run_driver.h
/// The time loop of a run: steps the engine, samples energies and probes at their cadences, watches for
/// blow-up, and keeps the linear-response counters. Writing the run file is separate (run_writer.h).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem/diagnostics.h"
#include "dem/scene_setup.h"
#include "dem/snapshots.h"
#include "dem/stability.h"
#include "dem/system.h"

namespace gw::dem {

/// Time series collected during a run.
struct RunRecord {
  std::vector<double> energy_time, kinetic, rotational, elastic_normal, elastic_tangential, wall_work;
  std::vector<double> dissipated_dashpot, dissipated_sliding;  ///< System::dissipation at the energy samples
  std::vector<double> probe_time;
  std::vector<double> wall_stress, wall_position;  ///< n_t × n_walls, row-major
  std::vector<double> layer_stress;                ///< n_t × n_slabs × 6
  std::vector<double> layer_displacement, layer_velocity, layer_angular_velocity;  ///< n_t × n_slabs × 3
  std::vector<Vec3> position0;                     ///< positions at t = 0
  SnapshotRecord snapshots;                        ///< per-particle snapshots (output.snapshot_every)
};

/// Outcome of a run, and what the time loop carries from step to step besides the System and the record
/// (a checkpoint holds it, dem/checkpoint.h).
struct RunResult {
  std::int64_t steps_done = 0;
  bool blew_up = false;
  int stop_signal = 0;                 ///< the signal that stopped the run at a step boundary (0: none)
  std::string message;                 ///< why the run stopped early (empty when it completed)
  double wall_seconds = 0;             ///< of the time loop in this process
  std::size_t n_contacts_initial = 0, n_contacts_min = 0, n_contacts_max = 0;
  std::size_t n_sliding_max = 0;       ///< most contacts at the Coulomb limit in any step
  std::size_t n_tension_max = 0;       ///< most contacts with an attractive dashpot force in any step
  std::size_t n_rebuilds = 0;          ///< neighbour-list rebuilds after the initial build
  double energy_static = 0;            ///< energy before the perturbation [J] (the blow-up check's reference)
  double energy_initial = 0, energy_final = 0;
  /// Ran every step it was set up for.
  bool completed() const { return !blew_up && stop_signal == 0; }
};

/// Called every `progress_every` steps with (step, n_steps).
using ProgressFn = std::function<void(std::int64_t, std::int64_t)>;

/// What the caller of the time loop hooks into it.
struct RunHooks {
  ProgressFn progress;                               ///< may be empty
  std::int64_t checkpoint_every = 0;                 ///< steps between checkpoint() calls (0: none)
  /// Called at the end of every checkpoint_every-th step before the last, with the outcome so far.
  std::function<void(const RunResult&)> checkpoint;
  /// Polled after every step: a non-zero signal number stops the run there (stop_signal, message).
  std::function<int()> stop_requested;
};

/// Runs `settings.n_steps` steps of `settings.dt` on `system`. Stops early, with blew_up = true and a
/// message naming the step, when a value becomes non-finite or the energy created without a source,
/// E(t) − E0 − W_walls, exceeds blowup_factor × the wave energy (E0 − E_static) + |W_walls| + E_floor,
/// E_floor = ½ k_n (1e-6 a_min)² N (so that a packing at rest has a scale). Applies the scene's layer
/// perturbation at t = 0 (throws gw::InputError if it would open contacts and linearity was required).
RunResult run_simulation(System& system, const RunSettings& settings, RunRecord& record, const RunHooks& hooks);
/// The same with only a progress callback.
RunResult run_simulation(System& system, const RunSettings& settings, RunRecord& record,
                         const ProgressFn& progress = nullptr);

/// Continues a run from the end of step `so_far.steps_done`: `system`, `record` and `so_far` as a
/// checkpoint restored them (the Engine::Resume state). The steps, samples and counters that follow are
/// those the uninterrupted run makes, bit for bit.
RunResult resume_simulation(System& system, const RunSettings& settings, RunRecord& record, const RunResult& so_far,
                            const RunHooks& hooks);

}  // namespace gw::dem
