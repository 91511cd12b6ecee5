#pragma once
/// \file system.h
/// Everything a DEM run evolves: particles, box, walls, contact parameters, contact history, the
/// neighbour list and the running counters. The engine (engine.h) advances it; diagnostics read it.
#include <cstdint>
#include <vector>

#include "dem/box.h"
#include "dem/contact_params.h"
#include "dem/neighbour_list.h"
#include "dem/pair_springs.h"
#include "dem/particles.h"
#include "dem/wall.h"

namespace gw::dem {

/// Per-step counters of the contact loop (read by the linear-response report).
struct StepCounters {
  std::size_t n_contacts = 0;        ///< particle–particle contacts with δ > 0
  std::size_t n_wall_contacts = 0;   ///< particle–wall contacts with δ > 0
  std::size_t n_sliding = 0;         ///< contacts at the Coulomb limit (pairs and walls)
  std::size_t n_tension = 0;         ///< contacts whose normal force came out attractive (dashpot)
};

/// The complete evolving state of a DEM run.
struct System {
  Particles particles;
  Box box;
  std::vector<Wall> walls;
  ContactParams params;
  double density = 0;             ///< grain material density ρ [kg/m³]
  double time = 0;                ///< [s]
  std::int64_t step = 0;
  NeighbourList list{0.0};
  PairSprings pair_spring;                       ///< ξ per neighbour-list pair (frictional scenes only)
  std::vector<std::vector<Vec3>> wall_spring;    ///< ξ per wall per particle (frictional scenes only)
  std::vector<std::vector<std::uint32_t>> wall_candidates;  ///< particles within reach of each wall
  double wall_work = 0;           ///< cumulative work done on the particles by the walls [J]
  StepCounters counters;          ///< counters of the latest force evaluation

  bool frictional() const { return params.frictional(); }
  bool has_walls() const { return !walls.empty(); }
};

}  // namespace gw::dem
