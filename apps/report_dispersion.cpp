// The dispersion section of wave_report (apps/report_sections.h): k–ω map of a periodic column's layer
// field, mode-by-mode fits, lattice branches of the packing's own contacts, the continuum line ω = c k,
// and the long-wave speeds of the DEM fit and of the lattice.
#include <algorithm>
#include <cmath>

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
