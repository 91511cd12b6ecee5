#pragma once
/// \file column_setup.h
/// Maps a scene file (and optionally stiffness.h5) to a ColumnProblem: the keys of the `[continuum]`
/// table, the drive pulse, probe planes and duration (see the key list in column_setup.cpp).
/// No deal.II types; used by apps/continuum_wave.cpp and its tests.
#include <array>
#include <string>
#include <vector>

#include "continuum/elastic_wave_solver.h"

namespace gw { class Scene; }

namespace gw::continuum {

/// A column run as the scene describes it.
struct ColumnRun {
  ColumnProblem problem;
  double duration = 0.0;              ///< simulated time [s] (`time.duration`)
  double probe_interval = 0.0;        ///< probe sampling interval [s]; 0 = every step
  double max_frequency = 0.0;         ///< the pulse's 1 % spectral extent [Hz]
  double nodes_per_wavelength = 0.0;  ///< p lambda_min / h for the slowest wave at max_frequency
  std::array<double, 3> speeds{};     ///< phase speeds along z, ascending (S, S, P) [m/s]
  std::string material_source;        ///< "scene" or "<file>:/stiffness/<tensor>"
  std::vector<std::string> warnings;  ///< e.g. a mesh too coarse for the pulse
};

/// Reads the run from `scene`; when `stiffness_file` is non-empty, C and rho come from
/// /stiffness/<tensor>/C_voigt and /stiffness attr rho_bulk of that file. Throws gw::InputError
/// (bad or missing keys, non-positive-definite C) and gw::IoError (unreadable file).
ColumnRun column_from_scene(Scene& scene, const std::string& stiffness_file, const std::string& tensor);

/// Reports unknown keys inside `[continuum]` only: the DEM's tables share the scene file.
void check_continuum_keys(Scene& scene);

}  // namespace gw::continuum
