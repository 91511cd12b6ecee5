// The dispersion section of wave_report (apps/report_sections.h): k–ω map of a periodic column's layer
// field, mode-by-mode fits, lattice branches of the packing's own contacts, the continuum line ω = c k,
// and the long-wave speeds of the DEM fit and of the lattice.
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/lattice_dynamics.h"
#include "apps/report_sections.h"
#include "common/errors.h"

namespace report {
namespace an = gw::analysis;
using nlohmann::json;

namespace {

/// The layer field that carries `wave`: u_axis for P, u along the polarization for S, ω about the spin
/// axis for the rotational wave (displacements rather than velocities: the mode fits see the same
/// frequencies, and the map has less weight at high ω).
an::LayerSignals wave_field(const ModelProbes& m, const std::string& wave, std::string* name) {
  const int pol = m.spec.signal.component;
  if (wave == "rotational") {
    *name = std::string("omega_") + "xyz"[pol];
    return an::layer_signals(m.probes, an::ProbeField::kAngularVelocity, pol);
  }
  const int c = wave == "P" ? m.probes.axis : pol;
  *name = std::string("u_") + "xyz"[c];
  return an::layer_signals(m.probes, an::ProbeField::kDisplacement, c);
}

/// The continuum's speed for `wave`: the relaxed (else affine) Christoffel speed whose polarization is
/// closest to the DEM's (P: along the axis; S: along the perturbation); 0 for the rotational wave.
double continuum_speed(const an::StiffnessSummary& st, const std::string& wave, int pol) {
  if (wave == "rotational" || st.scene_speeds.empty()) return 0;
  const an::DirectionSpeeds& ds = st.scene_speeds.count("relaxed") ? st.scene_speeds.at("relaxed") : st.scene_speeds.begin()->second;
  if (wave == "P") return ds.speed[0];
  return std::abs(ds.polarization[1][pol]) >= std::abs(ds.polarization[2][pol]) ? ds.speed[1] : ds.speed[2];
}

/// Lattice branches along the axis for k in [0, k_max], and the long-wave slopes as rows.
json lattice_branches(const an::Fabric& fab, int axis, double k_max, std::vector<an::SpeedRow>* rows) {
  const an::LatticeCell cell = an::primitive_cell(fab, 0);
  Eigen::Vector3d dir = Eigen::Vector3d::Zero();
  dir[axis] = 1;
  std::vector<double> k;
  for (int i = 0; i <= 120; ++i) k.push_back(k_max * i / 120.0);
  const an::LatticeDispersion d = an::lattice_dispersion(cell, dir, k);
  // Long-wave slopes at k ℓ = 1e-3 (relative dispersion error (kℓ)²/24 ≈ 4e-8), picked by kind, so that
  // the zero modes of free rotations (k_t = 0) are never taken for an acoustic branch.
  const double k_small = 1e-3 * k_max;
  const an::LatticeDispersion small = an::lattice_dispersion(cell, dir, {k_small});
  const std::pair<const char*, double> slopes[] = {
      {"P", small.p[0] / k_small}, {"S1", small.s_fast[0] / k_small}, {"S2", small.s_slow[0] / k_small}};
  for (const auto& [wave, v] : slopes)
    if (std::isfinite(v))
      rows->push_back({"lattice", "long-wave slope", wave, v, std::numeric_limits<double>::quiet_NaN(),
                       "Bloch waves of the one-particle cell (6 DOF), omega/k at k = 1e-3 pi/h"});
  // Bands in ascending order (continuous through avoided crossings, unlike the per-kind picks).
  json bands = json::array();
  for (std::size_t b = 0; b < d.modes.front().size(); ++b) {
    std::vector<double> w;
    for (const auto& modes_at_k : d.modes) w.push_back(modes_at_k[b].omega);
    bands.push_back(w);
  }
  return {{"k", k}, {"bands", bands}, {"P", d.p}, {"S1", d.s_fast}, {"S2", d.s_slow}, {"rotational", d.rotational}};
}

/// Mode-by-mode fits (k_n, ω) of every fitted component; modes without a spectral peak are skipped.
json mode_points(const an::LayerSignals& s, int n_components) {
  std::vector<double> k, omega;
  an::SinusoidFitOptions opt;
  opt.n_components = n_components;
  for (int n = 1; n <= static_cast<int>(s.n_l / 2); ++n) {
    try {
      for (const an::ModeFit& f : an::fit_modes(s, {n}, opt))
        for (double w : f.fit.omega) {
          k.push_back(f.k);
          omega.push_back(w);
        }
    } catch (const gw::NumericalError&) {
    }
  }
  return {{"k", k}, {"omega", omega}};
}

/// The rotational branch as far as a periodic column measures it (it has a cut-off and
/// a near-zero group velocity at long waves, so no time of flight): its frequency at every mode
/// k_n = 2 pi n / L from the mode fits (of the two coupled frequencies, the one nearest the lattice's
/// rotational branch, else the higher: the S branch starts at 0) and the group velocity
/// v_g = (omega_{n+1} - omega_n) / (k_{n+1} - k_n) between neighbouring modes where it is measurable:
/// where |omega_{n+1} - omega_n| exceeds three times the two fits' frequency uncertainties
/// delta omega = sqrt(12) r / T (r the fit's relative residual, T the record: the Cramer–Rao bound of a
/// tone's frequency, sqrt(12) / (sqrt(SNR N) T), Rife & Boorstyn 1974, IEEE Trans. Inf. Theory 20, 591,
/// with SNR = 1/r^2 and without the 1/sqrt(N) of white noise, which a fit residual is not). The lattice's
/// branch at the same k when the packing is a Bravais lattice. Appends the DEM's v_g at the longest
/// measurable wave (and the lattice's there) to `rows`: the long-wave end of the branch, before any
/// crossing with the S branch it couples to.
json rotational_branch(const an::LayerSignals& s, const std::optional<an::Fabric>& fabric, int axis,
                       std::vector<an::SpeedRow>* rows) {
  std::vector<double> k;
  for (int n = 1; n <= static_cast<int>(s.n_l / 2); ++n) k.push_back(2 * M_PI * n / s.period());
  std::vector<double> w_lat;
  if (fabric && an::is_bravais(*fabric)) {
    Eigen::Vector3d dir = Eigen::Vector3d::Zero();
    dir[axis] = 1;
    w_lat = an::lattice_dispersion(an::primitive_cell(*fabric, 0), dir, k).rotational;
  }
  an::SinusoidFitOptions opt;
  opt.n_components = 2;
  std::vector<double> w_dem(k.size(), std::nan("")), dw_fit(k.size(), std::nan(""));
  const double record = static_cast<double>(s.n_t) * s.dt;
  for (std::size_t i = 0; i < k.size(); ++i) {
    try {
      const std::vector<an::ModeFit> fit = an::fit_modes(s, {static_cast<int>(i) + 1}, opt);
      const std::vector<double>& w = fit.front().fit.omega;
      if (w.empty()) continue;
      double best = w.back();  // ascending: the higher
      if (!w_lat.empty() && std::isfinite(w_lat[i]))
        for (double x : w) if (std::abs(x - w_lat[i]) < std::abs(best - w_lat[i])) best = x;
      w_dem[i] = best;
      dw_fit[i] = std::sqrt(12.0) * std::max(fit.front().fit.relative_residual, 1e-12) / record;
    } catch (const gw::NumericalError&) {
    }
  }
  std::vector<double> k_mid;
  json vg_dem = json::array(), vg_lat = json::array();
  double best_v = 0, best_lat = std::nan(""), best_k = 0;
  for (std::size_t i = 0; i + 1 < k.size(); ++i) {
    k_mid.push_back(0.5 * (k[i] + k[i + 1]));
    const double dw = w_dem[i + 1] - w_dem[i], dk = k[i + 1] - k[i];
    const bool measurable = std::isfinite(dw) && std::abs(dw) > 3.0 * (dw_fit[i] + dw_fit[i + 1]);
    vg_dem.push_back(measurable ? json(dw / dk) : json());
    const double lat = w_lat.empty() ? std::nan("") : (w_lat[i + 1] - w_lat[i]) / dk;
    vg_lat.push_back(std::isfinite(lat) ? json(lat) : json());
    if (measurable && best_v == 0) best_v = dw / dk, best_lat = lat, best_k = k_mid.back();
  }
  json wd = json::array(), wl = json::array();
  for (double w : w_dem) wd.push_back(std::isfinite(w) ? json(w) : json());
  for (double w : w_lat) wl.push_back(std::isfinite(w) ? json(w) : json());
  if (best_v != 0) {
    char detail[200];
    std::snprintf(detail, sizeof detail, "rotational branch: d omega/dk between mode fits at k h = %.3g (cut-off f(k1) = %.4g kHz)",
                  best_k * s.dz, (std::isfinite(w_dem[0]) ? w_dem[0] : 0.0) / (2e3 * M_PI));
    rows->push_back({"DEM", "group velocity (mode fits)", "rotational", best_v, std::numeric_limits<double>::quiet_NaN(), detail});
    if (std::isfinite(best_lat))
      rows->push_back({"lattice", "group velocity (branch)", "rotational", best_lat, std::numeric_limits<double>::quiet_NaN(),
                       "Bloch waves of the one-particle cell, the same k pair"});
  }
  return {{"k", k}, {"omega_dem", wd}, {"omega_lattice", wl}, {"k_mid", k_mid}, {"group_velocity_dem", vg_dem},
          {"group_velocity_lattice", vg_lat}, {"frequency_uncertainty", dw_fit}};
}

}  // namespace

json dispersion_section(const ModelProbes& dem, const std::optional<an::Fabric>& fabric,
                        const std::optional<an::StiffnessSummary>& stiffness, std::vector<an::SpeedRow>* rows) {
  const an::ProbeSeries& pr = dem.probes;
  if (!dem.spec.periodic || pr.n_l() < 8 || pr.n_t() < 64) return json();
  const std::string wave = an::wave_of(dem.spec.signal, pr.axis);
  std::string field;
  const an::LayerSignals s = wave_field(dem, wave, &field);
  const int n_components = wave == "P" ? 1 : 2;  // S and rotation couple along the axis (probe_series.h)
  if (wave != "rotational") {
    try {
      const an::LongWaveFit lw = an::long_wave_speed(s, n_components);
      char detail[160];
      std::snprintf(detail, sizeof detail, "%s modes n = 1, 2: omega/k = %.5g, %.5g m/s, Richardson to k -> 0",
                    field.c_str(), lw.v1, lw.v2);
      rows->push_back({"DEM", "mode fit k -> 0", wave, lw.speed, std::abs(lw.speed - lw.v1), detail});
    } catch (const gw::NumericalError&) {
    }
  }
  const an::KwMap map = an::kw_map(s);
  const double k_edge = M_PI / s.dz;
  json out = {{"field", field}, {"wave", wave}, {"k_zone_edge", k_edge}};
  if (fabric && an::is_bravais(*fabric)) out["lattice"] = lattice_branches(*fabric, pr.axis, k_edge, rows);
  if (stiffness) out["continuum_speed"] = continuum_speed(*stiffness, wave, dem.spec.signal.component);
  out["modes"] = mode_points(s, n_components);
  if (wave == "rotational") out["rotational_branch"] = rotational_branch(s, fabric, pr.axis, rows);
  // The map as log10 of the power relative to its maximum, floored at 1e-8, up to the frequency
  // above which every bin is below that floor.
  const double p_max = *std::max_element(map.power.begin(), map.power.end());
  std::size_t n_w = 1;
  for (std::size_t ik = 0; ik < map.k.size(); ++ik)
    for (std::size_t iw = 0; iw < map.omega.size(); ++iw)
      if (map.at(ik, iw) > 1e-8 * p_max) n_w = std::max(n_w, iw + 1);
  json log_power = json::array();
  for (std::size_t ik = 0; ik < map.k.size(); ++ik) {
    std::vector<double> row(n_w);
    for (std::size_t iw = 0; iw < n_w; ++iw) row[iw] = std::log10(std::max(map.at(ik, iw) / p_max, 1e-8));
    log_power.push_back(row);
  }
  out["map"] = {{"k", map.k}, {"omega", std::vector<double>(map.omega.begin(), map.omega.begin() + static_cast<long>(n_w))},
                {"log10_power", log_power}};
  return out;
}

}  // namespace report
