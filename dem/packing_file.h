#pragma once
/// \file packing_file.h
/// A prepared packing saved to HDF5 and loaded back by any scene (`packing.type = "file"`); the schema
/// is in docs/hdf5_schema.md, section "packing.h5".
#include <string>

#include "dem/packing_preparation.h"
#include "dem/system.h"

namespace gw::dem {

/// How a stored packing was made, beside the scene's provenance: what packing.reuse compares
/// (random_scene.h) and the summary line of its preparation. Empty strings when not recorded.
struct PackingOrigin {
  std::string inputs;   ///< every input of the placement and preparation, as text (random_scene.h)
  std::string summary;  ///< preparation_summary() of the preparation that made it
};

/// Writes positions (as `s` holds them: a prepared packing's are wrapped into the box), radii, box,
/// walls, the packing statistics, the rattler flags and `origin` to `path`, with the provenance of
/// `scene_file` / `scene_text`. Written to a temporary file and renamed, so that a reader never sees
/// a partial file. Throws gw::IoError.
void write_packing_file(const std::string& path, const System& s, const PackingStats& stats,
                        const std::string& scene_file, const std::string& scene_text, const PackingOrigin& origin = {});

/// Replaces the particles, box and walls of `s` by those stored in `path` (spheres at rest, density
/// `density`, the positions bit for bit as stored) and drops what was indexed by the former spheres
/// (neighbour list, springs, wall candidates). Throws gw::IoError for an unreadable file and
/// gw::InputError naming `scene_file` and `key` for a file that is not a grainwave packing.
void read_packing_file(const std::string& path, double density, System& s, const std::string& scene_file,
                       const std::string& key);

/// The origin recorded in the packing file `path`. Throws gw::IoError for an unreadable file and
/// gw::InputError naming `scene_file` and `key` for a file that is not a grainwave packing.
PackingOrigin read_packing_origin(const std::string& path, const std::string& scene_file, const std::string& key);

}  // namespace gw::dem
