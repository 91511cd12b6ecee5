#pragma once
/// \file neighbour_list.h
/// Cell list + Verlet half list with a skin (design.md §3). Pairs (i, j > i) are stored row by row
/// (CSR), each row sorted by j, with the periodic image shift of j fixed at build time, so the force
/// loop needs no minimum-image rounding. Per-pair history (the tangential spring) is stored parallel
/// to the pair arrays and carried over rebuilds by merging the sorted rows.
#include <cstdint>
#include <vector>

#include "common/vec3.h"
#include "dem/box.h"

namespace gw::dem {

/// A Verlet half list over a set of spheres.
class NeighbourList {
public:
  /// `skin` [m] is added to a_i + a_j for the list cutoff.
  explicit NeighbourList(double skin = 0) : skin_(skin) {}

  /// Builds the list for `x` (already wrapped into the box) and radii `a`. When `history` is given it
  /// holds one value per pair of the old list and is remapped in place to the new pairs (zero for new ones).
  void build(const std::vector<Vec3>& x, const std::vector<double>& a, const Box& box,
             std::vector<Vec3>* history = nullptr);

  /// A rebuild is due when some particle moved more than skin/2 − extra since the last build (`extra`
  /// [m], e.g. a wall's travel). The integrator tests that while it moves the particles: the positions
  /// at the last build (empty before the first) and the squared displacement beyond which a rebuild is
  /// due, (skin/2 − extra)², or a negative number when one is due anyway.
  const std::vector<Vec3>& reference() const { return reference_; }
  double rebuild_limit2(double extra = 0) const;

  std::size_t n_pairs() const { return j_.size(); }
  std::size_t n_builds() const { return n_builds_; }
  /// Unique over all lists of the process and all their builds (0 before the first): a cache of
  /// anything derived from the pairs is valid while this is unchanged.
  std::uint64_t build_serial() const { return build_serial_; }
  double skin() const { return skin_; }
  const std::vector<std::uint32_t>& row_start() const { return row_start_; }  ///< size N+1
  const std::vector<std::uint32_t>& partner() const { return j_; }           ///< j of each pair
  const std::vector<std::uint32_t>& first() const { return i_; }             ///< i of each pair
  const std::vector<std::uint8_t>& shift_code() const { return shift_; }      ///< image code of each pair
  /// The image shift (added to x_i − x_j) for a code.
  const Vec3& shift(std::uint8_t code) const { return shifts_[code]; }
  /// The code of the opposite shift, shift(opposite(c)) = −shift(c) (codes are (s_x + 1) + 3 (s_y + 1)
  /// + 9 (s_z + 1) with s ∈ {−1, 0, 1}, neighbour_list.cpp).
  static std::uint8_t opposite(std::uint8_t code) { return static_cast<std::uint8_t>(26 - code); }

private:
  double skin_;
  std::vector<std::uint32_t> row_start_, i_, j_;
  std::vector<std::uint8_t> shift_;
  std::vector<Vec3> reference_;  // positions at the last build
  Vec3 shifts_[27];
  std::size_t n_builds_ = 0;
  std::uint64_t build_serial_ = 0;
};

/// All pairs i < j with |x_i − x_j| < a_i + a_j + cutoff_extra (minimum image), by brute force (for tests).
std::vector<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const std::vector<Vec3>& x,
                                                                       const std::vector<double>& a,
                                                                       const Box& box, double cutoff_extra);

}  // namespace gw::dem
