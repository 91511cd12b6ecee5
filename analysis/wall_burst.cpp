/// \file wall_burst.cpp
/// Receivers, windows and the attenuation estimate of a wall-driven column (wall_burst.h).
#include "analysis/wall_burst.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace gw::analysis {

WallBurstResult measure_wall_burst(const ProbeSeries& probes, const WallBurstSetup& setup,
                                   const std::vector<double>& frequencies) {
  const WallSeries& walls = probes.walls;
  if (walls.n_w() != 2) throw InputError("", "probes/walls", "a wall burst needs a column with two walls");
  if (probes.n_l() == 0 || probes.n_t() < 2) throw InputError("", "probes/layers", "a wall burst needs layer probes");
  if (!(setup.reference_speed > 0)) throw InputError("", "", "wall burst: the reference speed must be positive");
  const std::size_t w = walls.driven();
  const double z_w = walls.position[w], z_f = walls.position[1 - w];
  const double sense = z_f > z_w ? 1.0 : -1.0;  // the direction of travel
  const std::size_t la = probes.nearest_layer(setup.position0), lb = probes.nearest_layer(setup.position1);
  std::vector<std::size_t> layers;
  for (std::size_t l = 0; l < probes.n_l(); ++l) {
    const double z = probes.z[l];
    if ((z - probes.z[la]) * sense >= 0 && (probes.z[lb] - z) * sense >= 0) layers.push_back(l);
  }
  std::sort(layers.begin(), layers.end(), [&](std::size_t a, std::size_t b) { return (probes.z[a] - probes.z[b]) * sense < 0; });
  if (layers.size() < 2)
    throw InputError("", "probes.positions", "the two receivers must be different layers, the second farther from the driven wall");
  const double z_a = probes.z[layers.front()], z_b = probes.z[layers.back()];
  if ((z_a - z_w) * sense <= 0 || (z_f - z_b) * sense <= 0)
    throw InputError("", "probes.positions", "the receivers must lie between the driven wall and the far wall");
  WallBurstResult r;
  std::vector<std::vector<double>> series;
  ReceiverRow row;
  for (std::size_t l : layers) {
    series.push_back(probes.layer_series(probes.velocity, 3, l, static_cast<std::size_t>(setup.component)));
    row.distance.push_back(std::abs(probes.z[l] - z_a));
    r.receivers.push_back(probes.z[l]);
  }
  for (const auto& s : series) row.series.push_back(&s);
  row.t0 = probes.time.front();
  row.dt = (probes.time.back() - probes.time.front()) / static_cast<double>(probes.n_t() - 1);
  row.reference_speed = setup.reference_speed;
  row.taper = setup.taper;
  // The echo bound T0, the lead before the earliest arrival (the margin plus the start taper, so that the
  // taper weighs only samples before any arrival) and a window ending `margin` before the echo.
  const double t_echo = 2.0 * std::abs(z_f - z_b) / setup.reference_speed;
  const double lead = setup.margin + 0.5 * setup.taper * t_echo;
  row.window_start = setup.source_time + std::abs(z_a - z_w) / setup.reference_speed - lead;
  row.window_start = std::max(row.window_start, row.t0);
  const double t_b = row.window_start + std::abs(z_b - z_a) / setup.reference_speed;  // the last window's start
  row.window_length = t_echo + lead - setup.margin;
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

}  // namespace gw::analysis
