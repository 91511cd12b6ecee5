/// \file spectrum.cpp
/// One-sided spectra and transfer functions on FFTW real-to-complex transforms with cached plans.
#include "analysis/spectrum.h"

#include <fftw3.h>

#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace gw::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// fftw_malloc'ed array (SIMD-aligned, as the cached plans expect) freed with fftw_free.
template <class T>
struct FftwArray {
  struct Free {
    void operator()(T* p) const { fftw_free(p); }
  };
  explicit FftwArray(std::size_t n) : ptr(static_cast<T*>(fftw_malloc(sizeof(T) * std::max<std::size_t>(n, 1)))) {
    if (!ptr) throw std::bad_alloc();
  }
  T* get() const { return ptr.get(); }
  std::unique_ptr<T, Free> ptr;
};

/// One r2c (forward) and one c2r (inverse) plan per transform length, made under a mutex (the planner
/// is not thread-safe) and kept.
class PlanCache {
public:
  static PlanCache& instance() {
    static PlanCache cache;
    return cache;
  }
  fftw_plan get(std::size_t n, bool inverse = false) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = plans_.find({n, inverse});
    if (it != plans_.end()) return it->second;
    // Planned on private arrays with FFTW_ESTIMATE; executed later with fftw_execute_dft_r2c (c2r) on
    // the caller's fftw_malloc'ed arrays (same alignment), which FFTW allows (new-array execute).
    FftwArray<double> re(n);
    FftwArray<fftw_complex> cx(n / 2 + 1);
    fftw_plan p = inverse ? fftw_plan_dft_c2r_1d(static_cast<int>(n), cx.get(), re.get(), FFTW_ESTIMATE)
                          : fftw_plan_dft_r2c_1d(static_cast<int>(n), re.get(), cx.get(), FFTW_ESTIMATE);
    if (!p) throw std::runtime_error("spectrum: FFTW could not plan a transform of length " + std::to_string(n));
    plans_.emplace(std::pair{n, inverse}, p);
    return p;
  }
  PlanCache(const PlanCache&) = delete;
  PlanCache& operator=(const PlanCache&) = delete;

private:
  PlanCache() = default;
  ~PlanCache() {
    for (auto& kv : plans_) fftw_destroy_plan(kv.second);
  }
  std::mutex mutex_;
  std::map<std::pair<std::size_t, bool>, fftw_plan> plans_;
};

/// One-sided factor c_k (see spectrum.h).
double one_sided_factor(std::size_t k, std::size_t m) { return (k == 0 || 2 * k == m) ? 1.0 : 2.0; }

/// The windowed (and optionally mean-removed) series.
std::vector<double> prepared(const std::vector<double>& x, const SpectrumOptions& options,
                             const std::vector<double>& w) {
  double mean = 0.0;
  if (options.remove_mean) {
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
  }
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = w[i] * (x[i] - mean);
  return y;
}

void check(const std::vector<double>& x, double dt) {
  if (x.empty()) throw std::invalid_argument("spectrum: empty series");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("spectrum: dt must be positive and finite");
}

}  // namespace

std::vector<double> window_weights(Window window, std::size_t n) {
  std::vector<double> w(n, 1.0);
  if (window == Window::kHann)
    for (std::size_t i = 0; i < n; ++i) w[i] = 0.5 * (1.0 - std::cos(2.0 * kPi * i / static_cast<double>(n)));
  return w;
}

std::size_t fft_length(std::size_t n, const SpectrumOptions& options) {
  if (options.n_fft != 0) {
    if (options.n_fft < n) throw std::invalid_argument("spectrum: n_fft is shorter than the series");
    return options.n_fft;
  }
  if (!options.pad_to_power_of_two) return n;
  std::size_t m = 1;
  while (m < n) m *= 2;
  return m;
}

std::vector<std::complex<double>> real_fft(const std::vector<double>& x, std::size_t n_fft) {
  if (n_fft < x.size() || n_fft == 0) throw std::invalid_argument("spectrum: n_fft must be >= the series length");
  fftw_plan plan = PlanCache::instance().get(n_fft);
  FftwArray<double> in(n_fft);
  FftwArray<fftw_complex> out(n_fft / 2 + 1);
  for (std::size_t i = 0; i < n_fft; ++i) in.get()[i] = i < x.size() ? x[i] : 0.0;
  fftw_execute_dft_r2c(plan, in.get(), out.get());
  std::vector<std::complex<double>> X(n_fft / 2 + 1);
  for (std::size_t k = 0; k < X.size(); ++k) X[k] = {out.get()[k][0], out.get()[k][1]};
  return X;
}

std::vector<double> inverse_real_fft(const std::vector<std::complex<double>>& X, std::size_t n_fft) {
  if (n_fft == 0 || X.size() != n_fft / 2 + 1) throw std::invalid_argument("spectrum: the inverse needs n_fft / 2 + 1 coefficients");
  fftw_plan plan = PlanCache::instance().get(n_fft, true);
  FftwArray<fftw_complex> in(X.size());  // c2r overwrites its input: a private copy
  FftwArray<double> out(n_fft);
  for (std::size_t k = 0; k < X.size(); ++k) in.get()[k][0] = X[k].real(), in.get()[k][1] = X[k].imag();
  fftw_execute_dft_c2r(plan, in.get(), out.get());
  std::vector<double> x(n_fft);
  for (std::size_t i = 0; i < n_fft; ++i) x[i] = out.get()[i] / static_cast<double>(n_fft);  // FFTW leaves 1/M out
  return x;
}

double PowerSpectrum::total_power() const {
  double sum = 0.0;
  for (double p : psd) sum += p;
  return sum * df;
}

PowerSpectrum power_spectrum(const std::vector<double>& x, double dt, const SpectrumOptions& options) {
  check(x, dt);
  const std::size_t n = x.size(), m = fft_length(n, options);
  const auto w = window_weights(options.window, n);
  double sum_w = 0.0, sum_w2 = 0.0;
  for (double v : w) sum_w += v, sum_w2 += v * v;
  const auto X = real_fft(prepared(x, options, w), m);
  PowerSpectrum ps;
  ps.n_fft = m;
  ps.n_samples = n;
  ps.df = 1.0 / (static_cast<double>(m) * dt);
  ps.frequency.resize(X.size());
  ps.psd.resize(X.size());
  ps.amplitude.resize(X.size());
  for (std::size_t k = 0; k < X.size(); ++k) {
    const double c = one_sided_factor(k, m);
    ps.frequency[k] = static_cast<double>(k) * ps.df;
    // Parseval for the DFT: sum_k |X_k|^2 = M sum_n (w x)_n^2, so sum_k psd_k df = sum (w x)^2 / sum w^2.
    ps.psd[k] = c * std::norm(X[k]) * dt / sum_w2;
    // A bin-centred sinusoid a sin(...) gives |X_k| = a sum_n w_n / 2 (coherent gain of the window).
    ps.amplitude[k] = c * std::abs(X[k]) / sum_w;
  }
  return ps;
}

std::vector<double> unwrap_phase(const std::vector<double>& phase) {
  std::vector<double> out(phase.size());
  double offset = 0.0;
  for (std::size_t k = 0; k < phase.size(); ++k) {
    if (k > 0) {
      const double jump = phase[k] + offset - out[k - 1];
      offset -= 2.0 * kPi * std::round(jump / (2.0 * kPi));
    }
    out[k] = phase[k] + offset;
  }
  return out;
}

TransferFunction transfer_function(const std::vector<double>& s0, const std::vector<double>& s1, double dt,
                                   const SpectrumOptions& options, double relative_floor) {
  check(s0, dt);
  if (s1.size() != s0.size()) throw std::invalid_argument("transfer function: series of different lengths");
  const std::size_t m = fft_length(s0.size(), options);
  const auto w = window_weights(options.window, s0.size());
  const auto X0 = real_fft(prepared(s0, options, w), m), X1 = real_fft(prepared(s1, options, w), m);
  double peak = 0.0;
  for (const auto& v : X0) peak = std::max(peak, std::abs(v));
  TransferFunction tf;
  const std::size_t nb = X0.size();
  tf.frequency.resize(nb);
  tf.h.assign(nb, 0.0);
  tf.magnitude.assign(nb, 0.0);
  tf.valid.assign(nb, false);
  std::vector<double> raw(nb, 0.0);
  for (std::size_t k = 0; k < nb; ++k) {
    tf.frequency[k] = static_cast<double>(k) / (static_cast<double>(m) * dt);
    if (peak > 0.0 && std::abs(X0[k]) >= relative_floor * peak) {
      tf.valid[k] = true;
      tf.h[k] = X1[k] / X0[k];
      tf.magnitude[k] = std::abs(tf.h[k]);
      raw[k] = std::arg(tf.h[k]);
    }
  }
  tf.phase = unwrap_phase(raw);
  return tf;
}

std::vector<double> attenuation(const TransferFunction& tf, double distance) {
  if (!(distance > 0.0)) throw std::invalid_argument("attenuation: distance must be positive");
  std::vector<double> a(tf.magnitude.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < a.size(); ++k)
    if (tf.valid[k] && tf.magnitude[k] > 0.0) a[k] = -std::log(tf.magnitude[k]) / distance;  // |S1| = |S0| e^{-alpha d}
  return a;
}

}  // namespace gw::analysis
