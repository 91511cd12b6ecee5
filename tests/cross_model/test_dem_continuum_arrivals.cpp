// Cross-model: DEM and continuum arrival times of the same pulse (issue 6: "continuum and DEM arrival times
// agree within 2 % for a pulse whose dominant wavelength spans ≥ 10 layers, and the gap grows for shorter
// pulses as the lattice dispersion predicts").
//
// Scene: data/scenes/fig4_band_limited.toml (the seed's periodic frictional column, 120 layers) with a
// 4 × 4 cross-section and no dashpots, so that both models are lossless; a Hann-weighted velocity kick of
// 2W + 1 layers (W = 6, 3, 1) sends a one-signed v_z pulse each way. The whole chain runs through the
// tools: dem_run → stiffness_from_fabric → continuum_wave (relaxed tensor) on the same scene; the peak
// arrival times at the receiver layer (z1, 31 layers from the kick) are compared.
//
// Prediction of the gap. Along z the P motion of this lattice is decoupled (layers move rigidly along z),
// so the DEM column is a chain whose modes k_n = 2πn/L evolve as cos(ω(k_n) t) with ω the lattice P branch
// (analysis/lattice_dynamics.h, the run's own contacts; velocity Verlet's ω_dt = (2/dt) asin(ω dt/2)).
// Synthesizing v_z at z1 from the kick's layer profile with the lattice ω(k) and with ω = c k (c the relaxed
// Christoffel speed) and timing both with the same estimator gives the predicted gap; the measured gap
// (DEM − continuum) must equal it within 0.3 % of the arrival time. That bound holds the parts neither
// synthesis models: the continuum starts from the smooth cos² profile whose samples are the DEM weights
// (continuum/column_setup.cpp; its spectrum differs from the samples' above ~π/((W+1)h), a few 1e-3 of
// the arrival for W = 1), the continuum's own phase error (< 1e-4 at its default 10 nodes per
// wavelength, docs/benchmarks.md) and the lattice's neglected prestress stiffness (2e-4 in ω, tests
// above) — the timing of the synthesized and measured series is the same code and sampling.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "analysis/fabric.h"
#include "analysis/lattice_dynamics.h"
#include "analysis/probe_pairs.h"
#include "analysis/probe_series.h"
#include "analysis/stiffness_reader.h"
#include "common/scene.h"
#include "tool_run.h"

namespace an = gw::analysis;

namespace {

const std::string kScene = std::string(GW_SOURCE_DIR) + "/data/scenes/fig4_band_limited.toml";
const std::string kSets = " --set packing.n_x=4 --set packing.n_y=4 --set material.gamma_n=0.0 --set time.duration=3e-4";

/// Peak arrival time at the receiver of `pair` [s].
double arrival(const an::ProbePair& pair) {
  for (const an::SpeedResult& r : an::probe_wave_speeds(pair))
    if (r.ok && r.tof.method == an::TofMethod::kPeak) return r.tof.time1;
  FAIL("no peak estimate for " << pair.signal);
  return 0;
}

/// The layer pair of a DEM or continuum file of the periodic column of length `period` [m], timed as
/// dem_run and wave_report do.
an::ProbePair layer_pair(const std::string& path, int half_width, double period) {
  const an::ProbeSeries probes = an::read_probe_series(path);
  gw::Scene scene = gw::Scene::from_file(kScene, {"perturbation.half_width=" + std::to_string(half_width)});
  const an::PairSpec spec = an::pair_spec(scene, true, period);
  const std::vector<an::ProbePair> pairs = an::probe_pairs(probes, spec);
  REQUIRE(pairs.size() == 1);
  return pairs.front();
}

/// v_z(t) at layer centre z of the chain of n layers (spacing h, first centre z_first) started by the
/// velocity profile v0 (at rest), with ω(k) for each mode k_n = 2πn/(n h).
std::vector<double> synthesize(const std::vector<double>& v0, double z_first, double h, double z,
                               const std::vector<double>& time, const std::function<double(double)>& omega) {
  const std::size_t n = v0.size();
  const double period = static_cast<double>(n) * h;
  std::vector<double> out(time.size(), 0.0);
  for (std::size_t m = 0; m < n; ++m) {
    const double k = 2 * M_PI * (static_cast<double>(m) - static_cast<double>(n / 2)) / period;
    std::complex<double> hat = 0;  // V_n = Σ_l v_l e^{−i k z_l}
    for (std::size_t l = 0; l < n; ++l) hat += v0[l] * std::exp(std::complex<double>(0, -k * (z_first + h * static_cast<double>(l))));
    const double w = omega(std::abs(k));
    for (std::size_t i = 0; i < time.size(); ++i)
      out[i] += (hat * std::exp(std::complex<double>(0, k * z))).real() * std::cos(w * time[i]) / static_cast<double>(n);
  }
  return out;
}

}  // namespace

TEST_CASE("DEM and continuum arrivals: within 2 % for a band-limited pulse, the gap as the lattice predicts",
          "[cross_model][continuum]") {
  double previous_gap = -1;
  for (int w : {6, 3, 1}) {
    const std::string tag = "arrival_w" + std::to_string(w);
    const std::string sets = kSets + " --set perturbation.half_width=" + std::to_string(w);
    REQUIRE(gw::test::run_tool(std::string(GW_DEM_RUN_EXE) + " " + kScene + " -o " + tag + ".h5 -q" + sets, tag + ".log") == 0);
    REQUIRE(gw::test::run_tool(std::string(GW_STIFFNESS_EXE) + " " + tag + ".h5 -o " + tag + ".st.h5", tag + ".log") == 0);
    REQUIRE(gw::test::run_tool(std::string(GW_CONTINUUM_WAVE_EXE) + " " + kScene + " --stiffness " + tag + ".st.h5 -o " + tag +
                                   ".c.h5 -q" + sets, tag + ".log") == 0);
    const an::ProbeSeries probes = an::read_probe_series(tag + ".h5");
    const std::size_t n = probes.n_l();
    const double h = (probes.z.back() - probes.z.front()) / static_cast<double>(n - 1);
    const an::ProbePair dem = layer_pair(tag + ".h5", w, h * n), cont = layer_pair(tag + ".c.h5", w, h * n);
    const double t_dem = arrival(dem), t_cont = arrival(cont);

    // The predictions: the kick's layer profile (dem/perturbation.cpp weights) through both dispersions.
    std::vector<double> v0(n, 0.0);
    for (int j = -w; j <= w; ++j) {
      const double c = std::cos(M_PI * j / (2.0 * w + 2.0));
      v0[static_cast<std::size_t>(10 + j)] = 1e-3 * c * c;
    }
    const an::LatticeCell cell = an::primitive_cell(an::read_fabric(tag + ".h5"), 0);
    const double dt = 4e-7;
    const auto lattice = [&cell, dt](double k) {
      if (k == 0) return 0.0;
      const double om = an::lattice_dispersion(cell, Eigen::Vector3d::UnitZ(), {k}).p[0];
      return 2 / dt * std::asin(om * dt / 2);
    };
    const double c = an::read_stiffness_summary(tag + ".st.h5").scene_speeds.at("relaxed").speed[0];
    an::ProbePair pred_lattice = dem, pred_continuum = dem;
    pred_lattice.s0 = synthesize(v0, probes.z.front(), h, dem.position0, probes.time, lattice);
    pred_lattice.s1 = synthesize(v0, probes.z.front(), h, dem.position1, probes.time, lattice);
    pred_continuum.s0 = synthesize(v0, probes.z.front(), h, dem.position0, probes.time, [c](double k) { return c * k; });
    pred_continuum.s1 = synthesize(v0, probes.z.front(), h, dem.position1, probes.time, [c](double k) { return c * k; });
    const double gap = (t_dem - t_cont) / t_cont;
    const double predicted = (arrival(pred_lattice) - arrival(pred_continuum)) / arrival(pred_continuum);
    INFO("W = " << w << ": DEM " << t_dem << " s, continuum " << t_cont << " s, gap " << gap << ", predicted " << predicted);
    CHECK(std::abs(gap - predicted) < 3e-3);
    if (w == 6) CHECK(std::abs(gap) < 0.02);  // dominant wavelength 2W + 2 = 14 layers
    CHECK(gap > previous_gap);                 // shorter pulses lag further behind the continuum
    previous_gap = gap;
    WARN("W = " << w << ": DEM-continuum arrival gap " << gap << " (lattice prediction " << predicted << ")");
    for (const char* ext : {".h5", ".st.h5", ".c.h5", ".log"}) std::remove((tag + ext).c_str());
  }
}
