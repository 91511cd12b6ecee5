// stiffness_from_fabric: the rank-four stiffness tensor of a DEM packing from its contact fabric
// (issue 4). Reads run.h5 (/fabric, /particles, /box; /probes/layers for --volume layers:i..j), writes
// stiffness.h5 (docs/hdf5_schema.md) atomically (temporary name, then rename), prints a summary and
// optionally writes it as JSON. Exit codes: 2 input error, 3 I/O error, 4 numerical failure.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/christoffel.h"
#include "analysis/fabric.h"
#include "analysis/stiffness_file.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"

namespace {

using namespace gw::analysis;

struct Options {
  std::string input, output = "stiffness.h5", volume = "box", summary;
  bool normal_only = false;
};

/// A root or group string attribute, empty when absent.
std::string attr_or_empty(const gw::h5::File& f, const std::string& object, const std::string& name) {
  try {
    return f.get_attr_string(object, name);
  } catch (const gw::IoError&) {
    return "";
  }
}

/// "box" or "layers:i..j" (layers of /probes/layers, inclusive).
AveragingVolume parse_volume(const std::string& spec, const gw::h5::File& f) {
  if (spec == "box") return {};
  std::smatch m;
  if (!std::regex_match(spec, m, std::regex(R"(layers:(\d+)\.\.(\d+))")))
    throw gw::InputError("", "--volume", "expected 'box' or 'layers:i..j', got '" + spec + "'");
  if (!f.exists("probes/layers/z") || !f.exists("probes/layers/thickness"))
    throw gw::InputError(f.path(), "probes/layers", "--volume layers:i..j needs /probes/layers/z and thickness");
  return slab_from_layers(f.read_double("probes/layers/z"), f.read_double("probes/layers/thickness"),
                          std::stoi(m[1]), std::stoi(m[2]));
}

Eigen::Vector3d scene_axis(const gw::h5::File& f) {
  const std::string axis = f.exists("probes") ? attr_or_empty(f, "probes", "axis") : "";
  if (axis == "x") return Eigen::Vector3d::UnitX();
  if (axis == "y") return Eigen::Vector3d::UnitY();
  return Eigen::Vector3d::UnitZ();
}

nlohmann::json voigt_json(const Tensor4& c) {
  const Matrix6 v = to_voigt(c);
  nlohmann::json rows = nlohmann::json::array();
  for (int a = 0; a < 6; ++a) rows.push_back({v(a, 0), v(a, 1), v(a, 2), v(a, 3), v(a, 4), v(a, 5)});
  return rows;
}

nlohmann::json speeds_json(const Tensor4& c, double rho, const Eigen::Vector3d& dir) {
  const ChristoffelWaves w = christoffel(c, rho, dir);
  return {{"P", w.waves[0].speed}, {"S1", w.waves[1].speed}, {"S2", w.waves[2].speed}};
}

nlohmann::json summary_json(const StiffnessResult& r) {
  const Tensor4& ca = r.affine.total;
  const Tensor4& cn = r.affine.normal;
  return {{"C_voigt_affine", voigt_json(ca)},
          {"C_voigt_relaxed", voigt_json(r.relaxed.relaxed)},
          {"C_voigt_affine_normal", voigt_json(cn)},
          {"rho_bulk", r.affine.rho_bulk},
          {"volume", r.affine.volume},
          {"normal_only", r.normal_only},
          {"n_particles", r.n_particles},
          {"n_contacts", r.affine.n_contacts},
          {"n_rattlers", r.relaxed.n_rattlers},
          {"scene_direction", {r.scene_direction[0], r.scene_direction[1], r.scene_direction[2]}},
          {"speeds", {{"affine", speeds_json(ca, r.affine.rho_bulk, r.scene_direction)},
                      {"relaxed", speeds_json(r.relaxed.relaxed, r.affine.rho_bulk, r.scene_direction)}}},
          // The seed's comparison (§3): C_zzzz / C_zzxx from the normal contributions only.
          {"seed_ratio_Czzzz_over_Czzxx_normal", cn(2, 2, 2, 2) / cn(2, 2, 0, 0)},
          {"symmetry_affine", {{"isotropic", symmetry_report(ca).rel_dist_isotropic},
                               {"transverse_z", symmetry_report(ca).rel_dist_transverse_z},
                               {"cubic", symmetry_report(ca).rel_dist_cubic}}}};
}

void print_summary(const nlohmann::json& j) {
  std::printf("stiffness_from_fabric: %d particles, %d contacts, V = %.6g m^3, rho_bulk = %.6g kg/m^3\n",
              j["n_particles"].get<int>(), j["n_contacts"].get<int>(), j["volume"].get<double>(),
              j["rho_bulk"].get<double>());
  for (const char* key : {"C_voigt_affine", "C_voigt_relaxed"}) {
    std::printf("%s [Pa] (xx yy zz yz xz xy):\n", key);
    for (const auto& row : j[key]) {
      for (const auto& v : row) std::printf(" %12.5e", v.get<double>());
      std::printf("\n");
    }
  }
  for (const char* kind : {"affine", "relaxed"}) {
    const auto& s = j["speeds"][kind];
    std::printf("speeds along the scene axis (%s): P %.4g, S1 %.4g, S2 %.4g m/s\n", kind, s["P"].get<double>(),
                s["S1"].get<double>(), s["S2"].get<double>());
  }
  std::printf("seed ratio C_zzzz/C_zzxx (normal contributions) = %.6g\n",
              j["seed_ratio_Czzzz_over_Czzxx_normal"].get<double>());
}

int run(const Options& o) {
  const Fabric fabric = read_fabric(o.input);
  StiffnessResult r;
  std::string scene_file, scene_text, overrides;
  {
    gw::h5::File in(o.input, gw::h5::File::Mode::kRead);
    const AveragingVolume vol = parse_volume(o.volume, in);
    r = compute_stiffness(fabric, vol, o.normal_only);
    r.scene_direction = scene_axis(in);
    scene_file = attr_or_empty(in, "/", "scene_file");
    scene_text = attr_or_empty(in, "/", "scene_text");
    overrides = attr_or_empty(in, "/", "overrides");
  }
  const std::string tmp = o.output + ".tmp";
  try {
    gw::h5::File out(tmp, gw::h5::File::Mode::kCreate);
    gw::write_provenance(out, "stiffness_from_fabric", scene_file, scene_text, overrides);
    out.set_attr("/", "input_file", o.input);
    out.set_attr("/", "volume_spec", o.volume);
    write_stiffness(out, r);
  } catch (...) {
    std::remove(tmp.c_str());  // never leave a half-written file behind
    throw;
  }
  if (std::rename(tmp.c_str(), o.output.c_str()) != 0) throw gw::IoError("cannot rename " + tmp + " to " + o.output);
  const nlohmann::json j = summary_json(r);
  print_summary(j);
  if (!o.summary.empty()) {
    std::ofstream js(o.summary);
    if (!(js << j.dump(2) << "\n")) throw gw::IoError("cannot write summary " + o.summary);
  }
  return gw::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stiffness_from_fabric: affine and relaxed stiffness tensors from a run's contact fabric"};
  Options o;
  app.add_option("run", o.input, "run.h5 written by dem_run (needs /fabric)")->required();
  app.add_option("-o,--output", o.output, "output stiffness.h5 (written atomically)");
  app.add_option("--volume", o.volume, "averaging volume: box | layers:i..j (from /probes/layers)");
  app.add_flag("--normal-only", o.normal_only, "drop the tangential springs (the seed's comparison)");
  app.add_option("--summary", o.summary, "write the summary as JSON to this file");
  app.set_version_flag("--version",
                       std::string("stiffness_from_fabric ") + gw::version_string() + " (" + gw::git_describe() + ")");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const gw::InputError& e) {
    std::fprintf(stderr, "stiffness_from_fabric: error: %s\n", e.what());
    return gw::kExitInput;
  } catch (const gw::IoError& e) {
    std::fprintf(stderr, "stiffness_from_fabric: I/O error: %s\n", e.what());
    return gw::kExitIo;
  } catch (const gw::NumericalError& e) {
    std::fprintf(stderr, "stiffness_from_fabric: numerical error: %s\n", e.what());
    return gw::kExitNumerical;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stiffness_from_fabric: error: %s\n", e.what());
    return gw::kExitOther;
  }
}
