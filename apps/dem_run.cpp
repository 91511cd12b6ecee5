// dem_run: runs one DEM scene (or a sweep of one key over a list of values) and writes run.h5
// (docs/hdf5_schema.md; a sweep writes one group per value under /sweep).
//   dem_run SCENE.toml -o run.h5 [--set key=value ...] [--sweep key=v1,v2,...] [--summary FILE.json]
// Exit codes: 0 ok, 2 bad input, 3 I/O error, 4 numerical blow-up (the output written so far is kept).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "apps/command_line.h"
#include "common/app_errors.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"
#include "common/scene.h"
#include "common/temp_output.h"
#include "dem/contact_params.h"
#include "dem/energy_balance.h"
#include "dem/engine.h"
#include "dem/run_driver.h"
#include "dem/run_writer.h"
#include "dem/stability.h"
#include "run_speeds.h"

namespace {

struct Options {
  std::string scene, output = "run.h5", summary, sweep;
  std::vector<std::string> sets;
  bool progress = false, quiet = false, allow_unstable = false;
};

/// Runs the scene with `sets` and writes it under `group` of `file`; returns the summary.
nlohmann::json run_one(const Options& o, const std::vector<std::string>& sets, gw::h5::File& file,
                       const std::string& group, std::string* scene_text) {
  gw::Scene scene = gw::Scene::from_file(o.scene, sets);
  *scene_text = scene.text();
  gw::dem::System sys;
  gw::dem::RunSettings rs;
  gw::dem::setup_from_scene(scene, sys, rs);
  if (o.allow_unstable) rs.allow_unstable_dt = true;
  const double m_ref = *std::min_element(sys.particles.mass.begin(), sys.particles.mass.end());
  const double t_c = gw::dem::contact_time(sys.params.k_n, sys.params.gamma_n, 0.5 * m_ref);
  const double r = gw::dem::restitution(sys.params.k_n, sys.params.gamma_n, 0.5 * m_ref);
  { gw::dem::Engine prepare(sys, rs.dt); }  // builds the contact network that the estimate reads
  const gw::dem::StabilityReport st = gw::dem::estimate_stability(sys);
  if (!o.quiet && !rs.preparation.empty()) std::printf("%s\n", rs.preparation.c_str());
  if (!o.quiet)
    std::printf("scene %s: %zu particles, t_c = %.4e s, r = %.4f, omega_max = %.4e rad/s (translations %.4e, "
                "rotations %.4e), stable dt < %.4e s, dt = %.4e s (t_c/%.1f)\n",
                rs.name.c_str(), sys.particles.size(), t_c, r, st.omega_max, st.omega_translation,
                st.omega_rotation, st.dt_critical, rs.dt, t_c / rs.dt);
  if (rs.dt > st.dt_critical && !rs.allow_unstable_dt) {
    char msg[480];
    std::snprintf(msg, sizeof msg,
                  "dt = %.4e s is above the stability limit %.4e s (2/omega_max = %.4e s reduced by the dashpots, "
                  "top-mode damping ratio %.3f; omega_max = %.4e rad/s: translations %.4e, rotations %.4e; "
                  "t_c = %.4e s); set time.allow_unstable_dt = true or pass --allow-unstable-dt to insist",
                  rs.dt, st.dt_critical, st.dt_critical_undamped, st.zeta_max, st.omega_max, st.omega_translation,
                  st.omega_rotation, t_c);
    throw gw::InputError(o.scene, "time.dt", msg);
  }
  const bool show = !o.quiet && (o.progress || isatty(STDERR_FILENO));
  const auto t0 = std::chrono::steady_clock::now();
  auto progress = [&](std::int64_t k, std::int64_t n) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "\r  step %lld/%lld  t = %.4e s  %5.1f%%  ETA %.1f s   ", static_cast<long long>(k),
                 static_cast<long long>(n), sys.time, 100.0 * double(k) / double(n), el * double(n - k) / double(k));
    if (k == n) std::fputc('\n', stderr);
  };
  gw::dem::RunRecord rec;
  const gw::dem::RunResult res = gw::dem::run_simulation(sys, rs, rec, show ? gw::dem::ProgressFn(progress) : nullptr);
  gw::dem::write_run(file, sys, rs, rec, res, t_c, r, group);
  const double ns =
      res.steps_done ? 1e9 * res.wall_seconds / (double(res.steps_done) * double(sys.particles.size())) : 0;
  nlohmann::json j = {{"scene", rs.name}, {"t_c", t_c}, {"restitution", r}, {"dt", rs.dt},
                      {"dt_critical", st.dt_critical}, {"dt_critical_undamped", st.dt_critical_undamped},
                      {"omega_max", st.omega_max}, {"omega_translation", st.omega_translation},
                      {"omega_rotation", st.omega_rotation}, {"n_particles", sys.particles.size()},
                      {"n_contacts", sys.counters.n_contacts}, {"n_wall_contacts", sys.counters.n_wall_contacts},
                      {"n_steps", res.steps_done}, {"wall_seconds", res.wall_seconds}, {"ns_per_particle_step", ns},
                      {"n_neighbour_builds", res.n_rebuilds}, {"contacts_opened", res.n_contacts_initial - res.n_contacts_min},
                      {"contacts_max_sliding", res.n_sliding_max}, {"energy_initial", res.energy_initial},
                      {"energy_final", res.energy_final}, {"completed", !res.blew_up}, {"kernel", "velocity Verlet"}};
  j["wave_speeds"] = wave_speeds_json(wave_probe_pairs(sys, rs, rec));
  const gw::dem::EnergyBalance bal = gw::dem::energy_balance(rec, res.energy_static);
  if (!rec.energy_time.empty())  // E(t) + D(t) − W(t) − E0 (energy_balance.h)
    j["energy_balance"] = {{"dissipated_dashpot", rec.dissipated_dashpot.back()},
                           {"dissipated_sliding", rec.dissipated_sliding.back()}, {"input", bal.input},
                           {"residual_max_abs", bal.max_abs}, {"residual_final", bal.final},
                           {"residual_relative", bal.relative()}, {"drift", bal.drift}};
  if (res.blew_up) j["stop_reason"] = res.message;
  if (!o.quiet) {
    std::printf("%lld steps in %.3f s: %.1f ns per particle-step; contacts %zu (particle) + %zu (wall); "
                "neighbour rebuilds %zu\nlinear response: %zu contacts opened, at most %zu at the Coulomb limit; "
                "energy %.6e -> %.6e J\n",
                static_cast<long long>(res.steps_done), res.wall_seconds, ns, sys.counters.n_contacts,
                sys.counters.n_wall_contacts, res.n_rebuilds, res.n_contacts_initial - res.n_contacts_min,
                res.n_sliding_max, res.energy_initial, res.energy_final);
    if (!rec.energy_time.empty())
      std::printf("energy balance E + D - W - E0: dissipated %.4e J (dashpots %.4e, sliding %.4e); residual max "
                  "%.3e J = %.2e of the input %.4e J, final %.3e J, drift %.3e J\n",
                  bal.dissipated, rec.dissipated_dashpot.back(), rec.dissipated_sliding.back(), bal.max_abs,
                  bal.relative(), bal.input, bal.final, bal.drift);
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
  return j;
}

/// "key=v1,v2,..." -> key and values (each a TOML value).
std::pair<std::string, std::vector<std::string>> parse_sweep(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw gw::InputError("", "--sweep", "expected key=v1,v2,... (e.g. material.mu=0,0.001,0.01)");
  std::vector<std::string> values;
  std::string rest = arg.substr(eq + 1), item;
  std::stringstream ss(rest);
  while (std::getline(ss, item, ',')) values.push_back(item);
  return {arg.substr(0, eq), values};
}

int run(const Options& o) {
  gw::TempOutput out(o.output);
  nlohmann::json summary;
  bool blew_up = false;
  {
    gw::h5::File f(out.path(), gw::h5::File::Mode::kCreate);
    std::string text, sets;
    for (const auto& s : o.sets) sets += s + "\n";
    if (o.sweep.empty()) {
      summary = run_one(o, o.sets, f, "", &text);
      blew_up = !summary["completed"].get<bool>();
    } else {
      const auto [key, values] = parse_sweep(o.sweep);
      f.set_attr("sweep", "key", key);
      std::string joined;
      summary = {{"sweep_key", key}, {"runs", nlohmann::json::array()}};
      for (std::size_t k = 0; k < values.size() && !blew_up; ++k) {
        std::vector<std::string> run_sets = o.sets;
        run_sets.push_back(key + "=" + values[k]);
        char group[32];
        std::snprintf(group, sizeof group, "sweep/%03zu", k);
        if (!o.quiet) std::printf("--- sweep %s = %s\n", key.c_str(), values[k].c_str());
        nlohmann::json j = run_one(o, run_sets, f, group, &text);
        f.set_attr(group, "sweep_value", values[k]);
        j["sweep_value"] = values[k];
        blew_up = !j["completed"].get<bool>();
        summary["runs"].push_back(j);
        joined += (joined.empty() ? "" : ",") + values[k];
      }
      f.set_attr("sweep", "values", joined);
      sets += "--sweep " + o.sweep + "\n";
    }
    gw::write_provenance(f, "dem_run", o.scene, text, sets);
    f.close();
  }
  out.commit();
  summary["output"] = o.output;
  if (!o.summary.empty()) gw::write_summary_file(o.summary, summary.dump(2));
  if (!o.quiet) std::printf("wrote %s\n", o.output.c_str());
  if (blew_up) {
    std::fprintf(stderr, "dem_run: numerical blow-up; the output up to that step was kept in %s\n", o.output.c_str());
    return gw::kExitNumerical;
  }
  return gw::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dem_run: discrete element simulation of one grainwave scene"};
  Options o;
  app.add_option("scene", o.scene, "scene file (TOML, see docs/scene_keys.md)")->required();
  app.add_option("-o,--output", o.output, "output HDF5 file (written atomically)");
  app.add_option("--set", o.sets, "override a scene key: key=value (TOML value), repeatable");
  app.add_option("--sweep", o.sweep, "run once per value of a key, into one file: key=v1,v2,... (e.g. material.mu=0,0.01)");
  app.add_option("--summary", o.summary, "write the summary as JSON to this file");
  app.add_flag("--progress", o.progress, "show the progress bar even when stderr is not a terminal");
  app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
  app.add_flag("--allow-unstable-dt", o.allow_unstable, "run even if dt exceeds the stability limit");
  app.set_version_flag("--version", std::string("dem_run ") + gw::version_string() + " (" + gw::git_describe() + ")");
  if (const auto code = gw::apps::parse_command_line(app, argc, argv)) return *code;
  return gw::run_reporting_errors("dem_run", [&] { return run(o); });
}
