// Unit tests of the HDF5 wrapper: round trips of datasets and attributes, clear errors.
#include <catch2/catch.hpp>

#include <cstdio>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"
#include "tests/h5_unwritten.h"

TEST_CASE("HDF5 datasets and attributes round-trip", "[h5]") {
  const std::string path = "test_h5_roundtrip.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    f.write("a/b/x", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3}, "m");
    f.write("ids", std::vector<std::int64_t>{7, 8}, {2});
    f.set_attr("/", "tool", "test");
    f.set_attr("a", "dt", 4e-7);
    gw::write_provenance(f, "test", "scene.toml", "x = 1", "");
  }
  gw::h5::File f(path, gw::h5::File::Mode::kRead);
  std::vector<std::size_t> dims;
  CHECK(f.read_double("a/b/x", &dims) == std::vector<double>{1, 2, 3, 4, 5, 6});
  CHECK(dims == std::vector<std::size_t>{2, 3});
  CHECK(f.read_int("ids") == std::vector<std::int64_t>{7, 8});
  CHECK(f.get_attr_string("a/b/x", "units") == "m");
  CHECK(f.get_attr_double("a", "dt") == 4e-7);
  CHECK(f.get_attr_string("/", "input_hash_fnv1a64") == gw::fnv1a64_hex("x = 1"));
  CHECK(f.exists("a/b/x"));
  CHECK_FALSE(f.exists("a/c/x"));
  CHECK_THROWS_AS(f.read_double("nope"), gw::IoError);
  std::remove(path.c_str());
}

TEST_CASE("opening a missing file is an IoError naming it", "[h5]") {
  try {
    gw::h5::File f("/nonexistent/dir/x.h5", gw::h5::File::Mode::kRead);
    FAIL("no error");
  } catch (const gw::IoError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/dir/x.h5") != std::string::npos);
  }
}

TEST_CASE("a dataset whose shape claims more than the file stores is refused before allocating", "[h5]") {
  const std::string path = "test_h5_claimed.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    f.close();
  }
  REQUIRE(gw::test::write_unwritten_dataset(path, "huge", hsize_t(1) << 40));  // 2^40 doubles, none stored
  gw::h5::File f(path, gw::h5::File::Mode::kRead);
  try {
    f.read_double("huge");
    FAIL("no error");
  } catch (const gw::InputError& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
    CHECK(std::string(e.what()).find("huge") != std::string::npos);
  }
  std::remove(path.c_str());
}
