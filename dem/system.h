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

/// The work of the dissipative contact forces since t = 0, integrated by the steps that run at
/// sampling level kSampleDissipation or above (contact_sample.h; a run that keeps the energy series
/// runs every step so). The dashpots' power is integrated by the trapezoidal rule over the force passes,
/// which is how velocity Verlet applies each force (half a step on either side of its evaluation).
struct Dissipation {
  double dashpot = 0;  ///< ∫ dashpot power dt [J]
  double sliding = 0;  ///< Σ sliding loss (contact_law.h, sliding_loss) [J]
  double power = 0;    ///< dashpot power of the latest force pass (read-only passes included) [W]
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
  Dissipation dissipation;        ///< cumulative dashpot and sliding work [J]
  StepCounters counters;          ///< counters of the latest force evaluation

  bool frictional() const { return params.frictional(); }
  bool has_walls() const { return !walls.empty(); }
  /// One tangential spring per pair of the current neighbour list (a frictional history to carry).
  bool has_list_springs() const { return !pair_spring.empty() && pair_spring.size() == list.n_pairs(); }
};

}  // namespace gw::dem
