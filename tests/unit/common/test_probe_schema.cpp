/// \file test_probe_schema.cpp
/// The probe series `/probes` (common/probe_schema.h): what the writers write reads back exactly (the
/// DEM's layout with walls, slabs and angular velocities under a sweep group; the continuum's with planes
/// and no walls), and each hostile file written here — a wrong shape, a NaN, a negative thickness, a
/// wall count that disagrees with the names, a bad axis, times that go backwards — is a one-line
/// gw::InputError naming the file and the dataset (an attribute as dataset.name) and what is allowed.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/probe_schema.h"
#include "tests/unit/common/schema_error.h"

namespace ph = gw::probe_h5;

namespace {

// One file per process: CTest runs each test case in its own process, side by side (-j).
const std::string kPath = "test_probe_schema." + std::to_string(getpid()) + ".h5";
constexpr std::size_t kNt = 4, kNl = 3, kNw = 2;

/// Entry k of a series = offset + k / 8 (exact in binary), so a wrong stride or swap shows.
std::vector<double> ramp(std::size_t n, double offset) {
  std::vector<double> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = offset + static_cast<double>(k) / 8.0;
  return v;
}

/// A DEM-like probe group under `parent`: two walls (P0 = 1e4 Pa), three slabs, angular velocities;
/// `edit` then changes the file.
void write_file(const std::string& parent = "", const std::function<void(gw::h5::File&)>& edit = {}) {
  gw::h5::File f(kPath, gw::h5::File::Mode::kCreate);
  const std::string g = ph::group_path(parent);
  ph::write_time(f, g, ramp(kNt, 0.0), 1, 0.004);
  ph::write_walls(f, g, kNt, {"bottom", "top"}, ramp(kNt * kNw, 1.0), ramp(kNt * kNw, 2.0), 1e4, true);
  const std::vector<double> spin = ramp(kNt * kNl * 3, 6.0);
  ph::write_layers(f, g, kNt, {0.001, 0.003, 0.005}, {0.002, 0.002, 0.002}, ramp(kNt * kNl * 6, 3.0),
                   ramp(kNt * kNl * 3, 4.0), ramp(kNt * kNl * 3, 5.0), &spin);
  if (edit) edit(f);
  f.close();
}

/// The probe dataset `name` at the root.
std::string at_root(const char* name) { return ph::path(ph::kProbes, name); }

/// Expects ph::read of the file to fail naming `key`, with `part` in the message.
void require_error(const std::string& key, const std::string& part) {
  gw::test::require_schema_error(kPath, [](const gw::h5::File& f) { ph::read(f); }, key, part);
}

}  // namespace

TEST_CASE("probe series: the documented names", "[common][probe_h5]") {
  CHECK(ph::group_path("") == "probes");
  CHECK(ph::group_path("sweep/000") == "sweep/000/probes");
  CHECK(at_root(ph::kSigmaN) == "probes/walls/sigma_n");
  CHECK(at_root(ph::kStress) == "probes/layers/stress");
}

TEST_CASE("probe series: what the writers write reads back exactly", "[common][probe_h5]") {
  write_file("sweep/000");
  {
    const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
    const ph::Series s = ph::read(f, "sweep/000");
    CHECK(s.axis == 1);
    CHECK(s.source == 0.004);
    CHECK(s.time == ramp(kNt, 0.0));
    REQUIRE(s.has_walls);
    CHECK(s.walls.names == std::vector<std::string>{"bottom", "top"});
    CHECK(s.walls.sigma_n == ramp(kNt * kNw, 1.0));
    CHECK(s.walls.position == ramp(kNt * kNw, 2.0));
    CHECK(s.walls.p0 == 1e4);
    CHECK(f.exists("sweep/000/probes/walls/sigma_n_over_P0"));
    REQUIRE(s.has_layers);
    CHECK(s.layers.z == std::vector<double>{0.001, 0.003, 0.005});
    CHECK(s.layers.stress == ramp(kNt * kNl * 6, 3.0));
    CHECK(s.layers.displacement == ramp(kNt * kNl * 3, 4.0));
    CHECK(s.layers.velocity == ramp(kNt * kNl * 3, 5.0));
    CHECK(s.layers.angular_velocity == ramp(kNt * kNl * 3, 6.0));
    CHECK_THROWS_AS(ph::read(f), gw::InputError);  // nothing at the root
  }
  {  // the continuum's layout: planes (thickness 0), no walls, no angular velocity, no source
    gw::h5::File f(kPath, gw::h5::File::Mode::kCreate);
    ph::write_time(f, "probes", ramp(kNt, 0.0), 2, std::nan(""));
    ph::write_layers(f, "probes", kNt, {0.5}, {0.0}, ramp(kNt * 6, 0.0), ramp(kNt * 3, 0.0), ramp(kNt * 3, 0.0), nullptr);
    f.close();
  }
  const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
  const ph::Series s = ph::read(f);
  CHECK(s.axis == 2);
  CHECK(std::isnan(s.source));
  CHECK_FALSE(s.has_walls);
  CHECK(s.layers.thickness == std::vector<double>{0.0});
  CHECK(s.layers.angular_velocity.empty());
  std::remove(kPath.c_str());
}

TEST_CASE("probe series: hostile files name the file and the dataset", "[common][probe_h5]") {
  const double nan = std::nan("");
  write_file("", [](gw::h5::File& f) { f.write(at_root(ph::kStress), std::vector<double>(kNt * kNl * 5, 0.0), {kNt, kNl, 5}, "Pa"); });
  require_error(at_root(ph::kStress), "expected 4 x 3 x 6, found 4 x 3 x 5");
  write_file("", [](gw::h5::File& f) { f.write(at_root(ph::kDisplacement), std::vector<double>(3 * kNl * 3, 0.0), {3, kNl, 3}, "m"); });
  require_error(at_root(ph::kDisplacement), "expected 4 x 3 x 3, found 3 x 3 x 3");  // one sample short of /probes/time
  write_file("", [&](gw::h5::File& f) {
    std::vector<double> v = ramp(kNt * kNl * 3, 0.0);
    v[5] = nan;
    f.write(at_root(ph::kVelocity), v, {kNt, kNl, 3}, "m/s");
  });
  require_error(at_root(ph::kVelocity), "entry 5 is not finite");
  write_file("", [](gw::h5::File& f) { f.write(at_root(ph::kThickness), std::vector<double>{0.002, -0.002, 0.002}, "m"); });
  require_error(at_root(ph::kThickness), "allowed: > 0 for a slab, 0 for a plane");
  write_file("", [](gw::h5::File& f) { f.write(at_root(ph::kThickness), std::vector<double>{0.002, 0.002}, "m"); });
  require_error(at_root(ph::kThickness), "expected 3, found 2");  // one per layer of /probes/layers/z
  write_file("", [](gw::h5::File& f) { f.write(at_root(ph::kTime), std::vector<double>{0.0, 0.25, 0.25, 0.5}, "s"); });
  require_error(at_root(ph::kTime), "allowed: increasing times");
  write_file("", [](gw::h5::File& f) { f.set_attr(at_root(ph::kSigmaN), ph::kNames, std::string("bottom,top,side")); });
  require_error(at_root(ph::kSigmaN) + ".names", "3 names for 2 walls");
  write_file("", [](gw::h5::File& f) { f.write(at_root(ph::kWallPosition), std::vector<double>(kNt * 3, 0.0), {kNt, 3}, "m"); });
  require_error(at_root(ph::kWallPosition), "expected 4 x 2, found 4 x 3");
  write_file("", [&](gw::h5::File& f) { f.set_attr(at_root(ph::kSigmaN), ph::kP0, -1.0); });
  require_error(at_root(ph::kSigmaN) + ".P0", "allowed: 0 <= P0 < inf");
  write_file("", [](gw::h5::File& f) { f.set_attr(ph::kProbes, ph::kAxis, std::string("w")); });
  require_error("probes.axis", "'w' (allowed: x, y or z)");
  write_file("", [&](gw::h5::File& f) { f.set_attr(ph::kProbes, ph::kSource, nan); });
  require_error("probes.source", "not finite");
  {
    gw::h5::File f(kPath, gw::h5::File::Mode::kCreate);
    f.write("probes/other", std::vector<double>{1.0}, "1");
    f.close();
  }
  require_error("probes", "no layer or wall probes");
  std::remove(kPath.c_str());
}

TEST_CASE("probe series: the layer geometry and the axis alone", "[common][probe_h5]") {
  write_file();
  {
    const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
    CHECK(ph::read_layer_geometry(f).thickness == std::vector<double>{0.002, 0.002, 0.002});
    CHECK(ph::read_axis_or(f, 2) == 1);
  }
  {
    gw::h5::File f(kPath, gw::h5::File::Mode::kCreate);
    f.write("particles/radius", std::vector<double>{1.0}, "m");
    f.close();
  }
  const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
  CHECK(ph::read_axis_or(f, 2) == 2);
  CHECK_THROWS_WITH(ph::read_layer_geometry(f), Catch::Contains(kPath + ": key 'probes/layers'"));
  std::remove(kPath.c_str());
}
