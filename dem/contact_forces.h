#pragma once
/// \file contact_forces.h
/// The contact loops that the engine calls once per step: particle pairs (batched, vectorised) and
/// particle–walls. Both evaluate the pure laws of contact_law.h; kWriteHistory = false leaves every
/// spring untouched (read-only evaluation for diagnostics).
#include "dem/contact_sample.h"
#include "dem/system.h"

namespace gw::dem {

/// Sets the particles' forces (and torques when kFriction) to the sums of their pair forces; counts
/// into `c`. With half_kick > 0 it may also apply the closing half kick v += half_kick F/m, ω +=
/// half_kick T/I while the sums are at hand (only when no other force is added afterwards, i.e. no
/// walls); returns whether it did, otherwise the caller kicks. With kSample > kSampleNone it adds the
/// pass's energies (and, at kSampleStress, each particle's contact stress sum) into `smp`, which the
/// caller has reset (contact_sample.h).
template <bool kFriction, bool kWriteHistory, int kSample = kSampleNone>
bool pair_forces(System& s, double dt, StepCounters& c, double half_kick = 0, ContactSample* smp = nullptr);

/// Adds particle–wall forces (and torques) and sets each wall's axial force; samples like pair_forces.
template <bool kFriction, bool kWriteHistory, int kSample = kSampleNone>
void wall_forces(System& s, double dt, StepCounters& c, ContactSample* smp = nullptr);

}  // namespace gw::dem
