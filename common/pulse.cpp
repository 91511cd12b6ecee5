/// \file pulse.cpp
/// The prescribed pulse shapes g(t) of pulse.h, their derivatives and their spectral extent.
#include "common/pulse.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include "common/scene.h"

namespace gw {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Ricker centre in units of T: s = tau - 1.5 T, so g(0)/A = (1 - 2 pi^2 1.5^2) exp(-pi^2 1.5^2) ~ -9.9e-9.
constexpr double kRickerCentre = 1.5;
/// The spectral level that defines max_frequency(), relative to the spectrum's peak.
constexpr double kSpectrumLevel = 0.01;

/// The Hann window's transform over [0, T] in units of A T / 2, as a function of x = f T (up to a
/// phase): sinc(x) / (1 - x^2), sinc(x) = sin(pi x) / (pi x); 1 at x = 0, 1/2 at x = +-1.
double hann_transform(double x) {
  if (std::abs(x) < 1e-12) return 1.0;
  const double den = 1.0 - x * x;
  if (std::abs(den) < 1e-9) return 0.5;
  return std::sin(kPi * x) / (kPi * x) / den;
}

/// Normalized amplitude spectrum |G(f)| / max_f |G| of each shape as a function of x = f T
/// (closed forms of the Fourier transform G(f) = int g(t) exp(-2 pi i f t) dt); n: a tone burst's cycles.
double normalized_spectrum(Pulse::Shape shape, double x, int n = 0) {
  switch (shape) {
    case Pulse::Shape::kStep:  // spectrum of dg/dt = (A pi / 2T) sin(pi tau / T): a half-sine, see below
    case Pulse::Shape::kHalfSine: {
      // |G| = (2 A T / pi) |cos(pi x)| / |1 - 4 x^2|, peak 2AT/pi at x = 0; limit pi/4 at x = 1/2.
      const double den = 1.0 - 4.0 * x * x;
      return std::abs(den) < 1e-9 ? kPi / 4.0 : std::abs(std::cos(kPi * x) / den);
    }
    case Pulse::Shape::kRaisedCosine:
      // Hann-window transform: |G| = (A T / 2) |sinc(x)| / |1 - x^2|; peak A T / 2 at x = 0.
      return std::abs(hann_transform(x));
    case Pulse::Shape::kToneBurst: {
      // sin(2 pi n tau / T) = (e^{i 2 pi n tau/T} - e^{-i 2 pi n tau/T}) / 2i shifts the Hann transform
      // to x = +-n: |G| = (A T / 4) |W(x - n) e^{i pi n} - W(x + n) e^{-i pi n}| with the common phase
      // e^{-i pi x} of both terms dropped, and e^{+-i pi n} = (-1)^n equal for whole n, so
      // |G| = (A T / 4) |W(x - n) - W(x + n)|; normalized by its value at x = n, 1 - W(2n) (W(2n) = 0
      // for whole n >= 1, the zeros of sinc), the peak (to O(1/n^3)) of the main lobe.
      return std::abs(hann_transform(x - n) - hann_transform(x + n));
    }
    case Pulse::Shape::kRicker:
      // |G| = A (2/sqrt(pi)) f^2 / f_p^3 exp(-f^2/f_p^2) (e.g. Wang 2015, Geophysics 80(2) A31), f_p = 1/T;
      // peak at f = f_p, so |G|/peak = x^2 exp(1 - x^2).
      return x * x * std::exp(1.0 - x * x);
  }
  return 0.0;
}

/// The largest x = f T at which normalized_spectrum reaches kSpectrumLevel: scan x in [0, n + 50] with
/// step 1e-3 (every envelope is below 1e-3 well before 50 past its peak: half-sine 1/(4x^2-1), raised
/// cosine and tone burst 1/(pi x (x^2-1)) about their centre, Ricker Gaussian), then bisect the last
/// crossing to 1e-12.
double spectral_extent(Pulse::Shape shape, int n = 0) {
  const double step = 1e-3, x_max = 50.0 + n;
  double last = 0.0;
  for (double x = 0.0; x <= x_max; x += step)
    if (normalized_spectrum(shape, x, n) >= kSpectrumLevel) last = x;
  double lo = last, hi = last + step;
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (normalized_spectrum(shape, mid, n) >= kSpectrumLevel ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

Pulse::Pulse(Shape shape, double amplitude, double duration, double start, int cycles)
    : shape_(shape), amplitude_(amplitude), duration_(duration), start_(start),
      cycles_(shape == Shape::kToneBurst ? cycles : 0) {
  if (shape == Shape::kToneBurst && cycles < 1)
    throw std::invalid_argument("Pulse: a tone burst needs at least one cycle");
  if (!(duration > 0.0) || !std::isfinite(duration))
    throw std::invalid_argument("Pulse: duration must be positive and finite");
  if (!std::isfinite(amplitude) || !std::isfinite(start))
    throw std::invalid_argument("Pulse: amplitude and start must be finite");
}

const std::vector<std::string>& Pulse::shape_names() {
  static const std::vector<std::string> names{"step", "half_sine", "raised_cosine", "ricker", "tone_burst"};
  return names;
}

Pulse Pulse::from_scene(Scene& scene, const std::string& prefix, const std::string& amplitude_unit) {
  const std::string p = prefix.empty() ? "" : prefix + ".";
  const auto& names = shape_names();
  if (!scene.has(p + "shape")) {
    scene.declare(p + "shape");
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
    scene.fail(p + "shape", "required key is missing (one of " + list + ")");
  }
  const std::string name = scene.get_string(p + "shape", "", names);
  Shape shape = Shape::kStep;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) shape = static_cast<Shape>(i);
  const double amplitude = scene.require_double(p + "amplitude", Range::positive(), amplitude_unit);
  const double duration = scene.require_double(p + "duration", Range::positive(), "s");
  const double start = scene.get_double(p + "start", 0.0, Range::non_negative(), "s");
  if (!std::isfinite(amplitude)) scene.fail(p + "amplitude", "must be finite");
  if (!std::isfinite(duration)) scene.fail(p + "duration", "must be finite");
  if (!std::isfinite(start)) scene.fail(p + "start", "must be finite");
  const int cycles = shape == Shape::kToneBurst ? static_cast<int>(scene.get_int(p + "cycles", 5, 1, 1000)) : 0;
  return Pulse(shape, amplitude, duration, start, cycles);
}

double Pulse::value(double t) const {
  const double tau = t - start_, T = duration_, A = amplitude_;
  if (shape_ == Shape::kStep) {
    if (tau <= 0.0) return 0.0;
    if (tau >= T) return A;
    return 0.5 * A * (1.0 - std::cos(kPi * tau / T));  // raised-cosine ramp, C1 at both ends
  }
  if (tau <= 0.0 || tau >= (end_time() - start_)) return 0.0;
  switch (shape_) {
    case Shape::kHalfSine: return A * std::sin(kPi * tau / T);
    case Shape::kRaisedCosine: return 0.5 * A * (1.0 - std::cos(2.0 * kPi * tau / T));
    case Shape::kRicker: {
      const double u = kPi * (tau - kRickerCentre * T) / T;  // pi f s with f = 1/T
      return A * (1.0 - 2.0 * u * u) * std::exp(-u * u);
    }
    case Shape::kToneBurst:
      return 0.5 * A * (1.0 - std::cos(2.0 * kPi * tau / T)) * std::sin(2.0 * kPi * cycles_ * tau / T);
    case Shape::kStep: break;
  }
  return 0.0;
}

double Pulse::derivative(double t) const {
  const double tau = t - start_, T = duration_, A = amplitude_;
  if (tau <= 0.0 || tau >= (end_time() - start_)) return 0.0;
  switch (shape_) {
    case Shape::kStep: return 0.5 * A * (kPi / T) * std::sin(kPi * tau / T);
    case Shape::kHalfSine: return A * (kPi / T) * std::cos(kPi * tau / T);
    case Shape::kRaisedCosine: return A * (kPi / T) * std::sin(2.0 * kPi * tau / T);
    case Shape::kRicker: {
      // d/dt [(1 - 2u^2) e^{-u^2}] = (pi/T) (4u^3 - 6u) e^{-u^2}, u = pi (tau - 1.5 T) / T.
      const double u = kPi * (tau - kRickerCentre * T) / T;
      return A * (kPi / T) * (4.0 * u * u * u - 6.0 * u) * std::exp(-u * u);
    }
    case Shape::kToneBurst: {
      // (h s)' = h' s + h s' with h = (1 - cos(2 pi tau/T))/2, s = sin(2 pi n tau/T).
      const double a = 2.0 * kPi * tau / T, b = cycles_ * a;
      return A * (kPi / T) * (std::sin(a) * std::sin(b) + cycles_ * (1.0 - std::cos(a)) * std::cos(b));
    }
  }
  return 0.0;
}

double Pulse::max_frequency() const {
  // Dimensionless extents f T, one per shape, computed once (thread-safe static initialization).
  static const std::array<double, 4> extent{spectral_extent(Shape::kStep), spectral_extent(Shape::kHalfSine),
                                            spectral_extent(Shape::kRaisedCosine),
                                            spectral_extent(Shape::kRicker)};
  if (shape_ == Shape::kToneBurst) return spectral_extent(shape_, cycles_) / duration_;  // depends on n
  return extent[static_cast<std::size_t>(shape_)] / duration_;
}

double Pulse::end_time() const {
  return start_ + (shape_ == Shape::kRicker ? 2.0 * kRickerCentre : 1.0) * duration_;
}

}  // namespace gw
