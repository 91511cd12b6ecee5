/// \file test_layer_perturbation.cpp
/// The DEM's layer shift and layer kick of a periodic column, mapped to the continuum by
/// column_from_scene (box field of one layer thickness, column_setup.h): the mapped field keeps the
/// layer's momentum / first moment exactly, and the P and S pulses it launches reach z1 at the times
/// (z1 - z_l) / c with c = sqrt(C33/rho) and sqrt(C55/rho) of an anisotropic tensor.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/scene.h"
#include "continuum/column_setup.h"
#include "tests/verification/continuum/column_fixture.h"

using namespace gw::continuum;
using namespace gw::continuum::test;

namespace {

/// A periodic column of 60 layers of height h = 1/60 m with the perturbation of layer 10 (z_l = 10.5 h),
/// probes at z_l and z1 = z_l + 15 h (the seed's Fig. 4 uses 21.2 layers; 15 leaves a longer tail window).
std::string periodic_scene(const std::string& type, const std::string& direction) {
  return "[boundary]\nz = \"periodic\"\n[packing]\nn_layers = 60\n"
         "[perturbation]\ntype = \"" + type + "\"\nlayer = 10\ndirection = \"" + direction + "\"\n"
         "amplitude = 1.0e-6\n"
         "[probes]\npositions = [0.175, 0.425]\n[time]\nduration = 1.0\n"
         "[continuum]\ndegree = 4\nscheme = \"fourth_order\"\nnodes_per_wavelength = 8\n"
         "probe_layers = false\n"  // only the two planes of probes.positions (indexed below)
         "[continuum.isotropic]\nlambda = 2.0\nmu = 1.0\nrho = 1.0\n"
         "[continuum.box]\nlo = [0.0, 0.0, 0.0]\nhi = [0.1, 0.1, 1.0]\n";
}

/// The anisotropic tensor of test_column_waves.cpp (z-Christoffel matrix diagonal: pure modes along z).
VoigtStiffness anisotropic() {
  const double c[6][6] = {{9.0, 3.1, 2.2, 0.4, 0.0, 0.7}, {3.1, 8.0, 2.6, 0.0, 0.3, 0.5},
                          {2.2, 2.6, 6.0, 0.0, 0.0, 0.9}, {0.4, 0.0, 0.0, 2.5, 0.0, 0.2},
                          {0.0, 0.3, 0.0, 0.0, 1.7, 0.1}, {0.7, 0.5, 0.9, 0.2, 0.1, 3.0}};
  return VoigtStiffness::from_row_major(&c[0][0], "test");
}

/// The series f(t_i) smoothed by a unit-mass Gaussian of width sigma (direct sum; zero outside).
std::vector<double> smoothed(const std::vector<ProbeSample>& s, const std::vector<double>& f, double sigma) {
  std::vector<double> out(f.size(), 0.0);
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = 1; j < f.size(); ++j) {
      const double dt = s[j].time - s[j - 1].time, x = (s[i].time - s[j].time) / sigma;
      out[i] += dt * f[j] * std::exp(-0.5 * x * x) / (std::sqrt(2 * M_PI) * sigma);
    }
  return out;
}

}  // namespace

TEST_CASE("layer shift / kick: box field of one layer with the layer's momentum", "[continuum][perturbation]") {
  // Layer l = 10 of mass M = rho A_xy h (rho = 1, A_xy = 0.01 m^2, h = 1/60 m) moved by A = 1e-6 (m or
  // m/s) along x; the kick less its mean A h / L (as the DEM: the column's centre of mass stays at rest).
  // The box is integrated piecewise, so the lumped projection keeps int rho u dV = M A (shift) and 0
  // (kick) to roundoff although the slab edges are not mesh nodes. A periodic column carries no
  // external force and 1^T K = 0 per component (K annihilates rigid translations), so
  // sum_i m_i u_i^n is exactly linear in n: constant M A for the shift, 0 for the kick (the Taylor
  // start adds only terms M^-1 K x, whose mass-weighted sums vanish). Bound 1e-10 of M A (M A t for the
  // kick): roundoff of ~200 steps on a sum of ~1e4 terms.
  const double mass_amp = 1.0 * 0.01 * (1.0 / 60) * 1e-6;  // M A [kg m or kg m/s]
  for (const std::string type : {"layer_shift", "layer_kick"}) {
    gw::Scene scene = gw::Scene::from_string(periodic_scene(type, "x"), "periodic.toml");
    const ColumnRun run = column_from_scene(scene, "", "relaxed");
    REQUIRE(run.problem.periodic_z);
    CHECK(run.layer_height == Approx(1.0 / 60).epsilon(1e-14));
    CHECK_FALSE(run.problem.drive);
    const bool shift = type == "layer_shift";
    const VectorField& f = shift ? run.problem.initial.displacement : run.problem.initial.velocity;
    REQUIRE(f);
    const double mean = shift ? 0.0 : 1e-6 / 60;  // A h / L
    CHECK(f({{0.05, 0.05, 10.5 / 60}})[0] == Approx(1e-6 - mean).epsilon(1e-14));
    CHECK(f({{0.05, 0.05, 9.5 / 60}})[0] == Approx(-mean).margin(1e-22));
    CHECK(f({{0.05, 0.05, 10.5 / 60}})[2] == 0.0);
    ElasticWaveSolver solver(run.problem);
    CHECK(solver.wall_names().empty());
    const auto m0 = solver.mass_moment();
    CHECK(std::abs(m0[0] - (shift ? mass_amp : 0.0)) < 1e-12 * mass_amp);
    CHECK(std::abs(m0[2]) < 1e-12 * mass_amp);
    run_to(solver, 0.1);
    const auto m1 = solver.mass_moment();
    const double scale = shift ? mass_amp : mass_amp * solver.time();  // what a kept kick's would be
    const double expected = shift ? mass_amp : 0.0;
    std::printf("[continuum] %s: (int rho u dV - expected) / M A = %.2e at t = 0, %.2e at t = %.3f s\n", type.c_str(),
                (m0[0] - expected) / mass_amp, (m1[0] - expected) / scale, solver.time());
    CHECK(std::abs(m1[0] - expected) < 1e-10 * scale);
  }
}

TEST_CASE("layer shift / kick: P and S arrivals at z1 travel at sqrt(C33/rho), sqrt(C55/rho)",
          "[continuum][perturbation]") {
  // d'Alembert: the box splits into two halves moving at +-c, each a box of amplitude A/2 (shift:
  // displacement; kick: velocity) centred at z_l -+ c t. Its time centroid at z1 is therefore
  // (z1 - z_l)/c for any consistent discretization (the zero-frequency group delay); the window closes
  // at 36 h/c, before the wave that went the other way round the period (45 h) reaches z1. The box's
  // spectrum extends to the lattice scale, where the p = 4 mesh (one element, 8 nodes per 2h) is dispersive: that
  // content trails behind and the window would cut it (measured without smoothing: 0.8-2.3e-3 error).
  // So the centroid is taken of the signal smoothed by a unit-mass Gaussian of width sigma = 2h/c:
  // convolution adds centroids (the kernel's is 0), so for a complete record nothing changes, but the
  // lattice-scale content (kh >= 1: factor exp(-(kh sigma c/h)^2/2) <= 0.14) no longer enters.
  // Within 3 sigma of the record's end the kernel is cut off, and a cut Gaussian passes the
  // lattice-scale ringing (a few % of the peak, its phase at the end set by dt: the centroid then
  // swung by up to 3e-3 for dt changes of 0.3 %); so the centroid stops at 36 h/c - 3 sigma = 30 h/c,
  // where the smoothed signal is complete, and the smoothed pulse (15.5 +- 6.5 h/c) lies inside.
  // Measured: P +3.5e-6 (shift), +2.8e-6 (kick), S -1.2e-6, -1.1e-6 (probe plane mid-element, 8 nodes
  // per 2h; 1e-6 to 1e-5 for steps 0.3 % apart). Tolerance 1e-3; a wrong tensor entry (C33 vs C55 vs
  // C44) or a source offset of one layer fails by > 5 %.
  const double rho = 1.5;
  const VoigtStiffness c = anisotropic();
  struct Case {
    std::string type, direction;
    unsigned component;
    double exact;
  };
  for (const Case& k : {Case{"layer_shift", "z", 2, std::sqrt(6.0 / rho)}, Case{"layer_shift", "x", 0, std::sqrt(1.7 / rho)},
                        Case{"layer_kick", "z", 2, std::sqrt(6.0 / rho)}, Case{"layer_kick", "x", 0, std::sqrt(1.7 / rho)}}) {
    gw::Scene scene = gw::Scene::from_string(periodic_scene(k.type, k.direction), "periodic.toml");
    ColumnRun run = column_from_scene(scene, "", "relaxed");
    run.problem.stiffness = c;
    run.problem.rho = rho;
    ElasticWaveSolver solver(run.problem);
    const double h = run.layer_height, z_l = 10.5 * h, z1 = run.problem.probe_z[1];
    const auto s = run_recorded(solver, 36.0 * h / k.exact);
    const bool shift = k.type == "layer_shift";
    std::vector<double> f;
    // Less the first sample: after a kick the column outside the layer starts at −A h / L (the kick's
    // mean is taken out), a constant the centroid must not see.
    for (const ProbeSample& x : s) f.push_back(shift ? x.displacement[1][k.component] : x.velocity[1][k.component]);
    for (std::size_t i = f.size(); i-- > 0;) f[i] -= f[0];
    const double sigma = 2.0 * h / k.exact;
    const std::vector<double> g = smoothed(s, f, sigma);
    std::vector<ProbeSample> inner;  // the samples where the smoothed signal is complete
    for (const ProbeSample& x : s)
      if (x.time <= 36.0 * h / k.exact - 3.0 * sigma) inner.push_back(x);
    const double t1 = centroid(inner, [&](const ProbeSample& x) { return g[static_cast<std::size_t>(&x - inner.data())]; });
    const double speed = (z1 - z_l) / t1;
    std::printf("[continuum] %s along %s: speed %.8f (exact %.8f, rel %.2e), %zu steps\n", k.type.c_str(),
                k.direction.c_str(), speed, k.exact, speed / k.exact - 1, s.size());
    CHECK(std::abs(speed / k.exact - 1) < 1e-3);
  }
}
