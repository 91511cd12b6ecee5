#pragma once
/// \file attenuation.h
/// Attenuation α(f) and phase and group velocities v(f) of a wave travelling past a row of receivers
/// downstream of its source, from windowed spectra taken alike at every receiver.
///
/// Windows. Receiver j at distance z_j from the first one (z_0 = 0 < z_1 < … along the travel
/// direction) is cut to [t_0 + z_j / c_ref, t_0 + z_j / c_ref + T]: the same length T and the same
/// Tukey taper (cosine tapers over a fraction r of T at each end, Harris 1978, Proc. IEEE 66, 51) for
/// every receiver, moved along with a reference speed c_ref. If every window holds the whole direct
/// wave and nothing else, the windowing is exact: in a linear medium the spectra are then those of the
/// untruncated signals, and the ratio of two receivers' spectra is the medium's transfer function
///   H(f) = S_j(f) / S_0(f) = exp(i k(ω) z_j),  |H| = exp(−α z_j)        (u ∝ exp(i(kz − ωt)))
/// for a plane wave (a lossless medium gives |H| = 1 at every f, whatever its dispersion). The caller
/// chooses t_0 and T so that the windows start before the first arrival and end before the first
/// unwanted one (a reflection, the periodic image), e.g. from the source's timing.
///
/// Spectra are evaluated at exactly the requested frequencies (a direct Fourier sum over the window, no
/// binning), with the time origin of each window at its own start: S_j(f) = exp(−2πi f t_j) Y_j(f).
///   α(f)   = −ln|Y_n / Y_0| / z_n                                   [Np/m]
///   τ_p(f) = Σ_j ( (z_j − z_{j−1}) / c_ref − Δarg_j / (2π f) )      phase delay, Δarg_j = arg(Y_j / Y_{j−1}) ∈ (−π, π]
///   v_p    = z_n / τ_p,    v_g = z_n / τ_g,  τ_g = z_n / c_ref − (1/2π) d arg(Y_n / Y_0) / df
/// The phase is unwrapped receiver by receiver, so v_p is unambiguous when each step's phase delay differs
/// from (z_j − z_{j−1}) / c_ref by less than half a period: with every layer of a column as a receiver
/// this holds up to the Brillouin-zone edge (k Δz < π); with two receivers only, |z_n (1/v_p − 1/c_ref)|
/// < 1/(2f) is the condition.
#include <cstddef>
#include <vector>

namespace gw::analysis {

/// The row of receivers and their windows.
struct ReceiverRow {
  std::vector<const std::vector<double>*> series;  ///< signal at each receiver (same sampling, same length)
  std::vector<double> distance;                    ///< z_j from the first receiver, ascending, z_0 = 0 [m]
  double t0 = 0;          ///< time of the first sample [s]
  double dt = 0;          ///< sample spacing [s]
  double window_start = 0;   ///< t_0, the first receiver's window start [s]
  double window_length = 0;  ///< T [s]
  double reference_speed = 0;  ///< c_ref [m/s]
  double taper = 0.1;     ///< Tukey fraction r in [0, 1] (0: rectangular): r T / 2 at each end
  /// The start taper's fraction when it must differ from the end's (< 0: `taper`), e.g. shorter when the
  /// record starts too soon before the first arrival to hold r T / 2 of quiet samples.
  double taper_start = -1;
};

/// The estimate at one frequency.
struct AttenuationPoint {
  double frequency = 0;       ///< f [Hz]
  double magnitude = 0;       ///< |H| = |Y_n / Y_0| [1]
  double alpha = 0;           ///< α [Np/m]
  double phase_velocity = 0;  ///< v_p [m/s] (0 when τ_p ≤ 0)
  double group_velocity = 0;  ///< v_g [m/s] (0 when τ_g ≤ 0)
  double sender_amplitude = 0;  ///< |Y_0| / Σ w, the first receiver's amplitude at f [signal unit]
};

/// The estimates at every frequency of `frequencies` [Hz, > 0]. Throws std::invalid_argument when the row has
/// fewer than two receivers, the distances do not ascend from 0, a window leaves the series, or
/// dt, T or c_ref is not positive.
std::vector<AttenuationPoint> attenuation_between(const ReceiverRow& row, const std::vector<double>& frequencies);

}  // namespace gw::analysis
