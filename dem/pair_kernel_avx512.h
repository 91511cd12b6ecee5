#pragma once
/// \file pair_kernel_avx512.h
/// The pair kernel of the seed's contact models, frictional without a tangential dashpot (μ > 0,
/// k_t > 0, γ_t = 0) and frictionless (normal forces only), written in AVX-512 intrinsics, for builds whose target has AVX-512F (GW_NATIVE on such a
/// CPU). Same laws and results as the batched kernel of contact_forces.cpp to round-off; only the data
/// movement differs (see pair_kernel_avx512.cpp). Other builds compile it out and kHaveAvx512PairKernel
/// is false; contact_forces.cpp's pair_forces is the one place that picks it.
#include "dem/contact_sample.h"
#include "dem/system.h"

namespace gw::dem {

#if defined(__AVX512F__)
inline constexpr bool kHaveAvx512PairKernel = true;
#else
inline constexpr bool kHaveAvx512PairKernel = false;
#endif

/// Sets the particles' forces and torques to their pair sums (kFriction: μ > 0, γ_t = 0; else forces
/// only) and counts into `c`;
/// with kWriteHistory = false the springs are left untouched. Returns false, and does nothing, when
/// fewer than half of the pairs lie in translation runs (pair_runs.h), where the batched kernel of
/// contact_forces.cpp is as fast or faster (docs/benchmarks.md). The springs of the runs stay in
/// run order in s.pair_spring between calls (pair_springs.h). Requires the rotational arrays and one
/// spring per pair. Defined only when kHaveAvx512PairKernel.
/// With half_kick > 0 the pass that writes the sums into the particles also applies the half kick
/// v += half_kick F/m, ω += half_kick T/I (contact_forces.h).
/// kFriction = false: the frictionless scene (normal forces only, no springs or torques).
/// kSample: what the pass also accumulates into `smp` (contact_sample.h, as pair_forces).
template <bool kFriction, bool kWriteHistory, int kSample = kSampleNone>
bool pair_forces_avx512(System& s, double dt, StepCounters& c, double half_kick = 0, ContactSample* smp = nullptr);

}  // namespace gw::dem
