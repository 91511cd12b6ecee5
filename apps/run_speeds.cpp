#include "run_speeds.h"

#include "analysis/probe_pairs.h"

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
  return an::probe_pairs(probe_series_of(s, rs, r), spec);
}

nlohmann::json wave_speeds_json(const std::vector<an::ProbePair>& pairs) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& pair : pairs)
    for (const auto& r : an::probe_wave_speeds(pair)) {
      nlohmann::json j = {{"signal", r.signal}, {"method", an::method_name(r.tof.method)}};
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
