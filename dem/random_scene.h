#pragma once
/// \file random_scene.h
/// Scene keys of `packing.type = "random"` and `packing.type = "file"` (docs/scene_keys.md): the only
/// place where those strings become a RadiusDistribution, PlacementSpec and PreparationSpec.
#include <cstdint>
#include <string>
#include <vector>

#include "common/scene.h"
#include "dem/packing_preparation.h"
#include "dem/random_packing.h"

namespace gw::dem {

/// A random packing read from a scene in two steps: the radii first (the contact law's reference mass
/// depends on them), then placement and preparation once the contact law is known.
class RandomPackingScene {
public:
  /// Reads [packing] n_particles, seed and [packing.radii] and samples the radii; refuses (naming
  /// packing.n_particles) spheres whose memory estimate exceeds `memory_bytes`, before allocating them.
  RandomPackingScene(Scene& sc, double density, double memory_bytes);
  /// Mass of the smallest sphere [kg] (the reference for t_c and the default dt).
  double reference_mass() const { return reference_mass_; }
  /// The sampled radii [m].
  const std::vector<double>& radii() const { return radii_; }
  /// Places, compresses and relaxes into `s` (whose params and density are set); saves it when
  /// packing.save is given; keeps the summary (summary()). Returns the target pressure P0 (0 for a φ target).
  /// With packing.reuse, a packing stored there from the same inputs (placement, preparation, material,
  /// skin, radii, seed and this build's version, compared as text) is read instead of prepared; else
  /// the packing is prepared, written there and read back, so that both cases start the run from the
  /// same stored numbers. A file there that is not a grainwave packing is a gw::InputError.
  /// A preparation that misses its criteria within max_steps is a gw::InputError naming the numbers.
  /// With `prepare` false (validation only) every key is read and checked, the spheres are placed (and
  /// the preparation's walls added) but neither compressed nor relaxed, and no file is read or written.
  double build(Scene& sc, System& s, bool prepare = true);
  /// preparation_summary() of the last build (empty before).
  const std::string& summary() const { return summary_; }

private:
  std::vector<double> radii_;
  std::uint64_t seed_ = 1;
  double reference_mass_ = 0;
  std::string summary_;
};

/// Reads `packing.file` (relative paths are relative to the scene file's directory) into `s`.
void load_packing_from_scene(Scene& sc, System& s);

/// One-line summary of a preparation (printed by build()).
std::string preparation_summary(const PreparationReport& r);

}  // namespace gw::dem
