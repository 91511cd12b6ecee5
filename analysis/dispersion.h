#pragma once
/// \file dispersion.h
/// Dispersion relations ω(k) from layer signals s(t_i, z_l) of a periodic column (DEM and continuum
/// probes alike, docs/hdf5_schema.md /probes/layers): a space–time Fourier map with ridge extraction,
/// and a more accurate mode-by-mode time-domain fit of damped sinusoids; phase and group velocities.
///
/// Sign convention: plane waves are e^{i(kz − ωt)}. The k–ω map projects the signals on them,
///   S(k, ω) = Σ_i Σ_l w_i s(t_i, z_l) e^{−i(k z_l − ω t_i)},
/// so a wave travelling towards +z with ω > 0 lands at k > 0; only ω ≥ 0 is kept (s is real:
/// S(−k, −ω) = S(k, ω)*). k_n = 2π n / L on the period L = n_l Δz, ω_j = 2π j / (M Δt).
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "analysis/spectrum.h"

namespace gw::analysis {

/// Signals of n_l uniformly spaced layers of a periodic column, sampled every dt.
struct LayerSignals {
  std::vector<double> values;  ///< s(t_i, z_l), row-major n_t × n_l (signal unit)
  std::size_t n_t = 0;         ///< number of samples
  std::size_t n_l = 0;         ///< number of layers
  double dt = 0;               ///< sample spacing [s]
  double z0 = 0;               ///< centre of layer 0 [m]
  double dz = 0;               ///< layer spacing [m]; the column period is L = n_l dz
  /// s(t_i, z_l).
  double at(std::size_t i, std::size_t l) const { return values[i * n_l + l]; }
  /// Column period L = n_l dz [m].
  double period() const { return static_cast<double>(n_l) * dz; }
};

/// Checks sizes and spacings; throws gw::InputError naming the problem.
void validate_layer_signals(const LayerSignals& s);

/// Options of kw_map().
struct KwMapOptions {
  Window window = Window::kHann;  ///< time window w_i (space needs none: the column is periodic)
  std::size_t n_fft = 0;          ///< time transform length M ≥ n_t (0: n_t)
  bool remove_mean = true;        ///< subtract each layer's time mean before windowing
};

/// A k–ω power map.
struct KwMap {
  std::vector<double> k;      ///< n_l wave numbers 2πn/L, n = −⌊n_l/2⌋ … ⌈n_l/2⌉ − 1, ascending [rad/m]
  std::vector<double> omega;  ///< M/2 + 1 angular frequencies 2πj/(M dt) ≥ 0 [rad/s]
  /// Power per bin c_j |S(k, ω_j)|² / (n_l² M Σ w²), row-major n_k × n_ω, with the one-sided factor c_j
  /// = 2 except at j = 0 and (even M) j = M/2. Parseval: Σ power = Σ_il (w_i s_il)² / (n_l Σ_i w_i²),
  /// the mean square of s for the rectangular window [unit²].
  std::vector<double> power;
  double dk = 0;      ///< 2π/L [rad/m]
  double domega = 0;  ///< 2π/(M dt) [rad/s]
  /// Power at (k index, ω index).
  double at(std::size_t ik, std::size_t iw) const { return power[ik * omega.size() + iw]; }
  /// Σ power [unit²].
  double total_power() const;
};

/// The k–ω map of `s`: FFTW real transforms in time (spectrum.h's real_fft), then a direct DFT over the
/// n_l layers (exact for any n_l; n_l is small).
KwMap kw_map(const LayerSignals& s, const KwMapOptions& options = {});

/// One point of a ridge.
struct RidgePoint {
  double k = 0;      ///< [rad/m]
  double omega = 0;  ///< parabolic (log-power) refinement of the peak [rad/s]
  double power = 0;  ///< power at the peak bin [unit²]
};

/// Where to look for a ridge: k range and a frequency band, fixed or around a guide curve.
struct RidgeOptions {
  double k_min = 0;                                         ///< [rad/m]
  double k_max = std::numeric_limits<double>::infinity();   ///< [rad/m]
  double omega_min = 0;                                     ///< [rad/s]
  double omega_max = std::numeric_limits<double>::infinity();  ///< [rad/s]
  std::function<double(double)> guide;  ///< optional predicted ω(k) [rad/s] (e.g. a lattice branch)
  double guide_halfwidth = 0.2;         ///< band guide·(1 ± halfwidth) when a guide is set [1]
};

/// The largest-power ω in each k column of the band, refined by the parabola through the log powers of
/// the peak bin and its neighbours (exact for a Gaussian peak). Columns without bins in the band or
/// with zero power are skipped. A branch is one call with its own band or guide.
std::vector<RidgePoint> extract_ridge(const KwMap& map, const RidgeOptions& options);

/// Options of fit_damped_sinusoids().
struct SinusoidFitOptions {
  int n_components = 1;              ///< at most this many sinusoids
  /// Spectral peaks below this fraction of the largest are not fitted, and fitted components whose squared
  /// amplitude falls below this fraction of the strongest (a Hann side lobe taken for a peak) are dropped
  /// and the rest refitted [1].
  double min_relative_power = 1e-4;
  double omega_min = 0;              ///< peaks are searched in [omega_min, omega_max] [rad/s]
  double omega_max = std::numeric_limits<double>::infinity();  ///< [rad/s]
  bool fit_offset = true;            ///< add a constant per series
  int max_iterations = 100;          ///< Levenberg–Marquardt iterations
};

/// Damped sinusoids fitted jointly to several series sharing their frequencies and damping rates:
///   x_s(t) ≈ o_s + Σ_c e^{−γ_c t} (a_sc cos ω_c t + b_sc sin ω_c t),  t = i dt.
struct SinusoidFit {
  std::vector<double> omega;      ///< ω_c, ascending [rad/s]
  std::vector<double> gamma;      ///< γ_c [1/s]
  std::vector<double> amplitude;  ///< √(Σ_s a_sc² + b_sc²) (series unit)
  double relative_residual = 0;   ///< ‖x − fit‖ / ‖x − mean‖ [1]
  int iterations = 0;             ///< LM iterations used
};

/// Fits `series` (equal lengths, sampled every dt [s]). The frequencies start at the peaks of the summed
/// Hann-windowed, 8×-padded spectrum (parabolic refinement), then variable projection (Golub & Pereyra
/// 1973: the linear amplitudes are solved by least squares inside the residual) with Levenberg–Marquardt
/// on (ω_c, γ_c) minimizes ‖x − fit‖². Throws gw::InputError for empty or mismatched series and
/// gw::NumericalError when no spectral peak exists.
SinusoidFit fit_damped_sinusoids(const std::vector<std::vector<double>>& series, double dt,
                                 const SinusoidFitOptions& options = {});

/// The fit of one spatial Fourier mode of a periodic column.
struct ModeFit {
  int n = 0;        ///< mode index
  double k = 0;     ///< k_n = 2π n / L [rad/m]
  SinusoidFit fit;  ///< frequencies present in that mode
};

/// Projects the layer signals on cos(k_n z_l) and sin(k_n z_l), a_n(t) = (2/n_l) Σ_l s cos(k_n z_l),
/// b_n(t) = (2/n_l) Σ_l s sin(k_n z_l), and fits a_n, b_n jointly for every n in `modes`
/// (1 ≤ n ≤ n_l/2). Each mode of a periodic lattice column oscillates at the branch frequencies ω_b(k_n)
/// only, so the fit is free of the FFT's bin and leakage errors.
std::vector<ModeFit> fit_modes(const LayerSignals& s, const std::vector<int>& modes,
                               const SinusoidFitOptions& options = {});

/// Phase velocities ω/k [m/s] (k ≠ 0).
std::vector<double> phase_velocity(const std::vector<double>& k, const std::vector<double>& omega);

/// Group velocities dω/dk [m/s] by second-order finite differences on the (possibly non-uniform,
/// strictly increasing) k grid: the three-point formula inside, one-sided three-point at the ends
/// (two points: their slope). Throws gw::InputError for fewer than 2 points or a non-increasing grid.
std::vector<double> group_velocity(const std::vector<double>& k, const std::vector<double>& omega);

}  // namespace gw::analysis
