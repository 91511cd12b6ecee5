// Unit tests of the /probes reader and the branch fits (analysis/probe_series.h).
//
// A continuum-like file (no angular velocities) with synthetic layer displacements is written in the
// docs/hdf5_schema.md layout and read back: shapes and values round-trip exactly (doubles), layer_signals
// picks the right component (u_z vs u_x carry different frequencies, so a wrong stride or component
// would fit the wrong one), and fit_branches recovers them to 1e-9 (noise-free data, exact fit up to
// round-off; the bound leaves room for the 1e-6 round-off tolerance of written times). Missing layer
// probes and non-uniform layers are rejected.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "analysis/probe_series.h"
#include "common/errors.h"
#include "common/h5_file.h"

using namespace gw::analysis;

namespace {

constexpr std::size_t kNt = 400, kNl = 8;
constexpr double kDt = 1e-6, kDz = 1e-3;

/// ω of mode n in u_z (P) and u_x (S) of the synthetic file [rad/s].
double omega_p(int n) { return 2e5 * std::sin(M_PI * n / (2.0 * kNl)); }
double omega_s(int n) { return 1.4e5 * std::sin(M_PI * n / (2.0 * kNl)); }

void write_probes(const std::string& path, bool uniform_layers) {
  gw::h5::File f(path, gw::h5::File::Mode::kCreate);
  std::vector<double> t(kNt), z(kNl), th(kNl, kDz), stress(kNt * kNl * 6, 0.0), u(kNt * kNl * 3, 0.0);
  for (std::size_t i = 0; i < kNt; ++i) t[i] = static_cast<double>(i) * kDt;
  for (std::size_t l = 0; l < kNl; ++l) z[l] = (static_cast<double>(l) + 0.5) * kDz * (uniform_layers || l < 4 ? 1.0 : 1.1);
  for (std::size_t i = 0; i < kNt; ++i)
    for (std::size_t l = 0; l < kNl; ++l)
      for (int n = 1; n <= 3; ++n) {
        const double k = 2 * M_PI * n / (kNl * kDz);
        u[(i * kNl + l) * 3 + 2] += 1e-9 / n * std::cos(k * z[l] - omega_p(n) * t[i]);
        u[(i * kNl + l) * 3 + 0] += 2e-9 / n * std::sin(k * z[l] + omega_s(n) * t[i]);
      }
  f.write("probes/time", t, "s");
  f.set_attr("probes", "axis", std::string("z"));
  f.write("probes/layers/z", z, "m");
  f.write("probes/layers/thickness", th, "m");
  f.write("probes/layers/stress", stress, {kNt, kNl, 6}, "Pa");
  f.write("probes/layers/displacement", u, {kNt, kNl, 3}, "m");
  f.write("probes/layers/velocity", std::vector<double>(kNt * kNl * 3, 0.0), {kNt, kNl, 3}, "m/s");
}

}  // namespace

TEST_CASE("probe series: read back and fit the P and S branches", "[probes][dispersion]") {
  const std::string path = "test_probe_series.h5";
  write_probes(path, true);
  const ProbeSeries pr = read_probe_series(path);
  REQUIRE(pr.axis == 2);
  REQUIRE(pr.n_t() == kNt);
  REQUIRE(pr.n_l() == kNl);
  CHECK(pr.angular_velocity.empty());
  const LayerSignals s = layer_signals(pr, ProbeField::kDisplacement, 2);
  CHECK(s.dt == Approx(kDt).epsilon(1e-12));
  CHECK(s.dz == Approx(kDz).epsilon(1e-12));
  CHECK(s.at(7, 3) == pr.displacement[(7 * kNl + 3) * 3 + 2]);
  const BranchFits fits = fit_branches(pr, {1, 2, 3}, 1);
  CHECK(fits.transverse == 0);
  CHECK(fits.rotational.empty());
  for (int n = 1; n <= 3; ++n) {
    const auto m = static_cast<std::size_t>(n - 1);
    INFO("mode " << n << ": P " << fits.p[m].fit.omega[0] << " vs " << omega_p(n) << ", S " << fits.s[m].fit.omega[0]
                 << " vs " << omega_s(n));
    CHECK(std::abs(fits.p[m].fit.omega[0] / omega_p(n) - 1) < 1e-9);
    CHECK(std::abs(fits.s[m].fit.omega[0] / omega_s(n) - 1) < 1e-9);
  }
  std::remove(path.c_str());
}

TEST_CASE("probe series: bad input", "[probes]") {
  const std::string path = "test_probe_series_bad.h5";
  write_probes(path, false);
  const ProbeSeries pr = read_probe_series(path);
  CHECK_THROWS_AS(layer_signals(pr, ProbeField::kDisplacement, 2), gw::InputError);
  CHECK_THROWS_AS(layer_signals(pr, ProbeField::kAngularVelocity, 0), gw::InputError);
  CHECK_THROWS_AS(layer_signals(pr, ProbeField::kStress, 6), gw::InputError);
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    f.write("probes/time", std::vector<double>{0.0, 1.0}, "s");
  }
  CHECK_THROWS_AS(read_probe_series(path), gw::InputError);
  std::remove(path.c_str());
}
