#pragma once
/// \file box.h
/// The simulation box: an axis-aligned cuboid, periodic along any subset of x, y, z.
#include <array>
#include <cmath>

#include "common/vec3.h"

namespace gw::dem {

/// Axis-aligned box [lo, hi) with per-axis periodicity; minimum-image convention on periodic axes.
struct Box {
  Vec3 lo, hi;                               ///< corners [m]
  std::array<bool, 3> periodic{false, false, false};

  double length(int a) const { return hi[a] - lo[a]; }
  double volume() const { return length(0) * length(1) * length(2); }
  bool fully_periodic() const { return periodic[0] && periodic[1] && periodic[2]; }
  /// Minimum image of a separation vector on the periodic axes.
  Vec3 minimum_image(Vec3 d) const {
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) d[a] -= length(a) * std::nearbyint(d[a] / length(a));
    return d;
  }
  /// Wraps a position into [lo, hi) on the periodic axes.
  Vec3 wrap(Vec3 x) const {
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) x[a] -= length(a) * std::floor((x[a] - lo[a]) / length(a));
    return x;
  }
};

}  // namespace gw::dem
