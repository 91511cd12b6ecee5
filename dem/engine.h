#pragma once
/// \file engine.h
/// The time integrator: velocity Verlet (kick–drift–kick), second order and symplectic for conservative
/// forces (Verlet 1967; Swope et al. 1982). The combination of contact laws and boundaries is decided
/// once, here, from the scene (design.md §3): a frictionless scene allocates no springs and integrates
/// no rotations, a scene without walls has no wall loop.
#include <string>

#include "dem/contact_sample.h"
#include "dem/system.h"

namespace gw::dem {

/// Advances a System by fixed time steps.
class Engine {
public:
  /// Prepares `system` (wraps positions, builds the neighbour list, allocates history and rotations as the
  /// scene needs them) and evaluates the forces at t = system.time. `dt` [s]. A frictional system that
  /// already holds one tangential spring per pair of its list (and per particle and wall) keeps them: a
  /// prepared packing's history; otherwise the springs start at zero.
  Engine(System& system, double dt);
  /// Tag of the constructor that continues a run (dem/checkpoint.h).
  struct Resume {};
  /// Takes `system` as a checkpoint restored it, everything a step carries in place (rotations,
  /// predicted-velocity arrays, neighbour list, springs, wall candidates, the forces of the last step),
  /// and only chooses the kernel: the next step is the one the interrupted run would have made.
  Engine(System& system, double dt, Resume);

  /// One time step of length dt.
  void step() { step_fn_[kSampleNone](*system_, dt_, nullptr); }
  /// One time step whose force pass also fills `sample` at its level (contact_sample.h): the energies
  /// and contact stresses of the state at the end of the step, from the forces that completed it.
  void step(ContactSample& sample) { step_fn_[sample.level](*system_, dt_, &sample); }
  /// `n` steps.
  void run(std::int64_t n) {
    for (std::int64_t k = 0; k < n; ++k) step_fn_[kSampleNone](*system_, dt_, nullptr);
  }
  double dt() const { return dt_; }
  System& system() { return *system_; }
  /// The name of the kernel chosen at the dispatch point ("frictional+walls", ...).
  const std::string& kernel_name() const { return kernel_name_; }

private:
  void choose_kernel();
  using StepFn = void (*)(System&, double, ContactSample*);
  System* system_;
  double dt_;
  StepFn step_fn_[kSampleLevels];  ///< by sampling level
  std::string kernel_name_;
};

/// Wraps the positions into the box and rebuilds the neighbour list (carrying the tangential springs of
/// a frictional system) and the wall candidates, as the engine does when the skin is used up; for code
/// that changes positions or the box from outside the time loop (packing preparation).
void rebuild_lists(System& system);

/// Recomputes forces and torques for the current positions and velocities without advancing time
/// and without changing any contact history (used by probes and tests). With dt = 0 the tangential
/// force is −k_t ξ − γ_t v_t from the stored springs. Returns the counters. With `sample`, fills it at
/// its level as a step's force pass does (the springs as stored). Sets system.dissipation.power (the
/// dashpot power of this state, where the next step's trapezoidal rule starts) and nothing else of it.
StepCounters evaluate_forces_readonly(System& system, double dt, ContactSample* sample = nullptr);

}  // namespace gw::dem
