// probe_report: the pulse peaks of the wall probes of a run file (docs/hdf5_schema.md /probes/walls), for
// the seed's Fig. 2 comparison (docs/seed_experiments.md): every local maximum of the scaled stress change
// s(t) = (σ_n(t) − σ_n(0)) / P0 that is the largest within ±`window` seconds and above 10 % of the wall's
// largest, with its time (parabola through the top three samples), height and full width at half height
// (linear interpolation of the half-height crossings; half height measured from s = 0).
//   probe_report RUN.h5 [window=2e-5]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/h5_file.h"
#include "common/probe_schema.h"

namespace {

struct Peak {
  double time, height, width;
};

/// Half-height crossing left (dir = −1) or right (dir = +1) of sample i, interpolated linearly [s].
double half_crossing(const std::vector<double>& s, std::size_t i, int dir, double half, double t0, double dt) {
  std::size_t k = i;
  while (k > 0 && k + 1 < s.size() && s[k] >= half) k = dir < 0 ? k - 1 : k + 1;
  const std::size_t inner = dir < 0 ? k + 1 : k - 1;
  const double f = (half - s[k]) / (s[inner] - s[k]);  // fraction from k towards inner
  return t0 + dt * (double(k) + f * (double(inner) - double(k)));
}

std::vector<Peak> peaks(const std::vector<double>& s, double t0, double dt, double window) {
  double top = 0;
  for (double v : s) top = std::max(top, v);
  const auto w = static_cast<std::size_t>(std::ceil(window / dt));
  std::vector<Peak> out;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    if (s[i] < 0.1 * top) continue;
    bool is_max = true;
    for (std::size_t k = (i > w ? i - w : 0); k <= std::min(s.size() - 1, i + w) && is_max; ++k)
      if (s[k] > s[i] || (s[k] == s[i] && k < i)) is_max = false;
    if (!is_max) continue;
    // Vertex of the parabola through (i−1, i, i+1).
    const double a = s[i - 1], b = s[i], c = s[i + 1], den = a - 2 * b + c;
    const double x = den != 0 ? 0.5 * (a - c) / den : 0.0;
    const double h = b - 0.25 * (a - c) * x;
    out.push_back({t0 + dt * (double(i) + x), h,
                   half_crossing(s, i, +1, 0.5 * h, t0, dt) - half_crossing(s, i, -1, 0.5 * h, t0, dt)});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: probe_report RUN.h5 [window_s=2e-5]\n");
    return 2;
  }
  const double window = argc > 2 ? std::atof(argv[2]) : 2e-5;
  const gw::h5::File f(argv[1], gw::h5::File::Mode::kRead);
  const gw::probe_h5::Series probes = gw::probe_h5::read(f);
  const std::vector<double>& t = probes.time;
  const std::vector<double>& sig = probes.walls.sigma_n;
  const double p0 = probes.walls.p0;
  const std::size_t nt = t.size(), nw = probes.walls.names.size();
  if (nt < 2 || nw == 0 || !(p0 > 0)) {
    std::fprintf(stderr, "probe_report: %s has no wall probes of two samples or more at a P0 > 0\n", argv[1]);
    return 2;
  }
  for (std::size_t w = 0; w < nw; ++w) {
    const std::string& name = probes.walls.names[w];
    std::vector<double> s(nt);
    for (std::size_t i = 0; i < nt; ++i) s[i] = (sig[i * nw + w] - sig[w]) / p0;
    std::printf("wall %s (P0 = %.4g Pa):\n", name.c_str(), p0);
    for (const Peak& p : peaks(s, t[0], t[1] - t[0], window))
      std::printf("  peak at t = %.4e s: (sigma - sigma0)/P0 = %.4e, FWHM = %.3e s\n", p.time, p.height, p.width);
  }
  return 0;
}
