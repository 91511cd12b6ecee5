// The linearised contact network of the stability estimate (dem/stability.h, network_stiffness_product)
// checked against the contact law itself, differentiated numerically: the DEM's force passes
// (pair_forces, wall_forces, contact_law.h) evaluated on a small frictional cluster on a wall, displaced
// by ±h along a random direction q = (u, θ) per particle with the velocities q h / dt over one step (so
// that the tangential springs, zero before, become the contact-point displacement, v_t dt), give
// −dF/dq q by central differences. The operator leaves out the pre-stress (geometric) term of each pair,
// −(f_n/r)(I − n⊗n)(u_i − u_j) on i (the normal turns as the branch does; a wall's normal does not), so
// that term is added to its product here, from the law's f_n. What is compared is then the normal and
// tangential springs and every lever arm: a pair's a − δ/2 and a wall's a − δ (common/contact_geometry.h).
//
// Overlaps of 8–20 µm on radii of 0.9–1.1 mm (δ/a ≈ 1e-2), so that a wrong arm (a − δ/2 on a wall)
// changes the torques by ≈ 5e-3 and a missing geometric term the forces by ≈ f_n/(k r) ≈ 5e-3. The step
// h = 1e-10 m keeps every contact closed; the central difference is exact for the linear parts and its
// h² error is ~ (h/r)² ≈ 1e-14; round-off in δ (a few ulps of r, 4e-19 m, times k) over 2h gives
// ≈ 2e-9 of the products. Bound 1e-7.
#include <catch2/catch.hpp>

#include <vector>

#include "dem/engine.h"
#include "dem/stability.h"
#include "tests/law_derivative.h"

using namespace gw::dem;
using namespace gw::test;

TEST_CASE("the stability operator is the numerical derivative of the contact law, arms and springs",
          "[unit][dem][stability]") {
  for (bool hertz : {false, true}) {
    INFO((hertz ? "Hertz-Mindlin" : "linear"));
    // Hertz–Mindlin: k_n = 2 E* a_c and the incremental k_t = 8 G* a_c per contact; the central difference of
    // the δ^{3/2} force has the error (h/δ)²/8 ≈ 1e-11 besides the round-off above.
    System s = cluster(hertz);
    Engine engine(s, kDt);  // the list, the wall candidates, zero springs and the rotational arrays
    StepCounters c;
    pair_forces<true, false>(s, kDt, c);
    wall_forces<true, false>(s, kDt, c);
    REQUIRE(c.n_wall_contacts == 2);
    REQUIRE(c.n_contacts >= 2);
    const std::vector<double> q = random_direction(s.particles.size());
    const std::vector<double> numeric = law_derivative(s, q, 1e-10);
    std::vector<double> expected = network_stiffness_product(s, q);
    const std::vector<double> geo = geometric_product(s, q);
    for (std::size_t k = 0; k < q.size(); ++k) expected[k] += geo[k];
    CHECK(worst(numeric, expected, 0) < 1e-7);
    CHECK(worst(numeric, expected, 1) < 1e-7);
    // The geometric term is what the operator leaves out, and it is resolved here (not round-off).
    CHECK(worst(network_stiffness_product(s, q), expected, 0) > 1e-4);
  }
}
