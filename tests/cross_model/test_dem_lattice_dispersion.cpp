// Cross-model: the DEM dispersion of the seed's regular packing against Bloch-wave lattice dynamics.
//
// Scene: the seed's grains and contacts (a = 1 mm, ρ = 2000 kg/m³, k_n = 1e5 N/m, k_t = 0.2 k_n,
// μ = 0.5, no dashpots) in a periodic 4 × 4 × 32-layer column at P0 = 62 kPa. At t = 0 layer 0 gets a
// small velocity kick along z and x and a spin about x (displacements ~1e-10 m ≪ δ ≈ 9e-7 m: no contact
// opens, |f_t| ≪ μ f_n, so the response is linear with sticking springs). The layer-averaged u_z, u_x
// and ω_x are projected on the column's Fourier modes k_n = 2πn/L and fitted with damped sinusoids
// (analysis/dispersion.h); n = 1 … 8 is up to half the zone edge π/h (h the layer spacing).
//
// Prediction: the one-particle primitive cell of the DEM's own contact network (same overlap, arms
// a − δ/2), modes along z seen by u_z (P), u_x (S, coupled to θ_y) and θ_x (rotational, coupled to u_y),
// mapped through velocity Verlet's discrete dispersion ω_dt = (2/Δt) asin(ω Δt/2) (harmonic oscillator
// under kick–drift–kick; ≤ 2e-4 here).
//
// Tolerance 1 % (issue 6) for the default lattice, which neglects the prestress (geometric) stiffness
// f_n/ℓ ≈ δ k_n/ℓ = 4e-4 k_n = 2e-3 k_t like the relaxed tensor; it shifts the frequencies by a few 1e-4
// (measured: P 1.8e-4, S 5.5e-4, rotational 5.9e-5), and the fit itself is exact to round-off for
// linear data (unit tests), so 1 % has a 20× margin. With LatticeOptions::prestress the lattice is the
// exact linearization of the DEM's forces: measured P 1.4e-8, S 1.3e-6, rotational 2.1e-7; tolerance
// 1e-4, a fifth of the prestress effect it must resolve and far above what is left (the DEM's
// O(u/ℓ) ≈ 1e-7 geometric nonlinearity and round-off).
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "analysis/fabric.h"
#include "analysis/lattice_dynamics.h"
#include "analysis/probe_series.h"
#include "analysis/christoffel.h"
#include "analysis/relaxed_stiffness.h"
#include "analysis/speed_table.h"
#include "analysis/stiffness_tensor.h"
#include "dem/diagnostics.h"
#include "dem/engine.h"
#include "dem/perturbation.h"
#include "dem/regular_packing.h"
#include "tests/dem_column.h"

namespace an = gw::analysis;
namespace dem = gw::dem;

namespace {

constexpr int kLayers = 32;

/// Relative distance of `omega` to the nearest of `candidates`.
double nearest(const std::vector<double>& candidates, double omega) {
  double best = 1e300;
  for (double c : candidates) best = std::min(best, std::abs(omega / c - 1));
  return best;
}

/// The recorded column of the file comment.
struct ColumnRecord {
  an::Fabric fabric;         ///< the static contact network at t = 0
  an::ProbeSeries probes;    ///< layer displacements, velocities, angular velocities
  double dt = 0;             ///< DEM time step [s]
  std::size_t n_sliding = 0; ///< contacts at the Coulomb limit at the end
};

/// The column of the file comment, kicked at t = 0 and recorded for 2 ms.
ColumnRecord simulate() {
  dem::System sys;
  sys.density = 2000;
  sys.params.k_n = 1e5;
  sys.params.k_t = 0.2e5;
  sys.params.mu = 0.5;
  dem::RegularPackingSpec spec;
  spec.n_x = spec.n_y = 4;
  spec.n_layers = kLayers;
  spec.radius = 1e-3;
  spec.density = sys.density;
  spec.pressure = 62e3;
  spec.periodic_z = true;
  dem::build_regular_packing(spec, sys.params.k_n, sys);
  sys.list = dem::NeighbourList(0.2 * spec.radius);
  const double dt = 2e-7;
  dem::Engine engine(sys, dt);
  if (engine.kernel_name() != "frictional+periodic") throw std::logic_error("unexpected kernel " + engine.kernel_name());

  const dem::Slabs slabs = gw::test::layer_slabs(sys, kLayers);
  const std::vector<gw::Vec3> position0 = sys.particles.position;
  an::Fabric fab = gw::test::analysis_fabric(sys);  // the static network the lattice sees

  for (auto [kind, dir, amp] : {std::tuple{dem::LayerPerturbation::Kind::kKick, 2, 1e-5},
                                std::tuple{dem::LayerPerturbation::Kind::kKick, 0, 1e-5},
                                std::tuple{dem::LayerPerturbation::Kind::kSpin, 0, 1e-2}}) {
    dem::LayerPerturbation pert;
    pert.kind = kind;
    pert.direction = dir;
    pert.amplitude = amp;
    if (dem::opening_ratio(sys, slabs, pert) > 1e-3) throw std::logic_error("the kick would open contacts");
    dem::apply_perturbation(sys, slabs, pert);
  }

  // Record 2 ms ≈ 7 periods of the slowest mode (S, n = 1).
  const an::ProbeSeries probes = gw::test::record_layers(engine, slabs, position0, 2000, 5);
  return {fab, probes, dt, sys.counters.n_sliding};
}

/// Builds, kicks and records the column once; both test cases read the same record.
const ColumnRecord& column_record() {
  static const ColumnRecord record = simulate();
  return record;
}

}  // namespace

TEST_CASE("DEM dispersion of the regular packing matches lattice dynamics within 1 %", "[cross_model][dispersion]") {
  const ColumnRecord& rec = column_record();
  const an::Fabric& fab = rec.fabric;
  const an::ProbeSeries& probes = rec.probes;
  const double dt = rec.dt;
  REQUIRE(fab.n_contacts() == 6 * fab.n_particles());
  REQUIRE(rec.n_sliding == 0);

  std::vector<int> modes;
  for (int n = 1; n <= kLayers / 4; ++n) modes.push_back(n);
  const an::BranchFits fits = an::fit_branches(probes, modes);
  const auto verlet = [dt](double w) { return 2 / dt * std::asin(w * dt / 2); };
  for (bool prestress : {false, true}) {
    an::LatticeOptions lopt;
    lopt.prestress = prestress;
    const an::LatticeCell cell = an::primitive_cell(fab, 0, lopt);
    const double tol = prestress ? 1e-4 : 1e-2;
    double worst_p = 0, worst_s = 0, worst_r = 0;
    for (std::size_t m = 0; m < modes.size(); ++m) {
      const double k = fits.p[m].k;
      const std::vector<an::BlochMode> bloch = an::bloch_modes(cell, Eigen::Vector3d(0, 0, k));
      std::vector<double> seen_uz, seen_ux, seen_rx, rot;
      for (double w : an::frequencies_seen_by(bloch, 2)) seen_uz.push_back(verlet(w));
      for (double w : an::frequencies_seen_by(bloch, 0)) seen_ux.push_back(verlet(w));
      for (double w : an::frequencies_seen_by(bloch, 3)) seen_rx.push_back(verlet(w));
      for (const an::BlochMode& b : bloch)
        if (b.kind == an::ModeKind::kRotational && b.dof_share[3] > 1e-6) rot.push_back(verlet(b.omega));
      REQUIRE(seen_uz.size() == 1);  // P is decoupled along z
      REQUIRE(seen_ux.size() == 2);  // S and the θ_y rotation
      REQUIRE(rot.size() == 1);
      const an::SinusoidFit& fp = fits.p[m].fit;
      const an::SinusoidFit& fs = fits.s[m].fit;
      const an::SinusoidFit& fr = fits.rotational[m].fit;
      const double e_p = std::abs(fp.omega[0] / seen_uz[0] - 1);
      const double e_s = std::abs(fs.omega[0] / seen_ux[0] - 1);  // the acoustic S: lowest in u_x
      double e_r = 1e300;
      for (double w : fr.omega) e_r = std::min(e_r, std::abs(w / rot[0] - 1));
      INFO("prestress " << prestress << ", n " << modes[m] << ", k " << k << " rad/m: P dem " << fp.omega[0]
                        << " lattice " << seen_uz[0] << "; S dem " << fs.omega[0] << " lattice " << seen_ux[0]
                        << "; rotational lattice " << rot[0] << ", errors " << e_p << " " << e_s << " " << e_r);
      CHECK(e_p < tol);
      CHECK(e_s < tol);
      CHECK(e_r < tol);
      for (double w : fs.omega) CHECK(nearest(seen_ux, w) < tol);  // every fitted line is a lattice branch
      for (double w : fr.omega) CHECK(nearest(seen_rx, w) < tol);
      worst_p = std::max(worst_p, e_p);
      worst_s = std::max(worst_s, e_s);
      worst_r = std::max(worst_r, e_r);
    }
    WARN("prestress " << prestress << ": largest relative DEM-lattice differences P " << worst_p << ", S " << worst_s
                      << ", rotational " << worst_r);
  }
}

// DEM long-wave speeds against the relaxed tensor's Christoffel speeds (issue 6: within 1 %), on the same
// recorded column. The DEM speed is the mode fit's ω/k of modes n = 1, 2 extrapolated to k → 0
// (analysis/speed_table.h long_wave_speed: Richardson on ω/k = v0 − c k², leaving O((k1 h)⁴) ≈ 2e-7);
// the Christoffel speeds come from the relaxed tensor of the same contact network with ρ_bulk of the
// periodic box. They differ by the prestress stiffness f_n/ℓ that the tensor neglects (≤ 6e-4, as for the
// lattice above) and the Verlet phase error (ω dt/2)²/6 ≈ 1e-9 at n = 1: 1 % has a margin of > 10.
TEST_CASE("DEM long-wave speeds equal the relaxed Christoffel speeds within 1 %", "[cross_model][dispersion]") {
  const ColumnRecord& rec = column_record();
  an::AveragingVolume box;
  const an::RelaxedStiffness c = an::relaxed_stiffness(rec.fabric, box);
  const double rho = an::affine_stiffness(rec.fabric, box).rho_bulk;
  const an::ChristoffelWaves w = an::christoffel(c.relaxed, rho, Eigen::Vector3d::UnitZ());
  const double v_p = w.waves[0].speed, v_s = w.waves[1].speed;  // along z of this tetragonal packing S1 = S2
  REQUIRE(w.waves[0].longitudinality > 0.999);
  const an::LongWaveFit p = an::long_wave_speed(an::layer_signals(rec.probes, an::ProbeField::kDisplacement, 2), 1);
  const an::LongWaveFit s = an::long_wave_speed(an::layer_signals(rec.probes, an::ProbeField::kDisplacement, 0), 2);
  INFO("P: DEM " << p.speed << " (n = 1: " << p.v1 << ") vs relaxed Christoffel " << v_p << "; S: DEM " << s.speed
                 << " (n = 1: " << s.v1 << ") vs " << v_s);
  CHECK(std::abs(p.speed / v_p - 1) < 1e-2);
  CHECK(std::abs(s.speed / v_s - 1) < 1e-2);
  WARN("long-wave DEM vs relaxed Christoffel: P " << p.speed / v_p - 1 << ", S " << s.speed / v_s - 1);
}

// The same DEM long-wave speeds against the prestressed relaxed tensor (RelaxOptions::prestress, the wave
// tensor C^η + δ_ik σ⁰_jl of analysis/stiffness_tensor.h): the tensor then carries the geometric stiffness
// that the DEM's forces have, and the two agree to what is left of the DEM fit (Richardson O((k1 h)⁴) ≈ 2e-7,
// Verlet 1e-9, the fabric's tangential forces from the kick ≪ μ f_n; the S fit, whose branch couples to the
// rotations, keeps more: measured P −3.1e-6, S 1.2e-5). Tolerances 2e-5 (P) and 5e-5 (S), a ninth and a
// tenth of the prestress effect (P 1.9e-4, S 5.4e-4, the test above): without the term the check fails.
TEST_CASE("DEM long-wave speeds equal the prestressed relaxed Christoffel speeds", "[cross_model][dispersion]") {
  const ColumnRecord& rec = column_record();
  an::RelaxOptions opt;
  opt.prestress = true;
  const an::RelaxedStiffness c = an::relaxed_stiffness(rec.fabric, {}, opt);
  const an::ChristoffelWaves w = an::christoffel(an::wave_tensor(c.relaxed, c.initial_stress), c.rho_bulk,
                                                 Eigen::Vector3d::UnitZ());
  const an::LongWaveFit p = an::long_wave_speed(an::layer_signals(rec.probes, an::ProbeField::kDisplacement, 2), 1);
  const an::LongWaveFit s = an::long_wave_speed(an::layer_signals(rec.probes, an::ProbeField::kDisplacement, 0), 2);
  const double dp = p.speed / w.waves[0].speed - 1, ds = s.speed / w.waves[1].speed - 1;
  INFO("DEM vs prestressed relaxed Christoffel: P " << dp << ", S " << ds);
  CHECK(std::abs(dp) < 2e-5);
  CHECK(std::abs(ds) < 5e-5);
  WARN("long-wave DEM vs prestressed relaxed Christoffel: P " << dp << ", S " << ds);
}
