// Unit tests of the prescribed pulse shapes: values at known points, derivative against finite
// differences, continuity at start and end, the spectral extent max_frequency(), scene errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <string>

#include "common/errors.h"
#include "common/pulse.h"
#include "common/scene.h"

using gw::Pulse;
using Shape = Pulse::Shape;

namespace {
constexpr double kPi = 3.14159265358979323846;
const Shape kShapes[] = {Shape::kStep, Shape::kHalfSine, Shape::kRaisedCosine, Shape::kRicker, Shape::kToneBurst};
constexpr int kCycles = 5;  ///< the tone burst's n in the loops over kShapes (ignored by the other shapes)

/// |G(f)| of g (or of dg/dt when `use_derivative`) by the trapezoid rule on [start, end_time].
double spectrum(const Pulse& p, double f, bool use_derivative) {
  const int n = 4000;
  const double a = p.start(), h = (p.end_time() - a) / n;
  std::complex<double> sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = a + i * h;
    const double g = use_derivative ? p.derivative(t) : p.value(t);
    sum += (i == 0 || i == n ? 0.5 : 1.0) * g * std::polar(1.0, -2.0 * kPi * f * t);
  }
  return std::abs(sum) * h;
}
}  // namespace

TEST_CASE("pulse values at known points", "[pulse]") {
  const double A = 2e-6, T = 1e-4, t0 = 3e-5;
  // Exact closed-form values; 1e-12 relative allows only rounding in sin/cos/exp.
  const double tol = 1e-12 * A;
  Pulse step(Shape::kStep, A, T, t0), half(Shape::kHalfSine, A, T, t0);
  Pulse rc(Shape::kRaisedCosine, A, T, t0), ricker(Shape::kRicker, A, T, t0);
  CHECK(step.value(t0 - 1e-9) == 0.0);
  CHECK(std::abs(step.value(t0 + 0.5 * T) - 0.5 * A) < tol);
  CHECK(std::abs(step.value(t0 + 5 * T) - A) < tol);
  CHECK(std::abs(half.value(t0 + 0.5 * T) - A) < tol);
  CHECK(std::abs(half.value(t0 + T / 6.0) - 0.5 * A) < tol);  // sin(pi/6) = 1/2
  CHECK(half.value(t0 + 1.5 * T) == 0.0);
  CHECK(std::abs(rc.value(t0 + 0.5 * T) - A) < tol);
  CHECK(std::abs(rc.value(t0 + 0.25 * T) - 0.5 * A) < tol);
  CHECK(std::abs(ricker.value(t0 + 1.5 * T) - A) < tol);  // the documented centre s = tau - 1.5 T
  // Zeros of the Ricker main lobe at s = +-T / (pi sqrt 2).
  CHECK(std::abs(ricker.value(t0 + 1.5 * T + T / (kPi * std::sqrt(2.0)))) < tol);
  // Negligible start: |g(0+)| / A = 43.4 exp(-22.2) = 9.9e-9 (documented bound 1e-8).
  CHECK(std::abs(ricker.value(t0 + 1e-15)) < 1e-8 * A);
  CHECK(std::abs(ricker.value(t0 + 1e-15)) > 1e-9 * A);  // and the formula is the documented one
  CHECK(ricker.end_time() == Approx(t0 + 3 * T).epsilon(1e-14));
  CHECK(half.end_time() == Approx(t0 + T).epsilon(1e-14));
}

TEST_CASE("pulse derivative matches central finite differences", "[pulse]") {
  const double A = 1.5, T = 2e-3;
  for (Shape s : kShapes) {
    Pulse p(s, A, T, 1e-3, kCycles);
    // Central difference error h^2 |g'''| / 6 <= (1e-5)^2 (3 pi)^3 A / T / 6 ~ 5e-10 A/T for these shapes
    // (the tone burst's |g'''| <= (2 pi (n + 1))^3 A / T^3 with n = 5 gives 9e-7 A/T: 2e-6 for it);
    // rounding adds ~1e-16 A / (1e-5 T); tolerance 1e-7 A/T is safe but catches any wrong factor.
    const double h = 1e-5 * T;
    for (int i = 1; i < 300; ++i) {
      const double t = p.start() + (p.end_time() - p.start()) * i / 300.0;
      const double fd = (p.value(t + h) - p.value(t - h)) / (2 * h);
      INFO("shape " << static_cast<int>(s) << " t " << t);
      CHECK(std::abs(p.derivative(t) - fd) < (s == Shape::kToneBurst ? 2e-6 : 1e-7) * A / T);
    }
  }
}

TEST_CASE("pulse continuity at start and end", "[pulse]") {
  const double A = 1.0, T = 1.0, eps = 1e-9;
  for (Shape s : kShapes) {
    Pulse p(s, A, T, 0.5, kCycles);
    INFO("shape " << static_cast<int>(s));
    // g is continuous for all shapes: jumps below 1e-8 A (Ricker truncation bound; others ~ pi eps).
    for (double te : {p.start(), p.end_time()}) CHECK(std::abs(p.value(te + eps) - p.value(te - eps)) < 1e-8 * A);
    // dg/dt is continuous for all but the half-sine (whose jump is pi A / T by construction).
    for (double te : {p.start(), p.end_time()}) {
      const double jump = std::abs(p.derivative(te + eps) - p.derivative(te - eps));
      if (s == Shape::kHalfSine) CHECK(jump == Approx(kPi * A / T).epsilon(1e-6));
      else CHECK(jump < 1e-6 * A / T);
    }
  }
}

TEST_CASE("max_frequency is the last crossing of 1 % of the spectral peak", "[pulse]") {
  for (Shape s : kShapes) {
    const double T = 1e-4;
    Pulse p(s, 1.0, T, 0.0, kCycles);
    const bool deriv = (s == Shape::kStep);  // the step's criterion is on dg/dt (documented)
    // Peak of |G|: at f = 0 for the compact pulses, at f_p = 1/T for the Ricker, at the carrier n / T
    // for the tone burst (to O(1/n^3): the other lobe's tail at 2n).
    const double f_peak = s == Shape::kRicker ? 1.0 / T : (s == Shape::kToneBurst ? kCycles / T : 0.0);
    const double peak = spectrum(p, f_peak, deriv);
    const double fm = p.max_frequency();
    INFO("shape " << static_cast<int>(s) << " f_max T = " << fm * T);
    // Trapezoid error (4000 intervals; Euler-Maclaurin h^2/12 [F']) is <= 1e-6 of the peak, while 0.1 %
    // of f_max away from the crossing |G| differs from the 1 % level by >= 3e-5 of the peak (its slope).
    // The 0.005 f_max grid is 40x finer than the spectral lobes (width ~ 1/T).
    CHECK(spectrum(p, 0.999 * fm, deriv) > 0.01 * peak);
    double worst = 0.0;
    for (double f = 1.001 * fm; f < 4.0 * fm; f += 0.005 * fm) worst = std::max(worst, spectrum(p, f, deriv));
    CHECK(worst < 0.01 * peak);
  }
}

TEST_CASE("tone burst: Hann envelope times n cycles of the carrier", "[pulse]") {
  const double A = 3e-8, T = 4e-4, t0 = 1e-5;
  const double tol = 1e-12 * A;  // closed-form values: rounding only
  for (int n : {1, 4, 7}) {
    Pulse p(Shape::kToneBurst, A, T, t0, n);
    INFO("cycles " << n);
    CHECK(p.carrier_frequency() == Approx(n / T).epsilon(1e-15));
    CHECK(p.end_time() == Approx(t0 + T).epsilon(1e-15));
    // A quarter carrier period past the envelope's centre: h = (1 + cos(pi/(2n)))/2, sin = (-1)^n.
    const double tq = t0 + 0.5 * T + 0.25 * T / n;
    const double expect = A * (n % 2 ? -1.0 : 1.0) * 0.5 * (1.0 + std::cos(kPi / (2.0 * n)));
    CHECK(std::abs(p.value(tq) - expect) < tol);
    CHECK(std::abs(p.value(t0 + 0.5 * T)) < tol);  // a carrier zero at the envelope's centre
    CHECK(p.value(t0 - 1e-9) == 0.0);
    CHECK(p.value(t0 + 1.5 * T) == 0.0);
    // Zero mean (no net wall displacement): the integral is A T/4 (W(-n) - W(n)) e^{..} = 0 at f = 0.
    CHECK(spectrum(p, 0.0, false) < 1e-9 * A * T);
  }
  CHECK_THROWS_AS(Pulse(Shape::kToneBurst, 1.0, 1.0, 0.0, 0), std::invalid_argument);
  // max_frequency sits above the carrier by the Hann main lobe's half width 2/T and its first side lobes
  // (raised cosine alone: 2.796/T): n + 2.796 within 0.05 for n = 5 (the other lobe adds < 1e-3).
  CHECK(Pulse(Shape::kToneBurst, 1.0, 1.0, 0.0, 5).max_frequency() == Approx(5.0 + 2.796).margin(0.05));
}

TEST_CASE("pulse from scene reads keys and reports errors", "[pulse]") {
  auto scene = gw::Scene::from_string(
      "[drive]\nshape = \"ricker\"\namplitude = 1e-7\nduration = 2e-5\nstart = 1e-6\n", "p.toml");
  Pulse p = Pulse::from_scene(scene, "drive", "m");
  CHECK(p.shape() == Shape::kRicker);
  CHECK(p.amplitude() == 1e-7);
  CHECK(p.duration() == 2e-5);
  CHECK(p.start() == 1e-6);
  CHECK_NOTHROW(scene.check_unknown_keys());

  auto bad = gw::Scene::from_string("[drive]\nshape = \"gauss\"\namplitude = 1.0\nduration = 1.0\n", "b.toml");
  try {
    Pulse::from_scene(bad, "drive", "m");
    FAIL("no error for an unknown shape");
  } catch (const gw::InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("drive.shape") != std::string::npos);
    CHECK(m.find("gauss") != std::string::npos);
    for (const auto& n : Pulse::shape_names()) CHECK(m.find("\"" + n + "\"") != std::string::npos);
  }
  auto missing = gw::Scene::from_string("[drive]\namplitude = 1.0\nduration = 1.0\n", "m.toml");
  try {
    Pulse::from_scene(missing, "drive", "m");
    FAIL("no error for a missing shape");
  } catch (const gw::InputError& e) {
    CHECK(std::string(e.what()).find("half_sine") != std::string::npos);
  }
  auto neg = gw::Scene::from_string("[drive]\nshape = \"step\"\namplitude = 1.0\nduration = -1.0\n", "n.toml");
  CHECK_THROWS_AS(Pulse::from_scene(neg, "drive", "m"), gw::InputError);
  auto noamp = gw::Scene::from_string("[drive]\nshape = \"step\"\nduration = 1.0\n", "a.toml");
  CHECK_THROWS_WITH(Pulse::from_scene(noamp, "drive", "m/s"), Catch::Contains("drive.amplitude"));
  CHECK_THROWS_AS(Pulse(Shape::kStep, 1.0, 0.0), std::invalid_argument);
  // A tone burst's cycles: read (default 5), whole numbers 1..1000, the key named otherwise.
  auto burst = gw::Scene::from_string("[drive]\nshape = \"tone_burst\"\namplitude = 1.0\nduration = 1e-4\ncycles = 3\n", "t.toml");
  CHECK(Pulse::from_scene(burst, "drive", "m").cycles() == 3);
  for (const char* cycles : {"0", "1001", "2.5"}) {
    auto b = gw::Scene::from_string(std::string("[drive]\nshape = \"tone_burst\"\namplitude = 1.0\nduration = 1e-4\ncycles = ") + cycles + "\n", "t.toml");
    INFO("cycles = " << cycles);
    CHECK_THROWS_WITH(Pulse::from_scene(b, "drive", "m"), Catch::Contains("drive.cycles"));
  }
}
