/// \file report_space_time.cpp
/// The report's space–time picture: the timed layer field over z and t for each model
/// side by side, with the wave fronts of the measured speeds drawn over it.
#include <algorithm>
#include <cmath>
#include <string>

#include "apps/report_sections.h"

namespace an = gw::analysis;
using nlohmann::json;

namespace report {
namespace {

/// At most this many samples in time and this many planes per model: the map stays a few hundred kB.
constexpr std::size_t kMaxTimes = 400, kMaxPlanes = 240;

/// The layer field a model's speeds are timed on, at layer l over time.
std::vector<double> timed_series(const ModelProbes& m, std::size_t l) {
  std::size_t width = 3;
  const std::vector<double>& field = an::probe_field(m.probes, m.spec.signal.field, &width);
  return m.probes.layer_series(field, width, l, static_cast<std::size_t>(m.spec.signal.component));
}

}  // namespace

json space_time_section(const std::vector<const ModelProbes*>& models, const std::vector<an::SpeedRow>& rows) {
  // Fronts: the cross-correlation (else peak) speed of each model, from where its wave starts.
  const ModelProbes& dem = *models.front();
  const an::ProbeSeries& p = dem.probes;
  double v_min = 0;
  json fronts = json::array();
  for (const ModelProbes* m : models)
    for (const char* method : {"cross_correlation", "peak"}) {
      const auto r = std::find_if(rows.begin(), rows.end(), [&](const an::SpeedRow& x) {
        return x.source == m->label && x.method == method && std::isfinite(x.speed) && x.speed > 0 &&
               x.detail.find("wall") == std::string::npos;
      });
      if (r == rows.end()) continue;
      fronts.push_back({{"model", m->label}, {"method", method}, {"speed", r->speed}});
      v_min = v_min > 0 ? std::min(v_min, r->speed) : r->speed;
      break;
    }
  const double span = p.n_l() > 1 ? std::abs(p.z.back() - p.z.front()) : 0.0;
  const double t_show = v_min > 0 && span > 0 ? p.time.front() + 3.0 * span / v_min : 0.0;
  json maps = json::array();
  for (const ModelProbes* m : models) {
    const an::ProbeSeries& q = m->probes;
    if (q.n_l() < 8 || q.n_t() < 16) continue;  // a continuum with two probe planes has no picture
    std::size_t width = 3;
    if (an::probe_field(q, m->spec.signal.field, &width).size() != q.n_t() * q.n_l() * width) continue;  // e.g. no spins
    // Shown up to three transits of the column at its slowest measured front (the picture of the first
    // crossings; a record for a dispersion fit may hold dozens), else the whole record.
    std::size_t n_t = q.n_t();
    if (t_show > 0)
      while (n_t > 16 && q.time[n_t - 1] > t_show) --n_t;
    const std::size_t st = std::max<std::size_t>(1, (n_t + kMaxTimes - 1) / kMaxTimes);
    const std::size_t sl = std::max<std::size_t>(1, (q.n_l() + kMaxPlanes - 1) / kMaxPlanes);
    std::vector<double> z, t;
    for (std::size_t i = 0; i < n_t; i += st) t.push_back(q.time[i]);
    // The rest value: the median over the planes of their first sample (a kicked periodic column moves as
    // a whole at minus the kick's mean, dem/perturbation.h, while the kicked layers start at the kick).
    std::vector<double> first;
    for (std::size_t l = 0; l < q.n_l(); ++l) first.push_back(timed_series(*m, l).front());
    std::nth_element(first.begin(), first.begin() + static_cast<long>(first.size() / 2), first.end());
    const double rest = first[first.size() / 2];
    json values = json::array();  // values[plane][time], less the rest value
    for (std::size_t l = 0; l < q.n_l(); l += sl) {
      const std::vector<double> s = timed_series(*m, l);
      std::vector<double> row;
      for (std::size_t i = 0; i < n_t; i += st) row.push_back(s[i] - rest);
      values.push_back(row);
      z.push_back(q.z[l]);
    }
    maps.push_back({{"model", m->label}, {"z", z}, {"time", t}, {"values", values}});
  }
  if (maps.empty()) return json();
  json out = {{"field", dem.spec.signal.name}, {"maps", maps}, {"fronts", fronts}, {"periodic", dem.spec.periodic}};
  if (dem.spec.periodic && std::isfinite(p.source) && p.n_l() > 1) {
    out["source"] = p.source;
    out["period"] = dem.spec.period;
    out["z_lo"] = p.z.front() - 0.5 * (p.z[1] - p.z[0]);
  } else if (p.walls.n_w() == 2) {
    const std::size_t w = p.walls.driven();
    out["source"] = p.walls.position[w];
    out["far_wall"] = p.walls.position[1 - w];
  }
  return out;
}

}  // namespace report
