#pragma once
/// \file scene_setup.h
/// Turns a scene file into a ready System and the run settings, validating every key (docs/scene_keys.md).
/// This is the only place where scene strings become physics choices.
#include <cstdint>
#include <limits>
#include <string>

#include "common/memory_limit.h"
#include "common/scene.h"
#include "dem/diagnostics.h"
#include "dem/perturbation.h"
#include "dem/system.h"

namespace gw::dem {

/// Run settings that are not part of the evolving state.
struct RunSettings {
  std::string name;                 ///< scene name
  double dt = 0;                    ///< [s]
  std::int64_t n_steps = 0;
  bool allow_unstable_dt = false;
  /// The stable time step of the initial contact network (stability.h), set by the caller that estimated
  /// it; with Hertz–Mindlin contacts the run rechecks dt against it as the packing stiffens (0: no recheck).
  double dt_critical = 0;
  std::int64_t energy_every = 100;  ///< steps between energy samples (0: off)
  std::int64_t probe_every = 0;     ///< steps between probe samples (0: off)
  std::int64_t snapshot_every = 0;  ///< steps between per-particle snapshots (0: off; dem/snapshots.h)
  std::int64_t check_every = 100;   ///< steps between blow-up checks
  double blowup_factor = 1.0;       ///< stop when the energy created exceeds factor × the wave energy
  Slabs slabs;                      ///< probe slabs (the layers of a regular packing)
  double pressure = 0;              ///< P0 [Pa] used to scale wall stresses (0 when not prepared at P0)
  std::string scene_file;           ///< for error messages raised during the run
  LayerPerturbation perturbation;   ///< applied at t = 0 (periodic columns)
  bool require_linear = true;       ///< refuse a perturbation that would open contacts
  std::vector<double> probe_positions;  ///< positions along the axis for wave speeds [m]
  std::string probe_signal = "auto";    ///< which layer signal carries the wave (docs/scene_keys.md)
  std::string preparation;              ///< summary line of a random packing's preparation (else empty)
  /// Centre of the perturbed slab along the axis [m] (where the wave starts), NaN without a perturbation.
  double source_position() const {
    return perturbation.kind == LayerPerturbation::Kind::kNone ? std::numeric_limits<double>::quiet_NaN()
                                                                : slabs.centre(static_cast<std::size_t>(perturbation.layer));
  }
};

/// How far setup_from_scene() goes and how much memory the scene may ask for.
struct SetupLimits {
  /// The largest estimated memory of the run (particles, contacts, probe records) [bytes]; a scene that
  /// needs more is refused, naming the key that sets its size, before anything is allocated.
  double memory_bytes = machine_memory_bytes();
  /// false: validation only — every key is read and checked, but a random packing is placed without
  /// being compressed or relaxed (its box and slabs are the loose placement's), and no packing file is
  /// read back from packing.reuse or written to packing.save / packing.reuse.
  bool prepare = true;
};

/// Memory of a run per sphere [bytes]: state, neighbour list, springs, kernel workspace and the fabric
/// written at the end; dem_run's peak resident size grows by 2.7 kB per sphere (docs/benchmarks.md),
/// rounded up.
constexpr double kBytesPerParticle = 3072.0;

/// Reads `scene` into `system` (particles, box, walls, contact parameters) and `settings`.
/// Throws gw::InputError naming the file and key for every invalid value, including overlapping
/// particles beyond `packing.max_initial_overlap`, non-positive radii or masses, a box too small for the
/// neighbour cutoff, and unknown keys (with the closest valid name).
/// The memory estimate is checked against `limits.memory_bytes` twice: when the number of spheres is
/// known (before placing them) and at the end, with the probe and energy records of n_steps.
void setup_from_scene(Scene& scene, System& system, RunSettings& settings, const SetupLimits& limits = {});

}  // namespace gw::dem
