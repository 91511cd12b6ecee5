#pragma once
/// \file pulse.h
/// Prescribed pulse shapes g(t) shared by the DEM (wall agitation, layer shift/kick) and the continuum
/// solver (the same wall motion), so that both are driven by exactly the same function.
#include <string>
#include <vector>

namespace gw {
class Scene;

/// A scalar pulse g(t) of amplitude `amplitude` (unit set by its use: m for a displacement,
/// m/s for a velocity, rad for a rotation) starting at `start` and lasting `duration`,
/// with tau = t - start and T = duration; g = 0 for tau <= 0.
///   step          : (A/2)(1 - cos(pi tau / T)) for 0 <= tau <= T, then A (held); C1 at both ends
///   half_sine     : A sin(pi tau / T) for 0 <= tau <= T, 0 otherwise (dg/dt jumps at the ends)
///   raised_cosine : (A/2)(1 - cos(2 pi tau / T)) for 0 <= tau <= T, 0 otherwise; C1
///   ricker        : A (1 - 2 pi^2 f^2 s^2) exp(-pi^2 f^2 s^2) with peak frequency f = 1/T and
///                   s = tau - 1.5 T, truncated to 0 <= tau <= 3 T. |g|/A <= 1e-8 at the truncation
///                   points (jump of ~1e-8 A), so the wavelet starts negligibly small; it has zero mean,
///                   its main lobe (between the zeros s = +-T/(pi sqrt 2)) is 0.45 T wide.
///   tone_burst    : A (1/2)(1 - cos(2 pi tau / T)) sin(2 pi n tau / T) for 0 <= tau <= T, 0 otherwise:
///                   n whole cycles of the carrier f0 = n / T under a Hann envelope (the ultrasonic
///                   tone burst); g, dg/dt and d2g/dt2 vanish at both ends (C2). Its spectrum is the
///                   Hann window's, centred on +-f0: the main lobe spans f0 +- 2/T = f0 (1 +- 2/n).
class Pulse {
public:
  enum class Shape { kStep, kHalfSine, kRaisedCosine, kRicker, kToneBurst };

  /// Throws std::invalid_argument unless duration > 0, all arguments are finite and, for a tone burst,
  /// cycles is a whole number >= 1 (ignored by the other shapes).
  Pulse(Shape shape, double amplitude, double duration, double start = 0.0, int cycles = 0);

  /// Reads `<prefix>.shape` (required, one of shape_names()), `<prefix>.amplitude` (required, > 0, in
  /// `amplitude_unit`; the direction belongs to the perturbation), `<prefix>.duration` [s] (required, > 0)
  /// and `<prefix>.start` [s] (default 0, >= 0); a tone burst also `<prefix>.cycles` (default 5, 1..1000). Errors are gw::InputError naming the key; an unknown
  /// shape lists the allowed names.
  static Pulse from_scene(Scene& scene, const std::string& prefix, const std::string& amplitude_unit);
  /// The shape names accepted in scene files, in the order of Shape.
  static const std::vector<std::string>& shape_names();

  double value(double t) const;       ///< g(t)
  double derivative(double t) const;  ///< dg/dt(t)
  /// A frequency above which the pulse's amplitude spectrum stays below 1 % of its peak [Hz]
  /// (used to check that a mesh or a lattice resolves the pulse). It is c/T with a per-shape constant c
  /// found once, numerically, from the closed-form spectrum: the last crossing of the 1 % level.
  /// half_sine c = 5.020, raised_cosine c = 2.796, ricker c = 2.764 (f_p = 1/T). The step's spectrum
  /// diverges at f -> 0, so for it the criterion is applied to dg/dt (a half-sine of length T): c = 5.020.
  /// A tone burst's c depends on n (c = n + 2.796 - O(1/n), the raised cosine's lobes shifted to f0).
  double max_frequency() const;
  /// The time after which g is constant: start + duration, or start + 3 duration for the Ricker [s].
  double end_time() const;

  Shape shape() const { return shape_; }            ///< the shape
  double amplitude() const { return amplitude_; }  ///< A (unit set by the use)
  double duration() const { return duration_; }    ///< T [s]
  double start() const { return start_; }          ///< start time [s]
  int cycles() const { return cycles_; }           ///< n of a tone burst (0 for the other shapes)
  /// The carrier frequency n / T of a tone burst [Hz]; 0 for the other shapes.
  double carrier_frequency() const { return shape_ == Shape::kToneBurst ? cycles_ / duration_ : 0.0; }

private:
  Shape shape_;
  double amplitude_, duration_, start_;
  int cycles_;
};

}  // namespace gw
