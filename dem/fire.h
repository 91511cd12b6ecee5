#pragma once
/// \file fire.h
/// FIRE, the Fast Inertial Relaxation Engine (Bitzek, Bitzek, Gumbsch, Moseler & Koskinen 2006,
/// PRL 97:170201): molecular dynamics whose velocities are steered towards the force and reset whenever
/// the power turns negative, with an adaptive time step. Here the MD step is the DEM engine's velocity
/// Verlet (engine.h), so contact laws, tangential springs, walls and rotations are those of the run.
#include <cstdint>
#include <memory>
#include <vector>

#include "dem/engine.h"

namespace gw::dem {

/// The parameters of Bitzek et al. (2006), with their recommended values.
struct FireParams {
  int n_min = 5;            ///< N_min: steps with P > 0 before Δt may grow
  double f_inc = 1.1;       ///< Δt growth factor
  double f_dec = 0.5;       ///< Δt reduction factor after an uphill step
  double alpha_start = 0.1; ///< α after a restart
  double f_alpha = 0.99;    ///< α reduction factor
  double dt_max_factor = 10;  ///< Δt_max = factor × the MD step (Bitzek et al. recommend ≈ 10)
};

/// One FIRE relaxation running on a System. The engine's Δt is fixed at construction, so Δt moves on a
/// ladder of engines Δt_k = Δt_max f_inc^−k (all built at once, before any step, while the springs are
/// those of the System); a reduction by f_dec moves down round(ln f_dec / ln f_inc⁻¹) rungs (7 for the
/// defaults: 1.1⁻⁷ = 0.513 ≈ 0.5). The degrees of freedom are translations and, in frictional scenes,
/// rotations, made commensurate by the radius: the power P = Σ F·v + T·ω, and the mixing
/// v ← (1 − α) v + α |V| F̂ uses |V|² = Σ v² + (a ω)² and |F|² = Σ F² + (T/a)² (Bitzek 2006, Eq. and
/// steps F1–F4), so that a ω and T/a mix like v and F.
class FireMinimiser {
public:
  /// `dt_md` [s] is the initial step (the MD step); Δt never exceeds dt_max_factor × dt_md.
  FireMinimiser(System& s, double dt_md, const FireParams& p = {});
  /// One MD step followed by the FIRE velocity update (F1–F4).
  void step();
  /// Zeroes all velocities and restarts α and Δt (after an external change such as a box rescale).
  void restart();
  double dt() const { return engines_[rung_]->dt(); }
  std::int64_t n_restarts() const { return n_restarts_; }

private:
  System* s_;
  FireParams p_;
  std::vector<std::unique_ptr<Engine>> engines_;  // the Δt ladder, rung 0 = Δt_max
  std::size_t rung_ = 0, rung_md_ = 0, rungs_down_ = 7;
  double alpha_;
  int n_positive_ = 0;
  std::int64_t n_restarts_ = 0;
};

}  // namespace gw::dem
