/// \file test_stiffness_schema.cpp
/// The validating reads of stiffness.h5 (common/stiffness_schema.h): a well-formed file reads back what
/// was written; each value of the wrong shape, not finite or out of range is a one-line gw::InputError
/// naming the file and the dataset (an attribute as group.name) and what is allowed.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/stiffness_schema.h"
#include "tests/unit/common/schema_error.h"

namespace sh = gw::stiffness_h5;

namespace {

// One file per process: CTest runs each test case in its own process, side by side (-j).
const std::string kPath = "test_stiffness_schema." + std::to_string(getpid()) + ".h5";

/// A minimal stiffness.h5: the relaxed Voigt tensor (entry k = k + 1), rho_bulk, volume, a column and
/// the scene direction; `edit` then changes it.
void write_file(const std::function<void(gw::h5::File&)>& edit = {}) {
  gw::h5::File f(kPath, gw::h5::File::Mode::kCreate);
  std::vector<double> c(36);
  for (int k = 0; k < 36; ++k) c[k] = k + 1.0;
  f.write(sh::voigt_name("relaxed"), c, {6, 6}, "Pa");
  f.set_attr(sh::kStiffness, sh::kRhoBulk, 1500.0);
  f.set_attr(sh::kStiffness, sh::kVolume, 2e-6);
  f.set_attr(sh::kColumn, sh::kLo, std::vector<double>{0.0, 0.0, 0.0});
  f.set_attr(sh::kColumn, sh::kHi, std::vector<double>{0.01, 0.01, 0.1});
  f.write(sh::kSceneDirection, std::vector<double>{0.0, 0.0, 1.0}, {3}, "1");
  if (edit) edit(f);
  f.close();
}

void require_error(const std::function<void(const gw::h5::File&)>& read, const std::string& key, const std::string& part) {
  gw::test::require_schema_error(kPath, read, key, part);
}

}  // namespace

TEST_CASE("stiffness.h5 names: the documented paths", "[common][stiffness_h5]") {
  CHECK(sh::voigt_name("relaxed") == "stiffness/relaxed/C_voigt");
  CHECK(sh::viscosity_voigt_name("affine") == "viscosity/affine/eta_voigt");
  CHECK(sh::speeds_group("affine", true) == "christoffel/scene_affine");
  CHECK(sh::speeds_group("relaxed", false) == "christoffel/relaxed");
}

TEST_CASE("stiffness.h5: a well-formed file reads back exactly", "[common][stiffness_h5]") {
  write_file();
  const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
  const std::array<double, 36> c = sh::read_voigt(f, sh::voigt_name("relaxed"));
  for (int k = 0; k < 36; ++k) CHECK(c[k] == k + 1.0);
  CHECK(sh::read_rho_bulk(f) == 1500.0);
  CHECK(sh::read_volume(f) == 2e-6);
  const auto col = sh::read_column(f);
  REQUIRE(col);
  CHECK(col->group == "column");
  CHECK(col->hi[2] == 0.1);
  CHECK(sh::read_scene_direction(f) == std::array<double, 3>{{0.0, 0.0, 1.0}});
  std::remove(kPath.c_str());
}

TEST_CASE("stiffness.h5: wrong shapes, non-finite and out-of-range values name the file and dataset", "[common][stiffness_h5]") {
  const std::string c_name = sh::voigt_name("relaxed");
  auto read_c = [&](const gw::h5::File& f) { sh::read_voigt(f, c_name); };
  write_file([&](gw::h5::File& f) { f.write(c_name, std::vector<double>(30, 1.0), {6, 5}, "Pa"); });
  require_error(read_c, c_name, "expected 6 x 6, found 6 x 5");
  write_file([&](gw::h5::File& f) {
    std::vector<double> c(36, 1.0);
    c[7] = std::nan("");
    f.write(c_name, c, {6, 6}, "Pa");
  });
  require_error(read_c, c_name, "entry 7 is not finite");
  require_error([](const gw::h5::File& f) { sh::read_voigt(f, sh::voigt_name("affine")); }, "stiffness/affine/C_voigt",
                "dataset missing");
  for (const double rho : {0.0, -1.0, HUGE_VAL, std::nan("")}) {
    write_file([&](gw::h5::File& f) { f.set_attr(sh::kStiffness, sh::kRhoBulk, rho); });
    require_error([](const gw::h5::File& f) { sh::read_rho_bulk(f); }, "stiffness.rho_bulk", "allowed: 0 < rho_bulk < inf");
  }
  write_file([](gw::h5::File& f) { f.set_attr(sh::kStiffness, sh::kVolume, -2e-6); });
  require_error([](const gw::h5::File& f) { sh::read_volume(f); }, "stiffness.volume", "allowed: 0 < volume < inf");
  write_file([](gw::h5::File& f) { f.set_attr(sh::kColumn, sh::kHi, std::vector<double>{0.01, 0.01, -0.1}); });
  require_error([](const gw::h5::File& f) { sh::read_column(f); }, "column.hi", "must exceed lo");
  write_file([](gw::h5::File& f) { f.set_attr(sh::kColumn, sh::kLo, std::vector<double>{0.0, 0.0}); });
  require_error([](const gw::h5::File& f) { sh::read_column(f); }, "column.lo", "expected 3 finite coordinates");
  write_file([](gw::h5::File& f) { f.write(sh::kSceneDirection, std::vector<double>{0.0, 0.0, 2.0}, {3}, "1"); });
  require_error([](const gw::h5::File& f) { sh::read_scene_direction(f); }, sh::kSceneDirection, "unit vector");
  std::remove(kPath.c_str());
}

TEST_CASE("stiffness.h5: the initial stress of a prestressed file", "[common][stiffness_h5]") {
  const std::vector<double> sigma{-3.0, 0.5, 0.0, 0.5, -2.0, 0.1, 0.0, 0.1, -1.0};
  write_file();  // no prestress attribute: a file from before it existed
  {
    const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
    CHECK_FALSE(sh::read_initial_stress(f));
  }
  write_file([](gw::h5::File& f) { f.set_attr(sh::kStiffness, sh::kPrestress, 0.0); });
  {
    const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
    CHECK_FALSE(sh::read_initial_stress(f));
  }
  write_file([&](gw::h5::File& f) {
    f.set_attr(sh::kStiffness, sh::kPrestress, 1.0);
    f.write(sh::kInitialStress, sigma, {3, 3}, "Pa");
  });
  {
    const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
    const auto s = sh::read_initial_stress(f);
    REQUIRE(s);
    for (std::size_t k = 0; k < 9; ++k) CHECK((*s)[k] == sigma[k]);
  }
  const auto read = [](const gw::h5::File& f) { sh::read_initial_stress(f); };
  write_file([](gw::h5::File& f) { f.set_attr(sh::kStiffness, sh::kPrestress, 2.0); });
  require_error(read, "stiffness.prestress", "expected 0 or 1");
  write_file([](gw::h5::File& f) { f.set_attr(sh::kStiffness, sh::kPrestress, 1.0); });
  require_error(read, sh::kInitialStress, "dataset missing");
  write_file([&](gw::h5::File& f) {
    f.set_attr(sh::kStiffness, sh::kPrestress, 1.0);
    f.write(sh::kInitialStress, std::vector<double>(6, 1.0), {2, 3}, "Pa");
  });
  require_error(read, sh::kInitialStress, "expected 3 x 3, found 2 x 3");
  write_file([&](gw::h5::File& f) {
    std::vector<double> bad = sigma;
    bad[1] = 0.6;
    f.set_attr(sh::kStiffness, sh::kPrestress, 1.0);
    f.write(sh::kInitialStress, bad, {3, 3}, "Pa");
  });
  require_error(read, sh::kInitialStress, "not symmetric");
  std::remove(kPath.c_str());
}
