#pragma once
/// \file perturbation.h
/// Layer perturbations of a periodic column (seed §3, Fig. 4 and abstract): at t = 0 one layer of particles
/// is displaced (P: along the propagation axis z, S: along x or y), given a velocity, or spun about an
/// axis (rotational mode). Wall agitation is a moving wall instead (walls.<name>.motion).
/// With half_width W > 0 the layers l0 − W .. l0 + W are perturbed with a Hann profile (band-limited
/// pulse): layer l0 + j gets A cos²(π j / (2W + 2)), so the spectrum is confined to wavelengths ≳ (W+1) h
/// and the lattice's dispersion acts little on it (docs/seed_experiments.md).
#include <string>

#include "dem/diagnostics.h"
#include "dem/system.h"

namespace gw::dem {

/// One instantaneous perturbation of a layer.
struct LayerPerturbation {
  enum class Kind { kNone, kShift, kKick, kSpin };
  Kind kind = Kind::kNone;
  int layer = 0;          ///< slab index of the perturbed layer
  int direction = 2;      ///< axis of the displacement / velocity / spin (0, 1, 2 = x, y, z)
  double amplitude = 0;   ///< m (shift), m/s (kick), rad/s (spin)
  int half_width = 0;     ///< W [layers]: 0 = the single layer, else the Hann profile over 2W + 1 layers
  /// Profile factor of slab `slab` of `n_slabs` (periodic distance to `layer`): cos²(π j / (2W + 2)) for
  /// |j| ≤ W, else 0.
  double weight(int slab, int n_slabs) const;
};

/// Largest relative overlap change max_c |Δδ_c| / δ_c that the perturbation imposes on the contacts of the
/// layers at t = 0 (shift: Δδ = A |w_i − w_j| |e·n| with the profile weights w; kick: the displacement scale A / ω_c with ω_c = sqrt(k_n / m_ij),
/// the amplitude of a kicked contact oscillator; spin: 0, a spin only stretches tangential springs).
/// Above 1 some contact would open: the response is not linear.
double opening_ratio(const System& s, const Slabs& slabs, const LayerPerturbation& p);

/// Applies the perturbation (times the profile weight) to the particles whose centres lie in the perturbed
/// slabs and that touch a neighbour or a wall. A free particle (a rattler of a random packing with no
/// contact) is left at rest: kicked, it would fly through its cage at the kick velocity, and that drift —
/// a zero-frequency, growing displacement of its slab — is no part of the network's wave (it spoiled the
/// mode fits of a random column). A kick of a column without walls is followed by the uniform
/// counter-velocity −(Σ m Δv)/(Σ m) of all touching particles: the column's centre of mass stays at rest
/// and the wave is the same (a continuum_wave column subtracts the same mean). Returns the number of
/// particles perturbed.
std::size_t apply_perturbation(System& s, const Slabs& slabs, const LayerPerturbation& p);

}  // namespace gw::dem
