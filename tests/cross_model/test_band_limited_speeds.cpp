// Cross-model: the continuum's peak speed of the seed Fig. 4 P column, low-passed to the band its mesh
// resolves (apps/report_sections.h layer_band, analysis/band_limit.h), does not depend on the mesh, and the
// low-passed DEM and continuum peak speeds differ by what the lattice and its dashpots predict.
//
// The scene's one-layer shift starts the continuum from a box: the velocity at a plane is two opposite
// spikes one layer apart, each ringing at the mesh's highest frequencies, and the raw peak estimator
// picked one spike or the other (238.7 m/s at the default mesh, 250.8 at nodes_per_wavelength = 32).
// The chain runs through the tools: dem_run → stiffness_from_fabric → continuum_wave at both meshes →
// wave_report, whose "DEM (low-passed)" and "continuum" rows are checked against:
// - each other across meshes, within 1e-3: both meshes resolve the band (f < c/(2h), wavelengths of two
//   layers and more) with ≥ 16 nodes per wavelength, where the solver's phase error is < 1e-4
//   (docs/benchmarks.md); what remains is the peak's parabolic interpolation at the two meshes' step
//   sizes (3.7e-7 and 1.8e-7 s), a few 1e-4 of the 125 µs delay at most;
// - the exact continuum solution (d'Alembert's, synthesized from the box's Fourier modes with ω = c k,
//   through the same filter and estimator), within 2e-3: the mesh's errors as above, and the synthesis'
//   own truncation, which moves its estimate by ±1e-3 (below);
// - the DEM's own prediction, within 2e-3: layers move rigidly along z in this lattice, so the column is
//   a damped chain whose mode k evolves with the lattice's P-branch frequency ω0(k) (lattice_dynamics.h,
//   the run's contacts; velocity Verlet's (2/dt) asin(ω dt/2)) and decay rate σ = (Γ/K) ω0²/2: every
//   contact between layers has n_z² = 1/2 and no tangential dashpot, so the modal damping over the
//   modal stiffness is Γ/K = γ_n n_z² / (k_n n_z² + k_t (1 − n_z²)) = γ_n / (k_n + k_t). Neglected: the
//   prestress stiffness (2e-4 in ω, test_dem_lattice_dispersion.cpp) and the integrator's treatment of
//   the dashpot (O((ω dt)²) = 5e-3 at the branch top, where the filter and the damping leave little).
// So the DEM–continuum gap, −7.8 %, is checked against the predicted one within 3e-3 (the sum of the
// two predictions' tolerances less their common part): the dispersion and the dashpots of the
// lattice, which the continuum does not have, not a mesh effect.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "analysis/band_limit.h"
#include "analysis/fabric.h"
#include "analysis/group_velocity.h"
#include "analysis/lattice_dynamics.h"
#include "analysis/probe_pairs.h"
#include "analysis/probe_series.h"
#include "common/scene.h"
#include "tool_run.h"

namespace an = gw::analysis;

namespace {

const std::string kScene = std::string(GW_SOURCE_DIR) + "/data/scenes/seed_fig4_periodic.toml";
// A 4 x 4 cross-section carries the same plane wave (docs/seed_experiments.md); the record ends past the
// windows' end, 2.3e-4 s, when the pulse running the other way round can first arrive.
const std::string kSets = " --set packing.n_x=4 --set packing.n_y=4 --set time.duration=2.5e-4 --set 'perturbation.direction=\"z\"'";

/// The peak speed of `pair` low-passed to `band` (wave_report's estimate).
double band_peak(const an::ProbePair& pair, const an::Band& band) {
  for (const an::SpeedResult& r : an::probe_wave_speeds(an::band_limited(pair, band)))
    if (r.ok && !r.precursor && r.tof.method == an::TofMethod::kPeak) return r.tof.speed;
  FAIL("no peak speed for " << pair.signal);
  return 0;
}

/// The only layer pair of a DEM or continuum file of the scene.
an::ProbePair layer_pair(const an::ProbeSeries& probes, double period) {
  gw::Scene scene = gw::Scene::from_file(kScene, {"perturbation.direction=\"z\""});
  const std::vector<an::ProbePair> pairs = an::probe_pairs(probes, an::pair_spec(scene, true, period));
  REQUIRE(pairs.size() == 1);
  return pairs.front();
}

/// The peak speed of row (source, "peak", "P") of a report.json.
double report_peak(const nlohmann::json& report, const std::string& source) {
  for (const auto& r : report["speeds"])
    if (r["source"] == source && r["method"] == "peak" && r["wave"] == "P" && r["speed"].is_number()) return r["speed"].get<double>();
  FAIL("no peak row of " << source);
  return 0;
}

/// Σ_k over the modes k = 2π n / period, 0 < |n| <= n_max, of the velocity −Re(U_k e^{ik(z − z_src)})
/// ω0²/ω_d e^{−σ t} sin(ω_d t) of a start from rest with displacement modes U_k, at each time (a mode of
/// a damped oscillator started by a displacement). `zone`: a lattice of 2 n_max layers, whose modes
/// ±n_max are one (the zone edge), each taken with half its weight.
std::vector<double> synthesize(const std::vector<double>& time, double z, double z_src, double period, int n_max,
                               const std::function<std::complex<double>(double)>& u_k,
                               const std::function<double(double)>& omega0, double damping_over_stiffness, bool zone) {
  std::vector<double> v(time.size(), 0.0);
  for (int n = -n_max; n <= n_max; ++n) {
    if (n == 0) continue;
    const double weight = zone && std::abs(n) == n_max ? 0.5 : 1.0;
    const double k = 2 * M_PI * n / period, w0 = omega0(std::abs(k));
    const double sigma = 0.5 * damping_over_stiffness * w0 * w0, wd = std::sqrt(w0 * w0 - sigma * sigma);
    const double a = weight * (u_k(k) * std::exp(std::complex<double>(0, k * (z - z_src)))).real() * w0 * w0 / wd;
    for (std::size_t i = 0; i < time.size(); ++i) v[i] -= a * std::exp(-sigma * time[i]) * std::sin(wd * time[i]);
  }
  return v;
}

}  // namespace

TEST_CASE("Fig. 4 P column low-passed to the mesh's band: mesh-independent continuum, DEM gap as predicted",
          "[cross_model][continuum][band]") {
  const std::string log = "band_limited.log";
  const std::string cont = std::string(GW_CONTINUUM_WAVE_EXE) + " " + kScene + " --stiffness bl.st.h5 -q" + kSets;
  REQUIRE(gw::test::run_tool(std::string(GW_DEM_RUN_EXE) + " " + kScene + " -o bl.h5 -q" + kSets, log) == 0);
  REQUIRE(gw::test::run_tool(std::string(GW_STIFFNESS_EXE) + " bl.h5 -o bl.st.h5", log) == 0);
  REQUIRE(gw::test::run_tool(cont + " -o bl.c10.h5", log) == 0);
  REQUIRE(gw::test::run_tool(cont + " -o bl.c32.h5 --set continuum.nodes_per_wavelength=32", log) == 0);
  for (const char* mesh : {"c10", "c32"})
    REQUIRE(gw::test::run_tool(std::string(GW_WAVE_REPORT_EXE) + " bl.h5 --stiffness bl.st.h5 --continuum bl." + mesh +
                                   ".h5 -o bl_" + mesh + " --no-figures", log) == 0);
  const nlohmann::json r10 = nlohmann::json::parse(gw::test::slurp("bl_c10/report.json"));
  const nlohmann::json r32 = nlohmann::json::parse(gw::test::slurp("bl_c32/report.json"));
  const nlohmann::json& b = r10["layers"]["band"];
  REQUIRE(b.is_object());
  CHECK(r32["layers"]["band"] == b);  // the band is the layer grid's, not the mesh's
  const an::Band band{b["f_pass"].get<double>(), b["f_stop"].get<double>(), ""};
  const double v10 = report_peak(r10, "continuum"), v32 = report_peak(r32, "continuum");
  const double v_dem = report_peak(r10, "DEM (low-passed)");
  CHECK(report_peak(r32, "DEM (low-passed)") == v_dem);
  INFO("low-passed peak speeds: continuum " << v10 << " / " << v32 << " m/s (default / 32 nodes per wavelength), DEM " << v_dem);
  CHECK(std::abs(v32 - v10) < 1e-3 * v10);

  // The exact continuum: the box of one layer (height h, at the source) as Fourier modes, ω = c k.
  const an::ProbeSeries dem_probes = an::read_probe_series("bl.h5"), c_probes = an::read_probe_series("bl.c10.h5");
  const std::size_t n_l = dem_probes.n_l();
  const double h = (dem_probes.z.back() - dem_probes.z.front()) / static_cast<double>(n_l - 1), period = h * static_cast<double>(n_l);
  const double amplitude = 1e-7, c = b["c_wave"].get<double>();  // the scene's shift [m]; the continuum's P speed
  an::ProbePair exact = layer_pair(c_probes, period);
  exact.v_max = b["c_max"].get<double>();
  // Every mode the continuum's probe sampling resolves (below its Nyquist frequency; the box's finer
  // modes would alias): the series are causal (at rest before the release), so the modes above the band
  // still reach into it through the switch-on at t = 0. The estimate moves by ±1e-3 with the number of
  // modes between 200 and this (~480): the sender's peak lies 8 samples after the release, on the
  // synthesis' truncation ringing.
  const double dt_c = c_probes.time[1] - c_probes.time[0];
  const int n_modes = static_cast<int>(std::floor(0.5 / dt_c * period / c));
  const auto box = [&](double k) { return std::complex<double>(amplitude * h / period * (k == 0 ? 1.0 : std::sin(k * h / 2) / (k * h / 2))); };
  const auto linear = [c](double k) { return c * k; };
  exact.s0 = synthesize(c_probes.time, exact.position0, c_probes.source, period, n_modes, box, linear, 0.0, false);
  exact.s1 = synthesize(c_probes.time, exact.position1, c_probes.source, period, n_modes, box, linear, 0.0, false);
  const double v_exact = band_peak(exact, band);
  CHECK(std::abs(v10 - v_exact) < 2e-3 * v_exact);

  // The DEM's damped chain: the shifted layer as the modes of the n_l-layer column.
  an::ProbePair chain = layer_pair(dem_probes, period);
  const an::Fabric fabric = an::read_fabric("bl.h5");
  std::vector<an::ProbePair> bounded{chain};
  gw::Scene scene = gw::Scene::from_file(kScene, {"perturbation.direction=\"z\""});
  an::bound_pair_speeds(bounded, fabric, an::pair_spec(scene, true, period), 2);
  chain.v_max = bounded.front().v_max;
  const an::LatticeCell cell = an::primitive_cell(fabric, 0);
  const double dt = 4e-7, k_n = 1e5, k_t = 0.2 * k_n, gamma_n = 0.04;  // the scene's dt and material
  const auto lattice = [&cell, dt](double k) {
    const double om = an::lattice_dispersion(cell, Eigen::Vector3d::UnitZ(), {k}).p[0];
    return 2 / dt * std::asin(om * dt / 2);
  };
  const auto shift = [&](double) { return std::complex<double>(amplitude / static_cast<double>(n_l)); };
  const int n_zone = static_cast<int>(n_l / 2);  // k up to the zone edge π/h
  chain.s0 = synthesize(dem_probes.time, chain.position0, dem_probes.source, period, n_zone, shift, lattice, gamma_n / (k_n + k_t), true);
  chain.s1 = synthesize(dem_probes.time, chain.position1, dem_probes.source, period, n_zone, shift, lattice, gamma_n / (k_n + k_t), true);
  const double v_chain = band_peak(chain, band);
  CHECK(std::abs(v_dem - v_chain) < 2e-3 * v_chain);

  const double gap = (v_dem - v10) / v10, predicted = (v_chain - v_exact) / v_exact;
  INFO("predicted: continuum " << v_exact << ", DEM " << v_chain << " m/s; gap " << gap << ", predicted " << predicted);
  CHECK(std::abs(gap - predicted) < 3e-3);
  WARN("low-passed to f < " << band.f_stop << " Hz: continuum " << v10 << " / " << v32 << " m/s (exact " << v_exact
                             << "), DEM " << v_dem << " (chain " << v_chain << "), gap " << gap << " (predicted " << predicted << ")");
  for (const char* f : {"bl.h5", "bl.st.h5", "bl.c10.h5", "bl.c32.h5", "band_limited.log"}) std::remove(f);
}
