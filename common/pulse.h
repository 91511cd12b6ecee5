#pragma once
/// \file pulse.h
/// Prescribed pulse shapes g(t) shared by the DEM (wall agitation, layer shift/kick) and the continuum
/// solver (the same wall motion), so that both are driven by exactly the same function.
#include <string>
#include <vector>

namespace gw {
class Scene;

/// A scalar pulse g(t) of amplitude `amplitude` (unit set by its use: m for a displacement,
/// m/s for a velocity, rad for a rotation) starting at `start` and lasting `duration`.
///   step          : smooth raised-cosine ramp 0 -> A over the rise time `duration`, then A (held)
///   half_sine     : A sin(pi tau / T) for 0 <= tau <= T, 0 otherwise
///   raised_cosine : (A/2)(1 - cos(2 pi tau / T)) for 0 <= tau <= T, 0 otherwise
///   ricker        : A (1 - 2 pi^2 f^2 s^2) exp(-pi^2 f^2 s^2), f = 1/T... see pulse.cpp for the exact
///                   centring (s = tau - T, so the wavelet is negligible at tau = 0)
/// with tau = t - start and T = duration.
class Pulse {
public:
  enum class Shape { kStep, kHalfSine, kRaisedCosine, kRicker };

  Pulse(Shape shape, double amplitude, double duration, double start = 0.0);

  /// Reads `<prefix>.shape`, `<prefix>.amplitude` (in `amplitude_unit`), `<prefix>.duration` [s] and
  /// `<prefix>.start` [s] from the scene, with range checks.
  static Pulse from_scene(Scene& scene, const std::string& prefix, const std::string& amplitude_unit);
  /// The shape names accepted in scene files, in the order of Shape.
  static const std::vector<std::string>& shape_names();

  double value(double t) const;       ///< g(t)
  double derivative(double t) const;  ///< dg/dt(t)
  /// A frequency above which the pulse's amplitude spectrum stays below 1 % of its peak [Hz]
  /// (used to check that a mesh or a lattice resolves the pulse).
  double max_frequency() const;
  /// The time after which g is constant (start + duration, or later for the Ricker wavelet) [s].
  double end_time() const;

  Shape shape() const { return shape_; }
  double amplitude() const { return amplitude_; }
  double duration() const { return duration_; }
  double start() const { return start_; }

private:
  Shape shape_;
  double amplitude_, duration_, start_;
};

}  // namespace gw
