#pragma once
/// \file fabric_schema.h
/// The one owner of run.h5's contact-fabric layout `/fabric`, `/fabric/walls`, of the walls `/walls` and
/// of the packing `/box`, `/material`, `/particles` it belongs to (docs/hdf5_schema.md, `run.h5`): the
/// names of its datasets and attributes, its writers (dem/run_writer.cpp, and analysis/fabric.cpp's
/// write_fabric for fabricated run files) and its validating reads (analysis/fabric.cpp's read_fabric).
/// A dataset of the wrong shape, a value not finite, an index out of range or a value out of its
/// physical range is a one-line gw::InputError naming the file and the dataset (an attribute as
/// `group.name`); an unreadable file a gw::IoError. No Eigen types, so every room may include it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gw::h5 { class File; }

namespace gw::fabric_h5 {

// Names from the run's root (a sweep's run sits under a prefix such as "sweep/000/").
inline constexpr char kFabric[] = "fabric";            ///< group; attr kTime
inline constexpr char kTime[] = "time";                ///< time of the snapshot [s]
inline constexpr char kI[] = "fabric/i";               ///< n_c particle ids (i < j)
inline constexpr char kJ[] = "fabric/j";               ///< n_c particle ids
inline constexpr char kBranch[] = "fabric/branch";     ///< n_c x 3, l = x_i − x_j (minimum image) [m]
inline constexpr char kNormal[] = "fabric/normal";     ///< n_c x 3 unit normal from j to i [1]
inline constexpr char kOverlap[] = "fabric/overlap";   ///< n_c, δ = a_i + a_j − |l| [m]
inline constexpr char kFN[] = "fabric/f_n";            ///< n_c normal force on i [N]
inline constexpr char kFT[] = "fabric/f_t";            ///< n_c x 3 tangential force on i [N]
inline constexpr char kKN[] = "fabric/k_n";            ///< n_c [N/m], > 0
inline constexpr char kKT[] = "fabric/k_t";            ///< n_c [N/m], >= 0
inline constexpr char kGammaN[] = "fabric/gamma_n";    ///< n_c [kg/s], >= 0 (absent in older files)
inline constexpr char kGammaT[] = "fabric/gamma_t";    ///< n_c [kg/s], >= 0 (absent in older files)
inline constexpr char kSliding[] = "fabric/sliding";   ///< n_c, 0 or 1 (uint8)
inline constexpr char kWalls[] = "fabric/walls";                 ///< group of the particle–wall contacts
inline constexpr char kWallParticle[] = "fabric/walls/particle"; ///< n_w particle ids
inline constexpr char kWallWall[] = "fabric/walls/wall";         ///< n_w wall indices
inline constexpr char kWallNormal[] = "fabric/walls/normal";     ///< n_w x 3 from the wall into the particle [1]
inline constexpr char kWallOverlap[] = "fabric/walls/overlap";   ///< n_w [m]
inline constexpr char kWallFN[] = "fabric/walls/f_n";            ///< n_w [N]
inline constexpr char kWallKN[] = "fabric/walls/k_n";            ///< n_w [N/m] (absent in older files)
inline constexpr char kWallKT[] = "fabric/walls/k_t";            ///< n_w [N/m] (absent in older files)
inline constexpr char kWallSliding[] = "fabric/walls/sliding";   ///< n_w, 0 or 1 (absent in older files)
inline constexpr char kWallGammaN[] = "fabric/walls/gamma_n";    ///< n_w [kg/s] (absent in older files)
inline constexpr char kWallGammaT[] = "fabric/walls/gamma_t";    ///< n_w [kg/s] (absent in older files)

// The packing the fabric belongs to: the box and the particles.
inline constexpr char kBox[] = "box";                            ///< group; attrs kLo, kHi, kPeriodic
inline constexpr char kLo[] = "lo";                              ///< 3 [m]
inline constexpr char kHi[] = "hi";                              ///< 3 [m], > lo
inline constexpr char kPeriodic[] = "periodic";                  ///< 3, 0 or 1
inline constexpr char kPosition[] = "particles/position";        ///< N x 3 at the snapshot, wrapped [m]
inline constexpr char kPosition0[] = "particles/position0";      ///< N x 3 at t = 0 [m]
inline constexpr char kRadius[] = "particles/radius";            ///< N [m], > 0
inline constexpr char kMass[] = "particles/mass";                ///< N [kg], > 0
inline constexpr char kVelocity[] = "particles/velocity";        ///< N x 3 at the snapshot [m/s]
inline constexpr char kAngularVelocity[] = "particles/angular_velocity";  ///< N x 3 at the snapshot [rad/s]

// The run's material: the pair law the per-contact columns of older files fall back on.
inline constexpr char kMaterial[] = "material";         ///< group; the attrs below
inline constexpr char kDensity[] = "density";           ///< [kg/m³]
inline constexpr char kMaterialKN[] = "k_n";            ///< [N/m]
inline constexpr char kMaterialKT[] = "k_t";            ///< [N/m]
inline constexpr char kMaterialGammaN[] = "gamma_n";    ///< [kg/s]
inline constexpr char kMaterialGammaT[] = "gamma_t";    ///< [kg/s]
inline constexpr char kMu[] = "mu";                     ///< friction coefficient [1]
inline constexpr char kContactTime[] = "t_c";           ///< [s]
inline constexpr char kRestitution[] = "restitution";   ///< [1]
inline constexpr char kDt[] = "dt";                     ///< [s]

// The run's walls (run.h5 /walls), which the wall contacts' indices point into.
inline constexpr char kRunWalls[] = "walls";                     ///< group; attr kNames (absent: no walls)
inline constexpr char kRunWallPosition0[] = "walls/position0";   ///< n_walls, along the axis at t = 0 [m]
inline constexpr char kRunWallPosition[] = "walls/position";     ///< n_walls, at the snapshot [m]
inline constexpr char kRunWallNormal[] = "walls/normal";         ///< n_walls x 3 inward, along a box axis [1]
inline constexpr char kNames[] = "names";                        ///< comma-separated, one per wall

/// The particle–particle contacts, one row each (vectors n x 3, row-major).
struct Contacts {
  std::vector<std::int64_t> i, j;
  std::vector<double> branch, normal, f_t;                        ///< n x 3
  std::vector<double> overlap, f_n, k_n, k_t, gamma_n, gamma_t;  ///< n each
  std::vector<std::uint8_t> sliding;                              ///< n, 0 or 1
  bool has_gamma = true;  ///< read: false for a file without gamma_n, gamma_t (then both empty)
  std::size_t size() const { return i.size(); }
};

/// The particle–wall contacts, one row each.
struct WallContacts {
  std::vector<std::int64_t> particle, wall;
  std::vector<double> normal;                                     ///< n x 3
  std::vector<double> overlap, f_n, k_n, k_t, gamma_n, gamma_t;  ///< n each
  std::vector<std::uint8_t> sliding;                              ///< n, 0 or 1
  bool has_k = true;      ///< read: false for a file without k_n, k_t, sliding (then all three empty)
  bool has_gamma = true;  ///< read: false for a file without gamma_n, gamma_t (then both empty)
  std::size_t size() const { return particle.size(); }
};

/// The simulation box.
struct Box {
  std::array<double, 3> lo{}, hi{};       ///< [m]
  std::array<bool, 3> periodic{};         ///< per axis
};

/// The particles of the snapshot, one row each.
struct Particles {
  std::vector<double> position;           ///< N x 3 [m]
  std::vector<double> radius, mass;       ///< N each [m], [kg]
  std::size_t size() const { return radius.size(); }
};

/// The pair law of the run.
struct PairLaw {
  double k_n = 0, k_t = 0, gamma_n = 0, gamma_t = 0;  ///< [N/m], [N/m], [kg/s], [kg/s]
};

/// The pair law /material records, for the per-contact columns an older file lacks: k_n, gamma_n, and
/// k_t, gamma_t when mu > 0 and k_t > 0 (the tangential law acts only then, dem/contact_params.h); an
/// absent attribute (or group) reads 0. Each attribute read must be finite and >= 0.
PairLaw read_material_law(const h5::File& f);

/// Writes /box under `prefix`.
void write_box(h5::File& f, const Box& box, const std::string& prefix = "");
/// Reads and validates /box under `prefix`: lo, hi 3 finite entries each with hi > lo on every axis,
/// periodic 3 entries 0 or 1.
Box read_box(const h5::File& f, const std::string& prefix = "");
/// Reads and validates /particles: position N x 3, radius and mass N (N > 0), all finite, radius and
/// mass > 0.
Particles read_particles(const h5::File& f);

/// The run's planar walls, one row each.
struct WallPlanes {
  std::vector<double> position0, position;  ///< n each [m]
  std::vector<double> normal;               ///< n x 3, inward unit normal along a box axis
  std::vector<std::string> names;           ///< n; read: empty when the file names none
  std::size_t size() const { return position0.size(); }
};

/// Writes /walls under `prefix` (nothing for no walls).
void write_wall_planes(h5::File& f, const WallPlanes& w, const std::string& prefix = "");
/// Reads and validates /walls (none when the file has no kRunWallPosition0): position0, position n finite
/// values, normal n x 3 unit vectors along a box axis, and, when the names attribute is present, one
/// name per wall.
WallPlanes read_wall_planes(const h5::File& f);

/// Writes the pair contacts under `prefix` ("" or e.g. "sweep/000/").
void write_contacts(h5::File& f, const Contacts& c, const std::string& prefix = "");
/// Writes the wall contacts under `prefix`.
void write_wall_contacts(h5::File& f, const WallContacts& w, const std::string& prefix = "");

/// Reads and validates /fabric's pair contacts of a packing of `n_particles`: every column n_c rows (n_c
/// from kI) of the documented width; i, j integers in 0..n_particles-1 with i != j; every value finite;
/// branch non-zero; normal of unit length (to 1e-6); k_n > 0; k_t, gamma_n, gamma_t >= 0; sliding 0 or 1.
Contacts read_contacts(const h5::File& f, std::size_t n_particles);
/// Reads and validates /fabric/walls (none when the file has no kWallParticle): particle in
/// 0..n_particles-1, wall in 0..n_walls-1, finite values, unit normal along a box axis, k_n > 0, k_t,
/// gamma_n, gamma_t >= 0, sliding 0 or 1 (each of the optional columns when present).
WallContacts read_wall_contacts(const h5::File& f, std::size_t n_particles, std::size_t n_walls);

}  // namespace gw::fabric_h5
