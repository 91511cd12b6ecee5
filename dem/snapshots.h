#pragma once
/// \file snapshots.h
/// Per-particle snapshots for visualisation (scene key output.snapshot_every, docs/hdf5_schema.md section
/// "/snapshots"): each snapshot step's positions, velocities, angular velocities, displacements from t = 0
/// and each particle's contact stress, kept in the run's record, written into run.h5 at the end of the run
/// and described by an XDMF time series that ParaView opens beside it.
#include <cstdint>
#include <string>
#include <vector>

#include "common/h5_file.h"
#include "dem/contact_sample.h"
#include "dem/system.h"

namespace gw::dem {

/// Doubles per particle and snapshot: position, velocity, angular velocity, displacement (3 each) and the
/// stress tensor (9).
constexpr int kSnapshotDoublesPerParticle = 21;
/// Bytes per particle and snapshot in memory and in run.h5: those doubles and the 8-byte rank.
constexpr double kSnapshotBytesPerParticle = 8.0 * kSnapshotDoublesPerParticle + 8.0;

/// The snapshots recorded so far; each per-particle series is n_snapshots × n_particles × width, row-major.
struct SnapshotRecord {
  std::vector<double> time;                                          ///< [s]
  std::vector<double> position, velocity, angular_velocity, displacement;  ///< width 3 [m, m/s, rad/s, m]
  std::vector<double> stress;                                        ///< width 9: the 3 × 3 tensor [Pa]
  std::size_t size() const { return time.size(); }
};

/// Appends a snapshot of the current state. `sample` holds the force pass's per-particle contact sums
/// Σ_c f^c ⊗ (x_p − x^c) (contact_sample.h, level kSampleStress); each particle's stress is that sum
/// divided by the particle's own volume 4/3 π a³ (compression positive, the convention of the slab
/// probes; no kinetic part). Positions are wrapped into the box, displacements are the minimum image
/// of x − x0 (as the slab probes').
void record_snapshot(const System& s, const std::vector<Vec3>& position0, const ContactSample& sample,
                     SnapshotRecord& r);

/// Number of snapshots a run of `steps` steps takes at cadence `every` (0: none; t = 0 included).
std::size_t n_snapshots(std::int64_t steps, std::int64_t every);

/// Bytes the snapshots of a run take in memory and in run.h5: n_snapshots × n_particles × (21 doubles
/// and the 8-byte rank).
double snapshot_bytes(std::size_t n_particles, std::int64_t steps, std::int64_t every);

/// Writes /snapshots (under `prefix`, "" or "sweep/000/"): time [n_s], radius [n], vertex [n] (0 .. n − 1, the
/// XDMF Polyvertex connectivity), and per snapshot k a
/// group "%06zu" with position, velocity, angular_velocity, displacement [n, 3], stress [n, 9] (row-major
/// 3 × 3) and rank [n] (the MPI rank that owned the particle; 0 in a serial run).
void write_snapshots(h5::File& f, const System& s, const SnapshotRecord& r, const std::string& prefix);

/// The XDMF 2 document of the snapshots written by write_snapshots(): a temporal collection of Polyvertex
/// grids whose datasets are referenced as `h5_name`:/<prefix>snapshots/... (a file name relative to the
/// XDMF file, so that the pair can be moved together).
std::string snapshot_xdmf(const std::string& h5_name, const std::string& prefix, std::size_t n_particles,
                          const std::vector<double>& time);

/// The XDMF file name beside a run file: "run.h5" -> "run.xdmf" (the extension .h5 replaced, else appended);
/// with a non-empty `tag` (a sweep's group) "run_<tag>.xdmf".
std::string snapshot_xdmf_path(const std::string& run_path, const std::string& tag = "");

/// Removes the XDMF files that an earlier run onto `run_path` left beside it and that this run did not
/// write (`written`, paths as snapshot_xdmf_path() gave them): they would name datasets the new run file
/// no longer has. Only files named as snapshot_xdmf_path() names them for this run file ("run.xdmf",
/// "run_sweep_<digits>.xdmf") whose first data item refers to this run file ("run.h5:/") are removed, so
/// the XDMF of another run file that happens to share the name ("run_sweep_000.h5") is kept. Call it after
/// the run file is committed. Returns the removed paths; gw::IoError naming a file that cannot be removed.
std::vector<std::string> remove_stale_snapshot_xdmf(const std::string& run_path, const std::vector<std::string>& written);

}  // namespace gw::dem
