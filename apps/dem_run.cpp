// dem_run: runs one DEM scene (or a sweep of one key over a list of values) and writes run.h5
// (docs/hdf5_schema.md; a sweep writes one group per value under /sweep), and with output.snapshot_every
// the particle snapshots' XDMF file beside it (run.xdmf; run_sweep_000.xdmf per sweep value).
//   dem_run SCENE.toml -o run.h5 [--set key=value ...] [--sweep key=v1,v2,...] [--summary FILE.json]
//           [--checkpoint ck.h5 [--checkpoint-every N]]
//   dem_run --restart ck.h5 -o run.h5 [--checkpoint ck.h5 [--checkpoint-every N]] [--summary FILE.json]
// A restart continues the checkpointed run with its stored scene (no --set, --sweep or scene argument)
// and writes the run file the uninterrupted run would have written (dem/checkpoint.h). SIGINT or SIGTERM
// stops the run after the current step: the output up to that step is written (completed = false),
// and the checkpoint too when --checkpoint was given.
// Exit codes: 0 ok, 2 bad input, 3 I/O error, 4 numerical blow-up (the output written so far is kept),
// 128 + the signal number (130 SIGINT, 143 SIGTERM) for a run stopped by a signal, its output kept.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "apps/command_line.h"
#include "common/app_errors.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/memory_limit.h"
#include "common/provenance.h"
#include "common/scene.h"
#include "common/temp_output.h"
#include "dem/checkpoint.h"
#include "dem/contact_params.h"
#include "dem/engine.h"
#include "dem/run_driver.h"
#include "dem/run_writer.h"
#include "dem/snapshots.h"
#include "dem/stability.h"
#include "dem_run_disk.h"
#include "dem_run_summary.h"

namespace {

struct Options {
  std::string scene, output = "run.h5", summary, sweep, checkpoint, restart;
  std::vector<std::string> sets;
  std::int64_t checkpoint_every = 0;
  bool progress = false, quiet = false, allow_unstable = false;
};

/// The stability check at the start of a run: refuses an unstable dt with the numbers.
void check_stability(const Options& o, const gw::dem::RunSettings& rs, const gw::dem::StabilityReport& st, double t_c) {
  if (rs.dt <= st.dt_critical || rs.allow_unstable_dt) return;
  char msg[480];
  std::snprintf(msg, sizeof msg,
                "dt = %.4e s is above the stability limit %.4e s (2/omega_max = %.4e s reduced by the dashpots, "
                "top-mode damping ratio %.3f; omega_max = %.4e rad/s: translations %.4e, rotations %.4e; "
                "t_c = %.4e s); set time.allow_unstable_dt = true or pass --allow-unstable-dt to insist",
                rs.dt, st.dt_critical, st.dt_critical_undamped, st.zeta_max, st.omega_max, st.omega_translation,
                st.omega_rotation, t_c);
  throw gw::InputError(o.scene, "time.dt", msg);
}

/// XDMF files written beside the run file, committed with it.
using XdmfOutputs = std::vector<std::unique_ptr<gw::TempOutput>>;

/// Runs the scene with `sets` (or continues o.restart) and writes it under `group` of `file`; returns the
/// summary. `ck` receives the scene (for provenance and checkpoints), `xdmf` the snapshots' XDMF file.
nlohmann::json run_one(const Options& o, const std::vector<std::string>& sets, gw::h5::File& file,
                       const std::string& group, gw::dem::CheckpointScene* ck, XdmfOutputs* xdmf) {
  if (!o.restart.empty()) *ck = gw::dem::read_checkpoint_scene(o.restart);
  else *ck = gw::dem::CheckpointScene{o.scene, "", sets};
  gw::Scene scene = o.restart.empty() ? gw::Scene::from_file(o.scene, sets)
                                      : gw::Scene::from_string(ck->text, ck->file, ck->overrides);
  ck->text = scene.text();
  gw::dem::System sys;
  gw::dem::RunSettings rs;
  gw::dem::setup_from_scene(scene, sys, rs);
  if (o.allow_unstable) rs.allow_unstable_dt = true;
  gw::apps::check_snapshot_disk(ck->file, o.output,
                                {{sys.particles.size(), gw::dem::n_snapshots(rs.n_steps, rs.snapshot_every)}});
  const double m_ref = *std::min_element(sys.particles.mass.begin(), sys.particles.mass.end());
  const double t_c = gw::dem::contact_time(sys.params.k_n, sys.params.gamma_n, 0.5 * m_ref);
  const double r = gw::dem::restitution(sys.params.k_n, sys.params.gamma_n, 0.5 * m_ref);
  { gw::dem::Engine prepare(sys, rs.dt); }  // the contact network that the estimate reads; a restart's arrays
  gw::dem::RunRecord rec;
  gw::dem::RunResult so_far;
  gw::dem::StabilityReport st;
  if (o.restart.empty()) st = gw::dem::estimate_stability(sys);
  else gw::dem::read_checkpoint(o.restart, sys, rs, rec, so_far, st);  // the figures of the run's start
  if (!o.quiet && !rs.preparation.empty()) std::printf("%s\n", rs.preparation.c_str());
  if (!o.quiet)
    std::printf("scene %s: %zu particles, t_c = %.4e s, r = %.4f, omega_max = %.4e rad/s (translations %.4e, "
                "rotations %.4e), stable dt < %.4e s, dt = %.4e s (t_c/%.1f)\n",
                rs.name.c_str(), sys.particles.size(), t_c, r, st.omega_max, st.omega_translation,
                st.omega_rotation, st.dt_critical, rs.dt, t_c / rs.dt);
  rs.dt_critical = st.dt_critical;  // the run rechecks a Hertz–Mindlin packing's dt against it
  if (o.restart.empty()) check_stability(o, rs, st, t_c);
  else if (!o.quiet)
    std::printf("restarting from %s after step %lld of %lld\n", o.restart.c_str(),
                static_cast<long long>(so_far.steps_done), static_cast<long long>(rs.n_steps));
  const bool show = !o.quiet && (o.progress || isatty(STDERR_FILENO));
  const auto t0 = std::chrono::steady_clock::now();
  gw::dem::RunHooks hooks;
  hooks.stop_requested = gw::stop_signal;
  if (show)
    hooks.progress = [&](std::int64_t k, std::int64_t n) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double done = double(k - so_far.steps_done);
      std::fprintf(stderr, "\r  step %lld/%lld  t = %.4e s  %5.1f%%  ETA %.1f s   ", static_cast<long long>(k),
                   static_cast<long long>(n), sys.time, 100.0 * double(k) / double(n), el * double(n - k) / done);
      if (k == n) std::fputc('\n', stderr);
    };
  hooks.checkpoint_every = o.checkpoint_every;
  if (!o.checkpoint.empty())
    hooks.checkpoint = [&](const gw::dem::RunResult& res) { gw::dem::write_checkpoint(o.checkpoint, *ck, sys, rec, res, st); };
  const gw::dem::RunResult res = o.restart.empty() ? gw::dem::run_simulation(sys, rs, rec, hooks)
                                                   : gw::dem::resume_simulation(sys, rs, rec, so_far, hooks);
  if (res.stop_signal && hooks.checkpoint) hooks.checkpoint(res);  // at the step boundary where it stopped
  gw::dem::write_run(file, sys, rs, rec, res, t_c, r, group);
  if (rs.snapshot_every > 0) {
    std::string tag = group;
    std::replace(tag.begin(), tag.end(), '/', '_');
    const std::string h5_name = o.output.substr(o.output.find_last_of('/') + 1);  // relative to the XDMF file
    xdmf->push_back(std::make_unique<gw::TempOutput>(gw::dem::snapshot_xdmf_path(o.output, tag)));
    gw::write_text(*xdmf->back(), gw::dem::snapshot_xdmf(h5_name, group.empty() ? "" : group + "/",
                                                         sys.particles.size(), rec.snapshots.time), "XDMF file");
  }
  nlohmann::json j = gw::apps::dem_run_summary(sys, rs, rec, res, st, t_c, r);
  if (!o.restart.empty()) j["restarted_after_step"] = so_far.steps_done;
  if (!o.quiet) gw::apps::print_dem_run_summary(j);
  return j;
}

/// The combinations of options that a restart and checkpoints allow (gw::InputError otherwise).
void check_options(const Options& o) {
  auto refuse = [](const std::string& what) { throw gw::InputError("", "", what); };
  if (o.restart.empty() && o.scene.empty()) refuse("a scene file (or --restart CHECKPOINT) is required");
  if (!o.restart.empty() && !o.scene.empty())
    refuse("--restart takes the scene from the checkpoint: give no scene file");
  if (!o.restart.empty() && (!o.sets.empty() || !o.sweep.empty()))
    refuse("--restart continues the stored scene as it was: --set and --sweep are not allowed");
  if (!o.sweep.empty() && !o.checkpoint.empty()) refuse("--checkpoint is for a single run, not a --sweep");
  if (o.checkpoint_every < 0) refuse("--checkpoint-every must be >= 0 steps (0: only when a signal stops the run)");
  if (o.checkpoint_every > 0 && o.checkpoint.empty()) refuse("--checkpoint-every needs --checkpoint FILE");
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

/// The exit code of a run's summary: a stop by a signal, a blow-up, or 0.
int exit_code(const nlohmann::json& j) {
  if (j.contains("stop_signal")) return 128 + j["stop_signal"].get<int>();
  return j["completed"].get<bool>() ? gw::kExitOk : gw::kExitNumerical;
}

int run(const Options& o) {
  check_options(o);
  gw::request_stop_on_signal();  // SIGINT, SIGTERM: stop after the current step and write what was run
  gw::TempOutput out(o.output);
  nlohmann::json summary;
  int code = gw::kExitOk;
  XdmfOutputs xdmf;
  {
    gw::h5::File f(out.path(), gw::h5::File::Mode::kCreate);
    gw::dem::CheckpointScene ck;
    std::string sets;
    if (o.sweep.empty()) {
      summary = run_one(o, o.sets, f, "", &ck, &xdmf);
      code = exit_code(summary);
    } else {
      const auto [key, values] = parse_sweep(o.sweep);
      gw::apps::check_snapshot_disk(o.scene, o.output, gw::apps::sweep_snapshots(o.scene, o.sets, key, values));
      f.set_attr("sweep", "key", key);
      std::string joined;
      summary = {{"sweep_key", key}, {"runs", nlohmann::json::array()}};
      for (std::size_t k = 0; k < values.size() && code == gw::kExitOk; ++k) {
        std::vector<std::string> run_sets = o.sets;
        run_sets.push_back(key + "=" + values[k]);
        char group[32];
        std::snprintf(group, sizeof group, "sweep/%03zu", k);
        if (!o.quiet) std::printf("--- sweep %s = %s\n", key.c_str(), values[k].c_str());
        nlohmann::json j = run_one(o, run_sets, f, group, &ck, &xdmf);
        f.set_attr(group, "sweep_value", values[k]);
        j["sweep_value"] = values[k];
        code = exit_code(j);
        summary["runs"].push_back(j);
        joined += (joined.empty() ? "" : ",") + values[k];
      }
      f.set_attr("sweep", "values", joined);
      ck.overrides = o.sets;
      sets = "--sweep " + o.sweep + "\n";
    }
    for (auto it = ck.overrides.rbegin(); it != ck.overrides.rend(); ++it) sets = *it + "\n" + sets;
    gw::write_provenance(f, "dem_run", ck.file, ck.text, sets);
    f.close();
  }
  out.commit();
  std::vector<std::string> written;
  for (const auto& x : xdmf) x->commit(), written.push_back(x->final_path());
  gw::dem::remove_stale_snapshot_xdmf(o.output, written);  // an earlier run's, naming datasets now gone
  summary["output"] = o.output;
  if (!o.summary.empty()) gw::write_summary_file(o.summary, summary.dump(2));
  if (!o.quiet) std::printf("wrote %s\n", o.output.c_str());
  if (code == gw::kExitNumerical)
    std::fprintf(stderr, "dem_run: numerical blow-up; the output up to that step was kept in %s\n", o.output.c_str());
  else if (code != gw::kExitOk)
    std::fprintf(stderr, "dem_run: stopped by signal %d; the output up to that step was kept in %s%s%s\n",
                 code - 128, o.output.c_str(), o.checkpoint.empty() ? "" : " and the checkpoint in ",
                 o.checkpoint.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dem_run: discrete element simulation of one grainwave scene"};
  Options o;
  app.add_option("scene", o.scene, "scene file (TOML, see docs/scene_keys.md); none with --restart");
  app.add_option("-o,--output", o.output, "output HDF5 file (written atomically)");
  app.add_option("--set", o.sets, "override a scene key: key=value (TOML value), repeatable");
  app.add_option("--sweep", o.sweep, "run once per value of a key, into one file: key=v1,v2,... (e.g. material.mu=0,0.01)");
  app.add_option("--summary", o.summary, "write the summary as JSON to this file");
  app.add_option("--checkpoint", o.checkpoint, "write a checkpoint of the run to this file (atomically): every "
                 "--checkpoint-every steps and when SIGINT/SIGTERM stops the run");
  app.add_option("--checkpoint-every", o.checkpoint_every, "steps between checkpoints (0: only at a signal)");
  app.add_option("--restart", o.restart, "continue the run stored in this checkpoint (its scene, no --set)");
  app.add_flag("--progress", o.progress, "show the progress bar even when stderr is not a terminal");
  app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
  app.add_flag("--allow-unstable-dt", o.allow_unstable, "run even if dt exceeds the stability limit");
  app.set_version_flag("--version", std::string("dem_run ") + gw::version_string() + " (" + gw::git_describe() + ")");
  if (const auto code = gw::apps::parse_command_line(app, argc, argv)) return *code;
  return gw::run_reporting_errors("dem_run", [&] { return run(o); });
}
