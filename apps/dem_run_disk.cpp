/// \file dem_run_disk.cpp
/// See dem_run_disk.h.
#include "dem_run_disk.h"

#include <cstdio>

#include "common/memory_limit.h"
#include "common/scene.h"
#include "dem/scene_setup.h"
#include "dem/snapshots.h"

namespace gw::apps {

void check_snapshot_disk(const std::string& scene_file, const std::string& output, const std::vector<SnapshotCount>& runs) {
  double n_snaps = 0, n_particle_snaps = 0;
  for (const auto& [n, k] : runs) {
    n_particle_snaps += double(n) * double(k);
    n_snaps += double(k);
  }
  const double bytes = n_particle_snaps * gw::dem::kSnapshotBytesPerParticle;  // dem/snapshots.h: 21 doubles and the rank
  const int per = static_cast<int>(gw::dem::kSnapshotBytesPerParticle);
  char what[200];
  if (runs.size() == 1)
    std::snprintf(what, sizeof what, "the particle snapshots, %zu x %zu particles x %d B", runs[0].second, runs[0].first, per);
  else
    std::snprintf(what, sizeof what, "the particle snapshots of the sweep's %zu runs, %.0f snapshots and %.0f particle "
                  "snapshots x %d B in all", runs.size(), n_snaps, n_particle_snaps, per);
  gw::check_disk(scene_file, "output.snapshot_every", bytes, gw::available_disk_bytes(output), output, what);
}

std::vector<SnapshotCount> sweep_snapshots(const std::string& scene_file, const std::vector<std::string>& sets,
                                           const std::string& key, const std::vector<std::string>& values) {
  std::vector<SnapshotCount> runs;
  for (const std::string& v : values) {
    std::vector<std::string> run_sets = sets;
    run_sets.push_back(key + "=" + v);
    gw::Scene scene = gw::Scene::from_file(scene_file, run_sets);
    gw::dem::System sys;
    gw::dem::RunSettings rs;
    gw::dem::SetupLimits validate_only;
    validate_only.prepare = false;
    gw::dem::setup_from_scene(scene, sys, rs, validate_only);
    runs.emplace_back(sys.particles.size(), gw::dem::n_snapshots(rs.n_steps, rs.snapshot_every));
  }
  return runs;
}

}  // namespace gw::apps
