/// \file test_lateral_uniform.cpp
/// The laterally uniform column (Lateral::kUniform, a 1-D mesh along z) against the 3-D column with one
/// periodic element across (Lateral::kResolved) on the same z mesh, degree and dt: the same probe series,
/// wall stresses, energy, wall work and mass moment. In exact arithmetic the two recursions are one (the
/// laterally constant functions are an invariant subspace of the 3-D M^-1 K and of M^-1 D, on which
/// they are the 1-D operators: elastic_wave_solver.h), so only roundoff separates them: the 3-D sums
/// run over (p + 1)^2 lateral nodes and its lateral derivatives of a constant are ~1e-16 instead of 0,
/// and a stable linear recursion carries such errors forward without amplifying them beyond the
/// number of steps (measured: 4e-15 to 2e-14 here, 6e-13 after 7672 steps on random_column). Bound
/// 1e-11 relative to each series' largest value; a real difference (a lateral weight lost, a Voigt
/// index swapped) is O(1). The anisotropic tensor couples all three polarizations along z
/// (the Christoffel matrix C_i3j3 has off-diagonal entries), so the 1-D kernel's choice of C entries is
/// checked on every one of them. Also: the scene keys that pick the lateral model, and the refusal of
/// a laterally varying initial field by the uniform column.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "common/errors.h"
#include "common/scene.h"
#include "continuum/column_setup.h"
#include "tests/verification/continuum/column_fixture.h"

using namespace gw::continuum;
using namespace gw::continuum::test;

namespace {

/// Positive definite (eigenvalues 1.57 ... 13.4), with C34, C35, C45 != 0: P, S1 and S2 along z couple.
VoigtStiffness coupled_anisotropic() {
  const double c[6][6] = {{9.0, 3.1, 2.2, 0.4, 0.0, 0.7}, {3.1, 8.0, 2.6, 0.0, 0.3, 0.5},
                          {2.2, 2.6, 6.0, 0.6, 0.4, 0.9}, {0.4, 0.0, 0.6, 2.5, 0.3, 0.2},
                          {0.0, 0.3, 0.4, 0.3, 1.7, 0.1}, {0.7, 0.5, 0.9, 0.2, 0.1, 3.0}};
  return VoigtStiffness::from_row_major(&c[0][0], "test");
}

/// max |a - b| / max |a| over one probe quantity of two equally long series.
double series_difference(const std::vector<ProbeSample>& a, const std::vector<ProbeSample>& b,
                         const std::function<std::vector<double>(const ProbeSample&)>& values) {
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::vector<double> x = values(a[i]), y = values(b[i]);
    for (std::size_t k = 0; k < x.size(); ++k) {
      scale = std::max(scale, std::abs(x[k]));
      diff = std::max(diff, std::abs(x[k] - y[k]));
    }
  }
  return scale > 0.0 ? diff / scale : diff;
}

/// Runs `p` resolved (one element across, its CFL step) and uniform (the same dt) for `n_steps`
/// steps and checks that every recorded quantity agrees.
void check_same_column(ColumnProblem p, int n_steps, const std::string& label) {
  p.n_cells[0] = p.n_cells[1] = 1;
  p.lateral = Lateral::kResolved;
  ElasticWaveSolver full(p);
  p.lateral = Lateral::kUniform;
  p.dt = full.dt();
  ElasticWaveSolver line(p);
  const unsigned nodes = (p.degree + 1) * (p.degree + 1);  // per cross-section of one element across
  CHECK(full.n_dofs() == nodes * line.n_dofs());
  CHECK(line.total_mass() == Approx(full.total_mass()).epsilon(1e-13));
  CHECK(line.wall_names() == full.wall_names());
  std::vector<ProbeSample> a(n_steps), b(n_steps);
  for (int i = 0; i < n_steps; ++i) {
    full.step(&a[i]);
    line.step(&b[i]);
  }
  const auto walls = [](const ProbeSample& s) { return s.wall_sigma_n; };
  const auto stress = [](const ProbeSample& s) {
    std::vector<double> v;
    for (const auto& x : s.stress) v.insert(v.end(), x.begin(), x.end());
    return v;
  };
  const auto flat3 = [](const std::vector<std::array<double, 3>>& s) {
    std::vector<double> v;
    for (const auto& x : s) v.insert(v.end(), x.begin(), x.end());
    return v;
  };
  const double d_stress = series_difference(a, b, stress);
  const double d_u = series_difference(a, b, [&](const ProbeSample& s) { return flat3(s.displacement); });
  const double d_v = series_difference(a, b, [&](const ProbeSample& s) { return flat3(s.velocity); });
  const double d_walls = series_difference(a, b, walls);
  const double d_energy = std::abs(line.energy() / full.energy() - 1);
  std::printf("[continuum] %s: uniform vs resolved over %d steps: stress %.1e, u %.1e, v %.1e, walls %.1e, "
              "energy %.1e; lambda_max %.6e vs %.6e\n", label.c_str(), n_steps, d_stress, d_u, d_v, d_walls,
              d_energy, line.lambda_max(), full.lambda_max());
  CHECK(d_stress < 1e-11);
  CHECK(d_u < 1e-11);
  CHECK(d_v < 1e-11);
  CHECK(d_walls < 1e-11);
  CHECK(d_energy < 1e-11);
  if (!p.periodic_z) CHECK(line.wall_work() == Approx(full.wall_work()).epsilon(1e-11));
  // int rho u dV against M max|u| of the probes (a kick's moment is 0 up to roundoff).
  double u_max = 0.0;
  for (const ProbeSample& x : a)
    for (const auto& u : x.displacement)
      for (double v : u) u_max = std::max(u_max, std::abs(v));
  const auto m_full = full.mass_moment(), m_line = line.mass_moment();
  for (int c = 0; c < 3; ++c) CHECK(std::abs(m_line[c] - m_full[c]) < 1e-11 * full.total_mass() * u_max);
}

/// A periodic column of 60 layers (h = 1/60 m) with a Hann-profiled kick of layers 10 +- 2 along `direction`.
std::string periodic_scene(const std::string& direction) {
  return "[boundary]\nz = \"periodic\"\n[packing]\nn_layers = 60\n"
         "[perturbation]\ntype = \"layer_kick\"\nlayer = 10\ndirection = \"" + direction + "\"\n"
         "amplitude = 1.0e-6\nhalf_width = 2\n"
         "[probes]\npositions = [0.175, 0.43]\n[time]\nduration = 1.0\n"
         "[continuum]\ndegree = 4\nnodes_per_wavelength = 8\n"
         "[continuum.isotropic]\nlambda = 2.0\nmu = 1.0\nrho = 1.0\n"
         "[continuum.viscosity]\nlambda = 1.0e-4\nmu = 2.0e-4\n"
         "[continuum.box]\nlo = [0.0, 0.0, 0.0]\nhi = [0.1, 0.1, 1.0]\n";
}

}  // namespace

TEST_CASE("laterally uniform column: the probe series of one element across, to roundoff", "[continuum][lateral]") {
  // Wall-driven (fixed far end), drive oblique to all three axes, p = 2 and the leapfrog scheme;
  // probes in an element and on an element face (0.5 = 8 dz: both neighbours' sides averaged).
  const GaussianPulse g;
  const double n = std::sqrt(1.0 + 0.25 + 1.0);
  ColumnProblem walls = isotropic_column(2, 16, TimeScheme::kLeapfrog, g, {{1.0 / n, 0.5 / n, 1.0 / n}});
  walls.stiffness = coupled_anisotropic();
  walls.rho = 1.5;
  walls.probe_z = {0.3, 0.5};
  check_same_column(walls, 300, "walls, p = 2, leapfrog");
  // Traction-free far end, p = 4, fourth-order scheme, the pulse reflected there within the window.
  ColumnProblem free_end = isotropic_column(4, 8, TimeScheme::kFourthOrder, g, {{0.0, 1.0, 0.0}});
  free_end.stiffness = coupled_anisotropic();
  free_end.far_end = FarEnd::kFree;
  free_end.probe_z = {0.25, 1.0};
  check_same_column(free_end, 400, "free end, p = 4, fourth order");
  // The periodic column of a DEM layer kick as column_from_scene maps it (Hann profile), with
  // Kelvin–Voigt damping; the scene's tensor replaced by the coupled one.
  gw::Scene scene = gw::Scene::from_string(periodic_scene("x"), "periodic.toml");
  ColumnRun run = column_from_scene(scene, "", "relaxed");
  REQUIRE(run.problem.lateral == Lateral::kUniform);
  run.problem.stiffness = coupled_anisotropic();
  check_same_column(run.problem, 300, "periodic kick, p = 4, fourth order, damped");
}

TEST_CASE("continuum.lateral: uniform by default, resolved on request or with n_lateral", "[continuum][lateral][input]") {
  gw::Scene plain = gw::Scene::from_string(periodic_scene("z"), "plain.toml");
  CHECK(column_from_scene(plain, "", "relaxed").problem.lateral == Lateral::kUniform);
  gw::Scene resolved = gw::Scene::from_string(periodic_scene("z"), "resolved.toml", {"continuum.lateral=\"resolved\""});
  const ColumnRun r = column_from_scene(resolved, "", "relaxed");
  CHECK(r.problem.lateral == Lateral::kResolved);
  CHECK(r.problem.n_cells[0] == 1);
  gw::Scene wide = gw::Scene::from_string(periodic_scene("z"), "wide.toml", {"continuum.n_lateral=2"});
  const ColumnRun w = column_from_scene(wide, "", "relaxed");
  CHECK(w.problem.lateral == Lateral::kResolved);
  CHECK(w.problem.n_cells[0] == 2);
  gw::Scene both = gw::Scene::from_string(periodic_scene("z"), "both.toml",
                                          {"continuum.n_lateral=2", "continuum.lateral=\"uniform\""});
  CHECK_THROWS_WITH(column_from_scene(both, "", "relaxed"), Catch::Contains("continuum.n_lateral"));
}

TEST_CASE("the uniform column refuses an initial field that varies across it", "[continuum][lateral][input]") {
  // A shift u_z = A cos(2 pi x / L_x) on one slab: not a function of z alone. The resolved column
  // takes it; the uniform one must not silently take its value on the centre line.
  ColumnProblem p;
  p.hi = {{0.1, 0.1, 1.0}};
  p.n_cells = {{1, 1, 8}};
  p.periodic_z = true;
  p.stiffness = VoigtStiffness::isotropic(2.0, 1.0);
  p.initial.displacement = [](const std::array<double, 3>& x) {
    std::array<double, 3> u{};
    if (x[2] >= 0.25 && x[2] < 0.5) u[2] = 1e-6 * std::cos(2 * M_PI * x[0] / 0.1);
    return u;
  };
  p.initial.z_breaks = {0.25, 0.5};
  CHECK_NOTHROW(ElasticWaveSolver{p});
  p.lateral = Lateral::kUniform;
  CHECK_THROWS_AS(ElasticWaveSolver{p}, gw::InputError);
  CHECK_THROWS_WITH(ElasticWaveSolver{p}, Catch::Contains("varies across the column"));
}
