#pragma once
/// \file probe_speeds.h
/// Wave speeds from probe series (docs/hdf5_schema.md /probes), the same for DEM and continuum runs:
/// pick the signal of two probe positions, choose search windows that exclude the later (reflected or
/// wrapped-around) arrivals, and run every time-of-flight estimator.
#include <cmath>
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
  /// Path from the source to position1 the direct way [m]; NaN: the sender is the source, |position1 −
  /// position0|.
  double source_distance = std::nan("");
  /// When the source acted [s]; NaN: at the first sample's time (a band-limited pair keeps the filter's
  /// lead before it, band_limit.h).
  double source_time = std::nan("");
  /// Peak and threshold of both signals with the sign of the sender's largest |signal| in its window
  /// instead of |signal|: the receiver's arrival is then the same motion as the sender's.
  bool sender_sign = false;
  /// Largest group velocity of the lattice branches the signal sees [m/s] (group_velocity.h); 0: unknown.
  double v_max = 0;
  /// Without a lattice bound (v_max = 0): the speed above which an estimate is labelled a precursor, not
  /// a speed (group_velocity.h disordered_speed_bound) [m/s]; 0: none. It does not set the windows.
  double v_precursor = 0;
  std::string signal;  ///< what the signals are, for summaries ("sigma_zz", "wall sigma_n", ...)
};

/// One estimate or the reason it failed.
struct SpeedResult {
  TimeOfFlight tof;
  std::string signal;
  bool ok = false;
  std::string error;       ///< why the estimator failed (ok = false)
  bool no_arrival = false; ///< no identified arrival before the first unwanted one (ok = false, `reason`)
  bool precursor = false;  ///< ok, but faster than ProbePair::v_max: it times a precursor, not the wave
  std::string reason;      ///< why there is no arrival, or why the estimate is a precursor
};

/// Runs peak, threshold (10 %) and cross-correlation estimators on `pair`.
///
/// With a speed bound (v_max > 0) and an unwanted arrival (extra_path > 0) the windows are fixed before
/// looking at the signals: nothing that took the long way (the other-way pulse round a periodic column,
/// the echo between walls) reaches position1 before t_u = t0 + (d_r + extra_path)/v_max, d_r the
/// source distance: the receiver's search window ends there, the sender's d/v_max earlier (d =
/// |position1 − position0|, the two windowed alike). The receiver then has an identified arrival
/// only if its largest baseline-removed |signal| in the window is ≥ 5 % of the sender's and is a
/// maximum inside it (more than 2 samples before its end, not a signal still growing when the window
/// closes); otherwise every method returns no_arrival with the reason. An estimate faster than v_max
/// (or, without it, v_precursor) by more than twice its uncertainty is flagged precursor.
///
/// Without a bound, the direct arrival is found first from the threshold crossing at position1; when
/// extra_path > 0 the search window at position1 ends halfway between the direct arrival and the
/// unwanted one (extra_path / v later), and the window at position0 ends at the direct arrival time at
/// position1.
std::vector<SpeedResult> probe_wave_speeds(const ProbePair& pair);

}  // namespace gw::analysis
