#pragma once
/// \file bench_timing.h
/// What the benchmarks measure with: the CPU time of the calling thread (on a shared machine it leaves
/// out the time the thread waited for a core) and the median of repeated figures.
#include <algorithm>
#include <ctime>
#include <vector>

namespace gw::bench {

/// CPU seconds consumed by the calling thread.
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// The median of `v` (the upper one of an even count).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace gw::bench
