#pragma once
/// \file checkpoint.h
/// A dem_run checkpoint: everything that decides the rest of a run's trajectory and its records, at the
/// end of a step, so that a run continued from it makes the same steps, samples and file as the run that
/// was not interrupted, bit for bit (docs/hdf5_schema.md, section "checkpoint.h5"). What is stored and
/// what is made again on reading:
/// - stored: the scene (text, file name, overrides), positions, velocities, angular velocities, forces
///   and torques (velocity Verlet carries F(t) into the next step), the tangential springs of the pairs
///   (in list order: PairSprings::list() writes the vectorised kernel's run-order copy back first, and
///   the kernel makes its copy again from the list on the first step after reading) and of the walls, the neighbour list's reference positions and its pairs, the wall
///   candidates, each wall's motion state, time, step, wall work and counters, every series recorded so
///   far (the particle snapshots included) with the positions at t = 0, the run's counters and energies, the stability figures at start;
/// - made again: everything the scene fixes (radii, masses, contact law, box, wall kinds and
///   trajectories, slabs, cadences), by setting the stored scene up as the run did (a random packing is
///   prepared again, bit for bit; its radii and masses are compared with the stored ones), and the
///   neighbour list, built at the stored reference positions and compared pair by pair with the stored
///   one. The predicted velocities are recomputed at the start of every step; the layer search hint of
///   the probes only speeds the search up; there is no random state after the preparation.
#include <string>
#include <vector>

#include "dem/run_driver.h"
#include "dem/stability.h"
#include "dem/system.h"

namespace gw::dem {

/// The format version written into and required of a checkpoint.
constexpr int kCheckpointVersion = 1;

/// The scene of a checkpointed run.
struct CheckpointScene {
  std::string file;                    ///< the scene file's name as given to dem_run
  std::string text;                    ///< its text as read
  std::vector<std::string> overrides;  ///< the --set overrides, in order
};

/// Writes the run at the end of step `res.steps_done` to `path`, atomically (common/temp_output.h).
/// Throws gw::IoError.
void write_checkpoint(const std::string& path, const CheckpointScene& scene, const System& s, const RunRecord& r,
                      const RunResult& res, const StabilityReport& st);

/// The scene stored in the checkpoint `path`. Throws gw::IoError for an unreadable file and
/// gw::InputError naming the file and the dataset or attribute for one that is no dem_run checkpoint
/// of this version.
CheckpointScene read_checkpoint_scene(const std::string& path);

/// Restores the run stored in `path` into `s`, `r`, `res` and `st`: `s` and `rs` set up from
/// read_checkpoint_scene()'s scene and prepared by an Engine (engine.h), as dem_run does before a run.
/// Validates every dataset's shape and values against the scene; throws gw::InputError naming the file
/// and dataset when one does not fit, gw::IoError when one cannot be read. Then resume_simulation()
/// continues the run.
void read_checkpoint(const std::string& path, System& s, const RunSettings& rs, RunRecord& r, RunResult& res,
                     StabilityReport& st);

}  // namespace gw::dem
