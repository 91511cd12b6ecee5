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
};

/// Outcome of a run.
struct RunResult {
  std::int64_t steps_done = 0;
  bool blew_up = false;
  std::string message;                 ///< why the run stopped early (empty when it completed)
  double wall_seconds = 0;
  std::size_t n_contacts_initial = 0, n_contacts_min = 0, n_contacts_max = 0;
  std::size_t n_sliding_max = 0;       ///< most contacts at the Coulomb limit in any step
  std::size_t n_tension_max = 0;       ///< most contacts with an attractive dashpot force in any step
  std::size_t n_rebuilds = 0;          ///< neighbour-list rebuilds after the initial build
  double energy_initial = 0, energy_final = 0;
  double energy_static = 0;            ///< total energy before the perturbation [J]
};

/// Called every `progress_every` steps with (step, n_steps).
using ProgressFn = std::function<void(std::int64_t, std::int64_t)>;

/// Runs `settings.n_steps` steps of `settings.dt` on `system`. Stops early, with blew_up = true and a
/// message naming the step, when a value becomes non-finite or the energy created without a source,
/// E(t) − E0 − W_walls, exceeds blowup_factor × the wave energy (E0 − E_static) + |W_walls| + E_floor,
/// E_floor = ½ k_n (1e-6 a_min)² N (so that a packing at rest has a scale). Applies the scene's layer
/// perturbation at t = 0 (throws gw::InputError if it would open contacts and linearity was required).
RunResult run_simulation(System& system, const RunSettings& settings, RunRecord& record,
                         const ProgressFn& progress = nullptr);

}  // namespace gw::dem
