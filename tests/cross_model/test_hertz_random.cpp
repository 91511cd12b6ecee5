// Cross-model: a random packing of Hertz–Mindlin glass beads prepared by dem_run against effective-medium
// theory (analysis/effective_medium.h): its affine moduli against the affine moduli of an isotropic
// fabric with its own coordination, volume fraction and mean contact stiffnesses, and against Walton's
// closed form at its pressure; and its relaxed shear modulus well below the affine one (Makse et al.
// 1999, PRL 83:5070; 2004, PRE 70:061302), measured.
//
// The packing: data/scenes/hertz_random_pressure.toml cut to 300 spheres (radii 0.09–0.11 mm) in a
// periodic box of aspect 1 : 1 : 2, prepared frictionlessly to P = 100 kPa by FIRE (≈ 5 s), then a run of a
// few steps with μ = 0.5, whose sticking contacts carry Mindlin's k_t = 8 G* a_c in the fabric.
// Moduli: the isotropic projection (λ, μ) of each tensor (analysis/tensor4.h), K = λ + 2μ/3, G = μ.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/effective_medium.h"
#include "analysis/fabric.h"
#include "analysis/relaxed_stiffness.h"
#include "analysis/stiffness_tensor.h"
#include "analysis/tensor4.h"
#include "tool_run.h"

namespace an = gw::analysis;

namespace {

struct Moduli {
  double bulk = 0, shear = 0;
};

Moduli isotropic_part(const an::Tensor4& c) {
  const an::SymmetryReport s = an::symmetry_report(c);
  return {s.lambda + 2.0 * s.mu / 3.0, s.mu};
}

}  // namespace

TEST_CASE("Hertz-Mindlin random packing: affine moduli as effective-medium theory, relaxed shear far below",
          "[cross_model][hertz]") {
  const std::string run = "hertz_random_run.h5";
  const std::string cmd = std::string(GW_DEM_RUN_EXE) + " " + GW_SOURCE_DIR + "/data/scenes/hertz_random_pressure.toml -q -o " +
                          run + " --set packing.n_particles=300 --set packing.aspect=[1.0,1.0,2.0] --set probes.n_slabs=8 "
                          "--set probes.positions=[0.0002,0.0006] --set time.duration=1e-7";
  REQUIRE(gw::test::run_tool(cmd, "hertz_random.log") == 0);
  const an::Fabric fab = an::read_fabric(run);
  // Coordination over the particles with contacts (rattlers carry no stress), volume fraction, mean radius,
  // mean stiffnesses, pressure from the static stress.
  std::vector<int> z(fab.n_particles(), 0);
  for (const an::Contact& c : fab.contacts) ++z[static_cast<std::size_t>(c.i)], ++z[static_cast<std::size_t>(c.j)];
  double n_loaded = 0, solid = 0, a_mean = 0, k_n = 0, k_t = 0, trace = 0;
  for (std::size_t p = 0; p < fab.n_particles(); ++p) {
    n_loaded += z[p] > 0;
    solid += 4.0 / 3.0 * M_PI * std::pow(fab.radius[p], 3);
    a_mean += fab.radius[p] / double(fab.n_particles());
  }
  for (const an::Contact& c : fab.contacts) {
    k_n += c.k_n / double(fab.n_contacts()), k_t += c.k_t / double(fab.n_contacts());
    trace += c.f_n * c.branch.norm();  // Σ f ⊗ l, trace
  }
  const double volume = fab.box_volume(), phi = solid / volume, coordination = 2.0 * double(fab.n_contacts()) / n_loaded;
  const double pressure = trace / (3.0 * volume);
  REQUIRE(pressure == Approx(1e5).epsilon(0.03));  // the preparation's target, to its tolerance (2 %)
  REQUIRE(k_t > 0);

  const Moduli affine = isotropic_part(an::affine_stiffness(fab, {}).total);
  const an::RelaxedStiffness relaxed = an::relaxed_stiffness(fab, {});
  const Moduli rel = isotropic_part(relaxed.relaxed);
  const an::IsotropicModuli iso = an::affine_isotropic_moduli(k_n, k_t, a_mean, coordination, phi);
  const an::IsotropicModuli walton = an::walton_moduli({70e9, 0.2}, a_mean, coordination, phi, pressure);
  INFO("Z = " << coordination << ", phi = " << phi << ", P = " << pressure << " Pa; K: affine " << affine.bulk
              << ", isotropic-fabric " << iso.bulk << ", Walton " << walton.bulk << ", relaxed " << rel.bulk
              << "; G: affine " << affine.shear << ", isotropic-fabric " << iso.shear << ", Walton " << walton.shear
              << ", relaxed " << rel.shear);
  // Walton takes every contact at the mean force f̄; the packing's mean stiffness is ⟨k_n⟩ ∝ ⟨f^{1/3}⟩ ≤ f̄^{1/3}
  // (Jensen; Γ(4/3) = 0.89 for an exponential force distribution), so its affine moduli lie below
  // Walton's by r_k = ⟨k_n⟩ / k_n(f̄), times what the fabric's own anisotropy and polydispersity change
  // (affine / isotropic-fabric). Measured: K affine/Walton 0.926, affine/isotropic fabric 0.989.
  const an::HertzPair glass_pair = an::hertz_pair({70e9, 0.2}, a_mean, {70e9, 0.2}, a_mean);
  const double f_mean = an::mean_contact_force(pressure, a_mean, coordination, phi);
  const double r_k = k_n / an::hertz_contact(glass_pair, an::hertz_overlap(glass_pair, f_mean)).k_n;
  INFO("<k_n> / k_n(mean force) = " << r_k);
  CHECK(std::abs(affine.bulk / iso.bulk - 1) < 0.03);   // fabric anisotropy 0.05-0.1, radii +-10 %
  CHECK(std::abs(affine.shear / iso.shear - 1) < 0.03);
  CHECK(affine.bulk / walton.bulk == Approx(r_k * affine.bulk / iso.bulk).epsilon(0.02));  // ℓ ≈ 2ā in both forms
  CHECK(affine.bulk / walton.bulk > 0.85);
  CHECK(affine.bulk / walton.bulk < 1.0);
  CHECK(affine.shear / walton.shear > 0.85);
  CHECK(affine.shear / walton.shear < 1.0);
  // Relaxation (non-affine displacements and rotations) takes far more of the shear modulus than of the
  // bulk modulus (Makse et al. 2004: G well below its effective-medium value, K close to it). Measured:
  // relaxed/affine K 0.956, G 0.713.
  CHECK(rel.bulk / affine.bulk > 0.9);
  CHECK(rel.shear / affine.shear < 0.8);
  CHECK(1 - rel.shear / affine.shear > 3 * (1 - rel.bulk / affine.bulk));
  std::remove(run.c_str());
  std::remove("hertz_random.log");
  WARN("K affine/Walton " << affine.bulk / walton.bulk << ", G affine/Walton " << affine.shear / walton.shear
                          << "; K affine/isotropic fabric " << affine.bulk / iso.bulk << ", G " << affine.shear / iso.shear
                          << "; relaxed/affine K " << rel.bulk / affine.bulk << ", G " << rel.shear / affine.shear);
}
