#pragma once
/// \file wall_burst.h
/// The transmission experiment of a wall-bounded column: a pulse (a tone burst, common/pulse.h) sent in
/// by the driven wall, received by the layers between two probe positions downstream of it, windowed
/// alike (attenuation.h) between its first arrival and the echo from the far wall.
///
/// Windows. With the driven wall at z_w (at t = 0), the far wall at z_f, the first receiver at z_a and
/// the last at z_b (z_w < z_a < z_b < z_f along the axis, or mirrored), and c_ref the largest speed in
/// the medium (the long-wave speed of a lattice, whose group velocities are all below it; of a
/// continuum, its wave speed), the first unwanted arrival at z_b (the echo) comes T0 = 2 |z_f − z_b| / c_ref
/// after the earliest direct one. Receiver j's window starts at
///   s_j = t_source + |z_j − z_w| / c_ref − lead,   lead = margin + (r/2) T0 / (1 − r/2)
/// (nothing can have arrived earlier, and the start taper of fraction r, r T / 2 long, weighs only that
/// quiet lead), and all windows last T = T0 + lead − margin: each ends `margin` before its receiver's
/// first unwanted arrival. Where the record starts less than `lead` before the first arrival, the window
/// starts with the record, keeps its end, and its start taper shrinks to the quiet samples there are.
/// T is shortened to the record where the record ends first (`record_limited`). Every series is taken
/// less its first sample (its rest value). The direct burst must have passed z_b by the end taper: the
/// caller's geometry.
#include <cstddef>
#include <vector>

#include "analysis/attenuation.h"
#include "analysis/probe_series.h"

namespace gw::analysis {

/// What the measurement takes.
struct WallBurstSetup {
  double position0 = 0;        ///< first receiver position along the axis [m] (nearest layer is used)
  double position1 = 0;        ///< last receiver position [m], farther from the driven wall
  int component = 2;           ///< velocity component timed (the axis for a P burst)
  double reference_speed = 0;  ///< c_ref [m/s]
  double source_time = 0;      ///< when the wall starts to move [s]
  double margin = 0;           ///< window lead before the earliest possible arrival [s]
  double taper = 0.1;          ///< Tukey fraction of the windows
  double source_extent = 0;    ///< half-width of a periodic column's perturbed layers about its source [m]
  double period = 0;           ///< a periodic column's period [m]; 0: n_l times the first layer spacing
};

/// The measurement.
struct WallBurstResult {
  std::vector<AttenuationPoint> points;  ///< per requested frequency
  std::vector<double> receivers;         ///< receiver layer centres [m]
  double distance = 0;                   ///< |z_b − z_a| [m]
  double window_start = 0;               ///< s_a [s]
  double window_length = 0;              ///< T [s]
  bool record_limited = false;           ///< the record ended before the echo bound
};

/// Measures `probes` (a run.h5 or continuum.h5 of a column with two walls, one driven) at `frequencies`
/// [Hz]. Every layer between the two nearest to the positions is a receiver (a DEM run records them
/// all; a continuum file its probe planes). Throws gw::InputError when the file has not two walls or
/// no layers, when the positions select fewer than two layers, or when the receivers are not downstream
/// of the driven wall.
WallBurstResult measure_wall_burst(const ProbeSeries& probes, const WallBurstSetup& setup,
                                   const std::vector<double>& frequencies);

/// The same for a periodic column started by a layer perturbation at `probes.source` (z_s): receivers
/// are the layers from position0 to position1, both downstream of z_s (0 < z_a − z_s < z_b − z_s, taken
/// along the shorter way round), the first unwanted arrival at z_b is the pulse that went the other way,
/// after the path L − (z_b − z_s), so T0 = (L − 2 (z_b − z_s)) / c_ref with L = n_l Δz the period.
/// setup.source_time is the perturbation's time (the first sample). Throws gw::InputError when the file
/// records no source, the receivers are not both downstream, or T0 <= 0 (the other-way pulse overtakes).
WallBurstResult measure_periodic_pulse(const ProbeSeries& probes, const WallBurstSetup& setup,
                                       const std::vector<double>& frequencies);

}  // namespace gw::analysis
