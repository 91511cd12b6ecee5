#pragma once
/// \file time_of_flight.h
/// Wave-speed estimators between two probe signals s0(t), s1(t) sampled at the same uniform times
/// t_i = t0 + i dt: peak-to-peak time, first arrival at a threshold, and cross-correlation lag, each with
/// sub-sample refinement and a one-standard-deviation uncertainty (see time_of_flight.cpp for the
/// derivations).
///
/// Every method first removes a baseline (the wall stress before arrival is P0, not 0): baseline and
/// noise level are the mean and standard deviation of the signal's pre-arrival part, either a given
/// time window or, by default, the first half of the samples of the search window that precede the
/// first sample deviating from the window's first sample by 20 % of the largest deviation. With fewer
/// than 8 pre-arrival samples the noise is taken as 0 and the baseline as the first sample.
///
/// Uncertainty = sqrt(noise part^2 + interpolation-bias bound^2). The noise part is the linear
/// propagation of white sample noise through the estimator; the bias bound is the leading Taylor error
/// of the interpolation, with derivatives estimated from the samples and shrunk by twice their own noise
/// (so that noise is not counted twice). Dispersion is not an error of the estimator but a property of
/// the signals: for a pulse broadened on its way, the peak and cross-correlation delays follow the
/// pulse centre, while the threshold delay is shorter (the broadened front arrives earlier).
///
/// Choice of method: the peak uses three samples and so is the most noise-sensitive (for a Gaussian of
/// sd 12 samples and noise 0.2 % of the peak: 0.5 samples scatter, against 0.11 for a 20 % threshold and
/// 0.015 for the cross-correlation, which uses the whole pulse); prefer the cross-correlation for noisy
/// probes of same-sign pulses, and the peak for the seed's peak-to-peak speeds.
#include <limits>
#include <string>
#include <vector>

namespace gw::analysis {

/// Uniform sampling shared by both signals: t_i = t0 + i dt [s].
struct Sampling {
  double t0 = 0.0;  ///< time of the first sample [s]
  double dt = 0.0;  ///< sample spacing [s], > 0
};

/// A closed time interval [begin, end] [s]; the default covers everything.
struct TimeWindow {
  double begin = -std::numeric_limits<double>::infinity();  ///< [s]
  double end = std::numeric_limits<double>::infinity();     ///< [s]
};

/// The time-of-flight estimators.
enum class TofMethod { kPeak, kThreshold, kCrossCorrelation };
/// Which extremum defines the pulse: the maximum of s, of -s, or of |s| (after baseline removal).
enum class Polarity { kPositive, kNegative, kAbsolute };

/// Name of a method as written in summaries: "peak", "threshold", "cross_correlation".
std::string method_name(TofMethod method);

/// Options of time_of_flight().
struct TofOptions {
  TofMethod method = TofMethod::kPeak;    ///< estimator
  Polarity polarity = Polarity::kAbsolute;  ///< extremum used by peak and threshold (and time0 of xcorr)
  double threshold_fraction = 0.1;        ///< first arrival at this fraction of the peak, in (0, 1)
  TimeWindow window0, window1;            ///< search windows for s0 and s1 (exclude reflections here)
  /// Pre-arrival windows for baseline and noise; begin >= end (the default) selects the automatic rule.
  TimeWindow noise_window0{0.0, 0.0}, noise_window1{0.0, 0.0};
  /// Cross-correlation lags searched, as delays [s] (default: 0 .. the record length).
  double min_delay = 0.0, max_delay = std::numeric_limits<double>::infinity();
};

/// Baseline and noise level of a signal's pre-arrival part.
struct SignalLevel {
  double baseline = 0.0;   ///< mean of the pre-arrival samples (signal unit)
  double noise = 0.0;      ///< their standard deviation (signal unit)
  std::size_t n_pre = 0;   ///< number of pre-arrival samples used
};

/// A time with its one-standard-deviation uncertainty.
struct TimeEstimate {
  double time = 0.0;         ///< [s]
  double uncertainty = 0.0;  ///< [s]
};

/// A speed with its one-standard-deviation uncertainty.
struct SpeedEstimate {
  double speed = 0.0;        ///< [m/s]
  double uncertainty = 0.0;  ///< [m/s]
};

/// The result reported in summaries (issue 3: method, two positions, two times, speed).
struct TimeOfFlight {
  TofMethod method = TofMethod::kPeak;  ///< estimator used
  double position0 = 0.0, position1 = 0.0;  ///< probe positions [m]
  double time0 = 0.0, time1 = 0.0;          ///< arrival times at the probes [s] (xcorr: time1 = time0 + delay)
  double time0_uncertainty = 0.0, time1_uncertainty = 0.0;  ///< [s]
  double delay = 0.0, delay_uncertainty = 0.0;               ///< time1 - time0 [s]
  double speed = 0.0, speed_uncertainty = 0.0;               ///< |position1 - position0| / delay [m/s]
  SignalLevel level0, level1;                                ///< baselines and noise levels used
};

/// Baseline and noise of `s` from `noise_window` (automatic rule of the file comment when begin >= end),
/// restricted to the search window `search`.
SignalLevel signal_level(const std::vector<double>& s, Sampling sampling, TimeWindow search,
                         TimeWindow noise_window);

/// Time of the extremum of s (selected by `polarity`, after removing `level.baseline`) in `search`,
/// refined by the parabola through the extreme sample and its two neighbours.
TimeEstimate peak_time(const std::vector<double>& s, Sampling sampling, Polarity polarity, TimeWindow search,
                       const SignalLevel& level);

/// First time in `search` at which the (baseline-removed, polarity-selected) signal reaches
/// `fraction` of its peak, by linear interpolation between the two samples around the crossing.
/// The noise must be well below fraction x peak (say 5x) for the first crossing to be the arrival.
TimeEstimate threshold_time(const std::vector<double>& s, Sampling sampling, Polarity polarity, double fraction,
                            TimeWindow search, const SignalLevel& level);

/// Delay of s1 relative to s0 maximizing the cross-correlation R(k) = sum_i x0_i x1_{i+k} of the
/// baseline-removed, windowed signals over the lags in [min_delay, max_delay], refined by a parabola.
/// Cost O(n x n_lags) (direct sum).
TimeEstimate cross_correlation_delay(const std::vector<double>& s0, const std::vector<double>& s1,
                                     Sampling sampling, const TofOptions& options, const SignalLevel& level0,
                                     const SignalLevel& level1);

/// v = distance / delay with sigma_v = v sqrt((sigma_d/d)^2 + (sigma_tau/tau)^2) (first-order propagation).
SpeedEstimate wave_speed(double distance, double delay, double delay_uncertainty, double distance_uncertainty = 0.0);

/// Runs the chosen estimator on s0 (at position0 [m]) and s1 (at position1 [m]).
/// Throws std::invalid_argument on too short or mismatched signals or dt <= 0, std::runtime_error when a
/// peak lies on a search-window edge or the delay is not positive.
TimeOfFlight time_of_flight(const std::vector<double>& s0, const std::vector<double>& s1, Sampling sampling,
                            double position0, double position1, const TofOptions& options = {});

}  // namespace gw::analysis
