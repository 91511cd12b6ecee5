#pragma once
/// \file energy_balance.h
/// The energy balance of a run's energy series: what the contact forces dissipated, measured in the
/// force pass (System::dissipation), against what the particles' energy and the walls' work say.
#include <vector>

#include "dem/run_driver.h"

namespace gw::dem {

/// R(t) = E(t) + D(t) − W(t) − E0 at each energy sample: E the kinetic, rotational and elastic
/// energies, D the dashpot and sliding work, W the walls' work on the particles, E0 = E(0). Zero for
/// the exact dynamics; velocity Verlet leaves a bounded O((ω dt)²) oscillation of the wave energy and
/// O(dt²) in the integrated dissipation (system.h, contact_law.h sliding_loss).
struct EnergyBalance {
  std::vector<double> residual;  ///< R at each energy sample [J]
  double input = 0;              ///< energy put in: E0 − E_static + max |W| [J], the scale of R
  double dissipated = 0;         ///< D at the last sample [J]
  double max_abs = 0;            ///< max |R| [J]
  double final = 0;              ///< R at the last sample [J]
  double drift = 0;              ///< least-squares slope of R(t) times the record's duration [J]
  /// max |R| / input (0 when nothing was put in).
  double relative() const { return input > 0 ? max_abs / input : 0.0; }
};

/// The balance of a run's energy series (empty when the run kept none); `e_static` the total energy
/// before the perturbation (RunResult::energy_static).
EnergyBalance energy_balance(const RunRecord& record, double e_static);

}  // namespace gw::dem
