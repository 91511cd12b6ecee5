// stiffness_from_fabric: the rank-four stiffness tensor of a DEM packing from its contact fabric
// (issue 4), and the affine viscosity of its dashpots (γ in place of k, an affine estimate). Reads run.h5
// (/fabric with /fabric/walls, /particles, /box, /walls; /probes/layers for --volume layers:i..j),
// writes stiffness.h5 (docs/hdf5_schema.md; /column is the continuum's column, between the walls at
// t = 0 for a wall-bounded run) atomically (temporary name, then rename), prints a summary and
// optionally writes it as JSON (apps/stiffness_summary.h).
// Volume: `auto` = `walls` when the run has wall contacts, else `box` (analysis/stiffness_tensor.h).
// --prestress adds the geometric terms of the loaded contacts (analysis/stiffness_tensor.h, docs/stiffness.md).
// Exit codes: 2 input error, 3 I/O error, 4 numerical failure.
#include <charconv>
#include <cstdio>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/fabric.h"
#include "analysis/stiffness_file.h"
#include "apps/command_line.h"
#include "apps/stiffness_summary.h"
#include "common/app_errors.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/probe_schema.h"
#include "common/provenance.h"
#include "common/temp_output.h"

namespace {

using namespace gw::analysis;

struct Options {
  std::string input, output = "stiffness.h5", volume = "auto", summary;
  bool normal_only = false, prestress = false;
  std::vector<std::string> speeds;  ///< dem_run summary JSON files
  double v_p = 0, v_s = 0;          ///< measured speeds from the command line [m/s]
};

/// "auto", "box", "walls" or "layers:i..j" (layers of /probes/layers, inclusive); sets `kind`.
AveragingVolume parse_volume(const std::string& spec, const gw::h5::File& f, const Fabric& fab, std::string& kind) {
  kind = spec == "auto" ? (fab.wall_contacts.empty() ? "box" : "walls") : spec;
  AveragingVolume v;
  v.walls = kind == "walls";
  if (kind == "box" || kind == "walls") return v;
  kind = "slab";
  std::smatch m;
  if (!std::regex_match(spec, m, std::regex(R"(layers:(\d+)\.\.(\d+))")))
    throw gw::InputError("", "--volume", "expected auto, box, walls or layers:i..j, got '" + spec + "'");
  const gw::probe_h5::Layers layers = gw::probe_h5::read_layer_geometry(f);
  const std::vector<double>& z = layers.z;
  if (z.empty()) throw gw::InputError(f.path(), gw::probe_h5::path(gw::probe_h5::kProbes, gw::probe_h5::kZ),
                                      "--volume layers:i..j: the run has no layers");
  // The indices are checked as numbers of any length before they become ints.
  const auto index = [&](const std::string& digits) {
    unsigned long long layer = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), layer);
    if (ec != std::errc() || end != digits.data() + digits.size() || layer >= z.size())
      throw gw::InputError(f.path(), "--volume", "layers " + m[1].str() + ".." + m[2].str() + ": layer " + digits +
                                                     " not in 0.." + std::to_string(z.size() - 1) + " (/probes/layers/z)");
    return static_cast<int>(layer);
  };
  return slab_from_layers(z, layers.thickness, index(m[1]), index(m[2]));
}

/// The run's propagation axis (/probes axis), +z when the file records none.
Eigen::Vector3d scene_axis(const gw::h5::File& f) { return Eigen::Vector3d::Unit(gw::probe_h5::read_axis_or(f, 2)); }

int run(const Options& o) {
  const Fabric fabric = read_fabric(o.input);
  StiffnessResult r;
  std::string scene_file, scene_text, overrides, kind;
  Eigen::Matrix3d stress;
  {
    gw::h5::File in(o.input, gw::h5::File::Mode::kRead);
    const AveragingVolume vol = parse_volume(o.volume, in, fabric, kind);
    r = compute_stiffness(fabric, vol, o.normal_only, o.prestress);
    stress = fabric_stress(fabric, vol);
    r.scene_direction = scene_axis(in);
    scene_file = in.get_attr_string_or("/", "scene_file", "");
    scene_text = in.get_attr_string_or("/", "scene_text", "");
    overrides = in.get_attr_string_or("/", "overrides", "");
  }
  {
    gw::TempOutput tmp(o.output);  // removed unless committed
    gw::h5::File out(tmp.path(), gw::h5::File::Mode::kCreate);
    gw::write_provenance(out, "stiffness_from_fabric", scene_file, scene_text, overrides);
    out.set_attr("/", "input_file", o.input);
    out.set_attr("/", "volume_spec", o.volume == "auto" ? "auto:" + kind : o.volume);
    write_stiffness(out, r);
    out.close();
    tmp.commit();
  }
  Eigen::Index axis = 2;
  r.scene_direction.cwiseAbs().maxCoeff(&axis);
  gw::apps::MeasuredSpeeds measured = gw::apps::read_measured_speeds(o.speeds, "xyz"[axis]);
  if (o.v_p > 0) measured.v_p = o.v_p, measured.source += measured.source.empty() ? "--vp" : ", --vp";
  if (o.v_s > 0) measured.v_s = o.v_s, measured.source += measured.source.empty() ? "--vs" : ", --vs";
  const nlohmann::json j = gw::apps::summary_json(r, stress, kind, measured, !fabric.wall_contacts.empty());
  gw::apps::print_summary(j);
  if (!o.summary.empty()) gw::write_summary_file(o.summary, j.dump(2));
  return gw::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stiffness_from_fabric: affine and relaxed stiffness tensors from a run's contact fabric"};
  Options o;
  app.add_option("run", o.input, "run.h5 written by dem_run (needs /fabric)")->required();
  app.add_option("-o,--output", o.output, "output stiffness.h5 (written atomically)");
  app.add_option("--volume", o.volume,
                 "averaging volume: auto (default: walls if the run has wall contacts, else box) | box (the /box "
                 "volume, pair contacts only: exact for periodic runs, includes the wall gaps otherwise) | walls "
                 "(the volume between the wall planes, wall contacts included with l = (a - delta) n; its fabric "
                 "stress is the run's P0) | layers:i..j (slab of /probes/layers i..j, pair contacts weighted by "
                 "their branch share; interior layers avoid the walls)");
  app.add_flag("--normal-only", o.normal_only, "drop the tangential springs (the seed's comparison)");
  app.add_flag("--prestress", o.prestress,
               "add the geometric stiffness -f_n/l of the loaded contacts: C becomes the Green-Lagrange tensor C^eta, "
               "the initial stress sigma0 is written, and the speeds are those of C^eta + delta_ik sigma0_jl (the "
               "prestressed lattice's long waves; analysis/stiffness_tensor.h)");
  app.add_option("--summary", o.summary, "write the summary as JSON to this file");
  app.add_option("--speeds", o.speeds,
                 "dem_run --summary JSON file(s) with measured wave_speeds (repeatable: e.g. the P run and the S run); "
                 "velocity along the scene axis or wall stress = v_P, across it = v_S, cross-correlation preferred");
  app.add_option("--vp", o.v_p, "measured P speed [m/s] (overrides --speeds), for the seed's (v_P/v_S)^2 comparison");
  app.add_option("--vs", o.v_s, "measured S speed [m/s] (overrides --speeds)");
  app.set_version_flag("--version",
                       std::string("stiffness_from_fabric ") + gw::version_string() + " (" + gw::git_describe() + ")");
  if (const auto code = gw::apps::parse_command_line(app, argc, argv)) return *code;
  return gw::run_reporting_errors("stiffness_from_fabric", [&] { return run(o); });
}
