#pragma once
/// \file packing_file.h
/// A prepared packing saved to HDF5 and loaded back by any scene (`packing.type = "file"`); the schema
/// is in docs/hdf5_schema.md, section "packing.h5".
#include <string>

#include "dem/packing_preparation.h"
#include "dem/system.h"

namespace gw::dem {

/// Writes positions, radii, box, walls and the packing statistics (and the rattler flags) to `path`
/// (truncating), with the provenance of `scene_file` / `scene_text`. Throws gw::IoError.
void write_packing_file(const std::string& path, const System& s, const PackingStats& stats,
                        const std::string& scene_file, const std::string& scene_text);

/// Replaces the particles, box and walls of `s` by those stored in `path` (spheres at rest, density
/// `density`). Throws gw::IoError for an unreadable file and gw::InputError naming `scene_file` and
/// `key` for a file that is not a grainwave packing.
void read_packing_file(const std::string& path, double density, System& s, const std::string& scene_file,
                       const std::string& key);

}  // namespace gw::dem
