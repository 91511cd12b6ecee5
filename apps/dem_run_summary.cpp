#include "dem_run_summary.h"

#include <cstdio>
#include <string>

#include "run_speeds.h"

namespace gw::apps {

nlohmann::json dem_run_summary(const gw::dem::System& s, const gw::dem::RunSettings& rs, const gw::dem::RunRecord& rec,
                               const gw::dem::RunResult& res, const gw::dem::StabilityReport& st, double t_c, double r) {
  const double ns =
      res.steps_done ? 1e9 * res.wall_seconds / (double(res.steps_done) * double(s.particles.size())) : 0;
  nlohmann::json j = {{"scene", rs.name}, {"t_c", t_c}, {"restitution", r}, {"dt", rs.dt},
                      {"dt_critical", st.dt_critical}, {"dt_critical_undamped", st.dt_critical_undamped},
                      {"omega_max", st.omega_max}, {"omega_translation", st.omega_translation},
                      {"omega_rotation", st.omega_rotation}, {"n_particles", s.particles.size()},
                      {"n_contacts", s.counters.n_contacts}, {"n_wall_contacts", s.counters.n_wall_contacts},
                      {"n_steps", res.steps_done}, {"wall_seconds", res.wall_seconds}, {"ns_per_particle_step", ns},
                      {"n_neighbour_builds", res.n_rebuilds}, {"contacts_opened", res.n_contacts_initial - res.n_contacts_min},
                      {"contacts_max_sliding", res.n_sliding_max}, {"energy_initial", res.energy_initial},
                      {"energy_final", res.energy_final}, {"completed", res.completed()}, {"kernel", "velocity Verlet"}};
  j["wave_speeds"] = wave_speeds_json(wave_probe_pairs(s, rs, rec));
  if (!res.completed()) j["stop_reason"] = res.message;
  if (res.stop_signal) j["stop_signal"] = res.stop_signal;
  return j;
}

void print_dem_run_summary(const nlohmann::json& j) {
  std::printf("%lld steps in %.3f s: %.1f ns per particle-step; contacts %zu (particle) + %zu (wall); "
              "neighbour rebuilds %zu\nlinear response: %zu contacts opened, at most %zu at the Coulomb limit; "
              "energy %.6e -> %.6e J\n",
              j["n_steps"].get<long long>(), j["wall_seconds"].get<double>(), j["ns_per_particle_step"].get<double>(),
              j["n_contacts"].get<std::size_t>(), j["n_wall_contacts"].get<std::size_t>(),
              j["n_neighbour_builds"].get<std::size_t>(), j["contacts_opened"].get<std::size_t>(),
              j["contacts_max_sliding"].get<std::size_t>(), j["energy_initial"].get<double>(),
              j["energy_final"].get<double>());
  for (const auto& w : j["wave_speeds"]) {
    if (w.contains("error")) {
      std::printf("  wave speed %-34s %-18s failed: %s\n", w["signal"].get<std::string>().c_str(),
                  w["method"].get<std::string>().c_str(), w["error"].get<std::string>().c_str());
      continue;
    }
    std::printf("  wave speed %-34s %-18s z %.4f -> %.4f m, t %.4e -> %.4e s: %.2f +- %.2f m/s\n",
                w["signal"].get<std::string>().c_str(), w["method"].get<std::string>().c_str(),
                w["position0"].get<double>(), w["position1"].get<double>(), w["time0"].get<double>(),
                w["time1"].get<double>(), w["speed"].get<double>(), w["speed_uncertainty"].get<double>());
  }
}

}  // namespace gw::apps
