#pragma once
/// \file fabric.h
/// The contact fabric of a static packing, in memory: particles, box and particle–particle contacts
/// (docs/hdf5_schema.md, `/fabric`), its reader from run.h5, and small lattice/random builders for tests.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gw::h5 { class File; }

namespace gw::analysis {

/// One particle–particle contact, as written by dem_run (schema `/fabric`).
struct Contact {
  std::int64_t i = 0;         ///< first particle id (i < j in run.h5)
  std::int64_t j = 0;         ///< second particle id
  Eigen::Vector3d branch;     ///< l = x_i − x_j, minimum image [m]
  Eigen::Vector3d normal;     ///< unit normal from j to i [1]
  double overlap = 0;         ///< δ = a_i + a_j − |l| [m]
  double f_n = 0;             ///< normal force on i, positive = repulsive [N]
  Eigen::Vector3d f_t;        ///< tangential force on i [N]
  double k_n = 0;             ///< normal stiffness [N/m]
  double k_t = 0;             ///< tangential stiffness [N/m]
  double gamma_n = 0;         ///< normal dashpot [kg/s]
  double gamma_t = 0;         ///< tangential dashpot [kg/s]
  bool sliding = false;       ///< at the Coulomb limit: carries no tangential stiffness (nor dashpot)
};

/// One particle–wall contact (schema `/fabric/walls`). A wall is a contact partner of infinite mass
/// (design.md §3); its contact point x_c lies on the wall plane, at distance a − δ from the centre.
struct WallContact {
  std::int64_t particle = 0;  ///< particle id
  std::int64_t wall = 0;      ///< wall index
  Eigen::Vector3d normal;     ///< unit normal from the wall into the particle (along a box axis) [1]
  double overlap = 0;         ///< δ = a − distance from the centre to the wall plane [m]
  double f_n = 0;             ///< normal force on the particle, positive = repulsive [N]
  double k_n = 0;             ///< normal stiffness [N/m]
  double k_t = 0;             ///< tangential stiffness [N/m]
  double gamma_n = 0;         ///< normal dashpot [kg/s]
  double gamma_t = 0;         ///< tangential dashpot [kg/s]
  bool sliding = false;       ///< at the Coulomb limit: carries no tangential stiffness (nor dashpot)
  double arm = 0;             ///< a − δ: distance from the centre to the contact point on the plane [m]
  /// Branch l = x_p − x_c = (a − δ) n from the contact point to the particle centre [m].
  Eigen::Vector3d branch() const { return arm * normal; }
};

/// One planar wall of the run (schema `/walls`): normal to a box axis, at position0 at t = 0.
struct WallPlane {
  std::string name;           ///< e.g. "bottom", "top"
  int axis = 2;               ///< 0, 1, 2 for x, y, z
  int side = -1;              ///< -1: lower wall (particles above it), +1: upper wall
  double position0 = 0;       ///< position along the axis at t = 0 [m]
  double position = 0;        ///< position at the fabric snapshot [m]
};

/// A packing's contact network with its particles and box (SI units throughout).
struct Fabric {
  std::vector<Eigen::Vector3d> position;  ///< particle centres, wrapped into the box [m]
  std::vector<double> radius;             ///< particle radii [m]
  std::vector<double> mass;               ///< particle masses [kg]
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();  ///< box lower corner [m]
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();  ///< box upper corner [m]
  std::array<bool, 3> periodic{{false, false, false}};  ///< periodic flag per axis
  std::vector<Contact> contacts;          ///< particle–particle contacts
  std::vector<WallContact> wall_contacts; ///< particle–wall contacts (empty for periodic packings)
  std::vector<WallPlane> walls;           ///< the run's walls (run.h5 /walls; empty: none or not recorded)

  /// Number of particles.
  std::size_t n_particles() const { return radius.size(); }
  /// Number of particle–particle contacts.
  std::size_t n_contacts() const { return contacts.size(); }
  /// Box volume Π (hi − lo) [m³].
  double box_volume() const;
};

/// Checks sizes, ids, unit normals, l ∥ n, finite and non-negative stiffnesses; throws gw::InputError
/// naming `source` (a file name or "fabric") and the first offending contact.
void validate_fabric(const Fabric& fabric, const std::string& source);

/// Reads /box, /particles (final positions, radius, mass), /fabric and /walls from a run.h5 file, with
/// the wall contacts of /fabric/walls when present. Wall contacts take k_n, k_t, sliding, gamma_n and
/// gamma_t from /fabric/walls/{k_n,k_t,sliding,gamma_n,gamma_t} when written, else (files written before
/// dem_run recorded them) k_n, gamma_n from /material and k_t, gamma_t from /material when /material
/// mu > 0 and k_t > 0 (the pair law of the run), sticking. Pair contacts take gamma_n, gamma_t from
/// /fabric/gamma_n, gamma_t, else from /material the same way.
/// Throws gw::InputError for a file without /fabric, a packing with no contacts or inconsistent
/// arrays, gw::IoError when the file cannot be read.
Fabric read_fabric(const std::string& run_h5);
/// read_fabric() of an open file (e.g. an in-memory image); messages name f.path().
Fabric read_fabric(const h5::File& f);

/// Writes the /box, /particles (position and position0 = the current positions, radius, mass), /fabric
/// and /walls subset of the run.h5 schema (with /fabric/walls including k_n, k_t, sliding, gamma_n,
/// gamma_t when there are wall contacts); used by tests and tools that fabricate run files.
void write_fabric(h5::File& file, const Fabric& fabric);

/// Parameters of the test lattices and random fabrics below.
struct LatticeSpec {
  int n_x = 4;              ///< cells (particles per row) along x
  int n_y = 4;              ///< cells along y
  int n_z = 4;              ///< cells (layers) along z
  double radius = 1e-3;     ///< particle radius a [m]
  double density = 2e3;     ///< material density ρ_p [kg/m³]
  double k_n = 1e5;         ///< normal stiffness [N/m]
  double k_t = 0;           ///< tangential stiffness [N/m]
  double gamma_n = 0;       ///< normal dashpot [kg/s]
  double gamma_t = 0;       ///< tangential dashpot [kg/s]
  bool periodic_z = true;   ///< false: z is bounded (no contacts across the z faces), like a wall-bounded column
};

/// Simple cubic lattice of touching spheres (spacing d = 2a), periodic on x, y (and z unless
/// spec.periodic_z is false), 3 contacts per particle; every periodic axis needs ≥ 3 cells.
Fabric simple_cubic_fabric(const LatticeSpec& spec);

/// The seed's regular packing: square layers of spacing d = 2a, each layer in the holes of the one
/// below, layer height d/√2 (FCC seen along [001]), 12 contacts per particle; periodic on x, y and,
/// unless spec.periodic_z is false, z (then n_z must be even for the z period to close). Layer L has its
/// centre at (L + ½)·d/√2, so the box height is n_z·d/√2 (each layer owns a slab of one layer height).
Fabric regular_layers_fabric(const LatticeSpec& spec);

/// Replaces the contacts by every pair (minimum image on periodic axes) closer than `cutoff`, with
/// stiffnesses k_n, k_t, dashpots gamma_n, gamma_t, overlap a_i + a_j − |l| (negative for a gap) and
/// f_n = k_n·max(δ, 0). Brute force O(N²): meant for test-sized packings.
void rebuild_contacts(Fabric& fabric, double cutoff, double k_n, double k_t, double gamma_n = 0, double gamma_t = 0);

/// Moves every particle by a uniform random offset in [−amplitude, amplitude]³ (wrapping periodic
/// axes) with a fixed `seed`, then rebuilds the contacts within `cutoff`: a disordered packing.
Fabric jittered_fabric(const Fabric& base, double amplitude, double cutoff, std::uint64_t seed);

/// n_particles uniformly random centres in a periodic cube of edge `edge`, contacts = pairs within
/// 2·spec.radius: a fabric whose contact directions are isotropic up to sampling error.
Fabric random_fabric(const LatticeSpec& spec, int n_particles, double edge, std::uint64_t seed);

/// Rotates positions, branches, normals and tangential forces by the rotation `q` (box unchanged):
/// the same contact network seen in a rotated frame.
Fabric rotated_fabric(const Fabric& fabric, const Eigen::Matrix3d& q);

}  // namespace gw::analysis
