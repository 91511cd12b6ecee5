#pragma once
/// \file provenance.h
/// Provenance attributes written on the root of every grainwave HDF5 file (design.md §1).
#include <cstdint>
#include <string>

namespace gw {
namespace h5 { class File; }

/// FNV-1a 64-bit hash of a byte string, as 16 hex digits (identifies an input file's content).
std::string fnv1a64_hex(const std::string& bytes);

/// `git describe` of the source tree at configure time.
const char* git_describe();
/// The project version.
const char* version_string();

/// Writes tool, version, git describe, scene text, overrides and the input hash on "/".
void write_provenance(h5::File& file, const std::string& tool, const std::string& scene_file,
                      const std::string& scene_text, const std::string& overrides);

}  // namespace gw
