#include "analysis/band_limit.h"

#include <cmath>
#include <complex>
#include <stdexcept>

#include "analysis/spectrum.h"

namespace gw::analysis {

double band_gain(const Band& band, double f) {
  if (f <= band.f_pass) return 1.0;
  if (f >= band.f_stop) return 0.0;
  return 0.5 * (1.0 + std::cos(M_PI * (f - band.f_pass) / (band.f_stop - band.f_pass)));
}

std::size_t band_lead_samples(const Band& band, double dt) {
  // The impulse response of band.h is bounded by 1/(pi t) / (4 Δ² t²): at t = 4/Δ that is Δ/(256 pi)
  // against its peak 2 f_m >= Δ, i.e. below 1.3e-3 of it.
  return static_cast<std::size_t>(std::ceil(4.0 / ((band.f_stop - band.f_pass) * dt)));
}

std::vector<double> low_pass(const std::vector<double>& x, double dt, const Band& band) {
  if (x.empty()) throw std::invalid_argument("low_pass: empty series");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("low_pass: dt must be positive and finite");
  if (!(band.f_pass > 0.0 && band.f_stop > band.f_pass))
    throw std::invalid_argument("low_pass: the band needs 0 < f_pass < f_stop");
  const std::size_t n = x.size(), lead = band_lead_samples(band, dt);
  // Lead at the first value (rest before the source), the record, its mirror image: no jump anywhere.
  std::size_t m = 1;
  while (m < lead + 2 * n) m *= 2;
  std::vector<double> y(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) y[lead + i] = y[lead + 2 * n - 1 - i] = x[i] - x[0];
  std::vector<std::complex<double>> spec = real_fft(y, m);
  for (std::size_t k = 0; k < spec.size(); ++k) spec[k] *= band_gain(band, static_cast<double>(k) / (static_cast<double>(m) * dt));
  const std::vector<double> z = inverse_real_fft(spec, m);
  std::vector<double> out(lead + n);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = z[i] + x[0];
  return out;
}

ProbePair band_limited(const ProbePair& pair, const Band& band) {
  ProbePair out = pair;
  const double dt = pair.sampling.dt;
  out.s0 = low_pass(pair.s0, dt, band);
  out.s1 = low_pass(pair.s1, dt, band);
  out.source_time = std::isfinite(pair.source_time) ? pair.source_time : pair.sampling.t0;
  out.sampling.t0 = pair.sampling.t0 - static_cast<double>(band_lead_samples(band, dt)) * dt;
  out.sender_sign = true;
  return out;
}

}  // namespace gw::analysis
