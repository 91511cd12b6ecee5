// Verification: the regular packing prepared at pressure P0 (dem/regular_packing.h) is in static
// equilibrium and carries the isotropic stress P0.
//
// Seed parameters (k = 1e5 N/m, γ0 = 0.04 kg/s, k_t = 0.2 k, μ = 0.5), P0 = 62 kPa: overlap δ0 = 8.77e-7 m,
// contact force k δ0 = 0.0877 N.
// * Static: after 1e4 steps of dt = 4e-7 s the largest speed stays below 1e-10 m/s. Justification: the
//   residual force on a particle is round-off in the overlaps, whose coordinates (~1e-2 m) are known to
//   ulp ≈ 2e-18 m, so |F| ≲ 12 k · 2e-18 ≈ 2e-12 N; such a static residual excites oscillations of speed
//   ≲ F/(m ω) ≈ 2e-12/(8.4e-6 · 1.5e5) ≈ 2e-12 m/s, and round-off accumulated over 1e4 steps as a random
//   walk adds ≲ dt · (F/m) · √1e4 ≈ 1e-11 m/s. A packing off equilibrium by even 1e-6 of δ0 would have
//   forces ~1e-7 N and speeds ~1e-7 m/s, so 1e-10 m/s separates the two by three orders of magnitude.
//   Checked fully periodic and with the two fixed z walls of the seed's set-up.
// * Stress: Luding's σ = (1/V) Σ_c f^c ⊗ l^c through slab_averages with one slab over the whole periodic
//   box, and independently as the sum over the fabric (f_n n ⊗ l)/V: diagonal (off-diagonals < 1e-12 P0),
//   σ_xx = σ_yy = σ_zz = P0 to 1e-10 relative (the packing is built from the exact overlap solving
//   P0 d² = 2√2 k δ; what remains is round-off of ~10³ summed terms); the walls carry P0 to 1e-10.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "dem_verification.h"

using namespace gw;
using namespace gw::dem;
using namespace gw::dem::test;

namespace {

double max_speed(const System& s) {
  double m = 0;
  for (const Vec3& v : s.particles.velocity) m = std::max(m, norm(v));
  return m;
}

}  // namespace

TEST_CASE("the compressed regular packing stays static", "[verification][dem]") {
  for (bool periodic_z : {true, false}) {
    System s = regular_packing(4, 4, 8, kSeedP0, periodic_z, seed_params());
    Engine e(s, kSeedDt);
    REQUIRE(s.counters.n_contacts + s.counters.n_wall_contacts > 0);
    const std::size_t builds = s.list.n_builds();
    e.run(10000);
    const double v = max_speed(s);
    double w = 0;
    for (const Vec3& om : s.particles.omega) w = std::max(w, norm(om) * kRadius);
    std::printf("[measured] static packing (%s): max speed after 1e4 steps %.3e m/s, max a*omega %.3e m/s\n",
                periodic_z ? "periodic" : "z walls", v, w);
    CHECK(v < 1e-10);
    CHECK(w < 1e-10);
    CHECK(s.list.n_builds() == builds);  // nothing moved: no rebuild
    // Every contact is still there: 6 per particle in the bulk (12 neighbours, each pair counted once).
    if (periodic_z) CHECK(s.counters.n_contacts == 6 * s.particles.size());
    if (!periodic_z) {
      REQUIRE(s.walls.size() == 2);
      CHECK(s.counters.n_wall_contacts == 2u * 4u * 4u);
      for (const Wall& wall : s.walls) CHECK(wall.normal_stress() == Approx(kSeedP0).epsilon(1e-10));
    }
  }
}

TEST_CASE("stress of the compressed regular packing is isotropic and equals P0", "[verification][dem]") {
  System s = regular_packing(4, 4, 8, kSeedP0, true, seed_params());
  Engine e(s, kSeedDt);
  e.run(100);
  Slabs one;
  one.axis = 2;
  one.edges = {s.box.lo.z, s.box.hi.z};
  one.cross_section = s.box.length(0) * s.box.length(1);
  const SlabAverages av = slab_averages(s, one, s.particles.position);
  const auto& sg = av.stress[0];
  // The same from the fabric: σ = (1/V) Σ_c (f_n n + f_t) ⊗ l, compression positive.
  const Fabric fab = extract_fabric(s);
  std::array<double, 6> sf{};
  for (const FabricContact& c : fab.contacts) {
    const Vec3 f = c.f_n * c.normal + c.f_t;
    sf[0] += f.x * c.branch.x;
    sf[1] += f.y * c.branch.y;
    sf[2] += f.z * c.branch.z;
    sf[3] += 0.5 * (f.y * c.branch.z + f.z * c.branch.y);
    sf[4] += 0.5 * (f.x * c.branch.z + f.z * c.branch.x);
    sf[5] += 0.5 * (f.x * c.branch.y + f.y * c.branch.x);
  }
  for (double& v : sf) v /= s.box.volume();
  std::printf("[measured] stress (slab): %.10e %.10e %.10e | %.2e %.2e %.2e Pa; fabric xx %.10e Pa; P0 = %.1f Pa\n",
              sg[0], sg[1], sg[2], sg[3], sg[4], sg[5], sf[0], kSeedP0);
  CHECK(fab.contacts.size() == 6 * s.particles.size());
  for (int d = 0; d < 3; ++d) {
    CHECK(sg[d] == Approx(kSeedP0).epsilon(1e-10));
    CHECK(sf[d] == Approx(kSeedP0).epsilon(1e-10));
  }
  CHECK(sg[0] == Approx(sg[1]).epsilon(1e-12));
  for (int d = 3; d < 6; ++d) {
    CHECK(std::abs(sg[d]) < 1e-12 * kSeedP0);
    CHECK(std::abs(sf[d]) < 1e-12 * kSeedP0);
  }
}
