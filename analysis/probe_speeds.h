#pragma once
/// \file probe_speeds.h
/// Wave speeds from probe series (docs/hdf5_schema.md /probes), the same for DEM and continuum runs:
/// pick the signal of two probe positions, choose search windows that exclude the later (reflected or
/// wrapped-around) arrivals, and run every time-of-flight estimator.
#include <string>
#include <vector>

#include "analysis/time_of_flight.h"

namespace gw::analysis {

/// Two probe signals on a common time axis and the geometry needed to window them.
struct ProbePair {
  std::vector<double> s0, s1;  ///< signals at position0 and position1 (same unit)
  Sampling sampling;
  double position0 = 0, position1 = 0;  ///< [m]
  /// Path length of the first *unwanted* arrival at position1 (a reflection or the periodic image going
  /// the other way) minus the direct distance |position1 − position0| [m]; 0 = no windowing.
  double extra_path = 0;
  std::string signal;  ///< what the signals are, for summaries ("sigma_zz", "wall sigma_n", ...)
};

/// One estimate or the reason it failed.
struct SpeedResult {
  TimeOfFlight tof;
  std::string signal;
  bool ok = false;
  std::string error;
};

/// Runs peak, threshold (10 %) and cross-correlation estimators on `pair`. The direct arrival is found
/// first from the threshold crossing at position1; when extra_path > 0 the search window at position1
/// ends halfway between the direct arrival and the unwanted one (extra_path / v later), and the window at
/// position0 ends at the direct arrival time at position1.
std::vector<SpeedResult> probe_wave_speeds(const ProbePair& pair);

}  // namespace gw::analysis
