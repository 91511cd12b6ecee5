/// \file report_attenuation.cpp
/// The report's attenuation section: alpha(f), v_p(f), v_g(f) of each model from receivers downstream of
/// the source, windowed alike up to the first unwanted arrival (analysis/wall_burst.h), with the exact
/// references the scene has: the layer chain of the DEM's own contacts (a regular packing along its
/// layers) and the Kelvin–Voigt continuum with the C, eta and rho the continuum ran with.
#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/damped_waves.h"
#include "analysis/wall_burst.h"
#include "apps/report_sections.h"
#include "common/errors.h"

namespace an = gw::analysis;
using nlohmann::json;

namespace report {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Shown where the first receiver still has this fraction of its peak amplitude (elsewhere |H| is the
/// ratio of two noise floors).
constexpr double kBandLevel = 3e-2;

/// The largest speed a model's pulse can travel at: the lattice's bound of its pairs (the DEM), else the
/// DEM's (the same column for the continuum), with 2 % for a continuum tensor a little stiffer than the
/// lattice's long waves; 0 when nothing bounds it.
double reference_speed(const std::vector<const ModelProbes*>& models) {
  double v = 0;
  for (const ModelProbes* m : models)
    for (const an::ProbePair& p : m->pairs) v = std::max(v, p.v_max);
  return 1.02 * v;
}

json nullable(const std::vector<double>& x) {
  json a = json::array();
  for (double v : x) a.push_back(std::isfinite(v) && v != 0.0 ? json(v) : json());
  return a;
}

}  // namespace

json attenuation_section(const std::vector<const ModelProbes*>& models, const std::optional<an::Fabric>& fabric,
                         const std::optional<KelvinVoigt>& continuum, double bound_speed) {
  json out = {{"models", json::array()}, {"references", json::array()}, {"notes", json::array()}};
  double c_ref = reference_speed(models);
  if (!(c_ref > 0)) c_ref = 1.1 * bound_speed;
  if (!(c_ref > 0)) {
    out["notes"].push_back("no speed bound for this packing (no lattice branch): no window can be placed before the first arrival");
    return out;
  }
  std::vector<double> freqs;
  double f_top = 0;
  // The layer spacing of the first model (the DEM: uniform slabs; a continuum file may add its probe
  // planes between its layer planes).
  const an::ProbeSeries& first = models.front()->probes;
  const double dz = first.n_l() > 1 ? first.z[1] - first.z[0] : 0.0;
  for (const ModelProbes* m : models) {
    const an::ProbeSeries& p = m->probes;
    if (m->spec.positions.size() != 2 || p.n_l() < 2 || p.n_t() < 16) continue;
    const double dt = (p.time.back() - p.time.front()) / static_cast<double>(p.n_t() - 1);
    an::WallBurstSetup setup;
    setup.position1 = m->spec.positions[1];
    setup.component = p.axis;
    if (m->spec.signal.field == an::ProbeField::kVelocity) setup.component = m->spec.signal.component;
    setup.reference_speed = c_ref;
    setup.margin = 10 * dt;
    const bool walls = p.walls.n_w() == 2 && m->spec.wall_drive;
    // A periodic column's first probe is the perturbed layer: the first receiver is a third of the way
    // to the second and at least two layers beyond the perturbed ones (source ± W): the layers the start
    // itself moves carry no travelling wave at t = 0.
    const double to_far = m->spec.positions[1] - p.source;
    const double lead_in = std::max(std::abs(to_far) / 3.0, (m->source_half_width + 2) * std::abs(dz));
    setup.position0 = walls ? m->spec.positions[0] : p.source + std::copysign(lead_in, to_far);
    setup.source_extent = (m->source_half_width + 0.5) * std::abs(dz);  // layers source ± W, each dz thick
    setup.period = m->spec.period;
    // Tukey taper 10 % (wall_burst.h: the start taper sees only the quiet lead). Longer tapers lower the
    // continuum's leakage floor but weigh the lattice's dispersed tail differently at near and far
    // receivers (docs/seed_experiments.md gives both for seed_fig4_periodic).
    setup.taper = 0.1;
    if (freqs.empty()) {
      f_top = 0.25 / dt;
      for (int i = 1; i <= 300; ++i) freqs.push_back(f_top * i / 300.0);
    }
    if (!walls && p.n_l() < 3) {
      out["notes"].push_back(m->label + ": records only its probe planes, the first at the perturbed layer: no two receivers downstream");
      continue;
    }
    an::WallBurstResult r;
    try {
      r = walls ? an::measure_wall_burst(p, setup, freqs) : an::measure_periodic_pulse(p, setup, freqs);
    } catch (const gw::InputError& e) {
      out["notes"].push_back(m->label + ": no attenuation (" + std::string(e.what()) + ")");
      continue;
    }
    double peak = 0;
    for (const an::AttenuationPoint& q : r.points) peak = std::max(peak, q.sender_amplitude);
    std::vector<double> f, amp, alpha, vp, vg;
    for (const an::AttenuationPoint& q : r.points) {
      // Two periods or more inside the window: below, the window's own spectral width (~1/T) dominates.
      if (q.sender_amplitude < kBandLevel * peak || q.frequency * r.window_length < 2.0) continue;
      f.push_back(q.frequency), amp.push_back(q.sender_amplitude), alpha.push_back(q.alpha);
      vp.push_back(q.phase_velocity), vg.push_back(q.group_velocity);
    }
    // The first model's band (the DEM: beyond it the lattice passes nothing) bounds the others'.
    if (!out["models"].empty()) {
      const double f_cap = out["models"].front()["frequency"].back().get<double>();
      while (!f.empty() && f.back() > f_cap) f.pop_back(), amp.pop_back(), alpha.pop_back(), vp.pop_back(), vg.pop_back();
    }
    if (f.empty()) continue;
    out["models"].push_back({{"model", m->label}, {"source", walls ? "driven wall" : "perturbed layer"},
                             {"taper", setup.taper},
                             {"receivers", r.receivers.size()}, {"first_receiver", r.receivers.front()},
                             {"distance", r.distance}, {"window_seconds", r.window_length},
                             {"record_limited", r.record_limited}, {"reference_speed", c_ref}, {"frequency", f},
                             {"sender_amplitude", amp}, {"alpha", alpha}, {"phase_velocity", nullable(vp)},
                             {"group_velocity", nullable(vg)}});
  }
  if (out["models"].empty()) return out;
  // References on the band the models show.
  double f_lo = 1e300, f_hi = 0;
  for (const json& m : out["models"]) {
    f_lo = std::min(f_lo, m["frequency"].front().get<double>());
    f_hi = std::max(f_hi, m["frequency"].back().get<double>());
  }
  // The chain's reference stops at 0.95 of its zone-edge frequency (above, the wave is evanescent).
  double omega_limit = 1e300;
  const auto curve = [&](const std::string& label, const auto& wave_of) {
    std::vector<double> f, alpha, vp;
    for (int i = 0; i <= 200; ++i) {
      const double fi = f_lo + (f_hi - f_lo) * i / 200.0;
      const an::DampedWave wv = wave_of(2 * kPi * fi);
      const double w = 2 * kPi * fi;
      if (!(wv.wavenumber > 0) || w > omega_limit) continue;  // only propagating waves
      f.push_back(fi), alpha.push_back(wv.alpha), vp.push_back(wv.phase_velocity);
    }
    out["references"].push_back({{"label", label}, {"frequency", f}, {"alpha", alpha}, {"phase_velocity", vp}});
  };
  if (fabric && fabric->n_particles() > 0) {
    try {
      const an::LayerChain chain = an::layer_chain(*fabric, fabric->n_particles() / 2, models.front()->probes.axis);
      omega_limit = 0.95 * chain.omega_max();
      curve("layer chain of the DEM contacts (exact for the lattice)", [&](double w) { return an::chain_wave(chain, w); });
    } catch (const gw::InputError&) {
      out["notes"].push_back("not a layered lattice along the axis: no exact chain reference");
    }
  }
  omega_limit = 1e300;
  if (continuum)
    curve(continuum->viscosity > 0 ? "Kelvin–Voigt continuum (its C, eta, rho)" : "elastic continuum (no viscosity: alpha = 0)",
          [&](double w) { return an::kelvin_voigt_wave(continuum->modulus, continuum->viscosity, continuum->rho, w); });
  return out;
}

std::optional<KelvinVoigt> continuum_material(const ModelProbes& cont, int axis, int component) {
  const std::optional<gw::continuum_h5::Model>& m = cont.continuum;
  if (!m) return std::nullopt;
  // The modulus of a plane wave along `axis` polarized along `component`: C_{a c a c} in Voigt form.
  static const int voigt[3][3] = {{0, 5, 4}, {5, 1, 3}, {4, 3, 2}};
  const auto v = static_cast<std::size_t>(voigt[axis][component]);
  KelvinVoigt kv;
  kv.modulus = m->c[v * 6 + v];
  kv.viscosity = m->eta.empty() ? 0.0 : m->eta[v * 6 + v];
  kv.rho = m->rho;
  return kv;
}

}  // namespace report
