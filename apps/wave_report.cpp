// wave_report: the report of one wave scene — DEM run, and when given its stiffness.h5 and continuum.h5 —
// as a folder with report.json (every number, computed by the C++ analysis: apps/report_sections.h),
// PNG figures and index.html drawn from it by wave_report_plot.py (matplotlib; it only draws).
//   wave_report RUN.h5 [--stiffness S.h5] [--continuum C.h5] -o DIR [--summary FILE.json] [--no-figures]
//   wave_report --gallery DIR     (DIR/index.html linking every DIR/*/index.html with its speeds table)
// Exit codes: 2 input error, 3 I/O error (also: the plotting script failed), 4 numerical failure.
#include <algorithm>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/fabric.h"
#include "analysis/group_velocity.h"
#include "apps/command_line.h"
#include "apps/report_sections.h"
#include "common/app_errors.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"
#include "common/temp_output.h"

namespace {

namespace an = gw::analysis;
namespace fs = std::filesystem;
using nlohmann::json;

struct Options {
  std::string run, stiffness, continuum, output = "report", summary, gallery;
  bool no_figures = false;
};

/// Runs `argv[0]` (looked up on PATH when it has no slash) with exactly these arguments, no shell in
/// between, so that no character of a path is ever interpreted; returns its exit status, -1 when it
/// could not be started or did not exit normally.
int run_program(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The plotting script installed next to this executable, run with Debian's python3 (design.md §7:
/// the first python3 on PATH may lack matplotlib) unless GW_PYTHON names another.
void draw(const std::string& mode, const std::string& dir) {
  const fs::path script = fs::read_symlink("/proc/self/exe").parent_path() / "wave_report_plot.py";
  if (!fs::exists(script)) throw gw::IoError(script.string() + ": plotting script not found next to wave_report");
  const char* env = std::getenv("GW_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  if (run_program({python, script.string(), mode, dir}) != 0)
    throw gw::IoError(dir + ": drawing the figures failed (" + python + " " + script.string() + " " + mode +
                      "; needs Debian's python3-matplotlib)");
}

/// Throws gw::InputError naming `option` when `path` is set but not a file.
void require_file(const std::string& path, const std::string& option) {
  if (!path.empty() && !fs::is_regular_file(path)) throw gw::InputError(path, option, "no such file");
}

/// Creates the report folder (and its parents); gw::IoError naming it when that is impossible: a file of
/// that name, a read-only or missing file system.
void make_output_folder(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw gw::IoError(dir + ": cannot create the report folder: a file of that name exists");
  fs::create_directories(dir, ec);
  if (ec) throw gw::IoError(dir + ": cannot create the report folder (" + ec.message() + ")");
}

/// The speed rows of the DEM ("DEM (low-passed)") and the continuum ("continuum") on their layer
/// signals low-passed to `band`, the band in each row's detail.
void add_band_rows(const report::ModelProbes& dem, const report::ModelProbes& cont, const report::LayerBand& band,
                   std::vector<an::SpeedRow>* rows) {
  char what[120];
  std::snprintf(what, sizeof what, "; low-passed to f < %.4g kHz (raised cosine from %.4g kHz)", 1e-3 * band.band.f_stop,
                1e-3 * band.band.f_pass);
  for (const auto& [m, source, v_max] : {std::tuple{&dem, "DEM (low-passed)", 0.0}, std::tuple{&cont, "continuum", band.c_max}})
    for (an::SpeedRow row : an::measured_speed_rows(report::band_limited_pairs(m->pairs, band.band, v_max), m->spec,
                                                    m->probes.axis, source)) {
      row.detail += what;
      rows->push_back(row);
    }
}

json build_report(const Options& o) {
  const gw::h5::File f(o.run, gw::h5::File::Mode::kRead);
  const bool sweep = f.has_attr("sweep", "key");
  std::vector<an::SpeedRow> rows;
  json r = {{"inputs", {{"run", o.run}, {"stiffness", o.stiffness}, {"continuum", o.continuum}}}};
  std::optional<an::StiffnessSummary> stiffness;
  if (!o.stiffness.empty()) stiffness = an::read_stiffness_summary(o.stiffness);
  if (sweep) {
    std::vector<report::SweepRun> runs;
    r["sweep"] = report::sweep_section(o.run, &rows, &runs);
    r["scaling"] = report::scaling_section(f.get_attr_string("sweep", "key"), runs);
    r["scene"] = report::read_model(o.run, "DEM", "sweep/000").scene_name;
  } else {
    report::ModelProbes dem = report::read_model(o.run, "DEM");
    const std::optional<an::Fabric> fabric = f.exists("fabric") ? std::optional<an::Fabric>(an::read_fabric(o.run)) : std::nullopt;
    if (fabric) an::bound_pair_speeds(dem.pairs, *fabric, dem.spec, dem.probes.axis);  // the lattice's speed bound
    r["scene"] = dem.scene_name;
    std::optional<report::ModelProbes> cont;
    if (!o.continuum.empty()) cont = report::read_model(o.continuum, "continuum");
    std::vector<const report::ModelProbes*> models{&dem};
    if (cont) models.push_back(&*cont);
    rows = an::measured_speed_rows(dem.pairs, dem.spec, dem.probes.axis, "DEM");
    // DEM and continuum compared in the band both carry (report_sections.h layer_band): both low-passed
    // alike before the estimators and the layer figures see them.
    std::optional<report::LayerBand> band;
    if (cont) band = report::layer_band(*cont);
    if (band) add_band_rows(dem, *cont, *band, &rows);
    r["walls"] = report::wall_section(models);
    r["layers"] = report::layer_section(models, band ? &band->band : nullptr);
    if (band && r["layers"].is_object()) r["layers"]["band"].update({{"c_wave", band->c_wave}, {"c_max", band->c_max}});
    r["spectra"] = report::spectra_section(models);
    std::optional<report::KelvinVoigt> kv;
    if (cont) {
      const int component = dem.spec.signal.field == an::ProbeField::kVelocity ? dem.spec.signal.component : dem.probes.axis;
      kv = report::continuum_material(*cont, dem.probes.axis, component);
    }
    // Where no lattice bounds the pulse (a random packing): the affine Christoffel P speed along the axis,
    // an upper bound of the long-wave speeds (the affine tensor bounds the relaxed one from above).
    double bound = 0;
    if (stiffness && stiffness->scene_speeds.count("affine")) bound = *std::max_element(stiffness->scene_speeds.at("affine").speed.begin(), stiffness->scene_speeds.at("affine").speed.end());
    r["attenuation"] = report::attenuation_section(models, fabric, kv, bound);
    r["energy"] = report::energy_section(f);
    r["dispersion"] = report::dispersion_section(dem, fabric, stiffness, &rows);
    if (cont && !band)
      for (const an::SpeedRow& row : an::measured_speed_rows(cont->pairs, cont->spec, cont->probes.axis, "continuum"))
        rows.push_back(row);
    r["space_time"] = report::space_time_section(models, rows);
  }
  if (stiffness) {
    r["stiffness"] = report::stiffness_section(*stiffness);
    for (const an::SpeedRow& row : an::christoffel_rows(*stiffness)) rows.push_back(row);
  }
  r["speeds"] = report::speeds_json(rows);
  return r;
}

int run(const Options& o) {
  if (!o.gallery.empty()) {
    if (!fs::is_directory(o.gallery)) throw gw::InputError(o.gallery, "--gallery", "not a directory");
    draw("gallery", o.gallery);
    std::printf("wave_report: %s/index.html\n", o.gallery.c_str());
    return 0;
  }
  if (o.run.empty()) throw gw::InputError("", "RUN.h5", "a run file is required (or --gallery DIR)");
  require_file(o.run, "RUN.h5");
  require_file(o.stiffness, "--stiffness");
  require_file(o.continuum, "--continuum");
  const json report = build_report(o);
  make_output_folder(o.output);
  {
    gw::TempOutput tmp(o.output + "/report.json");
    std::ofstream out(tmp.path());
    out << report.dump(1) << "\n";
    out.close();
    if (!out) throw gw::IoError(tmp.path() + ": cannot write");
    tmp.commit();
  }
  if (!o.no_figures) draw("report", o.output);
  if (!o.summary.empty()) gw::write_summary_file(o.summary, json{{"report", o.output}, {"speeds", report["speeds"]}}.dump(1) + "\n");
  std::printf("wave_report: %s/%s (%zu speed estimates)\n", o.output.c_str(), o.no_figures ? "report.json" : "index.html",
              report["speeds"].size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wave_report: figures, spectra, dispersion and the speeds table of a wave scene"};
  Options o;
  app.add_option("run", o.run, "run.h5 from dem_run");
  app.add_option("--stiffness", o.stiffness, "stiffness.h5 from stiffness_from_fabric");
  app.add_option("--continuum", o.continuum, "continuum.h5 from continuum_wave");
  app.add_option("-o,--output", o.output, "report folder (created)");
  app.add_option("--summary", o.summary, "also write the speeds table as JSON");
  app.add_flag("--no-figures", o.no_figures, "write report.json only");
  app.add_option("--gallery", o.gallery, "write DIR/index.html linking the reports in DIR's subfolders");
  app.set_version_flag("--version", std::string("wave_report ") + gw::version_string() + " (" + gw::git_describe() + ")");
  if (const auto code = gw::apps::parse_command_line(app, argc, argv)) return *code;
  return gw::run_reporting_errors("wave_report", [&] { return run(o); });
}
