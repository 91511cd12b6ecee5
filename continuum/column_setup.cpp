/// \file column_setup.cpp
/// Scene keys of continuum_wave (all optional unless marked):
///   [continuum] degree (1|2|4, default 4), scheme ("leapfrog"|"fourth_order", default fourth_order),
///     nodes_per_wavelength (default 10) or elements_per_length [1/m], lateral ("uniform"|"resolved",
///     default uniform unless n_lateral is set; see read_discretization), n_lateral (elements across x, y
///     of the resolved column, default 1), cfl_safety (default 0.5), dt [s] (default from the CFL estimate),
///     allow_unstable_dt (default false: a dt above the stability limit is refused),
///     far_end ("fixed"|"free", default fixed), drive (pulse table, default "perturbation.pulse",
///     else "walls.bottom.motion"), drive_direction ("x"|"y"|"z", default z), probe_interval [s],
///     snapshot_every (steps between the ParaView field files, field_series.h; default 0: none)
///   [continuum.isotropic] lambda, mu [Pa], rho [kg/m^3]   (when no stiffness file is given)
///   [continuum.viscosity] voigt (36 numbers, row-major) or lambda, mu [Pa s]: Kelvin–Voigt damping
///     (used per ViscositySource, column_setup.h; --viscosity from-stiffness takes the stiffness file's
///     affine dashpot viscosity instead)
///   [boundary] z ("walls"|"periodic", as dem_run); periodic: [perturbation] type ("layer_shift"|
///     "layer_kick"), layer, direction, amplitude [m or m/s] and [packing] n_layers (default 60), mapped
///     to an initial field (column_setup.h); a random or file packing with a layer perturbation is a
///     periodic column of [probes] n_slabs (required) slabs
///   [continuum.box] lo, hi [m]                            (required without a column/box in the stiffness file)
///   [probes] positions [m]; [time] duration [s] (required)
#include "continuum/column_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/memory_limit.h"
#include "common/pulse.h"
#include "common/scene.h"
#include "common/stiffness_schema.h"

namespace gw::continuum {
namespace {

namespace sh = gw::stiffness_h5;

/// The affine dashpot viscosity in stiffness.h5 (docs/hdf5_schema.md).
const std::string kEtaName = sh::viscosity_voigt_name("affine");

std::array<double, 3> read_point(Scene& scene, const std::string& key) {
  const auto v = scene.get_double_list(key, {}, Range(), "m");
  if (v.size() != 3) scene.fail(key, "expected a list of 3 coordinates [m]");
  return {{v[0], v[1], v[2]}};
}

/// A 6x6 dataset of stiffness.h5 as a Voigt matrix.
VoigtStiffness read_voigt(const h5::File& f, const std::string& name) {
  const std::array<double, 36> c = sh::read_voigt(f, name);
  return VoigtStiffness::from_row_major(c.data(), f.path() + ": key '" + name + "'");  // as InputError names a key
}

/// C, rho, the affine dashpot viscosity (when stored) and the column (/column, else /box, when stored)
/// from stiffness.h5 (common/stiffness_schema.h validates each value).
void read_stiffness_file(const h5::File& f, const std::string& tensor, ColumnRun& run, bool* has_box,
                         std::optional<VoigtStiffness>* eta) {
  const std::string& path = f.path();
  const std::string name = sh::voigt_name(tensor);
  if (!f.exists(name)) throw InputError(path, name, "tensor not found (run stiffness_from_fabric first?)");
  run.problem.stiffness = read_voigt(f, name);
  run.problem.rho = sh::read_rho_bulk(f);
  run.material_source = path + ":/" + name;
  if (f.exists(kEtaName)) *eta = read_voigt(f, kEtaName);
  const std::optional<sh::Box> column = sh::read_column(f);
  *has_box = column.has_value();
  if (column) {
    run.problem.lo = column->lo;
    run.problem.hi = column->hi;
    run.column_source = path + ":/" + column->group;
  }
}

/// Refuses a mesh whose memory cannot fit the machine, before it is built: the explicit scheme keeps at
/// least four vectors of one double per DoF (displacement, velocity, right-hand side, the diagonal mass),
/// a lower bound of what the solver allocates. DoFs: 3 (p n_z + 1) for the uniform column, times
/// (p n_lateral)^2 nodes across the periodic lateral faces of the resolved mesh. Blames n_lateral when the
/// lateral nodes outnumber those along z, else the key that set n_z.
void check_mesh_memory(Scene& scene, bool uniform, unsigned degree, unsigned n_lat, double nz) {
  const double across = uniform ? 1.0 : std::pow(double(degree) * double(n_lat), 2.0);
  const double along = double(degree) * nz + 1.0;
  const double dofs = 3.0 * across * along;
  const std::string key = across > along ? "continuum.n_lateral"
                          : scene.has("continuum.elements_per_length") ? "continuum.elements_per_length"
                                                                       : "continuum.nodes_per_wavelength";
  std::ostringstream what;
  what << dofs << " DoFs (" << nz << " elements along z, " << (uniform ? 1 : n_lat) << "^2 across, degree "
       << degree << ") x 4 vectors x 8 B, a lower bound";
  check_memory(scene.file(), key, 32.0 * dofs, machine_memory_bytes(), what.str());
  if (nz > double(std::numeric_limits<unsigned>::max()))
    scene.fail(key, "more elements along z than the mesh can count (" + std::to_string(nz) + ")");
}

/// The fastest P wave a material may carry [m/s]: about three times the upper bound of the speed of
/// sound in condensed matter, v_u = alpha (m_e / (2 m_p))^(1/2) c = 36 km/s (Trachenko et al., Sci. Adv. 6,
/// eabc8662, 2020). A density far below the stiffness's (1e-300 kg/m^3) would otherwise make the CFL step
/// so small that the run never ends (or its estimate not finite).
constexpr double kMaxWaveSpeed = 1e5;

/// Refuses a density `rho` [kg/m^3] (`key` of `file`) that is not finite or makes the P wave along z,
/// sqrt(Gamma_max / rho) with Gamma_max the largest eigenvalue of C's Christoffel matrix along z, faster
/// than kMaxWaveSpeed: the allowed range is rho >= Gamma_max / kMaxWaveSpeed^2. C is positive definite.
void check_density(const std::string& file, const std::string& key, double rho, const VoigtStiffness& c) {
  const double gamma_max = std::pow(c.speeds_z(1.0)[2], 2);  // [Pa]: rho c_P^2 at rho = 1 kg/m^3
  const double rho_min = gamma_max / (kMaxWaveSpeed * kMaxWaveSpeed);
  if (std::isfinite(rho) && rho >= rho_min) return;
  char what[80] = "is not a density";
  if (rho > 0.0 && std::isfinite(rho))
    std::snprintf(what, sizeof what, "makes the P wave along z travel at %.4g m/s", std::sqrt(gamma_max / rho));
  char msg[400];
  std::snprintf(msg, sizeof msg,
                "%.4g kg/m^3 %s (allowed: %.4g kg/m^3 <= density < inf, which keeps the P wave along z, "
                "sqrt(%.4g Pa / density), below %.0f m/s, about three times the fastest sound in condensed matter)",
                rho, what, rho_min, gamma_max, kMaxWaveSpeed);
  throw InputError(file, key, msg);
}

void read_material(Scene& scene, const h5::File* stiffness, const std::string& tensor, ColumnRun& run,
                   std::optional<VoigtStiffness>* eta) {
  bool has_box = false;
  const std::string stiffness_file = stiffness ? stiffness->path() : "";
  if (stiffness) {
    read_stiffness_file(*stiffness, tensor, run, &has_box, eta);
  } else {
    if (!scene.has("continuum.isotropic.lambda"))
      scene.fail("continuum.isotropic", "no material: pass --stiffness stiffness.h5 or set [continuum.isotropic]");
    const double lambda = scene.require_double("continuum.isotropic.lambda", Range(), "Pa");
    const double mu = scene.require_double("continuum.isotropic.mu", Range::positive(), "Pa");
    run.problem.rho = scene.require_double("continuum.isotropic.rho", Range::positive(), "kg/m^3");
    run.problem.stiffness = VoigtStiffness::isotropic(lambda, mu);
    run.material_source = "scene";
  }
  const std::string file = stiffness ? stiffness_file : scene.file();
  if (!run.problem.stiffness.is_positive_definite())
    throw InputError(file, stiffness ? sh::voigt_name(tensor) : "continuum.isotropic",
                     "stiffness tensor is not positive definite");
  check_density(file, stiffness ? std::string(sh::kStiffness) + "." + sh::kRhoBulk : "continuum.isotropic.rho",
                run.problem.rho, run.problem.stiffness);
  if (scene.has("continuum.box.lo") || !has_box) {
    run.problem.lo = read_point(scene, "continuum.box.lo");
    run.problem.hi = read_point(scene, "continuum.box.hi");
    run.column_source = "scene:[continuum.box]";
  }
}

/// [continuum.viscosity]: a Voigt 6x6 (36 entries) or an isotropic (lambda, mu) viscosity [Pa s]; empty
/// when the scene has none.
std::optional<VoigtStiffness> read_scene_viscosity(Scene& scene) {
  std::optional<VoigtStiffness> eta;
  if (scene.has("continuum.viscosity.voigt")) {
    const auto v = scene.get_double_list("continuum.viscosity.voigt", {}, Range(), "Pa s");
    if (v.size() != 36) scene.fail("continuum.viscosity.voigt", "expected 36 numbers (6x6, row-major) [Pa s]");
    eta = VoigtStiffness::from_row_major(v.data(), scene.file());
  } else if (scene.has("continuum.viscosity.mu")) {
    const double lambda = scene.get_double("continuum.viscosity.lambda", 0.0, Range(), "Pa s");
    const double mu = scene.require_double("continuum.viscosity.mu", Range::positive(), "Pa s");
    eta = VoigtStiffness::isotropic(lambda, mu);
  }
  if (eta && !eta->is_positive_semidefinite())
    scene.fail("continuum.viscosity", "viscosity tensor is not positive semidefinite (it would create energy)");
  return eta;
}

/// Chooses the Kelvin–Voigt viscosity (ViscositySource); `from_file` is the stiffness file's affine
/// dashpot viscosity, when it has one.
void select_viscosity(Scene& scene, ViscositySource mode, const std::string& stiffness_file,
                      const std::optional<VoigtStiffness>& from_file, ColumnRun& run) {
  const std::optional<VoigtStiffness> from_scene = read_scene_viscosity(scene);
  // auto: the scene's table, else undamped; the dashpot viscosity is opt-in (column_setup.h).
  if (mode == ViscositySource::kAuto) mode = from_scene ? ViscositySource::kScene : ViscositySource::kNone;
  run.viscosity_source = "none";
  if (mode == ViscositySource::kScene) {
    if (!from_scene) scene.fail("continuum.viscosity", "--viscosity scene, but the scene has no [continuum.viscosity]");
    run.problem.viscosity = from_scene;
    run.viscosity_source = "scene";
  } else if (mode == ViscositySource::kFromStiffness) {
    if (!from_file)
      throw InputError(stiffness_file.empty() ? "--stiffness" : stiffness_file, kEtaName,
                       "--viscosity from-stiffness needs a stiffness file with the affine dashpot viscosity "
                       "(stiffness_from_fabric writes it)");
    if (!from_file->is_positive_semidefinite())
      throw InputError(stiffness_file, kEtaName, "viscosity tensor is not positive semidefinite");
    if (from_scene) run.warnings.push_back("[continuum.viscosity] ignored: --viscosity from-stiffness");
    run.viscosity_source = stiffness_file + ":/" + kEtaName + " (affine estimate)";
    if (from_file->is_zero()) run.viscosity_source += ", zero: the run's dashpots are off";
    else run.problem.viscosity = from_file;
  } else if (from_scene) {
    run.warnings.push_back("[continuum.viscosity] ignored: --viscosity none");
  }
}

/// A periodic DEM column: its layer shift / kick as an initial box field (column_setup.h); `layered`: a
/// regular packing (its layers), else the probe slabs of a random or file packing.
void read_layer_perturbation(Scene& scene, bool layered, ColumnRun& run) {
  ColumnProblem& p = run.problem;
  const std::string type = scene.get_string("perturbation.type", "none", {"none", "layer_shift", "layer_kick", "layer_spin"});
  if (type == "none") scene.fail("perturbation.type", "a periodic column needs layer_shift or layer_kick to start a wave");
  if (type == "layer_spin")
    scene.fail("perturbation.type", "layer_spin has no continuum equivalent (a Cauchy continuum has no rotations)");
  // A regular packing's layers, or the probe slabs of a random or file packing (dem/scene_setup.cpp:
  // equal slabs over the periodic box, whose count the continuum cannot derive without the radii).
  if (!layered && !scene.has("probes.n_slabs"))
    scene.fail("probes.n_slabs", "required for the continuum of a random or file packing: the DEM's slab count (2 or more)");
  const auto n_layers = layered ? scene.get_int("packing.n_layers", 60, 2, 1000000) : scene.get_int("probes.n_slabs", 2, 2, 1000000);
  const double h = (p.hi[2] - p.lo[2]) / static_cast<double>(n_layers);  // layer l owns [lo + l h, lo + (l+1) h)
  const auto layer = scene.get_int("perturbation.layer", 0, 0, n_layers - 1);
  const std::string dir = scene.get_string("perturbation.direction", "z", {"x", "y", "z"});
  const bool shift = type == "layer_shift";
  const double amplitude = scene.require_double("perturbation.amplitude", {-1.0, 1.0, false, false}, shift ? "m" : "m/s");
  // perturbation.half_width W: the DEM moves layers layer ± j (periodic images) by the Hann weights
  // cos²(π j / (2W + 2)), j ≤ W (dem/perturbation.cpp). W = 0: the layer's box (its spectrum reaches the
  // zone edge, like the DEM's). W > 0: the smooth profile A cos²(π s / ((2W + 2) h)), |s| < (W + 1) h from
  // the layer centre, whose values at the layer centres are the DEM's weights and whose integral
  // A (W + 1) h equals the DEM's Σ_j w_j h (Σ_j cos²(π j/(2W+2)) = W + 1), so mass-weighted moments
  // agree; a staircase of boxes would add steps at every layer edge, broadband content the lattice
  // does not have.
  const long long half_width = scene.get_int("perturbation.half_width", 0, 0, (n_layers - 1) / 2);
  const double z_lo = p.lo[2] + static_cast<double>(layer) * h, z_hi = z_lo + h;
  const auto axis = static_cast<std::size_t>(dir[0] - 'x');
  const double period = p.hi[2] - p.lo[2], zc = z_lo + 0.5 * h, reach = static_cast<double>(half_width + 1) * h;
  VectorField box = [z_lo, z_hi, axis, amplitude](const std::array<double, 3>& x) {
    std::array<double, 3> v{};
    if (x[2] >= z_lo && x[2] < z_hi) v[axis] = amplitude;
    return v;
  };
  p.initial.z_breaks = {z_lo, z_hi};
  if (half_width > 0) {
    box = [zc, reach, period, axis, amplitude](const std::array<double, 3>& x) {
      std::array<double, 3> v{};
      const double s = x[2] - zc - period * std::round((x[2] - zc) / period);  // nearest periodic image
      if (std::abs(s) < reach) {
        const double c = std::cos(0.5 * M_PI * s / reach);
        v[axis] = amplitude * c * c;
      }
      return v;
    };
    const double lo = zc - reach - period * std::floor((zc - reach - p.lo[2]) / period);
    const double hi = zc + reach - period * std::floor((zc + reach - p.lo[2]) / period);
    p.initial.z_breaks = {std::min(lo, hi), std::max(lo, hi)};  // the support's ends, wrapped into the column
  }
  if (!shift) {
    // As the DEM (dem/perturbation.h): the kick less its mean A reach / L (each profile integrates to
    // A reach over the period), so that the periodic column's centre of mass stays at rest.
    const double mean = amplitude * reach / period;
    box = [box, mean, axis](const std::array<double, 3>& x) {
      std::array<double, 3> v = box(x);
      v[axis] -= mean;
      return v;
    };
  }
  (shift ? p.initial.displacement : p.initial.velocity) = box;
  p.periodic_z = true;
  run.layer_height = h;
  run.source = zc;
  // The box's spectrum h sinc(kh/2) reaches the lattice's Brillouin-zone edge k = pi/h; that
  // wavelength 2h of the slowest wave sets the mesh (finer structure is not the continuum's).
  run.max_frequency = run.problem.stiffness.speeds_z(p.rho)[0] / (2.0 * h);
}

void read_discretization(Scene& scene, ColumnRun& run) {
  ColumnProblem& p = run.problem;
  p.degree = static_cast<unsigned>(scene.get_int("continuum.degree", 4, 1, 4));
  if (p.degree == 3) scene.fail("continuum.degree", "degree 3 is not built (1, 2 or 4)");
  p.scheme = scene.get_string("continuum.scheme", "fourth_order", {"leapfrog", "fourth_order"}) == "leapfrog"
                 ? TimeScheme::kLeapfrog
                 : TimeScheme::kFourthOrder;
  p.cfl_safety = scene.get_double("continuum.cfl_safety", 0.5, {0.0, 1.0, true, false}, "1");
  p.dt = scene.get_double("continuum.dt", 0.0, Range::non_negative(), "s");
  p.allow_unstable_dt = scene.get_bool("continuum.allow_unstable_dt", false);
  p.far_end = scene.get_string("continuum.far_end", "fixed", {"fixed", "free"}) == "free" ? FarEnd::kFree : FarEnd::kFixed;
  // The lateral resolution (Lateral, elastic_wave_solver.h). Every source this reader builds is uniform
  // across the column (a layer perturbation moves whole slabs, the wall drive the whole z = lo face) and
  // the lateral faces are periodic, so u = u(z, t) exactly, whatever the anisotropy of C: the 1-D
  // column ("uniform", default) carries 3 (p n_z + 1) DoFs where one element across carries
  // (p + 1)^2 times as many, with the same probe series (to roundoff at equal dt). "resolved" is the 3-D
  // mesh with n_lateral elements across; setting n_lateral selects it.
  const bool has_n_lateral = scene.has("continuum.n_lateral");
  const bool uniform =
      scene.get_string("continuum.lateral", has_n_lateral ? "resolved" : "uniform", {"uniform", "resolved"}) == "uniform";
  if (uniform && has_n_lateral)
    scene.fail("continuum.n_lateral", "elements across need continuum.lateral = \"resolved\" (the uniform column has none)");
  p.lateral = uniform ? Lateral::kUniform : Lateral::kResolved;
  const auto n_lat = static_cast<unsigned>(scene.get_int("continuum.n_lateral", 1, 1, 1024));
  run.speeds = p.stiffness.speeds_z(p.rho);
  const double length = p.hi[2] - p.lo[2];
  if (!(length > 0.0)) scene.fail("continuum.box", "hi must exceed lo along z");
  // Nodes per wavelength N = p lambda_min / h with lambda_min = c_min / f_max (a degree-p element
  // carries p node spacings).
  double nz = 0.0;
  if (scene.has("continuum.elements_per_length")) {
    nz = std::ceil(length * scene.require_double("continuum.elements_per_length", Range::positive(), "1/m"));
  } else {
    const double n = scene.get_double("continuum.nodes_per_wavelength", 10.0, Range::positive(), "1");
    nz = std::ceil(length * run.max_frequency * n / (p.degree * run.speeds[0]));
  }
  if (run.layer_height > 0.0) {
    // Whole elements per DEM layer: the layer slabs (and the perturbed layer's box) are unions of
    // elements, so the box's projection stays symmetric about the layer centre (no source offset).
    const double n_layers = std::round(length / run.layer_height);
    nz = n_layers * std::ceil(std::max(1.0, nz) / n_layers);
  }
  check_mesh_memory(scene, uniform, p.degree, n_lat, std::max(1.0, nz));
  p.n_cells = {{n_lat, n_lat, static_cast<unsigned>(std::max(1.0, nz))}};
  run.nodes_per_wavelength = p.degree * run.speeds[0] / (run.max_frequency * length / p.n_cells[2]);
  if (run.nodes_per_wavelength < 5.0) {
    std::ostringstream msg;
    msg << "mesh too coarse for the pulse: " << run.nodes_per_wavelength << " nodes per wavelength of the slowest "
        << "wave at " << run.max_frequency << " Hz (want >= 5)";
    run.warnings.push_back(msg.str());
  }
}

}  // namespace

ViscositySource parse_viscosity_source(const std::string& name) {
  if (name == "auto") return ViscositySource::kAuto;
  if (name == "from-stiffness") return ViscositySource::kFromStiffness;
  if (name == "scene") return ViscositySource::kScene;
  if (name == "none") return ViscositySource::kNone;
  throw InputError("", "--viscosity", "expected auto, from-stiffness, scene or none, got '" + name + "'");
}

ColumnRun column_from_scene(Scene& scene, const std::string& stiffness_file, const std::string& tensor,
                            ViscositySource viscosity) {
  if (stiffness_file.empty()) return column_from_scene(scene, nullptr, tensor, viscosity);
  const h5::File f(stiffness_file, h5::File::Mode::kRead);
  return column_from_scene(scene, &f, tensor, viscosity);
}

ColumnRun column_from_scene(Scene& scene, const h5::File* stiffness, const std::string& tensor,
                            ViscositySource viscosity) {
  ColumnRun run;
  std::optional<VoigtStiffness> eta_file;
  const std::string stiffness_file = stiffness ? stiffness->path() : "";
  read_material(scene, stiffness, tensor, run, &eta_file);
  select_viscosity(scene, viscosity, stiffness_file, eta_file, run);
  // Periodic: boundary.z of a regular (or list) packing; a random or file packing with a layer
  // perturbation, which dem_run only accepts on a periodic column.
  const bool layered = scene.get_string("packing.type", "regular", {}) == "regular";
  const bool layer_source = scene.get_string("perturbation.type", "none", {}) != "none";
  if (scene.get_string("boundary.z", "walls", {"walls", "periodic"}) == "periodic" || (!layered && layer_source)) {
    read_layer_perturbation(scene, layered, run);
  } else {
    const std::string fallback = scene.has("perturbation.pulse") ? "perturbation.pulse" : "walls.bottom.motion";
    const std::string drive = scene.get_string("continuum.drive", fallback);
    const Pulse pulse = Pulse::from_scene(scene, drive, "m");
    run.max_frequency = pulse.max_frequency();
    run.problem.drive = [pulse](double t) { return pulse.value(t); };
    const std::string axis = scene.get_string("continuum.drive_direction", "z", {"x", "y", "z"});
    run.problem.drive_direction = {{axis == "x" ? 1.0 : 0.0, axis == "y" ? 1.0 : 0.0, axis == "z" ? 1.0 : 0.0}};
  }
  read_discretization(scene, run);
  run.problem.probe_z = scene.get_double_list("probes.positions", {}, Range(), "m");
  for (std::size_t k = 0; k < run.problem.probe_z.size(); ++k) {
    const double z = run.problem.probe_z[k];
    if (z < run.problem.lo[2] || z > run.problem.hi[2]) {
      std::ostringstream msg;
      msg << "probe plane z = " << z << " m lies outside the column [" << run.problem.lo[2] << ", "
          << run.problem.hi[2] << "] m";
      scene.fail("probes.positions[" + std::to_string(k) + "]", msg.str());
    }
  }
  // A periodic DEM column records every layer; the continuum then samples the plane at every layer
  // centre too (after the scene's own planes, which keep their positions): the attenuation estimate needs
  // receivers downstream of the source (apps/report_attenuation.cpp), and the first probe plane of such a
  // scene is the perturbed layer itself. continuum.probe_layers = false keeps only probes.positions.
  const bool probe_layers = scene.get_bool("continuum.probe_layers", true);  // read in every scene (a known key)
  if (run.layer_height > 0.0 && probe_layers) {
    const double h = run.layer_height, lo = run.problem.lo[2];
    const auto n_layers = static_cast<long long>(std::llround((run.problem.hi[2] - lo) / h));
    std::vector<double>& planes = run.problem.probe_z;
    for (long long l = 0; l < n_layers; ++l) {
      const double z = lo + (static_cast<double>(l) + 0.5) * h;
      const bool present = std::any_of(planes.begin(), planes.end(), [&](double q) { return std::abs(q - z) < 1e-6 * h; });
      if (!present) planes.push_back(z);
    }
    std::sort(planes.begin(), planes.end());
  }
  run.duration = scene.require_double("time.duration", Range::positive(), "s");
  run.probe_interval = scene.get_double("continuum.probe_interval", 0.0, Range::non_negative(), "s");
  run.snapshot_every = static_cast<std::size_t>(scene.get_int("continuum.snapshot_every", 0, 0, 1LL << 40));
  return run;
}

void check_continuum_keys(Scene& scene) { scene.check_unknown_keys("continuum"); }

}  // namespace gw::continuum
