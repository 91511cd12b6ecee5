// continuum_wave: the elastic-continuum comparator of a grainwave scene (issue 5, design.md §4).
//   continuum_wave SCENE.toml [--stiffness stiffness.h5 [--tensor affine|relaxed]] -o continuum.h5
//                  [--viscosity auto|from-stiffness|scene|none] [--summary FILE.json] [--set key=value ...]
//                  [--allow-unstable-dt] [--progress] [--quiet]
// Drives a periodic column with the scene's wall pulse (or its layer perturbation) and writes the shared
// /probes schema. Kelvin–Voigt damping (default auto): the scene's [continuum.viscosity] when set, else
// none; from-stiffness takes the stiffness file's affine dashpot viscosity (opt-in, as it can shrink the
// explicit step many-fold: continuum/column_setup.h). Runs under
// mpirun too (as root: OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1); rank 0 writes.
// Exit codes: 0 ok, 2 bad input, 3 I/O error, 4 numerical blow-up (a non-finite probe sample or state: the
// output is written with the samples before it and completed = "false", as dem_run's run.h5).
// continuum.snapshot_every = N writes the displacement, velocity and stress fields every N steps for
// ParaView: <out>_fields/fields_<index>.pvtu (+ a .vtu per rank) and the series <out>.pvd.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "apps/command_line.h"
#include "common/app_errors.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"
#include "common/scene.h"
#include "common/temp_output.h"
#include "common/continuum_schema.h"
#include "continuum/column_setup.h"
#include "continuum/elastic_wave_solver.h"
#include "continuum/probe_writer.h"
#include "continuum/time_loop.h"

namespace {

namespace gc = gw::continuum;

struct Options {
  std::string scene, stiffness, tensor = "relaxed", output = "continuum.h5", summary, viscosity = "auto";
  std::vector<std::string> sets;
  bool progress = false, quiet = false, allow_unstable = false;
};

void print_progress(std::size_t k, std::size_t n, double t) {
  const int width = 40, done = static_cast<int>(width * k / std::max<std::size_t>(n, 1));
  std::fprintf(stderr, "\r[%-*s] %5.1f %%  t = %.4e s", width, std::string(done, '#').c_str(), 100.0 * k / n, t);
  if (k == n) std::fprintf(stderr, "\n");
}

std::vector<double> flat(const gc::VoigtStiffness& v) {
  std::vector<double> out;
  for (const auto& row : v.c) out.insert(out.end(), row.begin(), row.end());
  return out;
}

void write_output(const Options& o, const gw::Scene& scene, const gc::ColumnRun& run,
                  const gc::ElasticWaveSolver& solver, const gc::ProbeRecorder& rec, const gc::LoopOutcome& outcome) {
  gw::TempOutput tmp(o.output);  // removed unless committed
  {
    gw::h5::File f(tmp.path(), gw::h5::File::Mode::kCreate);
    std::string overrides;
    for (const auto& s : scene.overrides()) overrides += s + "\n";
    gw::write_provenance(f, "continuum_wave", scene.file(), scene.text(), overrides);
    const auto& p = run.problem;
    gw::continuum_h5::Model m;
    m.box = {{p.lo[0], p.lo[1], p.lo[2]}, {p.hi[0], p.hi[1], p.hi[2]}, {true, true, p.periodic_z}};
    m.degree = static_cast<int>(p.degree);
    m.scheme = p.scheme == gc::TimeScheme::kLeapfrog ? "leapfrog" : "fourth_order";
    m.n_cells = {double(p.n_cells[0]), double(p.n_cells[1]), double(p.n_cells[2])};
    m.dt = solver.dt(), m.rho = p.rho;
    m.material = run.material_source, m.viscosity = run.viscosity_source, m.column = run.column_source;
    m.c = flat(p.stiffness);
    if (p.viscosity) m.eta = flat(*p.viscosity);
    gw::continuum_h5::write_model(f, m);
    rec.write(f);
    // As run.h5 (docs/hdf5_schema.md): after a blow-up the file holds the samples up to the last finite one.
    f.set_attr("/", "steps_done", static_cast<double>(outcome.steps_done));
    f.set_attr("/", "completed", outcome.completed() ? "true" : "false");
    if (!outcome.completed()) f.set_attr("/", "stop_reason", outcome.stop_reason);
    f.close();
  }
  tmp.commit();
}

/// The solver of `problem`. Its input errors name the scene's keys but no file (it reads none): they get
/// the scene's file name, as every other error of a scene key.
std::unique_ptr<gc::ElasticWaveSolver> make_solver(const gc::ColumnProblem& problem, const gw::Scene& scene) {
  try {
    return std::make_unique<gc::ElasticWaveSolver>(problem);
  } catch (const gw::InputError& e) {
    if (!e.file().empty()) throw;
    const std::string prefix = e.key().empty() ? "" : "key '" + e.key() + "': ";  // as InputError composes it
    throw gw::InputError(scene.file(), e.key(), std::string(e.what()).substr(prefix.size()));
  }
}

/// The warnings about the time step: above the stability limit (insisted on), or shrunk by the damping.
void warn_about_dt(const gc::ElasticWaveSolver& solver) {
  if (solver.dt() > solver.dt_critical())
    std::fprintf(stderr, "continuum_wave: warning: dt = %.4e s exceeds the stability limit %.4e s (allowed by "
                 "continuum.allow_unstable_dt or --allow-unstable-dt): the run will blow up\n", solver.dt(), solver.dt_critical());
  if (solver.dt_critical() < 0.5 * solver.dt_critical_elastic())
    std::fprintf(stderr, "continuum_wave: warning: Kelvin-Voigt damping limits dt to %.3e s, %.1f times below the "
                 "elastic limit %.3e s (--viscosity none runs undamped)\n", solver.dt_critical(),
                 solver.dt_critical_elastic() / solver.dt_critical(), solver.dt_critical_elastic());
}

/// The run's summary (printed, and written with --summary).
nlohmann::json summary(const Options& o, const gc::ColumnRun& run, const gc::ElasticWaveSolver& solver,
                       const gc::ProbeRecorder& rec, const gc::LoopOutcome& outcome, double seconds) {
  nlohmann::json j;
  j["dt"] = solver.dt();
  j["dt_critical"] = solver.dt_critical();
  j["dt_critical_elastic"] = solver.dt_critical_elastic();
  j["n_dofs"] = solver.n_dofs();
  j["n_cells"] = run.problem.n_cells;
  j["n_ranks"] = gc::MpiSession::size();
  j["wall_seconds"] = seconds;
  j["wave_speeds"] = {{"P", run.speeds[2]}, {"S1", run.speeds[1]}, {"S2", run.speeds[0]}};
  j["nodes_per_wavelength"] = run.nodes_per_wavelength;
  j["material"] = run.material_source;
  j["column"] = {{"lo", run.problem.lo}, {"hi", run.problem.hi}, {"source", run.column_source}};
  j["viscosity"] = run.viscosity_source;
  if (run.problem.viscosity) j["eta_voigt"] = run.problem.viscosity->c;
  j["damping_max"] = solver.damping_max();
  j["n_probe_samples"] = rec.size();
  j["n_steps"] = outcome.n_steps;
  j["steps_done"] = outcome.steps_done;
  j["completed"] = outcome.completed();
  if (!outcome.completed()) j["stop_reason"] = outcome.stop_reason;
  j["output"] = o.output;
  return j;
}

int run(const Options& o) {
  const bool root = gc::MpiSession::rank() == 0;
  gw::Scene scene = gw::Scene::from_file(o.scene, o.sets);
  gc::ColumnRun run = gc::column_from_scene(scene, o.stiffness, o.tensor, gc::parse_viscosity_source(o.viscosity));
  gc::check_continuum_keys(scene);
  if (o.allow_unstable) run.problem.allow_unstable_dt = true;
  if (root)
    for (const auto& w : run.warnings) std::fprintf(stderr, "continuum_wave: warning: %s\n", w.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  const std::unique_ptr<gc::ElasticWaveSolver> owned = make_solver(run.problem, scene);
  gc::ElasticWaveSolver& solver = *owned;
  gc::check_run_length(scene, run, solver);
  if (root) warn_about_dt(solver);
  const bool progress = root && !o.quiet && (o.progress || isatty(STDERR_FILENO));
  gc::ProbeRecorder rec(run.problem.probe_z, solver.wall_names(), run.source);
  // continuum.snapshot_every: the ParaView fields beside the output (continuum/field_series.h).
  std::optional<gc::FieldSeries> fields;
  if (run.snapshot_every > 0) fields.emplace(o.output);
  const gc::LoopOutcome outcome =
      gc::run_time_loop(solver, run, rec, progress ? print_progress : nullptr, fields ? &*fields : nullptr);
  if (progress && !outcome.completed()) std::fprintf(stderr, "\n");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int code = outcome.completed() ? gw::kExitOk : gw::kExitNumerical;
  if (!root) return code;
  write_output(o, scene, run, solver, rec, outcome);
  if (!fields) gc::FieldSeries::remove_earlier(o.output);  // an earlier run's fields would pass for this one's
  nlohmann::json j = summary(o, run, solver, rec, outcome, seconds);
  if (fields) j["fields"] = {{"series", fields->pvd_path()}, {"n_frames", fields->size()}};
  if (!o.summary.empty()) gw::write_summary_file(o.summary, j.dump(2));
  if (!o.quiet) std::printf("%s\n", j.dump(2).c_str());
  if (!outcome.completed())
    std::fprintf(stderr, "continuum_wave: numerical blow-up: %s; %s holds the %zu probe samples before it (completed = false)\n",
                 outcome.stop_reason.c_str(), o.output.c_str(), rec.size());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  gc::MpiSession mpi(argc, argv);
  CLI::App app{"continuum_wave: elastic continuum column driven like a grainwave scene"};
  Options o;
  app.add_option("scene", o.scene, "scene file (TOML; keys in continuum/column_setup.cpp)")->required();
  app.add_option("--stiffness", o.stiffness, "stiffness.h5 from stiffness_from_fabric (C, rho)");
  app.add_option("--tensor", o.tensor, "which tensor of stiffness.h5")->check(CLI::IsMember({"affine", "relaxed"}));
  app.add_option("--viscosity", o.viscosity,
                 "Kelvin-Voigt damping: auto (default: the scene's [continuum.viscosity] if set, else none) | "
                 "from-stiffness (the stiffness file's affine dashpot viscosity; may shrink dt many-fold) | scene | none")
      ->check(CLI::IsMember({"auto", "from-stiffness", "scene", "none"}));
  app.add_option("-o,--output", o.output, "output HDF5 file (written atomically)");
  app.add_option("--set", o.sets, "override a scene key: key=value (TOML value), repeatable");
  app.add_option("--summary", o.summary, "write the summary as JSON to this file");
  app.add_flag("--allow-unstable-dt", o.allow_unstable, "run a prescribed continuum.dt even above the stability limit");
  app.add_flag("--progress", o.progress, "show the progress bar even when stderr is not a terminal");
  app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
  app.set_version_flag("--version", std::string("continuum_wave ") + gw::version_string() + " (" + gw::git_describe() + ")");
  if (const auto code = gw::apps::parse_command_line(app, argc, argv)) return *code;
  return gw::run_reporting_errors("continuum_wave", [&] { return run(o); });
}
