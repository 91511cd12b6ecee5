#pragma once
/// \file probe_pairs.h
/// Which two probe signals a wave scene measures its speed between, chosen from a probe file alone
/// (DEM and continuum alike, docs/hdf5_schema.md /probes) and the scene's `[probes]` and `[perturbation]`
/// keys, so that dem_run's summary and the report time the same signals of every model.
///
/// - Walls: with two walls of which one moves, the driven wall's σ_n to the other wall's σ_n; the first
///   unwanted arrival at the receiver is the echo, 2 L later.
/// - Layers: with two probe positions, the layers nearest to them, on the scene's signal (`probes.signal`;
///   auto: the layer velocity along the shift or kick, the angular velocity about the spin axis: the
///   stress of the perturbed layer itself cancels to first order). In a periodic column of period L the
///   pulse running the other way reaches the receiver after L − d, between walls the echo after 2 d more.
#include <string>
#include <vector>

#include "analysis/probe_series.h"
#include "analysis/probe_speeds.h"

namespace gw {
class Scene;
}

namespace gw::analysis {

/// A layer signal: field and component.
struct LayerSignal {
  ProbeField field = ProbeField::kVelocity;
  int component = 2;  ///< Voigt index (xx, yy, zz, yz, xz, xy) for stress, axis otherwise
  std::string name;   ///< "v_z", "sigma_xz", "omega_x", ...
};

/// Parses a signal name (`sigma_zz`, `sigma_xz`, `sigma_yz`, `v_x` … `omega_z`); throws gw::InputError
/// naming `key` otherwise.
LayerSignal parse_layer_signal(const std::string& name, const std::string& key = "probes.signal");

/// The signal named by `probes.signal`: itself, or for "auto" the velocity along `direction` (0, 1, 2)
/// or, for a spin, the angular velocity about it.
std::string resolve_signal(const std::string& signal, bool spin, int direction);

/// What the scene says about its speed measurement.
struct PairSpec {
  std::vector<double> positions;  ///< probes.positions: sender and receiver along the axis [m] (0 or 2)
  LayerSignal signal;             ///< the layer signal timed between them
  bool wall_drive = false;        ///< a wall moves on a prescribed trajectory (walls.<name>.kind = "moving")
  bool periodic = false;          ///< the propagation axis is periodic
  double period = 0;              ///< column period along the axis when periodic [m]
};

/// The spec of a scene: `probes.positions`, `probes.signal` (auto resolved from `perturbation.type` and
/// `perturbation.direction`), whether `walls.bottom` or `walls.top` is a moving wall, and the column from `periodic` / `period` as the caller read them (a
/// run.h5 or continuum.h5 /box). Reads only; unknown keys are the producing tool's business.
PairSpec pair_spec(Scene& scene, bool periodic, double period);

/// The probe pairs of `probes` under `spec` (empty when the series are too short, < 16 samples).
std::vector<ProbePair> probe_pairs(const ProbeSeries& probes, const PairSpec& spec);

}  // namespace gw::analysis
