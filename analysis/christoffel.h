#pragma once
/// \file christoffel.h
/// Plane-wave phase speeds and polarizations from a stiffness tensor (Christoffel equation):
///   Γ_ik = C_ijkl n_j n_l,   Γ p = ρ v² p                       (e.g. Auld 1973; Carcione 2007, §1.2)
/// for a unit propagation direction n and the bulk density ρ = Σ m / V.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "analysis/tensor4.h"

namespace gw::analysis {

/// One plane wave.
struct Wave {
  double speed = 0;                ///< phase speed v = √(λ_Γ/ρ) [m/s] (0 for a non-positive eigenvalue)
  Eigen::Vector3d polarization;    ///< unit polarization p (sign arbitrary) [1]
  double longitudinality = 0;      ///< |p·n|: 1 for a pure P wave, 0 for a pure S wave [1]
};

/// The three waves for one direction, fastest first (P, S1, S2 by speed; for a quasi-P wave
/// longitudinality tells how pure it is).
struct ChristoffelWaves {
  Eigen::Vector3d direction;  ///< unit propagation direction [1]
  std::array<Wave, 3> waves;  ///< sorted by speed, descending
};

/// Solves the Christoffel equation for `direction` (normalized here). Throws gw::InputError for a
/// zero direction or a non-positive density.
ChristoffelWaves christoffel(const Tensor4& c, double rho_bulk, const Eigen::Vector3d& direction);

/// Directions on the quarter sphere used for the speed table: polar angle θ from z in n_theta steps
/// over [0, π/2] and azimuth φ in n_phi steps over [0, π/2] (θ = 0 once).
std::vector<Eigen::Vector3d> quarter_sphere_directions(int n_theta, int n_phi);

/// christoffel() for every direction.
std::vector<ChristoffelWaves> christoffel_table(const Tensor4& c, double rho_bulk,
                                                const std::vector<Eigen::Vector3d>& directions);

}  // namespace gw::analysis
