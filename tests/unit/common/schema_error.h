#pragma once
/// \file schema_error.h
/// For the tests of the schema modules' validating reads (common/*_schema.h): a read of a hostile file
/// must end in the project's one-line bad-input error naming the file and the dataset.
#include <catch2/catch.hpp>

#include <functional>
#include <string>

#include "common/errors.h"
#include "common/h5_file.h"

namespace gw::test {

/// Expects `read` of the HDF5 file `path` to throw a gw::InputError on one line that starts with
/// "<path>: key '<key>'" and contains `part` (what is wrong and what is allowed).
inline void require_schema_error(const std::string& path, const std::function<void(const h5::File&)>& read,
                                 const std::string& key, const std::string& part) {
  const h5::File f(path, h5::File::Mode::kRead);
  try {
    read(f);
    FAIL("no gw::InputError for " << key);
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find(path + ": key '" + key + "'") == 0);
    CHECK(what.find(part) != std::string::npos);
    CHECK(what.find('\n') == std::string::npos);
  }
}

}  // namespace gw::test
