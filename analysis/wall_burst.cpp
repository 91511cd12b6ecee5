/// \file wall_burst.cpp
/// Receivers, windows and the attenuation estimate of a wall-driven column (wall_burst.h).
#include "analysis/wall_burst.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace gw::analysis {

namespace {

/// The layers from the nearest to `position0` to the nearest to `position1`, ordered along `sense`.
std::vector<std::size_t> receiver_layers(const ProbeSeries& probes, const WallBurstSetup& setup, double sense) {
  const std::size_t la = probes.nearest_layer(setup.position0), lb = probes.nearest_layer(setup.position1);
  std::vector<std::size_t> layers;
  for (std::size_t l = 0; l < probes.n_l(); ++l) {
    const double z = probes.z[l];
    if ((z - probes.z[la]) * sense >= 0 && (probes.z[lb] - z) * sense >= 0) layers.push_back(l);
  }
  std::sort(layers.begin(), layers.end(), [&](std::size_t a, std::size_t b) { return (probes.z[a] - probes.z[b]) * sense < 0; });
  if (layers.size() < 2)
    throw InputError("", "probes.positions", "the two receivers must be different layers, the second farther from the source");
  return layers;
}

/// The row of `layers` with its first window starting when a wave from the source, `source_path` away
/// from the first receiver, could first arrive (less the lead), and the echo bound `t_echo` (file
/// comment of wall_burst.h).
WallBurstResult measure_row(const ProbeSeries& probes, const WallBurstSetup& setup, const std::vector<std::size_t>& layers,
                            double source_path, double t_echo, const std::vector<double>& frequencies) {
  if (!(setup.reference_speed > 0)) throw InputError("", "", "attenuation: the reference speed must be positive");
  WallBurstResult r;
  std::vector<std::vector<double>> series;
  ReceiverRow row;
  const double z_a = probes.z[layers.front()], z_b = probes.z[layers.back()];
  for (std::size_t l : layers) {
    series.push_back(probes.layer_series(probes.velocity, 3, l, static_cast<std::size_t>(setup.component)));
    // Less the receiver's value at the first sample, before anything arrives there: a kicked periodic
    // column moves as a whole at minus the kick's mean (dem/perturbation.h), a constant whose window
    // transform would add the same term to every receiver's spectrum and bias |H| towards 1 or beyond.
    const double rest = series.back().front();
    for (double& x : series.back()) x -= rest;
    row.distance.push_back(std::abs(probes.z[l] - z_a));
    r.receivers.push_back(probes.z[l]);
  }
  for (const auto& s : series) row.series.push_back(&s);
  row.t0 = probes.time.front();
  row.dt = (probes.time.back() - probes.time.front()) / static_cast<double>(probes.n_t() - 1);
  row.reference_speed = setup.reference_speed;
  row.taper = setup.taper;
  // The lead before the earliest arrival (the margin plus the start taper, so that the taper weighs only
  // samples before any arrival) and a window ending `margin` before the first unwanted arrival.
  // The start taper covers r T / 2 with T = t_echo + lead - margin: lead - margin = (r/2) T solved.
  const double lead = setup.margin + 0.5 * setup.taper * t_echo / (1.0 - 0.5 * setup.taper);
  row.window_start = setup.source_time + source_path / setup.reference_speed - lead;
  if (row.window_start < row.t0) {
    // The record starts less than `lead` before the first possible arrival: the window starts with the
    // record and its start taper shrinks to the quiet samples there are (none: rectangular start).
    const double quiet = std::max(0.0, setup.source_time + source_path / setup.reference_speed - setup.margin - row.t0);
    row.window_start = row.t0;
    row.taper_start = 2.0 * quiet / (t_echo + quiet);  // r0 T / 2 = quiet with T ~ t_echo + quiet
  }
  const double t_b = row.window_start + std::abs(z_b - z_a) / setup.reference_speed;  // the last window's start
  // Each window ends `margin` before the first unwanted arrival at its receiver (the same end whether or
  // not the start was moved to the record's start).
  row.window_length = row.taper_start < 0 ? t_echo + lead - setup.margin
                                           : setup.source_time + source_path / setup.reference_speed + t_echo - setup.margin - row.t0;
  const double room = probes.time.back() - t_b - row.dt;
  if (room < row.window_length) {
    row.window_length = room;
    r.record_limited = true;
  }
  r.points = attenuation_between(row, frequencies);
  r.distance = std::abs(z_b - z_a);
  r.window_start = row.window_start;
  r.window_length = row.window_length;
  return r;
}

}  // namespace

WallBurstResult measure_wall_burst(const ProbeSeries& probes, const WallBurstSetup& setup,
                                   const std::vector<double>& frequencies) {
  const WallSeries& walls = probes.walls;
  if (walls.n_w() != 2) throw InputError("", "probes/walls", "a wall burst needs a column with two walls");
  if (probes.n_l() == 0 || probes.n_t() < 2) throw InputError("", "probes/layers", "a wall burst needs layer probes");
  const std::size_t w = walls.driven();
  const double z_w = walls.position[w], z_f = walls.position[1 - w];
  const double sense = z_f > z_w ? 1.0 : -1.0;  // the direction of travel
  const std::vector<std::size_t> layers = receiver_layers(probes, setup, sense);
  const double z_a = probes.z[layers.front()], z_b = probes.z[layers.back()];
  if ((z_a - z_w) * sense <= 0 || (z_f - z_b) * sense <= 0)
    throw InputError("", "probes.positions", "the receivers must lie between the driven wall and the far wall");
  return measure_row(probes, setup, layers, std::abs(z_a - z_w), 2.0 * std::abs(z_f - z_b) / setup.reference_speed, frequencies);
}

WallBurstResult measure_periodic_pulse(const ProbeSeries& probes, const WallBurstSetup& setup,
                                       const std::vector<double>& frequencies) {
  if (!std::isfinite(probes.source)) throw InputError("", "probes/source", "a periodic pulse needs the perturbed layer's position");
  if (probes.n_l() < 3 || probes.n_t() < 2) throw InputError("", "probes/layers", "a periodic pulse needs layer probes");
  // The column's period: given, else that of uniformly spaced layers (a DEM run's slabs; a continuum file
  // may add the probe planes between its layer planes).
  const double period = setup.period > 0 ? setup.period : static_cast<double>(probes.z.size()) * (probes.z[1] - probes.z[0]);
  // Signed distance from the source the shorter way round.
  const auto from_source = [&](double z) { return z - probes.source - period * std::round((z - probes.source) / period); };
  const double sense = from_source(setup.position1) >= 0 ? 1.0 : -1.0;
  const double d_a = from_source(probes.z[probes.nearest_layer(setup.position0)]) * sense;
  const double d_b = from_source(probes.z[probes.nearest_layer(setup.position1)]) * sense;
  if (!(d_a > 0) || !(d_b > d_a))
    throw InputError("", "probes.positions", "both receivers must be downstream of the perturbed layer, the second farther");
  const double t_echo = (period - 2.0 * d_b) / setup.reference_speed;
  if (!(t_echo > 0)) throw InputError("", "probes.positions", "the pulse going the other way reaches the far receiver first");
  // Receivers: the layers between, in travel order (no wrap: d_b < L / 2 here).
  const std::vector<std::size_t> layers = receiver_layers(probes, setup, sense);
  // The perturbed layers reach `source_extent` from the source's centre: the wave can first arrive at
  // the first receiver after d_a - extent, and the other way round at the last after L - d_b - extent;
  // the window length is unchanged (both bounds move by the extent).
  return measure_row(probes, setup, layers, std::max(0.0, d_a - setup.source_extent), t_echo, frequencies);
}

}  // namespace gw::analysis
