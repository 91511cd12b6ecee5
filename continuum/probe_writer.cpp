/// \file probe_writer.cpp
/// The /probes layout of docs/hdf5_schema.md for the continuum solver.
#include "continuum/probe_writer.h"

#include <cassert>
#include <cmath>

#include "common/h5_file.h"

namespace gw::continuum {

ProbeRecorder::ProbeRecorder(std::vector<double> probe_z, std::vector<std::string> wall_names, double source)
    : z_(std::move(probe_z)), source_(source), wall_names_(std::move(wall_names)) {}

void ProbeRecorder::add(const ProbeSample& s) {
  assert(s.stress.size() == z_.size() && s.wall_sigma_n.size() == wall_names_.size());
  time_.push_back(s.time);
  sigma_n_.insert(sigma_n_.end(), s.wall_sigma_n.begin(), s.wall_sigma_n.end());
  wall_position_.insert(wall_position_.end(), s.wall_position.begin(), s.wall_position.end());
  for (std::size_t k = 0; k < z_.size(); ++k) {
    stress_.insert(stress_.end(), s.stress[k].begin(), s.stress[k].end());
    displacement_.insert(displacement_.end(), s.displacement[k].begin(), s.displacement[k].end());
    velocity_.insert(velocity_.end(), s.velocity[k].begin(), s.velocity[k].end());
  }
}

void ProbeRecorder::write(h5::File& file, double p0) const {
  const std::size_t n_t = time_.size(), n_w = wall_names_.size(), n_l = z_.size();
  file.write("probes/time", time_, "s");
  if (n_w) {  // a periodic column has no walls: no /probes/walls, as in run.h5
    file.write("probes/walls/sigma_n", sigma_n_, {n_t, n_w}, "Pa");
    file.write("probes/walls/position", wall_position_, {n_t, n_w}, "m");
    std::string names;
    for (std::size_t i = 0; i < n_w; ++i) names += (i ? "," : "") + wall_names_[i];
    file.set_attr("probes/walls/sigma_n", "names", names);
    file.set_attr("probes/walls/sigma_n", "P0", p0);
  }
  file.write("probes/layers/z", z_, "m");
  // Plane averages: a slab of zero thickness.
  file.write("probes/layers/thickness", std::vector<double>(n_l, 0.0), "m");
  file.write("probes/layers/stress", stress_, {n_t, n_l, 6}, "Pa");
  file.write("probes/layers/displacement", displacement_, {n_t, n_l, 3}, "m");
  file.write("probes/layers/velocity", velocity_, {n_t, n_l, 3}, "m/s");
  file.set_attr("probes", "axis", std::string("z"));
  if (std::isfinite(source_)) file.set_attr("probes", "source", source_);
}

}  // namespace gw::continuum
