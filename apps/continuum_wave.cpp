// continuum_wave: the elastic-continuum comparator of a grainwave scene (issue 5, design.md §4).
//   continuum_wave SCENE.toml [--stiffness stiffness.h5 [--tensor affine|relaxed]] -o continuum.h5
//                  [--viscosity auto|from-stiffness|scene|none] [--summary FILE.json] [--set key=value ...]
//                  [--progress] [--quiet]
// Drives a periodic column with the scene's wall pulse (or its layer perturbation) and writes the shared
// /probes schema. Kelvin–Voigt damping (default auto): the scene's [continuum.viscosity] when set, else
// none; from-stiffness takes the stiffness file's affine dashpot viscosity (opt-in, as it can shrink the
// explicit step many-fold: continuum/column_setup.h). Runs under
// mpirun too (as root: OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1); rank 0 writes.
// Exit codes: 0 ok, 2 bad input, 3 I/O error, 4 numerical blow-up.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "apps/command_line.h"
#include "common/app_errors.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"
#include "common/scene.h"
#include "common/step_count.h"
#include "common/temp_output.h"
#include "continuum/column_setup.h"
#include "continuum/elastic_wave_solver.h"
#include "continuum/probe_writer.h"

namespace {

namespace gc = gw::continuum;

struct Options {
  std::string scene, stiffness, tensor = "relaxed", output = "continuum.h5", summary, viscosity = "auto";
  std::vector<std::string> sets;
  bool progress = false, quiet = false;
};

void print_progress(std::size_t k, std::size_t n, double t) {
  const int width = 40, done = static_cast<int>(width * k / std::max<std::size_t>(n, 1));
  std::fprintf(stderr, "\r[%-*s] %5.1f %%  t = %.4e s", width, std::string(done, '#').c_str(), 100.0 * k / n, t);
  if (k == n) std::fprintf(stderr, "\n");
}

/// Runs all steps, sampling the probes every probe_interval; returns the recorder.
gc::ProbeRecorder integrate(gc::ElasticWaveSolver& solver, const gc::ColumnRun& run, bool progress) {
  gc::ProbeRecorder rec(run.problem.probe_z, solver.wall_names(), run.source);
  const auto n_steps = static_cast<std::size_t>(std::ceil(run.duration / solver.dt() - 1e-9));
  double next_probe = 0.0;
  gc::ProbeSample sample;
  for (std::size_t k = 0; k < n_steps; ++k) {
    const bool probe = solver.time() >= next_probe - 0.5 * solver.dt();
    solver.step(probe ? &sample : nullptr);
    if (probe) {
      const double probe_value = sample.wall_sigma_n.empty() ? sample.stress.empty() ? 0.0 : sample.stress[0][2]
                                                               : sample.wall_sigma_n[0];
      if (!std::isfinite(probe_value))
        throw gw::NumericalError("non-finite probe stress at t = " + std::to_string(sample.time) + " s");
      rec.add(sample);
      next_probe += run.probe_interval;
    }
    if (progress && (k % 200 == 0 || k + 1 == n_steps)) print_progress(k + 1, n_steps, solver.time());
  }
  return rec;
}

std::vector<double> flat(const gc::VoigtStiffness& v) {
  std::vector<double> out;
  for (const auto& row : v.c) out.insert(out.end(), row.begin(), row.end());
  return out;
}

void write_output(const Options& o, const gw::Scene& scene, const gc::ColumnRun& run,
                  const gc::ElasticWaveSolver& solver, const gc::ProbeRecorder& rec) {
  gw::TempOutput tmp(o.output);  // removed unless committed
  {
    gw::h5::File f(tmp.path(), gw::h5::File::Mode::kCreate);
    std::string overrides;
    for (const auto& s : scene.overrides()) overrides += s + "\n";
    gw::write_provenance(f, "continuum_wave", scene.file(), scene.text(), overrides);
    const auto& p = run.problem;
    f.set_attr("box", "lo", std::vector<double>(p.lo.begin(), p.lo.end()));
    f.set_attr("box", "hi", std::vector<double>(p.hi.begin(), p.hi.end()));
    f.set_attr("box", "periodic", std::vector<double>{1.0, 1.0, p.periodic_z ? 1.0 : 0.0});
    f.set_attr("continuum", "degree", static_cast<double>(p.degree));
    f.set_attr("continuum", "scheme", std::string(p.scheme == gc::TimeScheme::kLeapfrog ? "leapfrog" : "fourth_order"));
    f.set_attr("continuum", "n_cells", std::vector<double>(p.n_cells.begin(), p.n_cells.end()));
    f.set_attr("continuum", "dt", solver.dt());
    f.set_attr("continuum", "rho", p.rho);
    f.set_attr("continuum", "material", run.material_source);
    f.set_attr("continuum", "viscosity", run.viscosity_source);
    f.set_attr("continuum", "column", run.column_source);
    f.write("continuum/C_voigt", flat(p.stiffness), {6, 6}, "Pa");
    if (p.viscosity) f.write("continuum/eta_voigt", flat(*p.viscosity), {6, 6}, "Pa s");
    rec.write(f);
    f.close();
  }
  tmp.commit();
}

int run(const Options& o) {
  const bool root = gc::MpiSession::rank() == 0;
  gw::Scene scene = gw::Scene::from_file(o.scene, o.sets);
  gc::ColumnRun run = gc::column_from_scene(scene, o.stiffness, o.tensor, gc::parse_viscosity_source(o.viscosity));
  gc::check_continuum_keys(scene);
  if (root)
    for (const auto& w : run.warnings) std::fprintf(stderr, "continuum_wave: warning: %s\n", w.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  gc::ElasticWaveSolver solver(run.problem);
  gw::check_step_count(scene, run.duration, solver.dt(), "continuum.dt", solver.dt_critical());
  if (root && solver.dt_critical() < 0.5 * solver.dt_critical_elastic())
    std::fprintf(stderr, "continuum_wave: warning: Kelvin-Voigt damping limits dt to %.3e s, %.1f times below the "
                 "elastic limit %.3e s (--viscosity none runs undamped)\n", solver.dt_critical(),
                 solver.dt_critical_elastic() / solver.dt_critical(), solver.dt_critical_elastic());
  const bool progress = root && !o.quiet && (o.progress || isatty(STDERR_FILENO));
  const gc::ProbeRecorder rec = integrate(solver, run, progress);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!root) return gw::kExitOk;
  write_output(o, scene, run, solver, rec);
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
  j["output"] = o.output;
  if (!o.summary.empty()) gw::write_summary_file(o.summary, j.dump(2));
  if (!o.quiet) std::printf("%s\n", j.dump(2).c_str());
  return gw::kExitOk;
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
  app.add_flag("--progress", o.progress, "show the progress bar even when stderr is not a terminal");
  app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
  app.set_version_flag("--version", std::string("continuum_wave ") + gw::version_string() + " (" + gw::git_describe() + ")");
  if (const auto code = gw::apps::parse_command_line(app, argc, argv)) return *code;
  return gw::run_reporting_errors("continuum_wave", [&] { return run(o); });
}
