// Unit tests of the fabric reader (analysis/fabric.h): a round trip through run.h5 (docs/hdf5_schema.md)
// and clear errors for bad input. Round trips are exact (doubles stored as doubles).
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

#include "analysis/christoffel.h"
#include "analysis/fabric.h"
#include "analysis/stiffness_file.h"
#include "analysis/stiffness_tensor.h"
#include "common/errors.h"
#include "common/h5_file.h"

using namespace gw::analysis;

namespace {
/// Expects `f` to throw gw::InputError whose message contains `part`.
template <class F>
void require_input_error(F&& f, const std::string& part) {
  try {
    f();
    FAIL("no gw::InputError thrown");
  } catch (const gw::InputError& e) {
    INFO(e.what());
    CHECK(std::string(e.what()).find(part) != std::string::npos);
  }
}
}  // namespace

TEST_CASE("fabric round-trips through run.h5", "[stiffness][fabric]") {
  LatticeSpec spec;
  spec.k_t = 2e4;
  Fabric fab = regular_layers_fabric(spec);
  fab.contacts[3].sliding = true;
  fab.contacts[5].f_t = Eigen::Vector3d(1e-3, -2e-3, 0.5e-3);
  const std::string path = "test_stiffness_fabric_roundtrip.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    write_fabric(f, fab);
  }
  const Fabric back = read_fabric(path);
  std::remove(path.c_str());
  REQUIRE(back.n_particles() == fab.n_particles());
  REQUIRE(back.n_contacts() == fab.n_contacts());
  CHECK(back.hi == fab.hi);
  CHECK(back.periodic == fab.periodic);
  CHECK(back.position[7] == fab.position[7]);
  CHECK(back.mass == fab.mass);
  CHECK(back.contacts[3].sliding);
  CHECK_FALSE(back.contacts[4].sliding);
  CHECK(back.contacts[5].f_t == fab.contacts[5].f_t);
  CHECK(back.contacts[9].branch == fab.contacts[9].branch);
  CHECK(back.contacts[9].j == fab.contacts[9].j);
  CHECK(back.contacts[9].k_t == fab.contacts[9].k_t);
}

TEST_CASE("read_fabric: clear errors", "[stiffness][fabric]") {
  const std::string path = "test_stiffness_fabric_bad.h5";
  Fabric fab = simple_cubic_fabric({});
  SECTION("a run file without /fabric") {
    {
      gw::h5::File f(path, gw::h5::File::Mode::kCreate);
      f.write("particles/radius", fab.radius, "m");
    }
    require_input_error([&] { read_fabric(path); }, "/fabric");
  }
  SECTION("a packing with no contacts") {
    fab.contacts.clear();
    {
      gw::h5::File f(path, gw::h5::File::Mode::kCreate);
      write_fabric(f, fab);
    }
    require_input_error([&] { read_fabric(path); }, "no contacts");
  }
  SECTION("a missing fabric dataset") {
    {
      gw::h5::File f(path, gw::h5::File::Mode::kCreate);
      write_fabric(f, fab);
      f.write("fabric/k_t", std::vector<double>{1.0}, "N/m");  // wrong length
    }
    require_input_error([&] { read_fabric(path); }, "fabric/k_t");
  }
  SECTION("a normal that is not along the branch") {
    fab.contacts[2].normal = Eigen::Vector3d(0.6, 0.8, 0.0);
    {
      gw::h5::File f(path, gw::h5::File::Mode::kCreate);
      write_fabric(f, fab);
    }
    require_input_error([&] { read_fabric(path); }, "contact 2");
  }
  std::remove(path.c_str());
  SECTION("a file that does not exist is an I/O error") {
    CHECK_THROWS_AS(read_fabric("/nonexistent/run.h5"), gw::IoError);
  }
}

TEST_CASE("empty averaging volumes are input errors", "[stiffness][fabric]") {
  const Fabric fab = regular_layers_fabric({});
  AveragingVolume v;
  v.slab = true;
  v.z_lo = fab.hi[2] + 1.0;
  v.z_hi = fab.hi[2] + 2.0;
  require_input_error([&] { affine_stiffness(fab, v); }, "empty slab");
  v.z_lo = 0.0;
  v.z_hi = 0.0;
  require_input_error([&] { affine_stiffness(fab, v); }, "empty slab");
  require_input_error([&] { slab_from_layers({1.0, 2.0}, {1.0, 1.0}, 1, 2); }, "layers 1..2");
  Fabric none = fab;
  none.contacts.clear();
  require_input_error([&] { affine_stiffness(none, {}); }, "no contacts");
}

TEST_CASE("stiffness.h5 holds the tensors, density and speeds", "[stiffness][fabric]") {
  // Written values are read back exactly; the Voigt matrix and the scene speeds are those of the
  // in-memory result (the file is what continuum_wave reads, so its layout is part of the contract).
  LatticeSpec spec;
  spec.k_t = 0.2 * spec.k_n;
  const StiffnessResult r = compute_stiffness(regular_layers_fabric(spec), {}, false);
  const std::string path = "test_stiffness_file.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    write_stiffness(f, r);
  }
  gw::h5::File f(path, gw::h5::File::Mode::kRead);
  std::vector<std::size_t> dims;
  const std::vector<double> c = f.read_double("stiffness/relaxed/C", &dims);
  CHECK(dims == std::vector<std::size_t>{3, 3, 3, 3});
  CHECK(c[((2 * 3 + 2) * 3 + 2) * 3 + 2] == r.relaxed.relaxed(2, 2, 2, 2));
  const std::vector<double> v = f.read_double("stiffness/affine/C_voigt", &dims);
  CHECK(dims == std::vector<std::size_t>{6, 6});
  CHECK(v[4 * 6 + 4] == r.affine.total(0, 2, 0, 2));
  CHECK(f.get_attr_double("stiffness", "rho_bulk") == r.affine.rho_bulk);
  CHECK(f.get_attr_string("stiffness/affine/C_voigt", "units") == "Pa");
  const std::vector<double> s = f.read_double("christoffel/scene_affine/speed", &dims);
  CHECK(dims == std::vector<std::size_t>{1, 3});
  CHECK(s[0] == christoffel(r.affine.total, r.affine.rho_bulk, Eigen::Vector3d::UnitZ()).waves[0].speed);
  std::remove(path.c_str());
}
