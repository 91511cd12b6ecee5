#pragma once
/// \file random_packing.h
/// Random polydisperse packings, first stage: radii drawn from a distribution with a seeded,
/// bit-reproducible generator, and a loose placement without overlaps by random sequential addition
/// (RSA) on a cell list. Compression and relaxation follow in packing_preparation.h.
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "dem/system.h"

namespace gw::dem {

/// Reproducible random numbers. std::mt19937_64's output sequence is fixed by the C++ standard
/// ([rand.predef]: the 10000th value is 9981545732273789042), but the std distributions are
/// implementation-defined, so the mapping of its bits to numbers is our own.
class PackingRng {
public:
  explicit PackingRng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1): the top 53 bits times 2⁻⁵³ (every double of the form k 2⁻⁵³ equally likely).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal deviate by the Marsaglia polar method (Marsaglia & Bray 1964): u, v uniform in
  /// (−1, 1) with s = u² + v² in (0, 1) gives u sqrt(−2 ln s / s). Uses std::log (libm), so bit
  /// reproducibility holds for one C library; uniform radii and placement use only IEEE arithmetic.
  double normal();
  /// Uniform integer in [0, n), n > 0, by rejection of the biased top range (no modulo bias).
  std::uint64_t below(std::uint64_t n);

private:
  std::mt19937_64 engine_;
};

/// A radius distribution given in a scene (docs/scene_keys.md, [packing.radii]).
struct RadiusDistribution {
  enum class Kind { kUniform, kGaussian, kList };
  Kind kind = Kind::kUniform;
  double a_min = 0, a_max = 0;        ///< uniform: a in [a_min, a_max] [m]
  double mean = 0, width = 0;         ///< Gaussian: mean and standard deviation before truncation [m]
  double cutoff = 2.0;                ///< Gaussian: truncated to mean ± cutoff · width (resampled) [1]
  std::vector<double> values;         ///< list: radii [m]
  std::vector<double> fractions;      ///< list: number fractions (normalised to sum 1)
  std::string file, key = "packing.radii";  ///< where it came from, for error messages

  /// Throws gw::InputError naming file and key for an empty list, negative or zero radii, a negative
  /// width, fractions that do not match the values or are negative, or a truncation reaching a ≤ 0.
  void validate() const;
  /// Smallest and largest radius the distribution can produce [m].
  double smallest() const;
  double largest() const;
};

/// `n` radii from `d` (validated first). List: exactly round(f_k n) spheres of each radius (largest
/// remainder for the rest), so that fractions are met without sampling noise; the order is shuffled.
std::vector<double> sample_radii(const RadiusDistribution& d, std::size_t n, PackingRng& rng);

/// Geometry of the loose placement.
struct PlacementSpec {
  double volume_fraction = 0.3;            ///< φ0 = Σ (4/3)π a³ / V_box of the loose packing [1]
  Vec3 aspect{1, 1, 1};                    ///< box edge ratios L_x : L_y : L_z
  std::array<bool, 3> periodic{true, true, true};  ///< a non-periodic axis keeps spheres inside [lo + a, hi − a]
  std::size_t max_attempts = 5000;         ///< trial positions per sphere before giving up
  std::string file, key = "packing.volume_fraction0";  ///< for error messages
};

/// Places spheres of radii `radii` at random without overlaps (random sequential addition, largest
/// first, checked against a cell list of edge ≥ 2 a_max), in a box at the origin whose volume gives φ0.
/// Fills `s.box` and `s.particles` (at rest, density `density`). Throws gw::InputError naming file and key
/// when a sphere finds no free place in max_attempts trials: RSA saturates near φ ≈ 0.38 for equal
/// spheres (Torquato & Stillinger 2010, RMP 82:2633), a little higher for polydisperse ones.
void place_random(const std::vector<double>& radii, const PlacementSpec& spec, double density, PackingRng& rng,
                  System& s);

}  // namespace gw::dem
