#pragma once
/// \file run_speeds.h
/// The wave speeds that dem_run reports for a wave scene: between the two walls (wall agitation) or
/// between the layers nearest the scene's probe positions (periodic column), on the signal that the
/// perturbation excites (σ_zz for P, σ_xz / σ_yz for S, the angular velocity for a spin).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/probe_speeds.h"
#include "dem/run_driver.h"

/// The probe pairs of a finished run (empty when the scene is not a wave scene).
std::vector<gw::analysis::ProbePair> wave_probe_pairs(const gw::dem::System& s, const gw::dem::RunSettings& rs,
                                                      const gw::dem::RunRecord& r);

/// Runs every estimator on every pair; JSON array of {signal, method, position0, position1, time0, time1,
/// delay, speed, speed_uncertainty} (or {signal, method, error}).
nlohmann::json wave_speeds_json(const std::vector<gw::analysis::ProbePair>& pairs);
