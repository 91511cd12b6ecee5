#pragma once
/// \file contact_forces.h
/// The contact loops that the engine calls once per step: particle pairs (batched, vectorised) and
/// particle–walls. Both evaluate the pure laws of contact_law.h; kWriteHistory = false leaves every
/// spring untouched (read-only evaluation for diagnostics).
#include "dem/system.h"

namespace gw::dem {

/// Sets the particles' forces (and torques when kFriction) to the sums of their pair forces; counts
/// into `c`.
template <bool kFriction, bool kWriteHistory>
void pair_forces(System& s, double dt, StepCounters& c);

/// Adds particle–wall forces (and torques) and sets each wall's axial force.
template <bool kFriction, bool kWriteHistory>
void wall_forces(System& s, double dt, StepCounters& c);

}  // namespace gw::dem
