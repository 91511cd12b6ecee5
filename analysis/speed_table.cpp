#include "analysis/speed_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gw::analysis {

std::string wave_of(const LayerSignal& signal, int axis) {
  if (signal.field == ProbeField::kAngularVelocity) return "rotational";
  return signal.component == axis ? "P" : "S";  // Voigt 0, 1, 2 are the normal stresses, as the axes
}

std::vector<SpeedRow> measured_speed_rows(const std::vector<ProbePair>& pairs, const PairSpec& spec, int axis,
                                          const std::string& source) {
  std::vector<SpeedRow> rows;
  for (const ProbePair& pair : pairs) {
    const bool wall = pair.signal.rfind("wall", 0) == 0;
    for (const SpeedResult& r : probe_wave_speeds(pair)) {
      if (r.tof.method == TofMethod::kThreshold || (!r.ok && !r.no_arrival)) continue;
      SpeedRow row;
      row.source = source;
      row.method = method_name(r.tof.method);
      row.wave = wall ? "P" : wave_of(spec.signal, axis);
      if (r.no_arrival || r.precursor) {  // no speed: the row says why
        row.detail = pair.signal + ": " + (r.no_arrival ? "" : "precursor, not a speed: ") + r.reason;
        rows.push_back(row);
        continue;
      }
      row.speed = r.tof.speed;
      row.uncertainty = r.tof.speed_uncertainty;
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s, %.5g m -> %.5g m", pair.signal.c_str(), r.tof.position0, r.tof.position1);
      row.detail = buf;
      rows.push_back(row);
    }
  }
  return rows;
}

LongWaveFit long_wave_speed(const LayerSignals& s, int n_components) {
  SinusoidFitOptions opt;
  opt.n_components = n_components;
  const std::vector<ModeFit> fits = fit_modes(s, {1, 2}, opt);
  LongWaveFit out;
  out.k1 = fits[0].k;
  out.v1 = fits[0].fit.omega.front() / fits[0].k;  // omega is ascending: the acoustic branch comes first
  // At k2 the branch is the frequency nearest ω1 k2/k1. In a lattice that is the lowest one as well; a
  // disordered column is not translation invariant, so mode 1 leaks into the n = 2 projection at ω1
  // (ω/k = v1/2), and "lowest" would pick that leak.
  double best = std::numeric_limits<double>::infinity();
  for (double w : fits[1].fit.omega)
    if (std::abs(w / fits[1].k - out.v1) < std::abs(best / fits[1].k - out.v1)) best = w;
  out.v2 = best / fits[1].k;
  out.speed = (4 * out.v1 - out.v2) / 3;  // Richardson on ω/k = v0 − c k²
  return out;
}

std::vector<SpeedRow> christoffel_rows(const StiffnessSummary& st) {
  std::vector<SpeedRow> rows;
  for (const auto& [name, ds] : st.scene_speeds)
    for (std::size_t w = 0; w < 3; ++w) {
      SpeedRow row;
      row.source = "Christoffel (" + name + ")";
      row.method = "sqrt(C/rho)";
      row.wave = w == 0 ? "P" : (w == 1 ? "S1" : "S2");
      row.speed = ds.speed[w];
      const Eigen::Vector3d& p = ds.polarization[w];
      char buf[160];
      std::snprintf(buf, sizeof buf, "polarization (%.3f, %.3f, %.3f), rho_bulk %.6g kg/m^3", std::abs(p.x()),
                    std::abs(p.y()), std::abs(p.z()), st.rho_bulk);
      row.detail = buf;
      rows.push_back(row);
    }
  return rows;
}

}  // namespace gw::analysis
