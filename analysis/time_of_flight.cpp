/// \file time_of_flight.cpp
/// Time-of-flight estimators (peak, threshold, cross-correlation) and their uncertainties.
///
/// Notation: y_k are baseline-removed, polarity-selected samples around the extreme sample (k = 0),
/// sigma the white sample noise from the pre-arrival part, all offsets in samples unless stated.
#include "analysis/time_of_flight.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gw::analysis {
namespace {

/// Sample index range [first, last) of `window` within a record of n samples.
struct IndexRange {
  std::size_t first = 0, last = 0;
};

IndexRange index_range(std::size_t n, Sampling sampling, TimeWindow window) {
  const double lo = std::ceil((window.begin - sampling.t0) / sampling.dt - 1e-9);
  const double hi = std::floor((window.end - sampling.t0) / sampling.dt + 1e-9) + 1.0;
  IndexRange r;
  r.first = lo <= 0.0 ? 0 : static_cast<std::size_t>(std::min(lo, static_cast<double>(n)));
  r.last = hi <= 0.0 ? 0 : static_cast<std::size_t>(std::min(hi, static_cast<double>(n)));
  if (r.last < r.first) r.last = r.first;
  return r;
}

/// The sample as seen by the estimators: s - baseline, sign-flipped or rectified by the polarity.
double selected(double v, double baseline, Polarity polarity) {
  const double x = v - baseline;
  switch (polarity) {
    case Polarity::kPositive: return x;
    case Polarity::kNegative: return -x;
    case Polarity::kAbsolute: return std::abs(x);
  }
  return x;
}

/// max(0, |d| - 2 sd): a derivative estimate shrunk by twice its noise, so that pure noise gives 0.
double shrunk(double d, double sd) { return std::max(0.0, std::abs(d) - 2.0 * sd); }

/// Sub-sample vertex of a sampled maximum at `k` of y (accessor), with noise and bias in samples.
struct Vertex {
  double offset = 0.0;    ///< vertex position relative to k [samples]
  double noise_sd = 0.0;  ///< standard deviation from white sample noise sigma [samples]
  double bias = 0.0;      ///< bound of the parabolic-interpolation bias [samples]
  double value = 0.0;     ///< interpolated maximum
};

/// Parabola through y_{-1}, y_0, y_1: offset = (y_-1 - y_1) / (2 D), D = y_-1 - 2 y_0 + y_1
/// (e.g. Smith & Serra 1987, "PARSHL", quadratic peak interpolation). Linear noise propagation gives
/// sd = sigma sqrt(2 + 24 offset^2) / (2 |D|). Taylor-expanding y about the true vertex p gives the bias
/// offset - p = -(y3 / 6 y2)(1 + 3p^2) - p (1 - 4p^2) y4 / (12 y2) + ..., with y3, y4 from the 5-point
/// differences (y2 - 2y1 + 2y-1 - y-2)/2 and y2 - 4y1 + 6y0 - 4y-1 + y-2 (noise 1.58 sigma, 8.37 sigma).
template <class Get>
Vertex parabolic_vertex(Get y, bool has_outer, double sigma) {
  Vertex v;
  const double ym = y(-1), y0 = y(0), yp = y(1);
  const double d = ym - 2.0 * y0 + yp;
  if (!(d < 0.0)) {
    v.value = y0;
    return v;  // flat top: no refinement possible, offset 0
  }
  v.offset = (ym - yp) / (2.0 * d);
  v.value = y0 - (ym - yp) * (ym - yp) / (8.0 * d);
  v.noise_sd = sigma * std::sqrt(2.0 + 24.0 * v.offset * v.offset) / (2.0 * std::abs(d));
  if (has_outer) {
    const double y3 = 0.5 * (y(2) - 2.0 * yp + 2.0 * ym - y(-2));
    const double y4 = y(2) - 4.0 * yp + 6.0 * y0 - 4.0 * ym + y(-2);
    const double p = v.offset;
    v.bias = shrunk(y3, 1.58 * sigma) / (6.0 * std::abs(d)) * (1.0 + 3.0 * p * p) +
             std::abs(p * (1.0 - 4.0 * p * p)) * shrunk(y4, 8.37 * sigma) / (12.0 * std::abs(d));
  }
  return v;
}

void check_inputs(const std::vector<double>& s, Sampling sampling) {
  if (s.size() < 3) throw std::invalid_argument("time of flight: a signal needs at least 3 samples");
  if (!(sampling.dt > 0.0) || !std::isfinite(sampling.dt))
    throw std::invalid_argument("time of flight: dt must be positive and finite");
}

/// Index of the largest selected sample in r.
std::size_t argmax(const std::vector<double>& s, IndexRange r, double baseline, Polarity polarity) {
  std::size_t best = r.first;
  for (std::size_t i = r.first; i < r.last; ++i)
    if (selected(s[i], baseline, polarity) > selected(s[best], baseline, polarity)) best = i;
  return best;
}

/// Refined maximum of the selected signal in `search`; throws if it lies on the window's edge.
Vertex signal_peak(const std::vector<double>& s, Sampling sampling, Polarity polarity, TimeWindow search,
                   const SignalLevel& level, std::size_t& k) {
  check_inputs(s, sampling);
  const IndexRange r = index_range(s.size(), sampling, search);
  if (r.last - r.first < 3) throw std::invalid_argument("time of flight: search window holds < 3 samples");
  k = argmax(s, r, level.baseline, polarity);
  if (k == r.first || k + 1 == r.last)
    throw std::runtime_error("time of flight: the peak lies on the edge of the search window (t = " +
                             std::to_string(sampling.t0 + k * sampling.dt) + " s); widen the window");
  const bool outer = k >= r.first + 2 && k + 2 < r.last;
  const std::size_t kc = k;
  auto y = [&](int j) { return selected(s[kc + j], level.baseline, polarity); };
  return parabolic_vertex(y, outer, level.noise);
}

}  // namespace

std::string method_name(TofMethod method) {
  switch (method) {
    case TofMethod::kPeak: return "peak";
    case TofMethod::kThreshold: return "threshold";
    case TofMethod::kCrossCorrelation: return "cross_correlation";
  }
  return "unknown";
}

SignalLevel signal_level(const std::vector<double>& s, Sampling sampling, TimeWindow search,
                         TimeWindow noise_window) {
  check_inputs(s, sampling);
  const IndexRange r = index_range(s.size(), sampling, search);
  if (r.last == r.first) throw std::invalid_argument("time of flight: empty search window");
  IndexRange pre = index_range(s.size(), sampling, noise_window);
  if (!(noise_window.begin < noise_window.end)) {
    // Automatic rule: half of the samples before the first 20 % deviation from the first sample.
    const double ref = s[r.first];
    double max_dev = 0.0;
    for (std::size_t i = r.first; i < r.last; ++i) max_dev = std::max(max_dev, std::abs(s[i] - ref));
    std::size_t i20 = r.first;
    while (i20 < r.last && std::abs(s[i20] - ref) < 0.2 * max_dev) ++i20;
    pre = {r.first, r.first + (i20 - r.first) / 2};
  }
  SignalLevel level;
  const std::size_t n = pre.last - pre.first;
  if (n < 8) {
    level.baseline = s[r.first];
    return level;
  }
  double mean = 0.0, var = 0.0;
  for (std::size_t i = pre.first; i < pre.last; ++i) mean += s[i];
  mean /= static_cast<double>(n);
  for (std::size_t i = pre.first; i < pre.last; ++i) var += (s[i] - mean) * (s[i] - mean);
  level.baseline = mean;
  level.noise = std::sqrt(var / static_cast<double>(n - 1));
  level.n_pre = n;
  return level;
}

TimeEstimate peak_time(const std::vector<double>& s, Sampling sampling, Polarity polarity, TimeWindow search,
                       const SignalLevel& level) {
  std::size_t k = 0;
  const Vertex v = signal_peak(s, sampling, polarity, search, level, k);
  TimeEstimate e;
  e.time = sampling.t0 + (static_cast<double>(k) + v.offset) * sampling.dt;
  e.uncertainty = std::hypot(v.noise_sd, v.bias) * sampling.dt;
  return e;
}

TimeEstimate threshold_time(const std::vector<double>& s, Sampling sampling, Polarity polarity, double fraction,
                            TimeWindow search, const SignalLevel& level) {
  if (!(fraction > 0.0 && fraction < 1.0)) throw std::invalid_argument("time of flight: threshold fraction not in (0, 1)");
  std::size_t k = 0;
  const Vertex peak = signal_peak(s, sampling, polarity, search, level, k);
  const double thr = fraction * peak.value;
  const IndexRange r = index_range(s.size(), sampling, search);
  auto y = [&](std::size_t i) { return selected(s[i], level.baseline, polarity); };
  std::size_t i = r.first;
  while (i <= k && y(i) < thr) ++i;
  if (i == r.first) throw std::runtime_error("time of flight: the signal is above the threshold at the window start");
  const double ya = y(i - 1), yb = y(i);
  const double w = (thr - ya) / (yb - ya);  // linear interpolation of the crossing
  const double slope = yb - ya;             // per sample
  // Noise: the crossing moves by -(noise at the crossing - fraction x peak noise) / slope, with the
  // interpolated noise sd sigma sqrt((1-w)^2 + w^2) and peak-value noise ~ sigma.
  const double sigma = level.noise;
  // The baseline's own error sigma / sqrt(n_pre) moves the level s = f s_peak + (1 - f) b by (1 - f) db.
  const double base = level.n_pre > 0 ? (1 - fraction) * (1 - fraction) / static_cast<double>(level.n_pre) : 0.0;
  const double noise_sd = sigma * std::sqrt(fraction * fraction + (1 - w) * (1 - w) + w * w + base) / slope;
  // Bias of linear interpolation: |y''| w (1 - w) / 2 / slope, y'' from the second difference at i
  // (noise sqrt(6) sigma, shrunk by twice that).
  double bias = 0.0;
  if (i + 1 < s.size()) bias = 0.5 * shrunk(y(i + 1) - 2.0 * yb + ya, 2.45 * sigma) * w * (1.0 - w) / slope;
  TimeEstimate e;
  e.time = sampling.t0 + (static_cast<double>(i - 1) + w) * sampling.dt;
  e.uncertainty = std::hypot(noise_sd, bias) * sampling.dt;
  return e;
}

namespace {

/// Baseline-removed copy of s, zero outside `window` (the part that enters the correlation).
std::vector<double> windowed(const std::vector<double>& s, Sampling sampling, TimeWindow window, double baseline,
                             std::size_t& n_in) {
  const IndexRange r = index_range(s.size(), sampling, window);
  std::vector<double> x(s.size(), 0.0);
  for (std::size_t i = r.first; i < r.last; ++i) x[i] = s[i] - baseline;
  n_in = r.last - r.first;
  return x;
}

/// Sum of squared central differences ((x_{i+1} - x_{i-1})/2)^2 minus its expected noise part
/// n sigma^2 / 2, i.e. an estimate of the clean signal's sum of squared derivatives [per sample^2].
double derivative_energy(const std::vector<double>& x, std::size_t n_in, double sigma) {
  double sum = 0.0;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) sum += 0.25 * (x[i + 1] - x[i - 1]) * (x[i + 1] - x[i - 1]);
  return std::max(0.0, sum - 0.5 * static_cast<double>(n_in) * sigma * sigma);
}

/// R(k) = sum_i x0_i x1_{i+k} (direct sum).
double correlation(const std::vector<double>& x0, const std::vector<double>& x1, long k) {
  const long n = static_cast<long>(x0.size());
  double sum = 0.0;
  for (long i = std::max(0L, -k); i < std::min(n, n - k); ++i) sum += x0[i] * x1[i + k];
  return sum;
}

}  // namespace

TimeEstimate cross_correlation_delay(const std::vector<double>& s0, const std::vector<double>& s1,
                                     Sampling sampling, const TofOptions& options, const SignalLevel& level0,
                                     const SignalLevel& level1) {
  check_inputs(s0, sampling);
  if (s1.size() != s0.size()) throw std::invalid_argument("time of flight: signals of different lengths");
  std::size_t n0 = 0, n1 = 0;
  const auto x0 = windowed(s0, sampling, options.window0, level0.baseline, n0);
  const auto x1 = windowed(s1, sampling, options.window1, level1.baseline, n1);
  const long n = static_cast<long>(s0.size());
  const double lag_lo = std::ceil(options.min_delay / sampling.dt - 1e-9);
  const double lag_hi = std::floor(std::min(options.max_delay / sampling.dt + 1e-9, static_cast<double>(n - 1)));
  const long k_lo = static_cast<long>(std::max(lag_lo, static_cast<double>(1 - n)));
  const long k_hi = static_cast<long>(lag_hi);
  if (k_hi - k_lo < 2) throw std::invalid_argument("time of flight: fewer than 3 lags between min and max delay");
  long best = k_lo;
  double r_best = correlation(x0, x1, k_lo);
  for (long k = k_lo + 1; k <= k_hi; ++k) {
    const double r = correlation(x0, x1, k);
    if (r > r_best) r_best = r, best = k;
  }
  if (best == k_lo || best == k_hi)
    throw std::runtime_error("time of flight: the correlation maximum lies at the end of the lag range");
  // R is as smooth as the signals (noise enters it through a correlation with the signal), so its
  // higher differences are used unshrunk (sigma = 0) for the bias bound.
  auto r = [&](int j) { return correlation(x0, x1, best + j); };
  const bool outer = best - 2 >= 1 - n && best + 2 <= n - 1;
  const Vertex v = parabolic_vertex(r, outer, 0.0);
  // Noise: the vertex is -R'/R'' with R' = sum x0_i (x1_{i+k+1} - x1_{i-1+k})/2; white noise in x0
  // and x1 gives var(R') = sigma0^2 sum x1'^2 + sigma1^2 sum x0'^2 (exact for the discrete sums), and
  // R'' = R(k+1) - 2 R(k) + R(k-1) (cf. the least-squares delay variance, e.g. Carter 1987, Proc. IEEE 75).
  const double s00 = derivative_energy(x0, n0, level0.noise), s11 = derivative_energy(x1, n1, level1.noise);
  const double d = r(-1) - 2.0 * r(0) + r(1);
  const double noise_sd =
      d < 0.0 ? std::sqrt(level0.noise * level0.noise * s11 + level1.noise * level1.noise * s00) / std::abs(d) : 0.0;
  TimeEstimate e;
  e.time = (static_cast<double>(best) + v.offset) * sampling.dt;
  e.uncertainty = std::hypot(noise_sd, v.bias) * sampling.dt;
  return e;
}

SpeedEstimate wave_speed(double distance, double delay, double delay_uncertainty, double distance_uncertainty) {
  if (!(delay > 0.0)) throw std::runtime_error("wave speed: the delay " + std::to_string(delay) + " s is not positive");
  SpeedEstimate v;
  v.speed = distance / delay;
  // First-order propagation of independent errors: sigma_v^2 = (sigma_d / tau)^2 + (d sigma_tau / tau^2)^2.
  v.uncertainty = std::hypot(distance_uncertainty / delay, distance * delay_uncertainty / (delay * delay));
  return v;
}

TimeOfFlight time_of_flight(const std::vector<double>& s0, const std::vector<double>& s1, Sampling sampling,
                            double position0, double position1, const TofOptions& options) {
  check_inputs(s0, sampling);
  if (s1.size() != s0.size()) throw std::invalid_argument("time of flight: signals of different lengths");
  TimeOfFlight out;
  out.method = options.method;
  out.position0 = position0;
  out.position1 = position1;
  out.level0 = signal_level(s0, sampling, options.window0, options.noise_window0);
  out.level1 = signal_level(s1, sampling, options.window1, options.noise_window1);
  TimeEstimate e0, e1;
  if (options.method == TofMethod::kThreshold) {
    e0 = threshold_time(s0, sampling, options.polarity, options.threshold_fraction, options.window0, out.level0);
    e1 = threshold_time(s1, sampling, options.polarity, options.threshold_fraction, options.window1, out.level1);
  } else {
    e0 = peak_time(s0, sampling, options.polarity, options.window0, out.level0);
    if (options.method == TofMethod::kPeak)
      e1 = peak_time(s1, sampling, options.polarity, options.window1, out.level1);
  }
  out.time0 = e0.time;
  out.time0_uncertainty = e0.uncertainty;
  if (options.method == TofMethod::kCrossCorrelation) {
    const TimeEstimate lag = cross_correlation_delay(s0, s1, sampling, options, out.level0, out.level1);
    out.delay = lag.time;
    out.delay_uncertainty = lag.uncertainty;
    out.time1 = out.time0 + out.delay;
    out.time1_uncertainty = std::hypot(e0.uncertainty, lag.uncertainty);
  } else {
    out.time1 = e1.time;
    out.time1_uncertainty = e1.uncertainty;
    out.delay = e1.time - e0.time;
    out.delay_uncertainty = std::hypot(e0.uncertainty, e1.uncertainty);
  }
  const SpeedEstimate v = wave_speed(std::abs(position1 - position0), out.delay, out.delay_uncertainty);
  out.speed = v.speed;
  out.speed_uncertainty = v.uncertainty;
  return out;
}

}  // namespace gw::analysis
