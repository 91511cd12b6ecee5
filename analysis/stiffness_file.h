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
  RelaxedStiffness relaxed;           ///< relaxed tensor and solver diagnostics
  AveragingVolume volume;             ///< the averaging volume used
  bool normal_only = false;           ///< tangential springs dropped
  std::size_t n_particles = 0;        ///< particles in the fabric
  Eigen::Vector3d scene_direction = Eigen::Vector3d::UnitZ();  ///< the scene's propagation axis
  std::vector<Eigen::Vector3d> directions;  ///< directions of the speed table
  Eigen::Vector3d box_lo = Eigen::Vector3d::Zero();  ///< the fabric's box, lower corner [m]
  Eigen::Vector3d box_hi = Eigen::Vector3d::Zero();  ///< the fabric's box, upper corner [m]
  std::array<bool, 3> periodic{{false, false, false}};  ///< the fabric's periodic flags
};

/// Computes the affine and relaxed tensors of `fabric` over `volume` (see affine_stiffness() and
/// relaxed_stiffness()), the quarter-sphere speed table directions (7 polar × 4 azimuthal angles) and
/// copies the fabric's box.
StiffnessResult compute_stiffness(const Fabric& fabric, const AveragingVolume& volume, bool normal_only);

/// Writes the /box, /stiffness and /christoffel groups of stiffness.h5 (provenance is the caller's);
/// /box repeats the run's box (attrs lo, hi, periodic as in run.h5) so that continuum_wave needs no run.h5.
void write_stiffness(h5::File& file, const StiffnessResult& result);

}  // namespace gw::analysis
