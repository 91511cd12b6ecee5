#pragma once
/// \file dem_column.h
/// For cross-model tests of a periodic DEM column: its contact network as the analysis reads it, its
/// layer slabs, and a record of the layer averages over time.
#include <vector>

#include "analysis/fabric.h"
#include "analysis/probe_series.h"
#include "dem/diagnostics.h"
#include "dem/engine.h"

namespace gw::test {

/// The analysis fabric of the DEM's current contact network (each contact's k_n, k_t as the law gives them).
inline analysis::Fabric analysis_fabric(const dem::System& s) {
  analysis::Fabric fab;
  for (const Vec3& x : s.particles.position) fab.position.emplace_back(x.x, x.y, x.z);
  fab.radius = s.particles.radius;
  fab.mass = s.particles.mass;
  fab.lo = Eigen::Vector3d(s.box.lo.x, s.box.lo.y, s.box.lo.z);
  fab.hi = Eigen::Vector3d(s.box.hi.x, s.box.hi.y, s.box.hi.z);
  fab.periodic = s.box.periodic;
  for (const dem::FabricContact& c : dem::extract_fabric(s).contacts) {
    analysis::Contact k;
    k.i = c.i, k.j = c.j;
    k.branch = Eigen::Vector3d(c.branch.x, c.branch.y, c.branch.z);
    k.normal = Eigen::Vector3d(c.normal.x, c.normal.y, c.normal.z);
    k.overlap = c.overlap, k.f_n = c.f_n;
    k.f_t = Eigen::Vector3d(c.f_t.x, c.f_t.y, c.f_t.z);
    k.k_n = c.k_n, k.k_t = c.k_t, k.sliding = c.sliding;
    fab.contacts.push_back(k);
  }
  return fab;
}

/// `n_layers` equal slabs along z over the periodic box.
inline dem::Slabs layer_slabs(const dem::System& s, int n_layers) {
  dem::Slabs slabs;
  slabs.axis = 2;
  const double h = (s.box.hi.z - s.box.lo.z) / n_layers;
  for (int l = 0; l <= n_layers; ++l) slabs.edges.push_back(s.box.lo.z + l * h);
  slabs.cross_section = (s.box.hi.x - s.box.lo.x) * (s.box.hi.y - s.box.lo.y);
  return slabs;
}

/// Layer displacements (from `position0`), velocities and angular velocities, `n_samples` samples
/// `stride` steps apart, the first before any step.
inline analysis::ProbeSeries record_layers(dem::Engine& engine, const dem::Slabs& slabs,
                                           const std::vector<Vec3>& position0, int n_samples, int stride) {
  const dem::System& sys = engine.system();
  analysis::ProbeSeries probes;
  const std::size_t n_l = slabs.size();
  for (std::size_t l = 0; l < n_l; ++l) probes.z.push_back(slabs.centre(l));
  probes.thickness.assign(n_l, slabs.thickness(0));
  for (int i = 0; i < n_samples; ++i) {
    const dem::SlabAverages avg = dem::slab_averages(sys, slabs, position0);
    probes.time.push_back(sys.time);
    for (std::size_t l = 0; l < n_l; ++l)
      for (int a = 0; a < 3; ++a) {
        probes.displacement.push_back(avg.displacement[l][a]);
        probes.velocity.push_back(avg.velocity[l][a]);
        probes.angular_velocity.push_back(avg.angular_velocity[l][a]);
      }
    engine.run(stride);
  }
  return probes;
}

}  // namespace gw::test
