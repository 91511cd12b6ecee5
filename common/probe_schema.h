#pragma once
/// \file probe_schema.h
/// The one owner of the probe series layout `/probes` (docs/hdf5_schema.md, "Probe series"), shared by
/// run.h5 (dem/run_writer.cpp) and continuum.h5 (continuum/probe_writer.cpp) and read by the analysis
/// (analysis/probe_series.cpp) and stiffness_from_fabric (--volume layers:i..j): the names of its
/// datasets and attributes, its writers and its validating reader. A dataset of the wrong shape, a value
/// not finite or out of range is a one-line gw::InputError naming the file and the dataset (an attribute
/// as `dataset.name`); an unreadable file a gw::IoError. No Eigen or deal.II types, so every room may
/// include it.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace gw::h5 { class File; }

namespace gw::probe_h5 {

// Names inside the probe group (group_path()).
inline constexpr char kProbes[] = "probes";              ///< the group; attrs kAxis, kSource
inline constexpr char kAxis[] = "axis";                  ///< "x", "y" or "z": the propagation axis
inline constexpr char kSource[] = "source";              ///< centre of the perturbed layer [m] (optional)
inline constexpr char kTime[] = "time";                  ///< n_t [s], increasing
inline constexpr char kWalls[] = "walls";                ///< group of the wall series (absent: no walls)
inline constexpr char kSigmaN[] = "walls/sigma_n";       ///< n_t x n_w [Pa]; attrs kNames, kP0
inline constexpr char kSigmaNOverP0[] = "walls/sigma_n_over_P0";  ///< n_t x n_w [1] (DEM runs at P0 > 0)
inline constexpr char kWallPosition[] = "walls/position";  ///< n_t x n_w [m]
inline constexpr char kNames[] = "names";                ///< comma-separated wall names, one per column
inline constexpr char kP0[] = "P0";                      ///< the walls' static stress [Pa], >= 0
inline constexpr char kLayers[] = "layers";              ///< group of the layer series (absent: no layers)
inline constexpr char kZ[] = "layers/z";                 ///< n_l layer centres at t = 0 [m]
inline constexpr char kThickness[] = "layers/thickness"; ///< n_l slab thicknesses [m]; 0 for a plane
inline constexpr char kStress[] = "layers/stress";       ///< n_t x n_l x 6, Voigt, compression positive [Pa]
inline constexpr char kDisplacement[] = "layers/displacement";          ///< n_t x n_l x 3 [m]
inline constexpr char kVelocity[] = "layers/velocity";                  ///< n_t x n_l x 3 [m/s]
inline constexpr char kAngularVelocity[] = "layers/angular_velocity";   ///< n_t x n_l x 3 [rad/s] (DEM only)

/// The probe group under `parent`: "probes" for the root (""), else "<parent>/probes" (e.g. "sweep/000").
std::string group_path(const std::string& parent);
/// "<group>/<name>", `group` from group_path().
std::string path(const std::string& group, const char* name);

/// The wall series: one column per wall.
struct Walls {
  std::vector<std::string> names;  ///< n_w
  std::vector<double> sigma_n;     ///< n_t x n_w, compression positive [Pa]
  std::vector<double> position;    ///< n_t x n_w, along the axis [m]
  double p0 = 0;                   ///< static stress (0 when the file records none) [Pa]
};

/// The layer series: slab (thickness > 0) or plane (thickness 0) averages.
struct Layers {
  std::vector<double> z, thickness;                     ///< n_l each [m]
  std::vector<double> stress;                           ///< n_t x n_l x 6 [Pa]
  std::vector<double> displacement, velocity;           ///< n_t x n_l x 3 [m], [m/s]
  std::vector<double> angular_velocity;                 ///< n_t x n_l x 3 [rad/s]; empty when absent
};

/// A whole probe group as read.
struct Series {
  int axis = 2;                                           ///< 0, 1, 2 for x, y, z
  double source = std::numeric_limits<double>::quiet_NaN();  ///< NaN when the file records none [m]
  std::vector<double> time;                               ///< n_t [s]
  bool has_walls = false, has_layers = false;             ///< which blocks the file holds
  Walls walls;
  Layers layers;
};

/// Writes `<group>/time` and the group's `axis` (0..2) and, when finite, `source` attributes.
void write_time(h5::File& f, const std::string& group, const std::vector<double>& time, int axis, double source);
/// Writes `<group>/walls`: sigma_n and position (n_t x names.size() each, row-major), the names and P0
/// [Pa]; with `scaled` and P0 > 0 also sigma_n_over_P0.
void write_walls(h5::File& f, const std::string& group, std::size_t n_t, const std::vector<std::string>& names,
                 const std::vector<double>& sigma_n, const std::vector<double>& position, double p0, bool scaled);
/// Writes `<group>/layers`: z and thickness (n_l each), stress (n_t x n_l x 6), displacement and velocity
/// (n_t x n_l x 3) and, when given, angular_velocity (n_t x n_l x 3).
void write_layers(h5::File& f, const std::string& group, std::size_t n_t, const std::vector<double>& z,
                  const std::vector<double>& thickness, const std::vector<double>& stress,
                  const std::vector<double>& displacement, const std::vector<double>& velocity,
                  const std::vector<double>* angular_velocity);

/// Reads and validates the probe group under `parent` (group_path()): the file must hold wall or layer
/// probes; `axis` in x|y|z; time 1-D, finite and increasing; sigma_n and position n_t x n_w with one name
/// per column and P0 finite >= 0; z and thickness n_l (finite, thickness >= 0), stress n_t x n_l x 6,
/// displacement, velocity (and angular_velocity when present) n_t x n_l x 3; every value finite.
Series read(const h5::File& f, const std::string& parent = "");
/// The layer centres and thicknesses alone (validated as in read()); throws when the file has no layers.
Layers read_layer_geometry(const h5::File& f, const std::string& parent = "");
/// The `axis` attribute (0..2), or `fallback` when the file has no probe group or no such attribute.
int read_axis_or(const h5::File& f, int fallback, const std::string& parent = "");

}  // namespace gw::probe_h5
