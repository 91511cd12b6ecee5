#include "analysis/probe_pairs.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "common/scene.h"

namespace gw::analysis {

LayerSignal parse_layer_signal(const std::string& name, const std::string& key) {
  LayerSignal s;
  s.name = name;
  if (name == "sigma_zz" || name == "sigma_xz" || name == "sigma_yz") {
    s.field = ProbeField::kStress;
    s.component = name == "sigma_zz" ? 2 : (name == "sigma_xz" ? 4 : 3);  // Voigt xx, yy, zz, yz, xz, xy
    return s;
  }
  const bool omega = name.rfind("omega_", 0) == 0, v = name.rfind("v_", 0) == 0;
  const char axis = name.empty() ? '?' : name.back();
  if ((omega && name.size() == 7) || (v && name.size() == 3)) {
    if (axis >= 'x' && axis <= 'z') {
      s.field = omega ? ProbeField::kAngularVelocity : ProbeField::kVelocity;
      s.component = axis - 'x';
      return s;
    }
  }
  throw InputError("", key, "'" + name + "' is not one of sigma_zz, sigma_xz, sigma_yz, v_x, v_y, v_z, omega_x, omega_y, omega_z");
}

std::string resolve_signal(const std::string& signal, bool spin, int direction) {
  if (signal != "auto") return signal;
  return (spin ? "omega_" : "v_") + std::string(1, "xyz"[direction]);
}

PairSpec pair_spec(Scene& scene, bool periodic, double period) {
  PairSpec spec;
  spec.periodic = periodic;
  spec.period = period;
  if (scene.has("probes.positions"))
    spec.positions = scene.get_double_list("probes.positions", {}, Range{}, "m");
  const bool spin = scene.get_string("perturbation.type", "", {}) == "layer_spin";
  const std::string axis = scene.get_string("perturbation.direction", spin ? "x" : "z", {"x", "y", "z"});
  spec.signal = parse_layer_signal(resolve_signal(scene.get_string("probes.signal", "auto", {}), spin, axis[0] - 'x'));
  for (const char* wall : {"walls.bottom.kind", "walls.top.kind"})
    if (scene.has(wall) && scene.get_string(wall, "", {}) == "moving") spec.wall_drive = true;
  return spec;
}

std::vector<ProbePair> probe_pairs(const ProbeSeries& pr, const PairSpec& spec) {
  std::vector<ProbePair> out;
  const std::size_t nt = pr.n_t();
  if (nt < 16) return out;
  const Sampling sampling{pr.time[0], pr.time[1] - pr.time[0]};
  const WallSeries& w = pr.walls;
  if (spec.wall_drive && w.n_w() == 2) {
    const std::size_t a = w.driven(), b = 1 - a;
    {
      ProbePair p;
      p.s0 = w.stress_of(a);
      p.s1 = w.stress_of(b);
      p.sampling = sampling;
      p.position0 = w.position[a];
      p.position1 = w.position[b];
      p.extra_path = 2.0 * std::abs(p.position1 - p.position0);  // the echo from the receiver comes 2L later
      p.signal = "wall sigma_n (" + w.names[a] + " -> " + w.names[b] + ")";
      out.push_back(p);
    }
  }
  if (spec.positions.size() == 2 && pr.n_l() > 0) {
    std::size_t width = 3;
    const std::vector<double>* field = &probe_field(pr, spec.signal.field, &width);
    if (field->size() != nt * pr.n_l() * width) return out;  // e.g. no angular velocities in a continuum file
    const std::size_t l0 = pr.nearest_layer(spec.positions[0]), l1 = pr.nearest_layer(spec.positions[1]);
    const auto c = static_cast<std::size_t>(spec.signal.component);
    ProbePair p;
    p.s0 = pr.layer_series(*field, width, l0, c);
    p.s1 = pr.layer_series(*field, width, l1, c);
    p.sampling = sampling;
    p.position0 = pr.z[l0];
    p.position1 = pr.z[l1];
    const double d = std::abs(p.position1 - p.position0);
    // Periodic column: the pulse running the other way round from the source reaches the receiver after
    // L − d_r instead of d_r (d_r: source to receiver through the sender), extra = L − 2 d_r; with no
    // source recorded (ProbeSeries::source) the sender is taken as the source. A sender that the pulse
    // reaches after the receiver gives no pair. Between walls, the echo from the receiver's side.
    if (spec.periodic) {
      const double zs = std::isfinite(pr.source) ? pr.source : p.position0, L = spec.period;
      const double dir = p.position1 >= p.position0 ? 1.0 : -1.0;
      const auto along = [zs, L, dir](double z) {  // distance from the source in the direction of travel
        const double x = std::fmod(dir * (z - zs), L);
        return x < 0 ? x + L : x;
      };
      const double d_r = along(p.position1);
      p.extra_path = along(p.position0) <= d_r ? L - 2.0 * d_r : 0.0;
      p.source_distance = d_r;
    } else {
      p.extra_path = 2.0 * d;
    }
    p.signal = spec.signal.name + " (layers " + std::to_string(l0) + " -> " + std::to_string(l1) + ")";
    if (p.extra_path > 0) out.push_back(p);
  }
  return out;
}

}  // namespace gw::analysis
