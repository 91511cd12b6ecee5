#pragma once
/// \file probe_writer.h
/// Collects continuum ProbeSamples and writes them under /probes in the shared schema
/// (docs/hdf5_schema.md, grainwave-1), so one analysis reads DEM and continuum files alike.
#include <string>
#include <vector>

#include "continuum/elastic_wave_solver.h"

namespace gw::h5 { class File; }

namespace gw::continuum {

/// A growing probe series (plane probes at fixed z, the column's walls).
class ProbeRecorder {
public:
  /// \param probe_z plane positions [m]; \param wall_names the solver's wall names; \param source the
  /// centre of an initial layer field along z [m] (written as /probes source; NaN: none).
  ProbeRecorder(std::vector<double> probe_z, std::vector<std::string> wall_names, double source);
  /// Appends one sample; its sizes must match the probes and walls.
  void add(const ProbeSample& sample);
  /// Number of samples so far.
  std::size_t size() const { return time_.size(); }
  /// Writes /probes/time, /probes/walls/{sigma_n, position} (when there are walls), /probes/layers/{z, thickness, stress,
  /// displacement, velocity} and the `axis` attribute ("z"); `p0` [Pa] is the walls' static stress.
  void write(h5::File& file, double p0 = 0.0) const;

private:
  std::vector<double> z_;
  double source_;
  std::vector<std::string> wall_names_;
  std::vector<double> time_, sigma_n_, wall_position_, stress_, displacement_, velocity_;
};

}  // namespace gw::continuum
