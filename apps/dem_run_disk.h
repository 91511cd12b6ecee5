#pragma once
/// \file dem_run_disk.h
/// dem_run's disk check of the particle snapshots (output.snapshot_every) before a run or a sweep starts.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace gw::apps {

/// Particles and snapshots of one run.
using SnapshotCount = std::pair<std::size_t, std::size_t>;

/// Throws gw::InputError(scene_file, "output.snapshot_every", ...) when the snapshots of `runs` (one run,
/// or every run of a sweep, which all go into the one output file) would not fit on the file system of
/// `output` (statvfs of its directory).
void check_snapshot_disk(const std::string& scene_file, const std::string& output, const std::vector<SnapshotCount>& runs);

/// The particles and snapshots of each run of a sweep of `key` over `values` (with the overrides `sets`),
/// from its scenes read and validated without preparing their packings (SetupLimits::prepare = false):
/// a sweep is checked against the disk as a whole before its first run.
std::vector<SnapshotCount> sweep_snapshots(const std::string& scene_file, const std::vector<std::string>& sets,
                                           const std::string& key, const std::vector<std::string>& values);

}  // namespace gw::apps
