#include "analysis/probe_speeds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gw::analysis {
namespace {

/// Direct first arrival by the threshold method on the whole records (a first crossing is the direct
/// arrival whatever follows it).
TimeOfFlight direct_arrival(const ProbePair& p) {
  TofOptions o;
  o.method = TofMethod::kThreshold;
  o.threshold_fraction = 0.2;
  return time_of_flight(p.s0, p.s1, p.sampling, p.position0, p.position1, o);
}

/// Largest |s − s[0]| over the samples with t ≤ t_end, and its index.
std::pair<double, std::size_t> window_peak(const std::vector<double>& s, Sampling sm, double t_end) {
  double a = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < s.size() && sm.t0 + double(i) * sm.dt <= t_end; ++i)
    if (std::abs(s[i] - s[0]) > a) a = std::abs(s[i] - s[0]), at = i;
  return {a, at};
}

/// Why the receiver has no identified arrival before t_u (probe_wave_speeds), or "" when it has one.
std::string arrival_check(const ProbePair& p, double t_u, double d_r) {
  const double a0 = window_peak(p.s0, p.sampling, t_u).first;
  const auto [a1, i1] = window_peak(p.s1, p.sampling, t_u);
  const auto n_w = static_cast<std::size_t>(std::min<double>(double(p.s1.size()), std::floor((t_u - p.sampling.t0) / p.sampling.dt) + 1));
  char head[200];
  std::snprintf(head, sizeof head, "no arrival at z = %.4g m before t = %.4g s, when the pulse that took the long way "
                "(%.4g m) can first arrive at the largest group velocity %.4g m/s: ", p.position1, t_u,
                d_r + p.extra_path, p.v_max);
  char why[200];
  if (a0 <= 0 || a1 < 0.05 * a0) {
    std::snprintf(why, sizeof why, "the receiver's largest |signal| there is %.2g of the sender's (< 0.05)", a0 > 0 ? a1 / a0 : 0.0);
    return head + std::string(why);
  }
  if (i1 + 2 >= n_w) return head + std::string("the receiver's signal is still growing when the window closes");
  return "";
}

/// One no_arrival result per method, with the reason.
std::vector<SpeedResult> no_arrival(const ProbePair& pair, const std::string& why) {
  std::vector<SpeedResult> out;
  for (TofMethod m : {TofMethod::kPeak, TofMethod::kThreshold, TofMethod::kCrossCorrelation}) {
    SpeedResult r;
    r.signal = pair.signal;
    r.tof.method = m;
    r.tof.position0 = pair.position0, r.tof.position1 = pair.position1;
    r.no_arrival = true;
    r.reason = why;
    out.push_back(r);
  }
  return out;
}

/// The sign of the sender's largest |s0 − s0[0]| up to t_end: the polarity both peaks are taken with.
Polarity sender_polarity(const ProbePair& p, double t_end) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < p.s0.size() && p.sampling.t0 + double(i) * p.sampling.dt <= t_end; ++i)
    if (std::abs(p.s0[i] - p.s0[0]) > std::abs(p.s0[at] - p.s0[0])) at = i;
  return p.s0[at] < p.s0[0] ? Polarity::kNegative : Polarity::kPositive;
}

/// Why an estimate of `speed` above the pair's bound (v_max, else v_precursor) is a precursor.
std::string precursor_reason(const ProbePair& p, double speed) {
  char why[240];
  if (p.v_max > 0)
    std::snprintf(why, sizeof why, "%.4g m/s is faster than the largest group velocity %.4g m/s of the lattice "
                  "branches this signal sees: it times a precursor of the dispersed pulse, not a wave", speed, p.v_max);
  else
    std::snprintf(why, sizeof why, "%.4g m/s is faster than %.4g m/s, 2 %% above the relaxed long-wave speed of "
                  "this disordered packing: it times a precursor of the scattered pulse, not a wave", speed, p.v_precursor);
  return why;
}

}  // namespace

std::vector<SpeedResult> probe_wave_speeds(const ProbePair& pair) {
  std::vector<SpeedResult> out;
  TofOptions base;
  if (pair.extra_path > 0 && pair.v_max > 0) {
    const double d = std::abs(pair.position1 - pair.position0);
    const double d_r = std::isfinite(pair.source_distance) ? pair.source_distance : d;
    const double t_source = std::isfinite(pair.source_time) ? pair.source_time : pair.sampling.t0;
    const double t_u = t_source + (d_r + pair.extra_path) / pair.v_max;
    // The sender's window as long after its pulse as the receiver's after the earliest direct arrival
    // (d/v_max): both signals windowed alike, the sender's later ringing left out.
    base.window1 = {pair.sampling.t0, t_u};
    base.window0 = {pair.sampling.t0, t_u - d / pair.v_max};
    base.max_delay = t_u - t_source;
    const std::string why = arrival_check(pair, t_u, d_r);
    if (!why.empty()) return no_arrival(pair, why);
  } else if (pair.extra_path > 0) {
    try {
      const TimeOfFlight a = direct_arrival(pair);
      const double v = std::abs(pair.position1 - pair.position0) / a.delay;
      const double margin = 0.5 * pair.extra_path / v;  // half the lag of the unwanted arrival
      base.window1 = {pair.sampling.t0, a.time1 + margin};
      base.window0 = {pair.sampling.t0, a.time1};
      base.max_delay = a.delay + margin;
    } catch (const std::exception& e) {
      SpeedResult r;
      r.signal = pair.signal;
      r.error = std::string("no direct arrival found: ") + e.what();
      return {r};
    }
  }
  if (pair.sender_sign) base.polarity = sender_polarity(pair, base.window0.end);
  for (TofMethod m : {TofMethod::kPeak, TofMethod::kThreshold, TofMethod::kCrossCorrelation}) {
    SpeedResult r;
    r.signal = pair.signal;
    TofOptions o = base;
    o.method = m;
    try {
      r.tof = time_of_flight(pair.s0, pair.s1, pair.sampling, pair.position0, pair.position1, o);
      r.ok = true;
      const double bound = pair.v_max > 0 ? pair.v_max : pair.v_precursor;
      if (bound > 0 && r.tof.speed - 2.0 * r.tof.speed_uncertainty > bound) {
        r.precursor = true;
        r.reason = precursor_reason(pair, r.tof.speed);
      }
    } catch (const std::exception& e) {
      r.tof.method = m;
      r.error = e.what();
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace gw::analysis
