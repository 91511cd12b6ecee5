// Cross-model: the prestressed relaxed tensor of a DEM-prepared random packing against the lattice
// dynamics of the same contact network (analysis/relaxed_stiffness.h, analysis/lattice_dynamics.h).
//
// The packing: data/scenes/random_periodic_p0.toml cut to 100 spheres (radii 0.9–1.1 mm, frictionless
// FIRE compression to 62 kPa in a periodic box), prepared by dem_run. Its normal forces balance on every
// particle to the FIRE tolerance, which the tensor's treatment of the skew gradient needs
// (relaxed_stiffness.h). The lattice is the whole periodic box as one cell, 6N DOFs.
// Long waves: rattlers and other loose particles have zero modes, and long_wave_speeds() would pick
// those. So the three acoustic modes are the three with the largest mass-weighted mean translation
// |Σ m_p u_p|², at kℓ = 2e-3 and 1e-3 with the Richardson extrapolation of long_wave_limit(). Their mass
// leaves out the particles without contacts, which do not move with a long wave, and the tensor's
// speeds use the same density.
// Measured: ≤ 8e-9, with and without the prestress on both sides. Eigenvalue round-off is ε‖D‖/ω² ≈ 4e-9
// at kℓ = 1e-3, and the FIRE imbalance (8e-5 of the mean force) enters multiplied by the prestress effect.
// Tolerance 1e-7, 10⁴ below the prestress effect (P −1.1e-3, S −3.1e-3), which is checked as well.
// Normal springs only (the frictionless law the packing was prepared with): the prestress is then no
// small correction near isostaticity, S drops from 26.7 to 15.4 m/s along z (−43 %). Measured ≤ 1.2e-7:
// the slow S modes raise the round-off ε‖D‖/ω² by (v_P/v_S)² ≈ 60, to ≈ 3e-7. Tolerance 1e-6.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
#include <string>

#include "analysis/christoffel.h"
#include "analysis/fabric.h"
#include "analysis/lattice_dynamics.h"
#include "analysis/relaxed_stiffness.h"
#include "analysis/stiffness_tensor.h"
#include "tool_run.h"

namespace an = gw::analysis;

namespace {

/// ω/k of the three modes at `k` along `dir` that carry the most mean translation, fastest first.
std::array<double, 3> acoustic_slopes(const an::LatticeCell& cell, const Eigen::Vector3d& dir, double k) {
  std::vector<std::pair<double, double>> by_translation;
  for (const an::BlochMode& m : an::bloch_modes(cell, k * dir, dir)) {
    Eigen::Vector3cd mean = Eigen::Vector3cd::Zero();
    for (std::size_t p = 0; p < cell.n_particles(); ++p) mean += cell.mass[p] * m.amplitude.segment<3>(6 * static_cast<Eigen::Index>(p));
    by_translation.emplace_back(mean.squaredNorm(), m.omega / k);
  }
  std::sort(by_translation.begin(), by_translation.end(), std::greater<>());
  std::array<double, 3> v{by_translation[0].second, by_translation[1].second, by_translation[2].second};
  std::sort(v.begin(), v.end(), std::greater<>());
  return v;
}

/// Richardson-extrapolated acoustic slopes (file comment).
std::array<double, 3> acoustic_speeds(const an::LatticeCell& cell, const Eigen::Vector3d& dir, double ell) {
  const std::array<double, 3> v1 = acoustic_slopes(cell, dir, 2e-3 / ell), v2 = acoustic_slopes(cell, dir, 1e-3 / ell);
  std::array<double, 3> v{};
  for (std::size_t b = 0; b < 3; ++b) v[b] = (4 * v2[b] - v1[b]) / 3;
  return v;
}

/// The relaxed wave-tensor speeds (density `rho`) against the lattice's acoustic speeds along z and
/// (1, 2, 3), with and without the prestress on both sides; the prestress must soften every z wave.
void check_against_lattice(const an::Fabric& fab, double rho, bool normal_only, double tol) {
  std::array<std::array<double, 3>, 2> lattice_z{};
  for (bool prestress : {false, true}) {
    an::LatticeOptions lopt;
    lopt.prestress = prestress;
    lopt.normal_only = normal_only;
    const an::LatticeCell cell = an::lattice_cell(fab, lopt);
    an::RelaxOptions ropt;
    ropt.prestress = prestress;
    ropt.normal_only = normal_only;
    const an::RelaxedStiffness r = an::relaxed_stiffness(fab, {}, ropt);
    for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 2, 3).normalized()}) {
      const std::array<double, 3> v = acoustic_speeds(cell, dir, 2e-3);
      if (dir.z() == 1) lattice_z[prestress ? 1 : 0] = v;
      const an::ChristoffelWaves w = an::christoffel(an::wave_tensor(r.relaxed, r.initial_stress), rho, dir);
      for (std::size_t b = 0; b < 3; ++b) {
        INFO("normal only " << normal_only << ", prestress " << prestress << ", direction " << dir.transpose()
                            << ", wave " << b << ": lattice " << v[b] << " m/s, tensor " << w.waves[b].speed << " m/s");
        CHECK(std::abs(w.waves[b].speed / v[b] - 1) < tol);
      }
    }
  }
  for (std::size_t b = 0; b < 3; ++b) CHECK(lattice_z[0][b] / lattice_z[1][b] - 1 > 1e-4);  // the prestress softens
}

}  // namespace

TEST_CASE("DEM-prepared random packing: prestressed relaxed speeds equal the prestressed lattice's", "[cross_model][prestress]") {
  const std::string run = "prestress_random_run.h5", saved = "prestress_random_packing.h5";
  const std::string cmd = std::string(GW_DEM_RUN_EXE) + " " + GW_SOURCE_DIR + "/data/scenes/random_periodic_p0.toml -q -o " +
                          run + " --set packing.n_particles=100 --set 'packing.save=\"" + saved + "\"'";
  REQUIRE(gw::test::run_tool(cmd, "prestress_random.log") == 0);
  const an::Fabric fab = an::read_fabric(run);
  std::vector<int> n_contacts(fab.n_particles(), 0);
  for (const an::Contact& c : fab.contacts) ++n_contacts[static_cast<std::size_t>(c.i)], ++n_contacts[static_cast<std::size_t>(c.j)];
  double moving_mass = 0;
  for (std::size_t p = 0; p < fab.n_particles(); ++p)
    if (n_contacts[p] > 0) moving_mass += fab.mass[p];
  const double rho = moving_mass / fab.box_volume();
  check_against_lattice(fab, rho, false, 1e-7);
  check_against_lattice(fab, rho, true, 1e-6);
  std::remove(run.c_str());
  std::remove(saved.c_str());
  std::remove("prestress_random.log");
}
