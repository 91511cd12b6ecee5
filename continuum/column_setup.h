#pragma once
/// \file column_setup.h
/// Maps a scene file (and optionally stiffness.h5) to a ColumnProblem: the keys of the `[continuum]`
/// table, the drive pulse, probe planes and duration (see the key list in column_setup.cpp).
/// No deal.II types; used by apps/continuum_wave.cpp and its tests.
///
/// Periodic DEM columns (boundary.z = "periodic"): dem_run starts the wave by shifting (layer_shift,
/// amplitude A [m]) or kicking (layer_kick, A [m/s]) every particle of one layer l along e. Layer l
/// (centre (l + 1/2) h, h = (2a - delta)/sqrt(2), dem/regular_packing.cpp) owns the slab
/// [l h, (l + 1) h) of the periodic box, whose height is n_layers h; its mass is rho_bulk A_xy h. The
/// continuum equivalent is a box function of one layer thickness centred at the layer:
///   shift: u(x, 0) = A e on the slab, du/dt = 0;   kick: u = 0, du/dt(x, 0) = A e on the slab,
/// on a column periodic in z. Why: (i) it carries the same momentum int rho v dV = M_layer A (kick) and
/// the same first moment int rho u dV = M_layer A (shift) as the DEM perturbation, and the solver's
/// lumped projection keeps these integrals exactly; (ii) its spectrum A h sinc(kh/2) equals the discrete
/// layer field's spectrum A h up to O((kh)^2) in the long-wave range where the continuum is meant to
/// match the DEM (the chain's dispersion differs at kh ~ 1 anyway); (iii) each half of it travels
/// unchanged (d'Alembert), so the centroid of the pulse at z1 arrives at (z1 - z_l)/c, as in the DEM.
/// The layer height is taken as the box height over packing.n_layers (exact for dem_run's periodic box);
/// the mesh then has a whole number of elements per layer (rounded up from nodes_per_wavelength), so
/// the projected box stays symmetric about the layer centre: with a slab edge inside an element the
/// lumped projection shifts the pulse's centroid by a fraction of an element (measured: 1e-3 of a
/// 15-layer travel time).
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "continuum/elastic_wave_solver.h"

namespace gw { class Scene; }
namespace gw::h5 { class File; }

namespace gw::continuum {

/// Where the Kelvin–Voigt viscosity of a run comes from (continuum_wave --viscosity).
/// The stiffness file's dashpot viscosity is opt-in: the explicit damping term limits the step to
/// dt <= 1 / lambda_max(M^-1 D) (elastic_wave_solver.cpp), and lambda_max(M^-1 D) ~ (eta/C) lambda_max(M^-1 K)
/// grows with the mesh's highest mode, far above the lattice's: for seed_fig2_walls (eta/C = gamma_n/k_n =
/// 4e-7 s, omega_max of the mesh 2.4e7 rad/s) dt drops 35-fold below the elastic CFL step.
enum class ViscositySource {
  kAuto,           ///< the scene's [continuum.viscosity] if set, else none
  kFromStiffness,  ///< stiffness.h5 /viscosity/affine/eta_voigt: the DEM dashpots, affine estimate
  kScene,          ///< the scene's [continuum.viscosity] (an error when absent)
  kNone            ///< undamped
};

/// "auto", "from-stiffness", "scene" or "none"; throws gw::InputError naming --viscosity otherwise.
ViscositySource parse_viscosity_source(const std::string& name);

/// A column run as the scene describes it.
struct ColumnRun {
  ColumnProblem problem;
  double duration = 0.0;              ///< simulated time [s] (`time.duration`)
  double probe_interval = 0.0;        ///< probe sampling interval [s]; 0 = every step
  std::size_t snapshot_every = 0;     ///< steps between field files (continuum.snapshot_every; 0: none)
  double max_frequency = 0.0;         ///< the pulse's 1 % spectral extent [Hz]
  double nodes_per_wavelength = 0.0;  ///< p lambda_min / h for the slowest wave at max_frequency
  std::array<double, 3> speeds{};     ///< phase speeds along z, ascending (S, S, P) [m/s]
  double layer_height = 0.0;          ///< DEM layer height h of a periodic column [m] (0: wall-driven)
  double source = std::numeric_limits<double>::quiet_NaN();  ///< centre of the perturbed layer [m] (NaN: wall-driven)
  std::string material_source;        ///< "scene" or "<file>:/stiffness/<tensor>"
  std::string viscosity_source;       ///< "none", "scene" or "<file>:/viscosity/affine/eta_voigt (affine estimate)"
  std::string column_source;          ///< "scene:[continuum.box]", "<file>:/column" or "<file>:/box"
  std::vector<std::string> warnings;  ///< e.g. a mesh too coarse for the pulse
};

/// Reads the run from `scene`; when `stiffness_file` is non-empty, C and rho come from
/// /stiffness/<tensor>/C_voigt and /stiffness attr rho_bulk of that file, the column from its /column
/// (else /box) unless the scene sets [continuum.box], and the viscosity as `viscosity` says (a zero
/// dashpot tensor means undamped). Throws gw::InputError (bad or missing keys, missing or
/// non-positive-definite C, a viscosity that is not positive semidefinite or not available from the
/// chosen source, probe outside the column) and gw::IoError (unreadable file); a mesh below 5 nodes per
/// wavelength and an ignored [continuum.viscosity] are warnings in ColumnRun::warnings.
ColumnRun column_from_scene(Scene& scene, const std::string& stiffness_file, const std::string& tensor,
                            ViscositySource viscosity = ViscositySource::kAuto);
/// column_from_scene() with stiffness.h5 already open (e.g. an in-memory image); nullptr: no stiffness file.
ColumnRun column_from_scene(Scene& scene, const h5::File* stiffness, const std::string& tensor,
                            ViscositySource viscosity = ViscositySource::kAuto);

/// Reports unknown keys inside `[continuum]` only: the DEM's tables share the scene file.
void check_continuum_keys(Scene& scene);

}  // namespace gw::continuum
