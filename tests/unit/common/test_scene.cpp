// Unit tests of the scene reader: typed access, ranges, overrides, unknown-key suggestions.
#include <catch2/catch.hpp>

#include "common/errors.h"
#include "common/scene.h"

using gw::InputError;
using gw::Range;
using gw::Scene;

TEST_CASE("scene reads numbers, ints, strings and lists", "[scene]") {
  Scene s = Scene::from_string("[material]\nk_n = 100000\nmu = 0.5\nname = \"glass\"\n[sweep]\nmu = [0.0, 0.1]\n",
                               "t.toml");
  CHECK(s.require_double("material.k_n", Range::positive(), "N/m") == 1e5);
  CHECK(s.get_double("material.gamma_n", 0.04, Range::non_negative(), "kg/s") == 0.04);
  CHECK(s.get_string("material.name", "", {"glass", "steel"}) == "glass");
  CHECK(s.get_double_list("sweep.mu", {}, Range::non_negative(), "1") == std::vector<double>{0.0, 0.1});
  CHECK(s.get_double_list("material.mu", {}, Range::non_negative(), "1") == std::vector<double>{0.5});
  CHECK_NOTHROW(s.check_unknown_keys());
}

TEST_CASE("scene errors name the file, the key and the range", "[scene]") {
  Scene s = Scene::from_string("[material]\nk_n = -1.0\nkind = \"x\"\nk_tt = 3\n", "bad.toml");
  try {
    s.require_double("material.k_n", Range::positive(), "N/m");
    FAIL("no error");
  } catch (const InputError& e) {
    std::string m = e.what();
    CHECK(m.find("bad.toml") != std::string::npos);
    CHECK(m.find("material.k_n") != std::string::npos);
    CHECK(m.find("(0, inf)") != std::string::npos);
  }
  CHECK_THROWS_AS(s.get_string("material.kind", "", {"a", "b"}), InputError);
  CHECK_THROWS_AS(s.require_double("material.missing", Range::positive(), "m"), InputError);
  s.declare("material.k_t");
  try {
    s.check_unknown_keys();
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("did you mean 'material.k_t'") != std::string::npos);
  }
}

TEST_CASE("overrides replace and add keys, and syntax errors are reported with a line", "[scene]") {
  Scene s = Scene::from_string("[a]\nx = 1.0\n", "o.toml", {"a.x=2.5", "b.c.name=word", "b.n=3"});
  CHECK(s.require_double("a.x", Range{}, "") == 2.5);
  CHECK(s.get_string("b.c.name", "") == "word");
  CHECK(s.require_int("b.n", 0, 10) == 3);
  CHECK(s.text() == "[a]\nx = 1.0\n");
  CHECK_THROWS_AS(Scene::from_string("[a\nx=1", "syntax.toml"), InputError);
  CHECK_THROWS_AS(Scene::from_string("", "o.toml", {"novalue"}), InputError);
}

TEST_CASE("arrays of tables are indexed and normalized for the unknown-key check", "[scene]") {
  Scene s = Scene::from_string("[[walls]]\nkind = \"fixed\"\n[[walls]]\nkind = \"moving\"\n", "w.toml");
  REQUIRE(s.array_size("walls") == 2);
  CHECK(s.get_string("walls[1].kind", "") == "moving");
  CHECK_NOTHROW(s.check_unknown_keys());  // walls[0].kind is covered by walls[].kind
  CHECK(gw::edit_distance("kitten", "sitting") == 3);
}

TEST_CASE("check_unknown_keys(prefix) reports only keys under the prefix", "[scene]") {
  // A shared scene: [material] belongs to another tool and is never read here.
  Scene s = Scene::from_string("[material]\nk_n = 1.0\n[continuum]\ndegree = 2\ndegre = 4\n"
                               "[continuum.box]\nlo = [0.0, 0.0, 0.0]\n[continuum_extra]\nx = 1\n",
                               "p.toml");
  CHECK(s.get_int("continuum.degree", 1, 1, 4) == 2);
  s.get_double_list("continuum.box.lo", {}, Range{}, "m");
  try {
    s.check_unknown_keys("continuum");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.key() == "continuum.degre");
    CHECK(std::string(e.what()).find("did you mean 'continuum.degree'") != std::string::npos);
  }
  s.declare("continuum.degre");
  // material.k_n and continuum_extra.x (a different table that merely shares the prefix's letters) are
  // out of scope; the unscoped check still sees them.
  CHECK_NOTHROW(s.check_unknown_keys("continuum"));
  CHECK_THROWS_AS(s.check_unknown_keys(), InputError);
  CHECK_THROWS_AS(s.check_unknown_keys("material"), InputError);
  s.declare("material.k_n");
  CHECK_NOTHROW(s.check_unknown_keys("material"));
}
