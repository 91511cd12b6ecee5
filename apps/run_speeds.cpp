#include "run_speeds.h"

#include <cmath>

namespace {

using gw::analysis::ProbePair;

/// A layer signal: which series and which component.
struct Signal {
  enum class Kind { kStress, kVelocity, kAngularVelocity } kind = Kind::kStress;
  int component = 2;  // Voigt index for stress (xx,yy,zz,yz,xz,xy), axis for vectors
  std::string name;
};

/// The signal at one layer over time.
std::vector<double> layer_series(const gw::dem::RunRecord& r, std::size_t n_layers, std::size_t layer,
                                 const Signal& sig) {
  std::vector<double> out;
  const std::size_t nt = r.probe_time.size();
  for (std::size_t t = 0; t < nt; ++t) {
    if (sig.kind == Signal::Kind::kStress) out.push_back(r.layer_stress[(t * n_layers + layer) * 6 + sig.component]);
    else if (sig.kind == Signal::Kind::kVelocity) out.push_back(r.layer_velocity[(t * n_layers + layer) * 3 + sig.component]);
    else out.push_back(r.layer_angular_velocity[(t * n_layers + layer) * 3 + sig.component]);
  }
  return out;
}

std::size_t nearest_layer(const gw::dem::Slabs& slabs, double z) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < slabs.size(); ++k)
    if (std::abs(slabs.centre(k) - z) < std::abs(slabs.centre(best) - z)) best = k;
  return best;
}

/// Which signal: the scene's probes.signal, or from the perturbation: the layer velocity along the shift or
/// kick (P: v_z, S: v_x or v_y), the angular velocity about the spin axis. The layer-averaged stress at the
/// perturbed layer itself is a poor sender signal: its contacts above and below change with opposite
/// signs and cancel to first order, while its velocity carries the pulse.
Signal choose_signal(const gw::dem::RunSettings& rs) {
  std::string name = rs.probe_signal;
  if (name == "auto") {
    const auto& p = rs.perturbation;
    const char axis = "xyz"[p.direction];
    name = (p.kind == gw::dem::LayerPerturbation::Kind::kSpin ? "omega_" : "v_") + std::string(1, axis);
  }
  Signal sig;
  sig.name = name;
  if (name.rfind("sigma_", 0) == 0) {
    sig.kind = Signal::Kind::kStress;
    sig.component = name == "sigma_zz" ? 2 : (name == "sigma_xz" ? 4 : 3);  // Voigt xx,yy,zz,yz,xz,xy
  } else {
    sig.kind = name.rfind("omega_", 0) == 0 ? Signal::Kind::kAngularVelocity : Signal::Kind::kVelocity;
    sig.component = name.back() - 'x';
  }
  return sig;
}

}  // namespace

std::vector<ProbePair> wave_probe_pairs(const gw::dem::System& s, const gw::dem::RunSettings& rs,
                                        const gw::dem::RunRecord& r) {
  std::vector<ProbePair> out;
  const std::size_t nt = r.probe_time.size();
  if (nt < 16) return out;
  const double dt_probe = r.probe_time[1] - r.probe_time[0];
  const bool agitated = std::any_of(s.walls.begin(), s.walls.end(),
                                    [](const gw::dem::Wall& w) { return w.kind == gw::dem::Wall::Kind::kMoving; });
  if (s.walls.size() == 2 && agitated) {
    const std::size_t a = s.walls[0].kind == gw::dem::Wall::Kind::kMoving ? 0 : 1, b = 1 - a;
    ProbePair p;
    for (std::size_t t = 0; t < nt; ++t) {
      p.s0.push_back(r.wall_stress[t * 2 + a]);
      p.s1.push_back(r.wall_stress[t * 2 + b]);
    }
    p.sampling = {r.probe_time[0], dt_probe};
    p.position0 = s.walls[a].position0;
    p.position1 = s.walls[b].position0;
    p.extra_path = 2.0 * std::abs(p.position1 - p.position0);  // the echo from the receiver comes 2L later
    p.signal = "wall sigma_n (" + s.walls[a].name + " -> " + s.walls[b].name + ")";
    out.push_back(p);
  }
  if (rs.probe_positions.size() == 2 && rs.slabs.size() > 0 && !r.layer_stress.empty()) {
    const Signal sig = choose_signal(rs);
    const std::size_t l0 = nearest_layer(rs.slabs, rs.probe_positions[0]);
    const std::size_t l1 = nearest_layer(rs.slabs, rs.probe_positions[1]);
    ProbePair p;
    p.s0 = layer_series(r, rs.slabs.size(), l0, sig);
    p.s1 = layer_series(r, rs.slabs.size(), l1, sig);
    p.sampling = {r.probe_time[0], dt_probe};
    p.position0 = rs.slabs.centre(l0);
    p.position1 = rs.slabs.centre(l1);
    const double d = std::abs(p.position1 - p.position0), L = s.box.length(rs.slabs.axis);
    // Periodic column: the pulse running the other way arrives after L − d; between walls, the echo.
    p.extra_path = s.box.periodic[rs.slabs.axis] ? L - 2.0 * d : 2.0 * d;
    p.signal = sig.name + " (layers " + std::to_string(l0) + " -> " + std::to_string(l1) + ")";
    if (p.extra_path > 0) out.push_back(p);
  }
  return out;
}

nlohmann::json wave_speeds_json(const std::vector<ProbePair>& pairs) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& pair : pairs)
    for (const auto& r : gw::analysis::probe_wave_speeds(pair)) {
      nlohmann::json j = {{"signal", r.signal}, {"method", gw::analysis::method_name(r.tof.method)}};
      if (r.ok) {
        j.update({{"position0", r.tof.position0}, {"position1", r.tof.position1}, {"time0", r.tof.time0},
                  {"time1", r.tof.time1}, {"delay", r.tof.delay}, {"speed", r.tof.speed},
                  {"speed_uncertainty", r.tof.speed_uncertainty}});
      } else {
        j["error"] = r.error;
      }
      arr.push_back(j);
    }
  return arr;
}
