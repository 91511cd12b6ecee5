#pragma once
/// \file spectrum.h
/// Spectra of uniformly sampled real series (FFTW): the one-sided power spectral density and amplitude
/// spectrum with a window and zero padding, and the transfer function receiver/sender with the
/// attenuation per frequency.
///
/// Conventions: X_k = sum_n w_n x_n exp(-2 pi i k n / M) over the N samples, zero-padded to M = n_fft
/// (FFTW's forward sign), f_k = k / (M dt) [Hz] for k = 0 .. floor(M/2). One-sided factor c_k = 2 except
/// at k = 0 and, for even M, k = M/2 (c_k = 1).
///
/// Threads: FFTW's planner is not thread-safe, its execution is. Plans are made once per transform
/// length (FFTW_ESTIMATE, on private buffers) under a process-wide mutex and cached for the life of the
/// process; every call then executes the cached plan on its own arrays, so these functions may be called
/// from several threads. Other code in the same process that creates FFTW plans must not do so at the
/// same time (it does not take this mutex).
#include <complex>
#include <cstddef>
#include <vector>

namespace gw::analysis {

/// Data window applied before the transform.
enum class Window {
  kRectangular,  ///< w_n = 1
  kHann          ///< periodic Hann, w_n = (1 - cos(2 pi n / N)) / 2 (Harris 1978, Proc. IEEE 66, 51)
};

/// Options shared by power_spectrum() and transfer_function().
struct SpectrumOptions {
  Window window = Window::kRectangular;  ///< data window
  /// Transform length M >= N. 0: N, or the next power of two >= N when pad_to_power_of_two.
  std::size_t n_fft = 0;
  bool pad_to_power_of_two = true;  ///< used only when n_fft == 0
  bool remove_mean = false;         ///< subtract the series' mean before windowing
};

/// The weights w_n, n = 0 .. n-1, of `window`.
std::vector<double> window_weights(Window window, std::size_t n);

/// The transform length M chosen by `options` for a series of n samples.
std::size_t fft_length(std::size_t n, const SpectrumOptions& options);

/// X_k, k = 0 .. M/2, of x zero-padded to M = n_fft >= x.size() (unnormalized forward transform).
std::vector<std::complex<double>> real_fft(const std::vector<double>& x, std::size_t n_fft);

/// x_n, n = 0 .. n_fft-1, from X_k, k = 0 .. n_fft/2 (the inverse of real_fft: x_n = (1/M) sum over the
/// full Hermitian spectrum of X_k exp(+2 pi i k n / M)); the imaginary parts of X_0 and, for even M,
/// X_{M/2} are ignored. Throws std::invalid_argument unless X.size() == n_fft / 2 + 1.
std::vector<double> inverse_real_fft(const std::vector<std::complex<double>>& X, std::size_t n_fft);

/// A one-sided spectrum.
struct PowerSpectrum {
  std::vector<double> frequency;  ///< f_k [Hz]
  /// Power spectral density c_k |X_k|^2 dt / sum_n w_n^2 [unit^2/Hz]. Parseval: sum_k psd_k df equals
  /// sum_n (w_n x_n)^2 / sum_n w_n^2, i.e. exactly the mean square of x for the rectangular window.
  std::vector<double> psd;
  /// Amplitude spectrum c_k |X_k| / sum_n w_n [unit]: a sinusoid a sin(2 pi f t) centred on a bin reads a.
  std::vector<double> amplitude;
  double df = 0.0;          ///< bin spacing 1 / (M dt) [Hz]
  std::size_t n_fft = 0;    ///< M
  std::size_t n_samples = 0;  ///< N
  /// sum_k psd_k df [unit^2].
  double total_power() const;
};

/// One-sided power spectrum of x sampled every dt [s]. Throws std::invalid_argument for an empty series,
/// dt <= 0 or n_fft < N.
PowerSpectrum power_spectrum(const std::vector<double>& x, double dt, const SpectrumOptions& options = {});

/// Transfer function H(f) = S1(f) / S0(f) of receiver s1 over sender s0 (same sampling and length).
struct TransferFunction {
  std::vector<double> frequency;             ///< f_k [Hz]
  std::vector<std::complex<double>> h;       ///< H(f_k) (0 where not valid)
  std::vector<double> magnitude;             ///< |H| (0 where not valid)
  /// arg H, unwrapped from f = 0 upward (jumps > pi removed) [rad]; meaningful up to the first invalid bin.
  std::vector<double> phase;
  /// |S0(f_k)| >= relative_floor max |S0|: where the sender has energy and H is meaningful.
  std::vector<bool> valid;
};

/// H = S1 / S0 with both series windowed and padded alike. For transient pulses use the rectangular
/// window (a fixed window would weigh the sender and the delayed receiver differently).
TransferFunction transfer_function(const std::vector<double>& s0, const std::vector<double>& s1, double dt,
                                   const SpectrumOptions& options = {}, double relative_floor = 1e-3);

/// Attenuation alpha(f) = -ln|H(f)| / distance [Np/m] for a plane wave travelling `distance` [m] from
/// sender to receiver (|S1| = |S0| exp(-alpha d)); NaN where H is not valid.
std::vector<double> attenuation(const TransferFunction& tf, double distance);

/// Removes jumps larger than pi between consecutive phases by adding multiples of 2 pi.
std::vector<double> unwrap_phase(const std::vector<double>& phase);

}  // namespace gw::analysis
