#pragma once
/// \file stiffness_schema.h
/// The one owner of the stiffness.h5 layout (docs/hdf5_schema.md, section `stiffness.h5`): the names of
/// its groups, datasets and attributes, used by the writer (analysis/stiffness_file.cpp) and every reader
/// (analysis/stiffness_reader.cpp, continuum/column_setup.cpp), and the validating reads of the values
/// the readers take. A value of the wrong shape, not finite or out of range is a one-line gw::InputError
/// naming the file and the dataset (an attribute as `group.name`); an unreadable file a gw::IoError.
/// No Eigen or deal.II types, so every room may include it.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace gw::h5 { class File; }

namespace gw::stiffness_h5 {

// Groups and the attributes on them.
inline constexpr char kStiffness[] = "stiffness";      ///< group; attrs kVolume, kRhoBulk, kVolumeKind, ...
inline constexpr char kViscosity[] = "viscosity";      ///< group; attr kEstimate
inline constexpr char kBox[] = "box";                  ///< group; attrs kLo, kHi, kPeriodic (the run's box)
inline constexpr char kColumn[] = "column";            ///< group; attrs kLo, kHi, kPeriodic, kSource
inline constexpr char kLo[] = "lo";                    ///< [m], 3 entries
inline constexpr char kHi[] = "hi";                    ///< [m], 3 entries
inline constexpr char kPeriodic[] = "periodic";        ///< 0/1, 3 entries
inline constexpr char kSource[] = "source";            ///< "walls" or "box"
inline constexpr char kRhoBulk[] = "rho_bulk";         ///< Σ m / V [kg/m³]
inline constexpr char kVolume[] = "volume";            ///< averaging volume [m³]
inline constexpr char kVolumeKind[] = "volume_kind";   ///< "box", "walls" or "slab"
inline constexpr char kZRange[] = "z_range";           ///< slab [z_lo, z_hi) [m]
inline constexpr char kNormalOnly[] = "normal_only";   ///< 0/1
inline constexpr char kPrestress[] = "prestress";       ///< 0/1: C holds C^η and the speeds the wave tensor's (analysis/stiffness_tensor.h)
inline constexpr char kNParticles[] = "n_particles";
inline constexpr char kNContacts[] = "n_contacts";
inline constexpr char kNDof[] = "n_dof";
inline constexpr char kNRattlers[] = "n_rattlers";
inline constexpr char kSolverResidual[] = "solver_residual";
inline constexpr char kEstimate[] = "estimate";        ///< text: why the viscosity is an affine estimate
inline constexpr char kRelDistIsotropic[] = "rel_dist_isotropic";        ///< on each tensor group
inline constexpr char kRelDistTransverseZ[] = "rel_dist_transverse_z";  ///< on each tensor group
inline constexpr char kRelDistCubic[] = "rel_dist_cubic";                ///< on each tensor group

// Datasets.
inline constexpr char kCorrectionMandel[] = "stiffness/correction_mandel";  ///< 6x6 [Pa]
inline constexpr char kInitialStress[] = "stiffness/initial_stress";  ///< 3x3 σ⁰, tension positive (zero without prestress) [Pa]
inline constexpr char kDirections[] = "christoffel/directions";             ///< n_d x 3 [1]
inline constexpr char kSceneDirection[] = "christoffel/scene_direction";    ///< 3 [1]
inline constexpr char kEigenvalues[] = "eigenvalues";  ///< in each tensor group: 6 Mandel eigenvalues
inline constexpr char kSpeed[] = "speed";              ///< in each speeds group: n_d x 3 [m/s]
inline constexpr char kLongitudinality[] = "longitudinality";  ///< in each speeds group: n_d x 3 [1]
inline constexpr char kPolarization[] = "polarization";        ///< in each speeds group: n_d x 3 x 3 [1]

/// The symbols of the two kinds of tensor group: "<sym>" (3x3x3x3), "<sym>_voigt" and "<sym>_mandel" (6x6).
inline constexpr char kC[] = "C";      ///< stiffness [Pa]
inline constexpr char kEta[] = "eta";  ///< viscosity [Pa s]
inline constexpr char kVoigtSuffix[] = "_voigt";
inline constexpr char kMandelSuffix[] = "_mandel";

/// The stiffness tensors stored, and the viscosity tensors (the affine ones).
inline constexpr const char* kTensors[] = {"affine", "affine_normal", "affine_tangential", "relaxed"};
inline constexpr const char* kViscosityTensors[] = {"affine", "affine_normal", "affine_tangential"};
/// The tensors whose Christoffel speeds are stored.
inline constexpr const char* kSpeedTensors[] = {"affine", "relaxed"};

/// "stiffness/<tensor>": the group of one stiffness tensor (datasets C, C_voigt, C_mandel, eigenvalues).
std::string tensor_group(const std::string& tensor);
/// "viscosity/<tensor>": the group of one viscosity tensor (datasets eta, eta_voigt, eta_mandel, eigenvalues).
std::string viscosity_group(const std::string& tensor);
/// "stiffness/<tensor>/C_voigt" [Pa].
std::string voigt_name(const std::string& tensor);
/// "viscosity/<tensor>/eta_voigt" [Pa s] (continuum_wave --viscosity from-stiffness reads the affine one).
std::string viscosity_voigt_name(const std::string& tensor);
/// "christoffel/<tensor>": the speed table over kDirections; "christoffel/scene_<tensor>" along kSceneDirection.
std::string speeds_group(const std::string& tensor, bool scene_direction);

/// Dataset `name` of exactly `shape`, every entry finite (row-major).
std::vector<double> read_finite(const h5::File& f, const std::string& name, const std::vector<std::size_t>& shape);
/// A 6x6 Voigt dataset `name`, row-major, every entry finite.
std::array<double, 36> read_voigt(const h5::File& f, const std::string& name);
/// /stiffness rho_bulk [kg/m³], finite and > 0.
double read_rho_bulk(const h5::File& f);
/// /stiffness volume [m³], finite and > 0.
double read_volume(const h5::File& f);

/// A box of the file (/column or /box) [m].
struct Box {
  std::array<double, 3> lo{}, hi{};
  std::string group;  ///< where it was read: kColumn or kBox
};
/// The column a continuum run spans: /column, else /box (older files); none when the file has neither.
/// Both bounds 3 finite entries with hi > lo on every axis.
std::optional<Box> read_column(const h5::File& f);
/// kSceneDirection: 3 finite entries of unit length (to 1e-6); +z when the file has none.
std::array<double, 3> read_scene_direction(const h5::File& f);

/// The initial stress σ⁰ (row-major 3x3, tension positive) [Pa] of a file written with the prestress
/// (/stiffness attr kPrestress = 1), none for kPrestress = 0 or a file without the attribute (written
/// before it existed, no prestress). kPrestress must be 0 or 1, kInitialStress 3x3, finite and symmetric
/// (to 1e-12 of its largest entry: it is a sum of n⊗n).
std::optional<std::array<double, 9>> read_initial_stress(const h5::File& f);

}  // namespace gw::stiffness_h5
