#pragma once
/// \file probe_series.h
/// The layer probes of a run.h5 or continuum.h5 (docs/hdf5_schema.md, `/probes`) in memory, their
/// conversion to the layer signals of dispersion.h, and the mode-by-mode dispersion fit of the three
/// branches seen along the propagation axis: P from the axial displacement, S from the first
/// transverse displacement, rotational from the angular velocity about that transverse axis.
#include <array>
#include <string>
#include <limits>
#include <vector>

#include "analysis/dispersion.h"

namespace gw::h5 { class File; }

namespace gw::analysis {

/// The `/probes/walls` series (DEM and continuum alike).
struct WallSeries {
  std::vector<std::string> names;  ///< wall names, n_w (attr `names` of sigma_n)
  std::vector<double> sigma_n;     ///< n_t × n_w normal stress, compression positive [Pa]
  std::vector<double> position;    ///< n_t × n_w wall position along its axis [m]
  double p0 = 0;                   ///< the static stress P0 the file records (attr `P0`; 0 when absent) [Pa]
  /// Number of walls.
  std::size_t n_w() const { return names.size(); }
  /// σ_n of wall `w` over time [Pa].
  std::vector<double> stress_of(std::size_t w) const;
  /// The wall whose position varies most over time (the driven one; 0 when none moves).
  std::size_t driven() const;
};

/// The `/probes` series (DEM and continuum alike): layers and/or walls.
struct ProbeSeries {
  int axis = 2;                           ///< propagation axis (0, 1, 2 = x, y, z)
  std::vector<double> time;               ///< t_i [s], n_t
  std::vector<double> z;                  ///< layer centres along the axis at t = 0 [m], n_l
  std::vector<double> thickness;          ///< layer thicknesses [m], n_l
  std::vector<double> stress;             ///< n_t × n_l × 6, Voigt, compression positive [Pa]
  std::vector<double> displacement;       ///< n_t × n_l × 3 [m]
  std::vector<double> velocity;           ///< n_t × n_l × 3 [m/s]
  std::vector<double> angular_velocity;   ///< n_t × n_l × 3 [rad/s]; empty when the file has none (continuum)
  WallSeries walls;                       ///< empty when the file has no /probes/walls (periodic column)
  /// Centre of the perturbed layer that started the wave, along the axis [m] (attribute /probes source);
  /// NaN when the file records none (a wall drive).
  double source = std::numeric_limits<double>::quiet_NaN();
  /// Number of samples.
  std::size_t n_t() const { return time.size(); }
  /// Number of layers (0 when the file has wall probes only).
  std::size_t n_l() const { return z.size(); }
  /// Component `component` of the n_t × n_l × width field `field` at layer `l` over time.
  std::vector<double> layer_series(const std::vector<double>& field, std::size_t width, std::size_t l,
                                   std::size_t component) const;
  /// The layer whose centre is nearest to `position` [m] (n_l() > 0).
  std::size_t nearest_layer(double position) const;
};

/// Reads `<group>/probes` of `path` (group "" = the root, or e.g. "sweep/000"). Throws gw::InputError
/// when the file has neither layer nor wall probes or inconsistent shapes, gw::IoError when it cannot be
/// read.
ProbeSeries read_probe_series(const std::string& path, const std::string& group = "");
/// read_probe_series() of an open file (e.g. an in-memory image); messages name f.path().
ProbeSeries read_probe_series(const h5::File& f, const std::string& group = "");

/// Which probed field a layer signal comes from.
enum class ProbeField { kStress, kDisplacement, kVelocity, kAngularVelocity };

/// The n_t × n_l × width array of `field` in `probes` (empty when the file has none, e.g. a continuum's
/// angular velocity) and its width: 6 for stress, 3 otherwise.
const std::vector<double>& probe_field(const ProbeSeries& probes, ProbeField field, std::size_t* width);

/// Component `component` (0–5 for stress in Voigt order, 0–2 otherwise) of `field` as layer signals.
/// Needs uniform sampling and uniformly spaced layers (relative tolerance 1e-6, the float round-off of
/// written times); throws gw::InputError otherwise or for a missing field. The column is taken as
/// periodic with period n_l Δz.
LayerSignals layer_signals(const ProbeSeries& probes, ProbeField field, int component);

/// Mode fits of the three branches of a periodic column.
struct BranchFits {
  std::vector<ModeFit> p;           ///< axial displacement u_axis (one component: the P branch)
  std::vector<ModeFit> s;           ///< transverse displacement u_t (the S branch and the rotation it couples to)
  std::vector<ModeFit> rotational;  ///< angular velocity ω_t about the same transverse axis (rotation and S)
  int transverse = 0;               ///< the transverse axis t: the first axis ≠ the propagation axis
};

/// fit_modes() on u_axis with one sinusoid, and on u_t and ω_t with `n_coupled` sinusoids each (about
/// the propagation axis z, u_x couples with θ_y and θ_x with u_y, so each signal carries the S and the
/// rotational frequency of its coupled pair). The rotational fit is skipped (empty) without angular
/// velocities.
BranchFits fit_branches(const ProbeSeries& probes, const std::vector<int>& modes, int n_coupled = 2,
                        const SinusoidFitOptions& options = {});

}  // namespace gw::analysis
