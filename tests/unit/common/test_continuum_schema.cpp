/// \file test_continuum_schema.cpp
/// continuum.h5's model `/continuum` and `/box` (common/continuum_schema.h): what the writer writes reads
/// back exactly, a file without /continuum/C_voigt has no model, and each hostile value written here — a
/// degree of 2.5 or 9, a cell count of 0 or two entries, a density of -1 or NaN, a time step of 0, a C of
/// the wrong shape, a box with hi <= lo — is a one-line gw::InputError naming the file and the dataset.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/continuum_schema.h"
#include "common/h5_file.h"
#include "tests/unit/common/schema_error.h"

namespace ch = gw::continuum_h5;

namespace {

const std::string kPath = "test_continuum_schema." + std::to_string(getpid()) + ".h5";

ch::Model model() {
  ch::Model m;
  m.box = {{{0.0, 0.0, -1e-3}}, {{2e-3, 2e-3, 0.1}}, {{true, true, false}}};
  m.degree = 4;
  m.scheme = "fourth_order";
  m.material = "relaxed", m.viscosity = "none", m.column = "scene";
  m.n_cells = {1, 1, 60};
  m.dt = 2.5e-8, m.rho = 1350.5;
  for (int k = 0; k < 36; ++k) m.c.push_back(k % 7 == 0 ? 1e8 + k : 1e6 * k);
  return m;
}

/// Writes the model, then lets `spoil` change the file.
void write(const ch::Model& m, const std::function<void(gw::h5::File&)>& spoil = {}) {
  gw::h5::File f(kPath, gw::h5::File::Mode::kCreate);
  ch::write_model(f, m);
  if (spoil) spoil(f);
  f.close();
}

void require_error(const std::string& key, const std::string& part) {
  gw::test::require_schema_error(kPath, [](const gw::h5::File& f) { ch::read_model(f); }, key, part);
}

}  // namespace

TEST_CASE("continuum.h5's model reads back what was written", "[unit][schema]") {
  ch::Model m = model();
  m.eta = std::vector<double>(36, 0.5);
  write(m);
  const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
  const std::optional<ch::Model> r = ch::read_model(f);
  REQUIRE(r);
  CHECK(r->c == m.c);
  CHECK(r->eta == m.eta);
  CHECK(r->rho == m.rho);
  CHECK(r->dt == m.dt);
  CHECK(r->degree == 4);
  CHECK(r->n_cells == m.n_cells);
  CHECK(r->box.lo == m.box.lo);
  CHECK(r->box.hi == m.box.hi);
  CHECK(r->box.periodic == m.box.periodic);
  CHECK(r->scheme == "fourth_order");
  CHECK(r->material == "relaxed");
  std::remove(kPath.c_str());
}

TEST_CASE("a file without /continuum/C_voigt has no continuum model", "[unit][schema]") {
  {
    gw::h5::File f(kPath, gw::h5::File::Mode::kCreate);
    f.set_attr(ch::kGroup, ch::kRho, 1000.0);
    f.close();
  }
  const gw::h5::File f(kPath, gw::h5::File::Mode::kRead);
  CHECK_FALSE(ch::read_model(f));
  std::remove(kPath.c_str());
}

TEST_CASE("hostile continuum models are one-line errors naming the file and the dataset", "[unit][schema]") {
  const auto set = [](const char* name, double v) { return [=](gw::h5::File& f) { f.set_attr(ch::kGroup, name, v); }; };
  write(model(), set(ch::kDegree, 2.5));
  require_error("continuum.degree", "integer in 1..4");
  write(model(), set(ch::kDegree, 9));
  require_error("continuum.degree", "integer in 1..4");
  write(model(), set(ch::kRho, -1));
  require_error("continuum.rho", "> 0 kg/m^3");
  write(model(), set(ch::kRho, std::nan("")));
  require_error("continuum.rho", "finite");
  write(model(), set(ch::kDt, 0));
  require_error("continuum.dt", "> 0 s");
  write(model(), [](gw::h5::File& f) { f.set_attr(ch::kGroup, ch::kNCells, std::vector<double>{1, 0, 60}); });
  require_error("continuum.n_cells", "3 integers in 1..1e9");
  write(model(), [](gw::h5::File& f) { f.set_attr(ch::kGroup, ch::kNCells, std::vector<double>{1, 60}); });
  require_error("continuum.n_cells", "3 integers in 1..1e9");
  write(model(), [](gw::h5::File& f) { f.write("continuum/eta_voigt", std::vector<double>(30, 1.0), {5, 6}, "Pa s"); });
  require_error(ch::kEta, "6 x 6");
  write(model(), [](gw::h5::File& f) { f.set_attr("box", "hi", std::vector<double>{2e-3, 2e-3, -1e-3}); });
  require_error("box.hi", "must exceed lo");
  std::remove(kPath.c_str());
}
