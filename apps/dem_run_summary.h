#pragma once
/// \file dem_run_summary.h
/// dem_run's summary of one run: the JSON written by --summary and the lines printed at the end.
#include <nlohmann/json.hpp>

#include "dem/run_driver.h"
#include "dem/stability.h"

namespace gw::apps {

/// The summary of a run of `s` with settings `rs` (its record `rec`, outcome `res`, the stability
/// figures `st` of its start, contact time `t_c` [s] and restitution `r`).
nlohmann::json dem_run_summary(const gw::dem::System& s, const gw::dem::RunSettings& rs, const gw::dem::RunRecord& rec,
                               const gw::dem::RunResult& res, const gw::dem::StabilityReport& st, double t_c, double r);

/// Prints the summary's figures and wave speeds on stdout.
void print_dem_run_summary(const nlohmann::json& j);

}  // namespace gw::apps
