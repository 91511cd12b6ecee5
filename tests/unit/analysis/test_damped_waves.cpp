// Unit tests of the damped plane-wave references (analysis/damped_waves.h).
//
// - The undamped layer chain of the seed's regular packing (with tangential springs) is the lattice's
//   P branch along z: for k h in (0, pi) the chain's k(omega) at the Bloch P frequency omega(k) returns k.
//   Both are exact closed forms of the same linearization (eigenvalue round-off ~1e-14 relative in omega,
//   amplified by 1/cos(kh/2) near the zone edge, <= 1e-12 at kh = 0.95 pi): tolerance 1e-9.
// - The damped chain's k satisfies its dispersion relation m w^2 = 4 (K - i w G) sin^2(kh/2) to round-off
//   (1e-12), decays towards +z (Im k > 0), and its long-wave limit is the Kelvin–Voigt continuum with
//   C = K h / A, eta = G h / A, rho = m / (A h): both alpha and v_p agree to O((kh)^2 / 24) (chain
//   dispersion; 1.3e-4 at kh = 0.06) plus O((w G / K)^2) (4e-6 here): tolerance 5e-4.
// - Kelvin–Voigt: alpha -> w^2 eta / (2 rho c^3) for w eta << C (first order in w eta / C; the next term
//   is 5/8 (w eta/C)^2 relative, 6e-6 at w eta / C = 3e-3): tolerance 1e-4.
// - Undamped chain group velocity c cos(kh/2) (d omega / dk of 2 sqrt(K/m) sin(kh/2)); the central
//   difference's error is <= 1e-8 up to kh = 2.5: tolerance 1e-7.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>

#include "analysis/damped_waves.h"
#include "analysis/fabric.h"
#include "analysis/lattice_dynamics.h"

using namespace gw::analysis;

namespace {
LatticeSpec seed_spec(double gamma_n) {
  LatticeSpec spec;  // a = 1 mm, rho = 2000 kg/m^3, k_n = 1e5 N/m, k_t = 0.2 k_n (seed §2.2, Fig. 4)
  spec.k_t = 2e4;
  spec.gamma_n = gamma_n;
  return spec;
}
}  // namespace

TEST_CASE("undamped layer chain is the regular packing's P branch along z", "[unit][analysis][attenuation]") {
  const Fabric f = regular_layers_fabric(seed_spec(0.0));
  const LayerChain c = layer_chain(f, 0, 2);
  const double a = 1e-3;
  CHECK(c.spacing == Approx(2 * a / std::sqrt(2.0)).epsilon(1e-12));
  // Four bonds above, four below at n_z^2 = 1/2, each counted half: K = 4 (k_n + k_t) / 2.
  CHECK(c.stiffness == Approx(2 * (1e5 + 2e4)).epsilon(1e-12));
  CHECK(c.damping == 0.0);
  LatticeOptions opt;
  opt.prestress = true;
  const LatticeCell cell = primitive_cell(f, 0, opt);
  for (double kh : {0.05, 0.5, 1.5, 2.5, 0.95 * M_PI}) {
    const double k = kh / c.spacing;
    const LatticeDispersion d = lattice_dispersion(cell, Eigen::Vector3d::UnitZ(), {k});
    const DampedWave w = chain_wave(c, d.p[0]);
    INFO("kh = " << kh);
    CHECK(w.wavenumber == Approx(k).epsilon(1e-9));
    CHECK(w.alpha == Approx(0.0).margin(1e-9 * k));
    // The central difference's truncation (dw)^2 k''' / (6 k') grows as 1/cos^2(kh/2) towards the zone
    // edge (1e-6 at kh = 0.95 pi): checked up to kh = 2.5.
    if (kh <= 2.5) CHECK(w.group_velocity == Approx(c.long_wave_speed() * std::cos(0.5 * kh)).epsilon(1e-7));
  }
}

TEST_CASE("damped layer chain: dispersion relation, decay, Kelvin–Voigt long-wave limit", "[unit][analysis][attenuation]") {
  const Fabric f = regular_layers_fabric(seed_spec(0.04));
  const LayerChain c = layer_chain(f, 0, 2);
  CHECK(c.damping == Approx(2 * 0.04).epsilon(1e-12));  // four bonds at n_z^2 = 1/2, gamma_t = 0
  for (double f_hz : {1e3, 1e4, 3e4}) {
    const double w = 2 * M_PI * f_hz;
    const DampedWave dw = chain_wave(c, w);
    const std::complex<double> k(dw.wavenumber, dw.alpha);
    const std::complex<double> s = std::sin(0.5 * k * c.spacing);
    const std::complex<double> residual = c.mass * w * w - 4.0 * std::complex<double>(c.stiffness, -w * c.damping) * s * s;
    INFO("f = " << f_hz);
    CHECK(std::abs(residual) < 1e-12 * c.mass * w * w);
    CHECK(dw.alpha > 0);
  }
  // Long waves: A = area per particle column, C = K h / A, eta = G h / A, rho = m / (A h).
  const double area = 4e-6, w = 2 * M_PI * 1e3;
  const DampedWave chain = chain_wave(c, w);
  const DampedWave kv = kelvin_voigt_wave(c.stiffness * c.spacing / area, c.damping * c.spacing / area,
                                          c.mass / (area * c.spacing), w);
  CHECK(chain.wavenumber * c.spacing < 0.06);
  CHECK(chain.alpha == Approx(kv.alpha).epsilon(5e-4));
  CHECK(chain.phase_velocity == Approx(kv.phase_velocity).epsilon(5e-4));
}

TEST_CASE("Kelvin–Voigt attenuation at small damping", "[unit][analysis][attenuation]") {
  const double C = 1e8, rho = 1500, c = std::sqrt(C / rho), eta = 10.0;
  const double w = 2 * M_PI * 5e3;  // w eta / C = 3.1e-3
  const DampedWave kv = kelvin_voigt_wave(C, eta, rho, w);
  CHECK(kv.alpha == Approx(w * w * eta / (2 * rho * c * c * c)).epsilon(1e-4));
  CHECK(kv.phase_velocity == Approx(c).epsilon(1e-4));
  CHECK(kelvin_voigt_wave(C, 0.0, rho, w).alpha == 0.0);
}

TEST_CASE("layer_chain refuses what is not a layer chain", "[unit][analysis][attenuation]") {
  LatticeSpec spec = seed_spec(0.0);
  const Fabric cubic = simple_cubic_fabric(spec);
  CHECK_NOTHROW(layer_chain(cubic, 0, 2));  // the cubic chain along z is one
  const Fabric jittered = jittered_fabric(regular_layers_fabric(spec), 0.05e-3, 2.1e-3, 7);
  CHECK_THROWS(layer_chain(jittered, 0, 2));  // its bonds have different heights
}
