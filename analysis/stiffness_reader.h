#pragma once
/// \file stiffness_reader.h
/// Reads back what a report needs from stiffness.h5 (docs/hdf5_schema.md): the Voigt tensors, the bulk
/// density and the Christoffel speeds and polarizations along the scene direction.
#include <array>
#include <map>
#include <string>

#include <Eigen/Core>

namespace gw::h5 { class File; }

namespace gw::analysis {

/// The Christoffel waves along one direction: speeds fastest first (P, S1, S2) and polarizations.
struct DirectionSpeeds {
  std::array<double, 3> speed{};             ///< [m/s]
  std::array<Eigen::Vector3d, 3> polarization;  ///< unit polarizations (sign arbitrary) [1]
};

/// The contents of a stiffness.h5 that a report shows.
struct StiffnessSummary {
  std::map<std::string, Eigen::Matrix<double, 6, 6>> voigt;  ///< per tensor name (affine, relaxed, ...) [Pa]
  std::map<std::string, DirectionSpeeds> scene_speeds;       ///< per tensor name (affine, relaxed)
  Eigen::Vector3d scene_direction = Eigen::Vector3d::UnitZ();  ///< the propagation axis [1]
  double rho_bulk = 0;  ///< Σ m / V [kg/m³]
  double volume = 0;    ///< averaging volume [m³]
  bool prestress = false;  ///< written with --prestress: C is C^η, the speeds are the wave tensor's (docs/stiffness.md)
  Eigen::Matrix3d initial_stress = Eigen::Matrix3d::Zero();  ///< σ⁰ with the prestress, tension positive [Pa]
};

/// Reads `path` (common/stiffness_schema.h). Throws gw::InputError naming the file and the dataset when
/// the file has no /stiffness group, no affine Voigt tensor, or a value of the wrong shape, not finite or
/// out of range (rho_bulk and volume > 0, a unit scene direction, the prestress flag 0/1 with a symmetric
/// 3×3 initial stress), gw::IoError when it cannot be read.
StiffnessSummary read_stiffness_summary(const std::string& path);
/// read_stiffness_summary() of an open file (e.g. an in-memory image); messages name f.path().
StiffnessSummary read_stiffness_summary(const h5::File& f);

}  // namespace gw::analysis
