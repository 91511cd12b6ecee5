#include "analysis/probe_speeds.h"

#include <cmath>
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

}  // namespace

std::vector<SpeedResult> probe_wave_speeds(const ProbePair& pair) {
  std::vector<SpeedResult> out;
  TofOptions base;
  if (pair.extra_path > 0) {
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
  for (TofMethod m : {TofMethod::kPeak, TofMethod::kThreshold, TofMethod::kCrossCorrelation}) {
    SpeedResult r;
    r.signal = pair.signal;
    TofOptions o = base;
    o.method = m;
    try {
      r.tof = time_of_flight(pair.s0, pair.s1, pair.sampling, pair.position0, pair.position1, o);
      r.ok = true;
    } catch (const std::exception& e) {
      r.tof.method = m;
      r.error = e.what();
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace gw::analysis
