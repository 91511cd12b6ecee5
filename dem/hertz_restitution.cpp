#include "dem/hertz_restitution.h"

#include <algorithm>
#include <cmath>

namespace gw::dem {
namespace {

/// X'' of the scaled collision.
double acceleration(double x, double v, double c, bool clip) {
  const double xp = std::max(x, 0.0);
  const double a = -xp * std::sqrt(xp) - c * std::sqrt(1.5) * std::sqrt(std::sqrt(xp)) * v;
  return clip ? std::min(a, 0.0) : a;
}

}  // namespace

double hertz_restitution(double c, bool clip) {
  constexpr double h = 1e-4, kEnd = 50.0;
  double x = 0.0, v = 1.0;
  for (double t = 0; t < kEnd; t += h) {
    const double k1x = v, k1v = acceleration(x, v, c, clip);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v, c, clip);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v, c, clip);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, v + h * k3v, c, clip);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    // The contact ends at X = 0 (the exit speed interpolated to the crossing), or with kClip once the
    // force has vanished on the way out (the speed is then constant).
    if (xn <= 0) return -(v + x / (x - xn) * (vn - v));
    if (clip && vn < 0 && acceleration(xn, vn, c, clip) == 0.0) return -vn;
    x = xn, v = vn;
  }
  return 0.0;
}

double hertz_damping(double restitution, bool clip) {
  if (restitution >= 1.0) return 0.0;
  double lo = 0.0, hi = 2.0;  // e(2) = 0: the contact does not end
  for (int it = 0; it < 48; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution(mid, clip) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace gw::dem
