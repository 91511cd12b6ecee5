#pragma once
/// \file stiffness_file.h
/// Writes stiffness.h5 (docs/hdf5_schema.md, section `stiffness.h5`): the affine and relaxed tensors
/// as 3×3×3×3, Voigt and Mandel 6×6, their eigenvalues, density, volume, and Christoffel speeds.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/relaxed_stiffness.h"
#include "analysis/stiffness_tensor.h"

namespace gw::h5 { class File; }

namespace gw::analysis {

/// Everything stiffness_from_fabric computes for one fabric.
struct StiffnessResult {
  AffineStiffness affine;             ///< affine tensor with its normal / tangential parts
  AffineStiffness viscosity;          ///< affine dashpot viscosity η [Pa s] (affine_viscosity())
  RelaxedStiffness relaxed;           ///< relaxed tensor and solver diagnostics
  AveragingVolume volume;             ///< the averaging volume used
  bool normal_only = false;           ///< tangential springs dropped
  bool prestress = false;             ///< geometric terms included (C^η, σ⁰; stiffness_tensor.h)
  std::size_t n_particles = 0;        ///< particles in the fabric
  Eigen::Vector3d scene_direction = Eigen::Vector3d::UnitZ();  ///< the scene's propagation axis
  std::vector<Eigen::Vector3d> directions;  ///< directions of the speed table
  Eigen::Vector3d box_lo = Eigen::Vector3d::Zero();  ///< the fabric's box, lower corner [m]
  Eigen::Vector3d box_hi = Eigen::Vector3d::Zero();  ///< the fabric's box, upper corner [m]
  std::array<bool, 3> periodic{{false, false, false}};  ///< the fabric's periodic flags
  Eigen::Vector3d column_lo = Eigen::Vector3d::Zero();  ///< the wave's column, lower corner [m]
  Eigen::Vector3d column_hi = Eigen::Vector3d::Zero();  ///< the wave's column, upper corner [m]
  std::string column_source = "box";  ///< "walls" (between the walls at t = 0) or "box" (the fabric's box)
};

/// The column a continuum run of this fabric spans: the box, with the bounds on each wall's axis
/// replaced by the walls' positions at t = 0 (Fabric::walls, run.h5 /walls). Without recorded walls it
/// is the box ("box"); a fabric with wall contacts but no /walls (an older run file) also gets the box.
void column_of(const Fabric& fabric, Eigen::Vector3d& lo, Eigen::Vector3d& hi, std::string& source);

/// Computes the affine and relaxed tensors and the affine viscosity of `fabric` over `volume` (see
/// affine_stiffness(), relaxed_stiffness() and affine_viscosity()), the quarter-sphere speed table
/// directions (7 polar × 4 azimuthal angles), copies the fabric's box and sets the column (column_of()).
/// `prestress` adds the geometric terms to both tensors (stiffness_tensor.h).
StiffnessResult compute_stiffness(const Fabric& fabric, const AveragingVolume& volume, bool normal_only,
                                  bool prestress = false);

/// Writes the /box, /column, /stiffness, /viscosity and /christoffel groups of stiffness.h5 (provenance is
/// the caller's); /box repeats the run's box (attrs lo, hi, periodic as in run.h5) and /column the column
/// of column_of(), so that continuum_wave needs no run.h5. With the prestress the tensors are C^η, the
/// initial stress σ⁰ is written beside them and the Christoffel speeds are those of the wave tensor
/// C^η + δ_ik σ⁰_jl (wave_tensor()).
void write_stiffness(h5::File& file, const StiffnessResult& result);

}  // namespace gw::analysis
