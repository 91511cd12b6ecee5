/// \file attenuation.cpp
/// Windowed direct Fourier sums at a row of receivers and the attenuation and velocities they give
/// (attenuation.h).
#include "analysis/attenuation.h"

#include <cmath>
#include <complex>
#include <string>

#include <stdexcept>

namespace gw::analysis {
namespace {

using cplx = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

/// Tukey weight at position x in [0, 1] of the window with taper fractions r0 (start) and r1 (end):
/// cosine ramps over r0 / 2 and r1 / 2 of the window.
double tukey(double x, double r0, double r1) {
  if (r0 > 0 && x < 0.5 * r0) return 0.5 * (1.0 - std::cos(2.0 * kPi * x / r0));
  if (r1 > 0 && x > 1.0 - 0.5 * r1) return 0.5 * (1.0 - std::cos(2.0 * kPi * (1.0 - x) / r1));
  return 1.0;
}

/// One receiver's window: first sample index, weights.
struct Cut {
  std::size_t first = 0;
  std::vector<double> w;
};

/// Y(f) = sum_n w_n s(t_first + n dt) exp(-2 pi i f n dt), time origin at the window's first sample.
cplx windowed_sum(const std::vector<double>& s, const Cut& c, double dt, double f) {
  const cplx step = std::polar(1.0, -2.0 * kPi * f * dt);
  cplx phase = 1.0, sum = 0.0;
  for (std::size_t n = 0; n < c.w.size(); ++n) {
    sum += c.w[n] * s[c.first + n] * phase;
    phase *= step;
    if ((n & 255u) == 255u) phase /= std::abs(phase);  // keep |phase| = 1 over long windows
  }
  return sum;
}

}  // namespace

std::vector<AttenuationPoint> attenuation_between(const ReceiverRow& row, const std::vector<double>& frequencies) {
  const std::size_t n_r = row.series.size();
  if (n_r < 2 || row.distance.size() != n_r) throw std::invalid_argument("attenuation: need two or more receivers, each with a distance");
  if (!(row.dt > 0) || !(row.window_length > 0) || !(row.reference_speed > 0))
    throw std::invalid_argument("attenuation: dt, the window length and the reference speed must be positive");
  if (row.distance[0] != 0.0) throw std::invalid_argument("attenuation: the first receiver's distance must be 0");
  for (std::size_t j = 1; j < n_r; ++j)
    if (!(row.distance[j] > row.distance[j - 1])) throw std::invalid_argument("attenuation: receiver distances must ascend");
  const std::size_t n_w = static_cast<std::size_t>(std::llround(row.window_length / row.dt));
  if (n_w < 4) throw std::invalid_argument("attenuation: the window holds fewer than 4 samples");
  std::vector<Cut> cuts(n_r);
  double w_sum = 0;
  for (std::size_t j = 0; j < n_r; ++j) {
    const double start = row.window_start + row.distance[j] / row.reference_speed;
    const double first = std::round((start - row.t0) / row.dt);
    if (first < 0 || first + static_cast<double>(n_w) > static_cast<double>(row.series[j]->size()))
      throw std::invalid_argument("attenuation: the window of receiver " + std::to_string(j) + " (from t = " + std::to_string(start) +
                       " s, " + std::to_string(row.window_length) + " s long) leaves the recorded series");
    cuts[j].first = static_cast<std::size_t>(first);
    cuts[j].w.resize(n_w);
    const double r0 = row.taper_start < 0 ? row.taper : row.taper_start;
    for (std::size_t n = 0; n < n_w; ++n)
      cuts[j].w[n] = tukey((static_cast<double>(n) + 0.5) / static_cast<double>(n_w), r0, row.taper);
  }
  for (double w : cuts[0].w) w_sum += w;
  // Each window's start is rounded to a sample: the time actually moved between receivers j-1 and j.
  std::vector<double> shift(n_r, 0.0);
  for (std::size_t j = 1; j < n_r; ++j)
    shift[j] = static_cast<double>(cuts[j].first) * row.dt - static_cast<double>(cuts[j - 1].first) * row.dt;
  const double z_n = row.distance.back();
  std::vector<AttenuationPoint> out;
  for (double f : frequencies) {
    if (!(f > 0)) throw std::invalid_argument("attenuation: frequencies must be positive");
    AttenuationPoint p;
    p.frequency = f;
    const double df = 1e-3 * f;  // for the group delay: d arg / df by a central difference
    double tau_p = 0;
    cplx first, last, first_lo, first_hi, last_lo, last_hi;
    cplx prev = windowed_sum(*row.series[0], cuts[0], row.dt, f);
    first = prev;
    for (std::size_t j = 1; j < n_r; ++j) {
      const cplx y = windowed_sum(*row.series[j], cuts[j], row.dt, f);
      // H_j = exp(-2 pi i f shift_j) Y_j / Y_{j-1} = exp(-2 pi i f tau_j): tau_j = shift_j - arg / (2 pi f).
      tau_p += shift[j] - std::arg(y / prev) / (2.0 * kPi * f);
      prev = y;
    }
    last = prev;
    first_lo = windowed_sum(*row.series[0], cuts[0], row.dt, f - df);
    first_hi = windowed_sum(*row.series[0], cuts[0], row.dt, f + df);
    last_lo = windowed_sum(*row.series[n_r - 1], cuts[n_r - 1], row.dt, f - df);
    last_hi = windowed_sum(*row.series[n_r - 1], cuts[n_r - 1], row.dt, f + df);
    const double total_shift = static_cast<double>(cuts[n_r - 1].first) * row.dt - static_cast<double>(cuts[0].first) * row.dt;
    // d arg(Y_n / Y_0) / df from the two neighbours (the change over 2 df is far below pi).
    const double darg = std::arg((last_hi / first_hi) / (last_lo / first_lo)) / (2.0 * df);
    const double tau_g = total_shift - darg / (2.0 * kPi);
    p.magnitude = std::abs(last / first);
    p.alpha = -std::log(p.magnitude) / z_n;
    p.phase_velocity = tau_p > 0 ? z_n / tau_p : 0.0;
    p.group_velocity = tau_g > 0 ? z_n / tau_g : 0.0;
    p.sender_amplitude = 2.0 * std::abs(first) / w_sum;
    out.push_back(p);
  }
  return out;
}

}  // namespace gw::analysis
