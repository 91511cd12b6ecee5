#pragma once
/// \file speed_table.h
/// The wave-speed table of a scene across models (issue: "a wave_speeds summary that collects, for a
/// scene, DEM peak-to-peak speed, DEM long-wave speed (from the dispersion fit), lattice long-wave speed,
/// Christoffel speeds (affine and relaxed), continuum speed"): one row per estimate, in a form the
/// report tool prints as it is.
#include <limits>
#include <string>
#include <vector>

#include "analysis/dispersion.h"
#include "analysis/probe_pairs.h"
#include "analysis/stiffness_reader.h"

namespace gw::analysis {

/// One estimate of one wave's speed.
struct SpeedRow {
  std::string source;  ///< "DEM", "continuum", "lattice", "Christoffel (affine)", "Christoffel (relaxed)"
  std::string method;  ///< "peak", "cross_correlation", "mode fit k -> 0", "long-wave slope", "sqrt(C/rho)"
  std::string wave;    ///< "P", "S", "S1", "S2", "rotational"
  double speed = std::numeric_limits<double>::quiet_NaN();        ///< [m/s]
  double uncertainty = std::numeric_limits<double>::quiet_NaN();  ///< one standard deviation, NaN if none [m/s]
  std::string detail;  ///< what was timed or fitted
};

/// The wave a layer signal carries along `axis` (0, 1, 2): "rotational" for an angular velocity, "P" for
/// the component along the axis (v_axis, σ_axis,axis), "S" otherwise.
std::string wave_of(const LayerSignal& signal, int axis);

/// The peak and cross-correlation estimates of every pair (the threshold estimate times the front of a
/// dispersed pulse, not the pulse, and is left out), labelled `source`. Wall pairs carry P waves; layer
/// pairs the wave of `spec.signal`. Failed estimates are skipped; a pair without an identified arrival
/// and a precursor (probe_speeds.h) give a row with speed NaN and the reason in its detail.
std::vector<SpeedRow> measured_speed_rows(const std::vector<ProbePair>& pairs, const PairSpec& spec, int axis,
                                          const std::string& source);

/// Long-wave phase velocity of the lowest branch in `s` (periodic column layer signals).
struct LongWaveFit {
  double speed = 0;  ///< v0 = (4 v1 − v2)/3 [m/s]
  double v1 = 0;     ///< ω/k of the lowest fitted frequency at k1 = 2π/L [m/s]
  double v2 = 0;     ///< ω/k at k2 = 2 k1 of the frequency nearest ω1 k2/k1 (the same branch) [m/s]
  double k1 = 0;     ///< [rad/m]
};

/// Fits modes n = 1, 2 of `s` with `n_components` damped sinusoids each (dispersion.h fit_modes) and
/// extrapolates the lowest frequency's ω/k to k → 0 by Richardson: a lattice branch has
/// ω/k = v0 − c k² + O(k⁴) (dispersion is even in k), so (4 v1 − v2)/3 = v0 + O(k1⁴).
/// Throws gw::NumericalError when a mode has no spectral peak (the branch was not excited).
LongWaveFit long_wave_speed(const LayerSignals& s, int n_components);

/// Rows of the Christoffel speeds (P, S1, S2) of each tensor in `stiffness` along the scene direction.
std::vector<SpeedRow> christoffel_rows(const StiffnessSummary& stiffness);

}  // namespace gw::analysis
