// Cross-model: the long-wave sound speeds of a Hertz–Mindlin fcc packing in the DEM against lattice
// dynamics and the relaxed stiffness tensor of its own contact network, and their pressure exponent.
//
// Scene: glass beads (E = 70 GPa, ν = 0.2, ρ = 2500 kg/m³, a = 0.1 mm; no dashpots, μ = 0.5) in the
// periodic 4 × 4 × 32-layer fcc column of dem/regular_packing.h at P = 1 kPa and 1 MPa. Every contact has
// the Hertz overlap of P, so the incremental stiffnesses k_n = 2 E* a_c, k_t = 8 G* a_c (a_c = √(R* δ))
// grow as P^{1/3} and the speeds as P^{1/6}. Layer 0 gets a velocity kick along z and x (displacements
// ~1e-4 of the smallest overlap: linear response, sticking springs).
//
// The DEM speed is the mode fit's ω/k of modes n = 1, 2 extrapolated to k → 0 (analysis/speed_table.h
// long_wave_speed, O((k₁h)⁴) ≈ 2e-7). Predictions, from the DEM's own static fabric (per-contact k_n, k_t
// written by the law):
//  * lattice dynamics with the prestress term (the exact linearization of the DEM's forces), its slope at
//    k = 1e-3 π/h (O((kℓ)²) ≈ 1e-6): measured P −2.0e-6 / −2.4e-6, S −4.4e-6 / −4.3e-6 (1 kPa / 1 MPa);
//    tolerance 1e-5, below the prestress effect at 1 MPa that it must include;
//  * the relaxed tensor's Christoffel speeds (no prestress term): measured P −1.1e-4, S −3.2e-4 at 1 MPa
//    (the prestress f_n/(k_n ℓ) = (2/3) δ/ℓ ≈ 4e-4), −3e-6 / −8e-6 at 1 kPa; tolerance 1 % as for the linear
//    law (issue 6);
//  * the pressure exponent ln(v(1 MPa)/v(1 kPa)) / ln 1000: the lattice's own to 1e-4 (the DEM's speed errors
//    above change it by < 1e-6), and 1/6 to 5e-4: measured 0.16654 (P), 0.16651 (S), the O(δ/ℓ) corrections
//    of the lattice at 1 MPa.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "analysis/christoffel.h"
#include "analysis/fabric.h"
#include "analysis/lattice_dynamics.h"
#include "analysis/probe_series.h"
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
constexpr double kA = 1e-4;

struct Column {
  an::Fabric fabric;
  an::ProbeSeries probes;
  double h = 0;  ///< layer spacing [m]
};

/// The kicked column of the file comment at pressure `pressure`, recorded over ~7 periods of mode S1.
Column simulate(double pressure) {
  dem::System sys;
  sys.density = 2500;
  dem::ContactParams& p = sys.params;
  p.law = dem::ContactLawKind::kHertzMindlin;
  const double e = 70e9, nu = 0.2, g = e / (2 * (1 + nu));
  p.hm.e_star = e / (2 * (1 - nu * nu)), p.hm.g_star = g / (2 * (2 - nu)), p.hm.density = sys.density;
  p.mu = 0.5;
  dem::RegularPackingSpec spec;
  spec.n_x = spec.n_y = 4;
  spec.n_layers = kLayers;
  spec.radius = kA;
  spec.density = sys.density;
  spec.pressure = pressure;
  spec.periodic_z = true;
  dem::build_regular_packing(spec, p, sys);
  const double delta = dem::regular_packing_overlap_hertz(kA, p.hm.e_star, pressure);
  const double a_c = std::sqrt(0.5 * kA * delta), m = sys.particles.mass[0];
  p.k_n = 2 * p.hm.e_star * a_c, p.k_t = 8 * p.hm.g_star * a_c;  // the reference linearization
  sys.list = dem::NeighbourList(0.2 * kA);
  const double t_c = M_PI / std::sqrt(p.k_n / (0.5 * m)), dt = t_c / 50;
  dem::Engine engine(sys, dt);
  if (engine.kernel_name() != "frictional+periodic") throw std::logic_error("unexpected kernel " + engine.kernel_name());

  const dem::Slabs slabs = gw::test::layer_slabs(sys, kLayers);
  const double h = slabs.thickness(0);
  const std::vector<gw::Vec3> position0 = sys.particles.position;
  Column col{gw::test::analysis_fabric(sys), {}, h};
  for (int dir : {2, 0}) {
    dem::LayerPerturbation pert;
    pert.kind = dem::LayerPerturbation::Kind::kKick;
    pert.direction = dir;
    pert.amplitude = 1e-4 * delta / t_c;  // a displacement ~1e-4 δ over a contact time
    dem::apply_perturbation(sys, slabs, pert);
  }
  // The S1 mode's period ≈ L / (0.6 v_P) with v_P ≈ ℓ √(k_n/m): recorded over 7 of them, 2000 samples.
  const double period = kLayers * h / (0.6 * 2 * kA * std::sqrt(p.k_n / m));
  const int n_samples = 2000, stride = std::max(1, static_cast<int>(7 * period / (n_samples * dt)));
  col.probes = gw::test::record_layers(engine, slabs, position0, n_samples, stride);
  if (sys.counters.n_sliding) throw std::logic_error("a contact slid");
  return col;
}

struct Speeds {
  double dem_p = 0, dem_s = 0;          ///< DEM long-wave speeds [m/s]
  double lattice_p = 0, lattice_s = 0;  ///< lattice dynamics with prestress
  double relaxed_p = 0, relaxed_s = 0;  ///< relaxed Christoffel speeds
};

Speeds speeds(double pressure) {
  const Column col = simulate(pressure);
  Speeds v;
  v.dem_p = an::long_wave_speed(an::layer_signals(col.probes, an::ProbeField::kDisplacement, 2), 1).speed;
  v.dem_s = an::long_wave_speed(an::layer_signals(col.probes, an::ProbeField::kDisplacement, 0), 2).speed;
  an::LatticeOptions lopt;
  lopt.prestress = true;
  const std::array<double, 3> lw =
      an::long_wave_speeds(an::primitive_cell(col.fabric, 0, lopt), Eigen::Vector3d::UnitZ(), 1e-3 * M_PI / col.h);
  v.lattice_p = lw[0], v.lattice_s = lw[1];  // along z of this tetragonal cell S1 = S2 (lw[1] = lw[2])
  an::AveragingVolume box;
  const an::ChristoffelWaves w = an::christoffel(an::relaxed_stiffness(col.fabric, box).relaxed,
                                                 an::affine_stiffness(col.fabric, box).rho_bulk, Eigen::Vector3d::UnitZ());
  v.relaxed_p = w.waves[0].speed, v.relaxed_s = w.waves[1].speed;
  return v;
}

}  // namespace

TEST_CASE("Hertz-Mindlin fcc: DEM long-wave speeds equal lattice dynamics, the relaxed tensor, and grow as P^(1/6)",
          "[cross_model][hertz]") {
  const Speeds lo = speeds(1e3), hi = speeds(1e6);
  for (const Speeds* v : {&lo, &hi}) {
    INFO("P: DEM " << v->dem_p << ", lattice " << v->lattice_p << ", relaxed " << v->relaxed_p << "; S: DEM " << v->dem_s
                   << ", lattice " << v->lattice_s << ", relaxed " << v->relaxed_s);
    CHECK(std::abs(v->dem_p / v->lattice_p - 1) < 1e-5);
    CHECK(std::abs(v->dem_s / v->lattice_s - 1) < 1e-5);
    CHECK(std::abs(v->dem_p / v->relaxed_p - 1) < 1e-2);
    CHECK(std::abs(v->dem_s / v->relaxed_s - 1) < 1e-2);
    WARN("DEM vs lattice (prestress): P " << v->dem_p / v->lattice_p - 1 << ", S " << v->dem_s / v->lattice_s - 1
                                          << "; vs relaxed: P " << v->dem_p / v->relaxed_p - 1 << ", S "
                                          << v->dem_s / v->relaxed_s - 1);
  }
  const double decades = std::log(1e6 / 1e3);
  const double n_p = std::log(hi.dem_p / lo.dem_p) / decades, n_s = std::log(hi.dem_s / lo.dem_s) / decades;
  const double l_p = std::log(hi.lattice_p / lo.lattice_p) / decades, l_s = std::log(hi.lattice_s / lo.lattice_s) / decades;
  INFO("exponents: DEM P " << n_p << ", S " << n_s << "; lattice P " << l_p << ", S " << l_s);
  CHECK(n_p == Approx(l_p).margin(1e-4));
  CHECK(n_s == Approx(l_s).margin(1e-4));
  CHECK(n_p == Approx(1.0 / 6.0).margin(5e-4));
  CHECK(n_s == Approx(1.0 / 6.0).margin(5e-4));
  WARN("pressure exponents 1 kPa to 1 MPa: DEM P " << n_p << ", S " << n_s << " (1/6 = 0.16667)");
}
