#pragma once
/// \file stability.h
/// The highest eigenfrequencies of the linearised contact network (translations, rotations, both) and
/// the stability limit of the integrator that follows from them (design.md §3: for k_t/k_n large
/// enough the rotational branch, not the translational one, is the fastest).
#include "dem/system.h"

namespace gw::dem {

/// Highest angular eigenfrequencies [rad/s] and the resulting stable time step [s].
struct StabilityReport {
  double omega_translation = 0;  ///< translational block only
  double omega_rotation = 0;     ///< rotational block only (0 without tangential springs)
  double omega_max = 0;          ///< all degrees of freedom coupled
  double dt_critical = 0;        ///< 2 / ω_max: velocity Verlet is unstable above it
  int n_iterations = 0;          ///< Lanczos iterations used on the network
};

/// Estimates the spectrum's top of M⁻¹K for the current contact network of `s` (springs k_n n⊗n and,
/// when frictional, k_t (I − n⊗n) acting at the contact points, so rotations couple through the arms;
/// pre-stress terms of order f/|l| ≪ k are neglected). Lanczos with `max_iterations` steps gives the top
/// Ritz value (a lower bound converging quickly to λ_max); the result is the larger of it and the exact
/// value for an isolated touching pair of the smallest particles and for such a particle on a wall, so a
/// loose system that is about to collide is covered too.
StabilityReport estimate_stability(const System& s, int max_iterations = 300);

}  // namespace gw::dem
