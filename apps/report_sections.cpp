#include "apps/report_sections.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "analysis/group_velocity.h"
#include "analysis/spectrum.h"
#include "common/continuum_schema.h"
#include "common/dataset_reads.h"
#include "common/errors.h"
#include "common/fabric_schema.h"
#include "common/h5_file.h"
#include "common/scene.h"

namespace report {
namespace an = gw::analysis;
using nlohmann::json;

namespace {

/// The scene a file was made from: its verbatim text with the `--set` overrides (docs/hdf5_schema.md
/// provenance; the `--sweep` line is not an override of one run).
gw::Scene scene_of(const gw::h5::File& f) {
  std::vector<std::string> overrides;
  std::istringstream lines(f.get_attr_string_or("/", "overrides", ""));
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line.rfind("--", 0) != 0) overrides.push_back(line);
  return gw::Scene::from_string(f.get_attr_string_or("/", "scene_text", ""), f.path() + " (scene_text)", overrides);
}

/// Every `stride`-th value of x, so that a figure's series stay small.
std::vector<double> thin(const std::vector<double>& x, std::size_t stride) {
  std::vector<double> out;
  for (std::size_t i = 0; i < x.size(); i += stride) out.push_back(x[i]);
  return out;
}

/// x − x[0]: the dynamic part of a signal that starts at rest (a wall stress starts at P0).
std::vector<double> minus_first(std::vector<double> x) {
  const double x0 = x.empty() ? 0.0 : x[0];
  for (double& v : x) v -= x0;
  return x;
}

/// The stride that keeps at most 2000 points.
std::size_t stride_for(std::size_t n) { return std::max<std::size_t>(1, (n + 1999) / 2000); }

/// The DEM's static stress P0 (the wall probes' attribute), or the largest |σ| at t = 0 of the layers.
double static_stress(const ModelProbes& m) {
  if (m.probes.walls.p0 > 0) return m.probes.walls.p0;
  double p = 0;
  for (std::size_t l = 0; l < m.probes.n_l(); ++l) p = std::max(p, std::abs(m.probes.stress[l * 6 + 2]));
  return p;
}

}  // namespace

ModelProbes read_model(const std::string& path, const std::string& label, const std::string& group) {
  ModelProbes m;
  m.label = label;
  const gw::h5::File f(path, gw::h5::File::Mode::kRead);
  m.probes = an::read_probe_series(f, group);
  gw::Scene scene = scene_of(f);
  m.scene_name = scene.get_string("scene.name", f.get_attr_string_or("/", "scene_file", ""), {});
  // A sweep keeps one box per run.
  const gw::fabric_h5::Box box = gw::fabric_h5::read_box(f, group.empty() ? "" : group + "/");
  const auto ax = static_cast<std::size_t>(m.probes.axis);
  m.spec = an::pair_spec(scene, box.periodic[ax], box.hi[ax] - box.lo[ax]);
  m.pairs = an::probe_pairs(m.probes, m.spec);
  m.shifted_start = scene.get_string("perturbation.type", "none", {}) == "layer_shift";
  m.source_half_width = static_cast<int>(scene.get_int("perturbation.half_width", 0, 0, 1000000));
  m.layer_start = scene.get_string("perturbation.type", "none", {}).rfind("layer_", 0) == 0;
  const bool regular = scene.get_string("packing.type", "regular", {}) == "regular";
  m.n_layers = static_cast<int>(regular ? scene.get_int("packing.n_layers", 60, 2, 1000000)
                                        : scene.get_int("probes.n_slabs", 2, 2, 1000000));
  if (group.empty()) m.continuum = gw::continuum_h5::read_model(f);
  return m;
}

json wall_section(const std::vector<const ModelProbes*>& models) {
  json series = json::array();
  const double p0 = static_stress(*models.front());
  for (const ModelProbes* m : models) {
    const an::WallSeries& w = m->probes.walls;
    const std::size_t s = stride_for(m->probes.n_t());
    for (std::size_t k = 0; k < w.n_w(); ++k) {
      std::vector<double> v = minus_first(w.stress_of(k));
      for (double& x : v) x /= p0;
      series.push_back({{"model", m->label}, {"label", m->label + " " + w.names[k] + " wall"},
                        {"time", thin(m->probes.time, s)}, {"values", thin(v, s)}});
    }
  }
  if (series.empty()) return json();
  return {{"p0", p0}, {"ylabel", "wall stress change (sigma_n - sigma_n(0)) / P0"}, {"series", series}};
}

json layer_section(const std::vector<const ModelProbes*>& models, const an::Band* band) {
  json timed = json::array(), stress = json::array();
  // A series low-passed to the band (when given), shown from the record's first sample (the filter's
  // lead before it, analysis/band_limit.h, is left out of the figure).
  const auto shown = [band](const std::vector<double>& x, double dt) {
    if (!band) return x;
    const std::vector<double> y = an::low_pass(x, dt, *band);
    return std::vector<double>(y.end() - static_cast<long>(x.size()), y.end());
  };
  std::string stress_label;
  const double p0 = static_stress(*models.front());
  for (const ModelProbes* m : models) {
    if (m->probes.n_l() == 0 || m->spec.positions.size() != 2) continue;
    const an::PairSpec& sp = m->spec;
    const std::string wave = an::wave_of(sp.signal, m->probes.axis);
    const int axis = m->probes.axis, pol = sp.signal.component;
    // The layer stress of the wave (seed Fig. 4: σ_zz for P, σ_xz / σ_yz for S; for a spin the shear
    // stress of the S wave it couples to); Voigt yz = 3, xz = 4, xy = 5 for the pair (axis, pol).
    const int spin_pol = 3 - axis - pol;  // ω about x carries u_y along z
    const int voigt = wave == "P" ? axis : 6 - axis - (wave == "rotational" ? spin_pol : pol);
    static const char* const kVoigt[] = {"xx", "yy", "zz", "yz", "xz", "xy"};
    stress_label = std::string("sigma_") + kVoigt[voigt];
    const std::size_t s = stride_for(m->probes.n_t());
    // Baseline: each layer's own stress at t = 0 (its static stress: P0 in a regular DEM column, the
    // slab's own in a random one, 0 in the continuum, which carries no prestress). After a layer shift
    // the layers next to it start strained, so there the receiver's, whose first sample the wave has
    // not reached (a regular column's layers all carry the same static stress).
    const auto comp = static_cast<std::size_t>(voigt);
    const double receiver0 = m->probes.stress[m->probes.nearest_layer(sp.positions[1]) * 6 + comp];
    for (std::size_t k = 0; k < sp.positions.size(); ++k) {
      const std::size_t l = m->probes.nearest_layer(sp.positions[k]);
      const double baseline = m->shifted_start ? receiver0 : m->probes.stress[l * 6 + comp];
      char label[96];
      std::snprintf(label, sizeof label, "%s z = %.4g m", m->label.c_str(), m->probes.z[l]);
      std::vector<double> v = m->probes.layer_series(m->probes.stress, 6, l, comp);
      for (double& x : v) x = (x - baseline) / p0;
      if (m->probes.n_t() > 1) v = shown(v, m->probes.time[1] - m->probes.time[0]);
      stress.push_back({{"model", m->label}, {"label", label}, {"probe", k == 0 ? "sender" : "receiver"},
                        {"time", thin(m->probes.time, s)}, {"values", thin(v, s)}});
    }
    for (const an::ProbePair& pair : m->pairs) {
      if (pair.signal.rfind("wall", 0) == 0) continue;
      for (const auto& [series, z, probe] : {std::tuple{&pair.s0, pair.position0, "sender"}, std::tuple{&pair.s1, pair.position1, "receiver"}}) {
        char label[96];
        std::snprintf(label, sizeof label, "%s z = %.4g m", m->label.c_str(), z);
        timed.push_back({{"model", m->label}, {"label", label}, {"probe", probe}, {"time", thin(m->probes.time, s)},
                         {"values", thin(shown(*series, pair.sampling.dt), s)}});
      }
    }
  }
  if (stress.empty()) return json();
  const std::string unit = models.front()->spec.signal.field == an::ProbeField::kAngularVelocity ? "rad/s" : "m/s";
  json out = {{"timed", {{"ylabel", "timed signal " + models.front()->spec.signal.name + " [" + unit + "]"}, {"series", timed}}},
              {"stress", {{"ylabel", "layer " + stress_label + " change / P0"}, {"series", stress}}}};
  if (band) out["band"] = {{"f_pass", band->f_pass}, {"f_stop", band->f_stop}, {"basis", band->basis}};
  return out;
}

std::optional<LayerBand> layer_band(const ModelProbes& cont) {
  if (!cont.layer_start || cont.probes.n_l() == 0 || !cont.continuum) return std::nullopt;
  const gw::continuum_h5::Model* material = &*cont.continuum;
  const int axis = cont.probes.axis;
  const int dof = an::signal_dof(cont.spec.signal.field, cont.spec.signal.component, axis);
  if (dof > 2) return std::nullopt;  // a rotation: the Cauchy continuum has none
  const double n_layers = cont.n_layers;
  const std::vector<double>& c = material->c;
  const std::array<double, 3>& n_cells = material->n_cells;
  const double rho = material->rho, degree = material->degree;
  const auto a = static_cast<std::size_t>(axis);
  const double length = material->box.hi[a] - material->box.lo[a], h = length / n_layers;
  // Christoffel along the axis: Γ_ik = C_{i a k a} (Voigt index of the pair (i, a): i = a ? i : 6 − i − a).
  const auto voigt = [](int i, int j) { return i == j ? i : 6 - i - j; };
  Eigen::Matrix3d gamma;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) gamma(i, k) = c[static_cast<std::size_t>(6 * voigt(i, axis) + voigt(k, axis))];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(gamma);
  LayerBand out;
  double c_min = HUGE_VAL, along = -1;
  for (int w = 0; w < 3; ++w) {
    const double v = std::sqrt(std::max(0.0, eig.eigenvalues()[w]) / rho);  // Γ p = ρ v² p
    out.c_max = std::max(out.c_max, v), c_min = std::min(c_min, v);
    if (std::abs(eig.eigenvectors()(dof, w)) > along) along = std::abs(eig.eigenvectors()(dof, w)), out.c_wave = v;
  }
  const double f_edge = out.c_wave / (2.0 * h);  // wavelength 2 h of the timed wave
  const double f_mesh = c_min * degree * n_cells[static_cast<std::size_t>(axis)] / (5.0 * length);  // 5 nodes per wavelength
  out.band.f_stop = std::min(f_edge, f_mesh);
  out.band.f_pass = 0.5 * out.band.f_stop;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: wavelengths of 2 layers (h = %.4g mm) and longer at the continuum's %.4g m/s",
                f_edge <= f_mesh ? "zone edge of the layer grid" : "coarse mesh, 5 nodes per wavelength", 1e3 * h, out.c_wave);
  out.band.basis = buf;
  return out;
}

std::vector<an::ProbePair> band_limited_pairs(const std::vector<an::ProbePair>& pairs, const an::Band& band, double v_max) {
  std::vector<an::ProbePair> out;
  for (const an::ProbePair& p : pairs) {
    if (p.signal.rfind("wall", 0) == 0) continue;
    out.push_back(an::band_limited(p, band));
    if (!(out.back().v_max > 0)) out.back().v_max = v_max;
  }
  return out;
}

json spectra_section(const std::vector<const ModelProbes*>& models) {
  json out = json::array();
  for (const ModelProbes* m : models) {
    if (m->pairs.empty()) continue;
    const an::ProbePair& pair = m->pairs.front();
    // The direct arrival only: cut both series halfway between the direct and the first unwanted
    // arrival at the receiver (the estimators' own window, analysis/probe_speeds.h).
    std::size_t n = pair.s0.size();
    for (const an::SpeedResult& r : an::probe_wave_speeds(pair))
      if (r.ok && r.tof.method == an::TofMethod::kPeak && pair.extra_path > 0) {
        const double t_end = r.tof.time1 + 0.5 * pair.extra_path / r.tof.speed;
        n = std::min(n, static_cast<std::size_t>(std::max(0.0, (t_end - pair.sampling.t0) / pair.sampling.dt)));
      }
    if (n < 16) continue;
    const std::vector<double> s0 = minus_first({pair.s0.begin(), pair.s0.begin() + static_cast<long>(n)});
    const std::vector<double> s1 = minus_first({pair.s1.begin(), pair.s1.begin() + static_cast<long>(n)});
    an::SpectrumOptions opt;
    opt.n_fft = 4 * an::fft_length(n, opt);  // zero padding: a smooth spectrum of the transient
    const an::PowerSpectrum p0 = an::power_spectrum(s0, pair.sampling.dt, opt), p1 = an::power_spectrum(s1, pair.sampling.dt, opt);
    const an::TransferFunction tf = an::transfer_function(s0, s1, pair.sampling.dt, opt);
    const std::vector<double> alpha = an::attenuation(tf, std::abs(pair.position1 - pair.position0));
    // Shown up to the highest frequency where the sender still has 3e-2 of its peak amplitude: cutting
    // the window while a disordered column's coda still rings leaves a leakage floor with ripples up to
    // 1–2e-2 of the peak (random_column: P 6e-3, S 1.3e-2), where |H| is the ratio of two leakage
    // tails, not an attenuation.
    const double a_max = *std::max_element(p0.amplitude.begin(), p0.amplitude.end());
    std::size_t top = 1;
    for (std::size_t k = 0; k < p0.amplitude.size(); ++k)
      if (p0.amplitude[k] >= 3e-2 * a_max) top = k + 1;
    const auto head = [top](const std::vector<double>& x) { return std::vector<double>(x.begin(), x.begin() + static_cast<long>(top)); };
    std::vector<double> mag = head(tf.magnitude), att = head(alpha);
    json att_json = json::array();
    for (double a : att) att_json.push_back(std::isfinite(a) ? json(a) : json());
    out.push_back({{"model", m->label}, {"signal", pair.signal}, {"distance", std::abs(pair.position1 - pair.position0)},
                   {"window_seconds", static_cast<double>(n) * pair.sampling.dt}, {"frequency", head(p0.frequency)},
                   {"sender_amplitude", head(p0.amplitude)}, {"receiver_amplitude", head(p1.amplitude)},
                   {"transfer_magnitude", mag}, {"attenuation", att_json}});
  }
  return out.empty() ? json() : out;
}

json sweep_section(const std::string& path, std::vector<an::SpeedRow>* rows, std::vector<SweepRun>* runs) {
  const gw::h5::File f(path, gw::h5::File::Mode::kRead);
  if (!f.has_attr("sweep", "key")) return json();
  const std::string key = f.get_attr_string("sweep", "key");
  json series = json::array();
  for (int k = 0;; ++k) {
    char group[32];
    std::snprintf(group, sizeof group, "sweep/%03d", k);
    if (!f.exists(group)) break;
    SweepRun run;
    run.value = f.get_attr_string(group, "sweep_value");
    const ModelProbes m = read_model(path, "DEM", group);
    run.rows = an::measured_speed_rows(m.pairs, m.spec, m.probes.axis, "DEM");
    for (an::SpeedRow r : run.rows) {
      r.source = "DEM (" + key + " = " + run.value + ")";
      rows->push_back(r);
    }
    const std::string prefix = std::string(group) + "/";
    const gw::fabric_h5::Box box = gw::fabric_h5::read_box(f, prefix);
    if (box.periodic[0] && box.periodic[1] && box.periodic[2]) {
      double mass = 0;
      for (double x : f.read_double(prefix + gw::fabric_h5::kMass)) mass += x;
      run.rho_bulk = mass / ((box.hi[0] - box.lo[0]) * (box.hi[1] - box.lo[1]) * (box.hi[2] - box.lo[2]));
    }
    runs->push_back(std::move(run));
    const an::WallSeries& w = m.probes.walls;
    if (w.n_w() != 2) continue;
    std::vector<double> v = minus_first(w.stress_of(1 - w.driven()));
    for (double& x : v) x /= static_stress(m);
    const std::size_t s = stride_for(m.probes.n_t());
    series.push_back({{"label", key + " = " + run.value}, {"time", thin(m.probes.time, s)}, {"values", thin(v, s)}});
  }
  if (series.empty()) return json();  // no walls: nothing to draw
  return {{"key", key}, {"ylabel", "receiver wall stress change / P0"}, {"series", series}};
}

json energy_section(const gw::h5::File& f) {
  if (!f.exists("energy/balance_residual") || !f.has_attr("energy/balance_residual", "input")) return json();
  const double input = f.get_attr_double("energy/balance_residual", "input");
  const std::vector<double> t = f.read_double("energy/time");
  if (t.size() < 2 || !(input > 0)) return json();
  const std::size_t s = stride_for(t.size());
  json series = json::array();
  double r_max = 0;
  for (const auto& [name, label] : {std::pair{"dissipated_dashpot", "dissipated by the dashpots D_d"},
                                    std::pair{"dissipated_sliding", "dissipated by sliding D_s"},
                                    std::pair{"balance_residual", "balance E + D - W - E0"}}) {
    std::vector<double> v = f.read_double(std::string("energy/") + name);
    for (double& x : v) x /= input;
    if (std::string(name) == "balance_residual")
      for (double x : v) r_max = std::max(r_max, std::abs(x));
    series.push_back({{"model", "DEM"}, {"label", label}, {"time", thin(t, s)}, {"values", thin(v, s)}});
  }
  return {{"input", input}, {"residual_relative", r_max}, {"ylabel", "energy / energy put in"}, {"series", series}};
}

json stiffness_section(const an::StiffnessSummary& s) {
  json t = json::object();
  for (const auto& [name, c] : s.voigt) {
    json rows = json::array();
    for (int i = 0; i < 6; ++i) {
      json row = json::array();
      for (int j = 0; j < 6; ++j) row.push_back(c(i, j));
      rows.push_back(row);
    }
    t[name] = rows;
  }
  return {{"rho_bulk", s.rho_bulk}, {"volume", s.volume}, {"voigt", t}};
}

json speeds_json(const std::vector<an::SpeedRow>& rows) {
  json out = json::array();
  for (const an::SpeedRow& r : rows)
    out.push_back({{"source", r.source}, {"method", r.method}, {"wave", r.wave}, {"speed", r.speed},
                   {"uncertainty", std::isfinite(r.uncertainty) ? json(r.uncertainty) : json()}, {"detail", r.detail}});
  return out;
}

}  // namespace report
