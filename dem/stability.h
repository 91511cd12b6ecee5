#pragma once
/// \file stability.h
/// The highest eigenfrequencies of the linearised contact network (translations, rotations, both) and
/// the stability limit of the integrator that follows from them (design.md §3: for k_t/k_n large
/// enough the rotational branch, not the translational one, is the fastest).
#include <vector>

#include "dem/system.h"

namespace gw::dem {

/// Highest angular eigenfrequencies [rad/s] and the resulting stable time step [s].
struct StabilityReport {
  double omega_translation = 0;  ///< translational block only
  double omega_rotation = 0;     ///< rotational block only (0 without tangential springs)
  double omega_max = 0;          ///< all degrees of freedom coupled
  double dt_critical = 0;        ///< stability limit of the integrator for the top mode, dashpots included [s]
  double dt_critical_undamped = 0;  ///< 2 / ω_max, the limit without dashpots [s]
  double zeta_max = 0;           ///< damping ratio of the top mode, ω_max max(γ_n/k_n, γ_t/k_t) / 2
  int n_iterations = 0;          ///< Lanczos iterations used on the network
};

/// Estimates the spectrum's top of M⁻¹K for the current contact network of `s` (springs k_n n⊗n and,
/// when frictional, k_t (I − n⊗n) acting at the contact points, so rotations couple through the arms;
/// pre-stress terms of order f/|l| ≪ k are neglected). Lanczos with `max_iterations` steps gives the top
/// Ritz value (a lower bound converging quickly to λ_max); the result is the larger of it and the exact
/// value for an isolated touching pair of the smallest particles and for such a particle on a wall, so a
/// loose system that is about to collide is covered too.
/// The dashpots shift the limit: for the top mode (the dashpot matrix is γ/k times the spring matrix, so a
/// mode of frequency ω is damped at the rate c = ω² γ/k) the limit is that of the engine's scheme on
/// x'' = −ω² x − c x', computed by damped_verlet_limit().
StabilityReport estimate_stability(const System& s, int max_iterations = 300);

/// y = K x for the linearised contact network of `s` (the operator estimate_stability() takes the
/// spectrum of, without the mass scaling): x holds (u, θ) per particle (6 values), y the restoring
/// forces and torques with their sign reversed, −dF/dq x, pre-stress terms left out as above.
std::vector<double> network_stiffness_product(const System& s, const std::vector<double>& x);

/// Largest dt for which the engine's velocity Verlet with predicted dashpot velocity is stable on the
/// damped oscillator x'' = −ω² x − c x' (spectral radius of the one-step map ≤ 1), by bisection [s].
double damped_verlet_limit(double omega, double c);

}  // namespace gw::dem
