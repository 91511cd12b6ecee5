/// \file probe_writer.cpp
/// The /probes layout of docs/hdf5_schema.md for the continuum solver.
#include "continuum/probe_writer.h"

#include <cassert>

#include "common/h5_file.h"
#include "common/probe_schema.h"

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
  const std::string group = probe_h5::group_path("");
  probe_h5::write_time(file, group, time_, 2, source_);  // the column runs along z
  // A periodic column has no walls: no /probes/walls, as in run.h5.
  if (!wall_names_.empty()) probe_h5::write_walls(file, group, time_.size(), wall_names_, sigma_n_, wall_position_, p0, false);
  // Plane averages: a slab of zero thickness.
  probe_h5::write_layers(file, group, time_.size(), z_, std::vector<double>(z_.size(), 0.0), stress_, displacement_, velocity_,
                         nullptr);
}

}  // namespace gw::continuum
