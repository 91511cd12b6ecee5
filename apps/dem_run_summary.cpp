#include "dem_run_summary.h"

#include <cstdio>
#include <string>

#include "dem/energy_balance.h"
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
  const gw::dem::EnergyBalance bal = gw::dem::energy_balance(rec, res.energy_static);
  if (!rec.energy_time.empty())  // E(t) + D(t) − W(t) − E0 (energy_balance.h)
    j["energy_balance"] = {{"dissipated_dashpot", rec.dissipated_dashpot.back()},
                           {"dissipated_sliding", rec.dissipated_sliding.back()}, {"dissipated", bal.dissipated},
                           {"input", bal.input}, {"residual_max_abs", bal.max_abs}, {"residual_final", bal.final},
                           {"residual_relative", bal.relative()}, {"drift", bal.drift}};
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
  if (j.contains("energy_balance")) {
    const auto& b = j["energy_balance"];
    std::printf("energy balance E + D - W - E0: dissipated %.4e J (dashpots %.4e, sliding %.4e); residual max "
                "%.3e J = %.2e of the input %.4e J, final %.3e J, drift %.3e J\n",
                b["dissipated"].get<double>(), b["dissipated_dashpot"].get<double>(),
                b["dissipated_sliding"].get<double>(), b["residual_max_abs"].get<double>(),
                b["residual_relative"].get<double>(), b["input"].get<double>(), b["residual_final"].get<double>(),
                b["drift"].get<double>());
  }
  for (const auto& w : j["wave_speeds"]) {
    const char* why = w.contains("error") ? "error" : (w.contains("reason") ? "reason" : nullptr);
    if (why) {  // failed, no arrival, or a precursor (run_speeds.h)
      std::printf("  wave speed %-34s %-18s %s: %s\n", w["signal"].get<std::string>().c_str(),
                  w["method"].get<std::string>().c_str(),
                  w.contains("error") ? "failed" : (w.value("arrival", true) ? "precursor" : "no speed"),
                  w[why].get<std::string>().c_str());
      continue;
    }
    std::printf("  wave speed %-34s %-18s z %.4f -> %.4f m, t %.4e -> %.4e s: %.2f +- %.2f m/s\n",
                w["signal"].get<std::string>().c_str(), w["method"].get<std::string>().c_str(),
                w["position0"].get<double>(), w["position1"].get<double>(), w["time0"].get<double>(),
                w["time1"].get<double>(), w["speed"].get<double>(), w["speed_uncertainty"].get<double>());
  }
}

}  // namespace gw::apps
