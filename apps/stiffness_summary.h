#pragma once
/// \file stiffness_summary.h
/// The summary of stiffness_from_fabric as JSON (printed and written with --summary), and the measured
/// wave speeds it compares with: from dem_run summary files (--speeds) or given directly (--vp, --vs).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "analysis/stiffness_file.h"

namespace gw::apps {

/// Measured P and S speeds (0 = not given) and where they came from.
struct MeasuredSpeeds {
  double v_p = 0;       ///< [m/s]
  double v_s = 0;       ///< [m/s]
  std::string source;   ///< file names and/or "command line"
};

/// Reads the `wave_speeds` of dem_run summary JSON files. An entry whose signal is the velocity along
/// the propagation axis `axis` (x, y or z) or a wall stress is a P speed, a velocity across it an S speed;
/// the cross-correlation estimate is preferred over peak and threshold. Throws gw::InputError for an
/// unreadable file or one without wave speeds.
MeasuredSpeeds read_measured_speeds(const std::vector<std::string>& files, char axis);

/// The summary: C_voigt_affine, C_voigt_relaxed (and the normal part), the affine dashpot viscosity
/// eta_voigt_affine [Pa s], the continuum column, rho_bulk, volume, the stress of
/// the fabric over the volume (check against the run's P0), speeds (P, S1, S2 along the scene direction for
/// both tensors; with the prestress those of the wave tensor C^η + δ_ik σ⁰_jl, and σ⁰ as initial_stress_voigt),
/// symmetry distances, solver diagnostics and the seed's comparison of C_zzzz/C_zzxx
/// (normal contributions only) with (v_P/v_S)² when speeds are given; `has_walls` adds a note on the
/// relaxed tensor of wall-bounded runs.
nlohmann::json summary_json(const analysis::StiffnessResult& r, const Eigen::Matrix3d& stress,
                            const std::string& volume_kind, const MeasuredSpeeds& measured, bool has_walls);

/// Prints the readable summary to stdout.
void print_summary(const nlohmann::json& j);

}  // namespace gw::apps
