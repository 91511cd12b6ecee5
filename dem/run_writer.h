#pragma once
/// \file run_writer.h
/// Writes a run's state, fabric, energy series and probes into an open HDF5 file (docs/hdf5_schema.md).
#include <string>

#include "common/h5_file.h"
#include "dem/run_driver.h"

namespace gw::dem {

/// Writes box, material, particles, fabric, energy, probes and snapshots under `group` ("" = the root; a
/// sweep writes one group per run, e.g. "sweep/000"). `t_c`, `restitution` as reported.
void write_run(h5::File& file, const System& s, const RunSettings& rs, const RunRecord& r, const RunResult& res,
               double t_c, double restitution, const std::string& group = "");

}  // namespace gw::dem
