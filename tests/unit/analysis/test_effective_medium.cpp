// Unit tests of the Hertz–Mindlin contact and effective-medium closed forms (analysis/effective_medium.h).
//
// Three independent routes must agree: (1) the contact law's stiffness against the numerical derivative
// of its force; (2) the affine moduli in contact-stiffness form against Walton's (1987) closed form in
// material constants; (3) the same moduli against the project's affine stiffness tensor
// (analysis/stiffness_tensor.h) of a fabric whose contact normals are the six axes of an icosahedron, a
// spherical 5-design, so that ⟨n⊗n⊗n⊗n⟩ is exactly isotropic and no sampling error enters.
// Tolerances: closed forms in double precision agree to ~1e-15 relative, so 1e-12; the central difference
// of the force with step h = 1e-4 δ has truncation error (h/δ)² ≈ 1e-8 and round-off ε F / h ≈ 1e-12, so 1e-7.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "analysis/effective_medium.h"
#include "analysis/fabric.h"
#include "analysis/stiffness_tensor.h"
#include "analysis/tensor4.h"

using namespace gw::analysis;
using Catch::Matchers::WithinRel;

namespace {

const ElasticGrain kGlass{70e9, 0.2};  // glass beads: E = 70 GPa, ν = 0.2
constexpr double kRadius = 1e-4;       // a = 0.1 mm

/// Walton (1987), Eqs. for infinitely rough spheres, in the material's Lamé constants.
IsotropicModuli walton_closed_form(const ElasticGrain& g, double z, double phi, double p) {
  const double mu = g.shear_modulus();
  const double lambda = 2.0 * mu * g.poisson_ratio / (1.0 - 2.0 * g.poisson_ratio);
  const double a = (1.0 / (4 * M_PI)) * (1.0 / mu - 1.0 / (mu + lambda));
  const double b = (1.0 / (4 * M_PI)) * (1.0 / mu + 1.0 / (mu + lambda));
  const double k = (1.0 / 6.0) * std::cbrt(3.0 * z * z * phi * phi * p / (std::pow(M_PI, 4) * b * b));
  return {k, 0.6 * k * (5 * b + a) / (2 * b + a)};
}

}  // namespace

TEST_CASE("Hertz–Mindlin contact: effective moduli, force, stiffnesses and the inverse overlap", "[unit][hertz]") {
  const HertzPair p = hertz_pair(kGlass, kRadius, kGlass, kRadius);
  const double nu = kGlass.poisson_ratio;
  CHECK_THAT(p.e_star, WithinRel(kGlass.youngs_modulus / (2 * (1 - nu * nu)), 1e-12));
  CHECK_THAT(p.g_star, WithinRel(kGlass.shear_modulus() / (2 * (2 - nu)), 1e-12));
  CHECK_THAT(p.r_star, WithinRel(kRadius / 2, 1e-12));
  for (double delta : {1e-9, 1e-8, 1e-7}) {
    const HertzContact c = hertz_contact(p, delta);
    const double h = 1e-4 * delta;
    const double dfdd = (hertz_contact(p, delta + h).force - hertz_contact(p, delta - h).force) / (2 * h);
    CHECK_THAT(c.k_n, WithinRel(dfdd, 1e-7));
    CHECK_THAT(c.contact_radius, WithinRel(std::sqrt(p.r_star * delta), 1e-12));
    // Mindlin over Hertz: k_t / k_n = 4 G* / E* = 2 (1 − ν) / (2 − ν) for identical grains.
    CHECK_THAT(c.k_t / c.k_n, WithinRel(2 * (1 - nu) / (2 - nu), 1e-12));
    CHECK_THAT(hertz_overlap(p, c.force), WithinRel(delta, 1e-12));
  }
  CHECK(hertz_contact(p, -1e-9).force == 0.0);
  CHECK(hertz_overlap(p, 0.0) == 0.0);
  CHECK_THROWS_AS(hertz_pair({0.0, 0.2}, kRadius, kGlass, kRadius), std::invalid_argument);
  CHECK_THROWS_AS(hertz_pair({70e9, 0.5}, kRadius, kGlass, kRadius), std::invalid_argument);
  CHECK_THROWS_AS(hertz_pair(kGlass, 0.0, kGlass, kRadius), std::invalid_argument);
}

TEST_CASE("the mean contact force of an fcc packing is sqrt(2) P R^2", "[unit][hertz]") {
  // fcc: 12 contacts, φ = π / (3√2); per sphere V = 4√2 R³ and 6 contacts of |l| = 2R, so 3P = 6 f 2R / V.
  for (double p : {1e3, 1e6})
    CHECK_THAT(mean_contact_force(p, kRadius, 12, M_PI / (3 * std::sqrt(2.0))), WithinRel(std::sqrt(2.0) * p * kRadius * kRadius, 1e-12));
}

TEST_CASE("Walton's moduli: the contact-stiffness form equals the closed form, K and G scale as P^(1/3)", "[unit][hertz]") {
  for (const ElasticGrain& g : {kGlass, ElasticGrain{29e9, 0.15}, ElasticGrain{200e9, 0.3}})
    for (double z : {4.5, 6.0, 8.0})
      for (double p : {1e3, 1e4, 1e5, 1e6}) {
        const double phi = 0.64;
        const IsotropicModuli ours = walton_moduli(g, kRadius, z, phi, p);
        const IsotropicModuli walton = walton_closed_form(g, z, phi, p);
        CHECK_THAT(ours.bulk, WithinRel(walton.bulk, 1e-12));
        CHECK_THAT(ours.shear, WithinRel(walton.shear, 1e-12));
        const IsotropicModuli tenfold = walton_moduli(g, kRadius, z, phi, 10 * p);
        CHECK_THAT(std::log10(tenfold.bulk / ours.bulk), WithinRel(1.0 / 3.0, 1e-12));
        CHECK_THAT(std::log10(tenfold.shear / ours.shear), WithinRel(1.0 / 3.0, 1e-12));
        // G/K = (3/5)(5 − 4ν)/(2 − ν): independent of Z, φ, P.
        const double nu = g.poisson_ratio;
        CHECK_THAT(ours.shear / ours.bulk, WithinRel(0.6 * (5 - 4 * nu) / (2 - nu), 1e-12));
      }
}

TEST_CASE("affine moduli of an isotropic fabric equal the project's affine stiffness tensor", "[unit][hertz]") {
  // Two particles bonded along the six icosahedral axes, each contact twice: Z = 2 · 12 / 2 = 12.
  const double gr = 0.5 * (1 + std::sqrt(5.0));
  const Eigen::Vector3d axes[6] = {{0, 1, gr}, {0, 1, -gr}, {1, gr, 0}, {1, -gr, 0}, {gr, 0, 1}, {-gr, 0, 1}};
  Fabric fab;
  fab.radius = {kRadius, kRadius};
  fab.mass = {1e-8, 1e-8};
  fab.position = {Eigen::Vector3d(1e-3, 1e-3, 1e-3), Eigen::Vector3d(2e-3, 2e-3, 2e-3)};
  fab.lo = Eigen::Vector3d::Zero();
  fab.hi = Eigen::Vector3d(3e-3, 2e-3, 1e-3);
  fab.periodic = {{true, true, true}};
  const double k_n = 2e5, k_t = 1.3e5;
  for (int copy = 0; copy < 2; ++copy)
    for (const Eigen::Vector3d& axis : axes) {
      Contact c;
      c.i = 0, c.j = 1;
      c.normal = axis.normalized();
      c.branch = 2 * kRadius * c.normal;
      c.k_n = k_n, c.k_t = k_t;
      c.f_t = Eigen::Vector3d::Zero();
      fab.contacts.push_back(c);
    }
  const AffineStiffness c = affine_stiffness(fab, {});
  const double phi = 2 * (4.0 / 3.0) * M_PI * std::pow(kRadius, 3) / fab.box_volume();
  const IsotropicModuli m = affine_isotropic_moduli(k_n, k_t, kRadius, 12, phi);
  // K = C_iijj / 9, G = (C_ijij − C_iijj / 3) / 10 for an isotropic tensor.
  double iijj = 0, ijij = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) iijj += c.total(i, i, j, j), ijij += c.total(i, j, i, j);
  CHECK_THAT(iijj / 9, WithinRel(m.bulk, 1e-12));
  CHECK_THAT((ijij - iijj / 3) / 10, WithinRel(m.shear, 1e-12));
  const Tensor4 iso = isotropic_tensor(m.bulk - 2.0 * m.shear / 3.0, m.shear);
  CHECK((c.total - iso).norm() < 1e-12 * iso.norm());
}
