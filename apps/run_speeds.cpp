#include "run_speeds.h"

#include "analysis/group_velocity.h"
#include "analysis/probe_pairs.h"
#include "dem/diagnostics.h"

namespace {

namespace an = gw::analysis;

/// The run's probes as the analysis reads them back from run.h5 (docs/hdf5_schema.md /probes).
an::ProbeSeries probe_series_of(const gw::dem::System& s, const gw::dem::RunSettings& rs, const gw::dem::RunRecord& r) {
  an::ProbeSeries p;
  p.axis = rs.slabs.axis;
  p.time = r.probe_time;
  for (std::size_t l = 0; l < rs.slabs.size() && !r.layer_stress.empty(); ++l) {
    p.z.push_back(rs.slabs.centre(l));
    p.thickness.push_back(rs.slabs.thickness(l));
  }
  p.stress = r.layer_stress;
  p.displacement = r.layer_displacement;
  p.velocity = r.layer_velocity;
  p.angular_velocity = r.layer_angular_velocity;
  for (const gw::dem::Wall& w : s.walls) p.walls.names.push_back(w.name);
  p.walls.sigma_n = r.wall_stress;
  p.walls.position = r.wall_position;
  p.source = rs.source_position();
  return p;
}

/// The run's final contact network as the analysis reads it from run.h5 (/particles, /box, /fabric).
an::Fabric analysis_fabric(const gw::dem::System& s) {
  an::Fabric f;
  const auto v = [](const gw::Vec3& x) { return Eigen::Vector3d(x.x, x.y, x.z); };
  for (std::size_t i = 0; i < s.particles.size(); ++i) f.position.push_back(v(s.box.wrap(s.particles.position[i])));
  f.radius = s.particles.radius;
  f.mass = s.particles.mass;
  f.lo = v(s.box.lo), f.hi = v(s.box.hi);
  f.periodic = {s.box.periodic[0], s.box.periodic[1], s.box.periodic[2]};
  const bool fr = s.frictional();
  for (const gw::dem::FabricContact& c : gw::dem::extract_fabric(s).contacts) {
    an::Contact a;
    a.i = c.i, a.j = c.j, a.branch = v(c.branch), a.normal = v(c.normal), a.overlap = c.overlap, a.f_n = c.f_n;
    a.f_t = v(c.f_t), a.k_n = c.k_n, a.k_t = fr ? c.k_t : 0.0, a.sliding = c.sliding;
    f.contacts.push_back(a);
  }
  return f;
}

}  // namespace

std::vector<an::ProbePair> wave_probe_pairs(const gw::dem::System& s, const gw::dem::RunSettings& rs,
                                            const gw::dem::RunRecord& r) {
  an::PairSpec spec;
  spec.positions = rs.probe_positions;
  const bool spin = rs.perturbation.kind == gw::dem::LayerPerturbation::Kind::kSpin;
  spec.signal = an::parse_layer_signal(an::resolve_signal(rs.probe_signal, spin, rs.perturbation.direction));
  for (const gw::dem::Wall& w : s.walls) spec.wall_drive |= w.kind == gw::dem::Wall::Kind::kMoving;
  spec.periodic = s.box.periodic[rs.slabs.axis];
  spec.period = s.box.length(rs.slabs.axis);
  std::vector<an::ProbePair> pairs = an::probe_pairs(probe_series_of(s, rs, r), spec);
  if (!pairs.empty()) an::bound_pair_speeds(pairs, analysis_fabric(s), spec, rs.slabs.axis);
  return pairs;
}

nlohmann::json wave_speeds_json(const std::vector<an::ProbePair>& pairs) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& pair : pairs)
    for (const auto& r : an::probe_wave_speeds(pair)) {
      nlohmann::json j = {{"signal", r.signal}, {"method", an::method_name(r.tof.method)}};
      if (pair.v_max > 0) j["v_group_max"] = pair.v_max;
      else if (pair.v_precursor > 0) j["v_precursor_bound"] = pair.v_precursor;
      if (r.no_arrival) {
        j.update({{"arrival", false}, {"reason", r.reason}});
      } else if (r.ok && r.precursor) {  // not a speed: its value under its own name
        j.update({{"arrival", true}, {"kind", "precursor"}, {"precursor_speed", r.tof.speed},
                  {"position0", r.tof.position0}, {"position1", r.tof.position1}, {"reason", r.reason}});
      } else if (r.ok) {
        j["arrival"] = true;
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
