// Unit tests of the Bloch-wave lattice dynamics (analysis/lattice_dynamics.h).
//
// - Long waves: the slopes ω/k of the three acoustic branches at k ℓ = 1e-3 equal the Christoffel speeds
//   of the relaxed stiffness tensor (analysis/relaxed_stiffness.h) with ρ_bulk. The finite-k error of the
//   slope is O((kℓ)²/24) ≈ 4e-8 (the chain's ω = v k (1 − (kℓ)²/24 + …)); eigenvalue round-off is
//   ε‖D‖/ω² ≈ 1e-16 × 40/(kℓ)² ≈ 4e-9 relative in ω². Tolerance 1e-6 relative. Checked for the seed's
//   regular packing (primitive cell and whole box, along z and an oblique direction) and for a jittered
//   (non-Bravais) packing, where relaxed and affine tensors differ by more than 100× the tolerance, so the
//   test tells them apart.
// - Simple cubic lattice along a cube axis: P is the linear chain ω = 2√(k_n/m)|sin(kd/2)| (Kittel ch. 4):
//   only the bonds along x stretch (k·l = 0 for the others), rotations do not couple to u_x by symmetry.
//   Exact up to round-off: 1e-10 relative.
// - Rotational branch at k = 0 (all particles spinning in phase about e, u = 0): at each contact both
//   material points move by α n×θ in opposite senses, Δ = 2α n×θ ⊥ n, so the contact force on i is
//   −k_t 2α n×θ and its torque (−α n) × (−2α k_t n×θ) = −2α² k_t (θ − n(n·θ)). Summed over the particle's
//   12 contacts: I Ω² = 2α² k_t Σ_c (1 − (n_c·e)²) = 2α² k_t (12 − 4) = 16 α² k_t for FCC (Σ_c n n = 4 I),
//   i.e. Ω² = 16 α² k_t / ((2/5) m a²) = 40 k_t/m at α = a, triple degenerate. Round-off only: 1e-10.
// - Folding: the primitive cell's 6 branches at k = 2πn/L_z appear in the whole box's 6N spectrum (1e-9).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "analysis/christoffel.h"
#include "analysis/fabric.h"
#include "analysis/lattice_dynamics.h"
#include "analysis/relaxed_stiffness.h"
#include "common/errors.h"

using namespace gw::analysis;

namespace {

LatticeSpec seed_spec() {
  LatticeSpec spec;  // a = 1 mm, ρ = 2000 kg/m³, k_n = 1e5 N/m (seed §2.2)
  spec.k_t = 0.2 * spec.k_n;
  return spec;
}

/// Relaxed-tensor Christoffel speeds along `dir` and the lattice slopes of `cell`, fastest first.
void check_long_wave(const Fabric& fab, const LatticeCell& cell, const Eigen::Vector3d& dir, double tol) {
  const RelaxedStiffness r = relaxed_stiffness(fab, {});
  const ChristoffelWaves w = christoffel(r.relaxed, r.rho_bulk, dir);
  const double ell = 2.0 * fab.radius[0];
  const std::array<double, 3> v = long_wave_speeds(cell, dir, 1e-3 / ell);
  REQUIRE(cell.rho_bulk() == Approx(r.rho_bulk).epsilon(1e-12));
  for (std::size_t b = 0; b < 3; ++b) {
    INFO("wave " << b << ": lattice " << v[b] << " m/s, Christoffel (relaxed) " << w.waves[b].speed << " m/s");
    CHECK(std::abs(v[b] / w.waves[b].speed - 1) < tol);
  }
}

}  // namespace

TEST_CASE("regular packing: long-wave slopes equal the relaxed Christoffel speeds", "[lattice]") {
  LatticeSpec spec = seed_spec();
  spec.n_x = spec.n_y = 3;  // 36 particles: the whole-box cell stays quick
  const Fabric fab = regular_layers_fabric(spec);
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 2, 3).normalized()}) {
    check_long_wave(fab, primitive_cell(fab, 0), dir, 1e-6);
    check_long_wave(fab, lattice_cell(fab), dir, 1e-6);
  }
  // along z the two S waves are degenerate (cubic symmetry) and the lowest three modes are S, S, P
  const LatticeDispersion disp = lattice_dispersion(primitive_cell(fab, 0), Eigen::Vector3d::UnitZ(), {1.0});
  CHECK(disp.modes[0][0].kind == ModeKind::kTransverse);
  CHECK(disp.modes[0][1].kind == ModeKind::kTransverse);
  CHECK(disp.modes[0][2].kind == ModeKind::kLongitudinal);
  CHECK(disp.s_fast[0] == Approx(disp.s_slow[0]).epsilon(1e-9));
}

TEST_CASE("jittered packing: long-wave slopes follow the relaxed, not the affine tensor", "[lattice]") {
  LatticeSpec spec = seed_spec();
  spec.n_x = spec.n_y = 3;
  spec.n_z = 4;
  const double d = 2 * spec.radius;
  const Fabric fab = jittered_fabric(regular_layers_fabric(spec), 0.04 * d, 1.12 * d, 7);
  REQUIRE(fab.n_contacts() == 6 * fab.n_particles());  // every FCC bond kept, no rattler
  const RelaxedStiffness r = relaxed_stiffness(fab, {});
  const Eigen::Vector3d dir = Eigen::Vector3d::UnitZ();
  const ChristoffelWaves relaxed = christoffel(r.relaxed, r.rho_bulk, dir);
  const ChristoffelWaves affine = christoffel(r.affine, r.rho_bulk, dir);
  double gap = 0;
  for (std::size_t b = 0; b < 3; ++b) gap = std::max(gap, affine.waves[b].speed / relaxed.waves[b].speed - 1);
  INFO("largest affine/relaxed speed excess " << gap);
  REQUIRE(gap > 1e-4);  // the relaxation matters at 100× the tolerance below
  check_long_wave(fab, lattice_cell(fab), dir, 1e-6);
}

TEST_CASE("simple cubic along a cube axis: P is the linear chain", "[lattice]") {
  for (double kt_ratio : {0.0, 0.3}) {
    LatticeSpec spec;
    spec.n_x = spec.n_y = spec.n_z = 3;
    spec.k_t = kt_ratio * spec.k_n;
    const Fabric fab = simple_cubic_fabric(spec);
    const LatticeCell cell = primitive_cell(fab, 0);
    const double d = 2 * spec.radius, m = fab.mass[0];
    std::vector<double> k;
    for (int s = 1; s <= 8; ++s) k.push_back(s * M_PI / (8 * d));  // up to the zone edge π/d
    const LatticeDispersion disp = lattice_dispersion(cell, Eigen::Vector3d::UnitX(), k);
    for (std::size_t s = 0; s < k.size(); ++s) {
      const double chain = 2 * std::sqrt(spec.k_n / m) * std::abs(std::sin(k[s] * d / 2));  // Kittel ch. 4
      INFO("k_t/k_n " << kt_ratio << ", kd " << k[s] * d << ": P " << disp.p[s] << ", chain " << chain);
      CHECK(std::abs(disp.p[s] / chain - 1) < 1e-10);
    }
  }
}

TEST_CASE("regular packing: rotational branch at k = 0 has Omega^2 = 16 alpha^2 k_t / I", "[lattice]") {
  const LatticeSpec spec = seed_spec();
  const Fabric fab = regular_layers_fabric(spec);
  const double m = fab.mass[0], a = spec.radius;
  const double inertia = 0.4 * m * a * a;
  double sum = 0;  // Σ_c (1 − n_x²) over particle 0's contacts, from the fabric itself
  for (const Contact& c : fab.contacts)
    if (c.i == 0 || c.j == 0) sum += 1 - c.normal.x() * c.normal.x();
  REQUIRE(sum == Approx(8.0).epsilon(1e-12));
  const double alpha = a - 0.5 * fab.contacts.front().overlap;
  const double omega_rot = std::sqrt(2 * alpha * alpha * spec.k_t * sum / inertia);
  CHECK(omega_rot == Approx(std::sqrt(40 * spec.k_t / m)).epsilon(1e-12));
  const std::vector<BlochMode> modes = bloch_modes(primitive_cell(fab, 0), Eigen::Vector3d::Zero());
  for (int b = 0; b < 3; ++b) CHECK(modes[static_cast<std::size_t>(b)].omega < 1e-6 * omega_rot);  // rigid translations
  for (int b = 3; b < 6; ++b) {
    const BlochMode& mode = modes[static_cast<std::size_t>(b)];
    INFO("mode " << b << ": " << mode.omega << " rad/s, closed form " << omega_rot);
    CHECK(std::abs(mode.omega / omega_rot - 1) < 1e-10);
    CHECK(mode.kind == ModeKind::kRotational);
    CHECK(mode.rotational == Approx(1.0).epsilon(1e-10));
  }
}

TEST_CASE("primitive-cell branches fold into the whole box's spectrum", "[lattice]") {
  LatticeSpec spec = seed_spec();
  spec.n_x = spec.n_y = 3;
  spec.n_z = 4;
  const Fabric fab = regular_layers_fabric(spec);
  const LatticeCell prim = primitive_cell(fab, 0), box = lattice_cell(fab);
  const double l_z = fab.hi.z() - fab.lo.z();
  for (int n : {1, 3}) {
    const Eigen::Vector3d k(0, 0, 2 * M_PI * n / l_z);
    const std::vector<BlochMode> big = bloch_modes(box, k), small = bloch_modes(prim, k);
    for (const BlochMode& s : small) {
      double best = 1e300;
      for (const BlochMode& b : big) best = std::min(best, std::abs(b.omega - s.omega));
      INFO("n " << n << ", primitive branch " << s.omega << " rad/s, nearest box branch off by " << best);
      CHECK(best < 1e-9 * big.back().omega);
    }
  }
}

TEST_CASE("lattice dynamics: bad input", "[lattice]") {
  LatticeSpec spec = seed_spec();
  spec.periodic_z = false;
  const Fabric fab = regular_layers_fabric(spec);
  CHECK_THROWS_AS(lattice_cell(fab), gw::InputError);
  CHECK_THROWS_AS(primitive_cell(fab, 0), gw::InputError);
}
