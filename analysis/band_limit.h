#pragma once
/// \file band_limit.h
/// Probe signals low-passed to a common band without shifting them in time, so that two models are
/// compared on the frequencies both carry (a DEM layer signal and a continuum plane probe: the
/// continuum's mesh resolves a band, the lattice carries nothing above its own; outside the common band
/// one model's content, e.g. the Gibbs ringing of a box start on a finite mesh, has no counterpart).
///
/// The filter is zero-phase, applied in the frequency domain (spectrum.h's real FFT): the spectrum of
/// the series is multiplied by the real gain
///   H(f) = 1 (f <= f_pass),  (1 + cos(pi (f - f_pass) / (f_stop - f_pass))) / 2 (f_pass < f < f_stop),  0 above,
/// the raised-cosine low-pass (its impulse response sin(2 pi f_m t)/(pi t) · cos(pi Δ t)/(1 − (2 Δ t)²),
/// f_m = (f_pass + f_stop)/2, Δ = f_stop − f_pass, is even in t and decays as t^-3; Proakis & Salehi,
/// Digital Communications, 5th ed., §9.2.1). A real, even H has zero phase: a pulse's peak stays where it
/// was (a symmetric pulse keeps its centre exactly), which a causal (e.g. Butterworth) filter would delay
/// by its group delay.
///
/// Zero phase means the response starts before the input: a pulse at the record's start (the sender
/// is often the perturbed layer itself, whose motion starts at the first sample) spreads to earlier
/// times. The column was at rest before the source acted at the first sample, so the series is
/// extended before it by its first value and the filtered series keeps that lead (band_lead_samples),
/// its first sample earlier than the record's. After the record's end it is extended by its mirror image
/// (no jump at the end that would ring back into the record).
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/probe_speeds.h"

namespace gw::analysis {

/// A low-pass band.
struct Band {
  double f_pass = 0;  ///< gain 1 up to here [Hz]
  double f_stop = 0;  ///< gain 0 from here [Hz], > f_pass
  std::string basis;  ///< how the band was chosen (for captions and tables)
};

/// H(f) of the file comment.
double band_gain(const Band& band, double f);

/// Samples of lead kept before the record's first sample: 4 / (f_stop − f_pass) (the response's tail
/// there is below 1e-3 of its peak) in samples of dt.
std::size_t band_lead_samples(const Band& band, double dt);

/// x low-passed to `band` (file comment): band_lead_samples(band, dt) samples of lead, then one sample per
/// sample of x. Throws std::invalid_argument for an empty series, dt <= 0 or a band without
/// 0 < f_pass < f_stop.
std::vector<double> low_pass(const std::vector<double>& x, double dt, const Band& band);

/// `pair` with both signals low-passed to `band`: the sampling starts band_lead_samples earlier, the
/// source still acts at the record's first sample (ProbePair::source_time), and the receiver's peak is
/// taken with the sign of the sender's (ProbePair::sender_sign: a low-passed layer-shift velocity is two
/// lobes of opposite sign, of equal size in a continuum without dispersion, so the larger |signal| is a
/// tie that round-off breaks; the sender's sign picks the same motion at both probes).
ProbePair band_limited(const ProbePair& pair, const Band& band);

}  // namespace gw::analysis
