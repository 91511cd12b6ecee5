#pragma once
/// \file wall.h
/// Planar walls normal to a coordinate axis: contact partners of infinite mass with the same contact
/// law as particle pairs (design.md §3). A wall is fixed, moves on a prescribed trajectory, or is
/// stress-controlled (it has a mass and moves to hold a target normal stress).
#include <optional>
#include <string>

#include "common/pulse.h"

namespace gw::dem {

/// One planar wall. Its inward normal is +e_axis for side = -1 (a lower wall) and −e_axis for side = +1.
struct Wall {
  enum class Kind { kFixed, kMoving, kStress };
  std::string name;
  Kind kind = Kind::kFixed;
  int axis = 2;                  ///< 0, 1, 2 for x, y, z
  int side = -1;                 ///< -1: lower wall (particles above it), +1: upper wall
  double position0 = 0;          ///< initial position along the axis [m]
  double position = 0;           ///< current position [m]
  double velocity = 0;           ///< current velocity along the axis [m/s] (mid-step during a step)
  double velocity_pred = 0;      ///< predicted end-of-step velocity, seen by the dashpots [m/s]
  double area = 0;               ///< area the wall stress is computed over [m²]
  // kMoving: position = position0 + inward * g(t), inward = -side.
  std::optional<Pulse> trajectory;
  // kStress: M ẍ = F_particles + inward σ_target A − γ_w ẋ.
  double mass = 0;               ///< [kg]
  double target_stress = 0;      ///< σ_target [Pa], compression positive
  double damping = 0;            ///< γ_w [kg/s]
  double force = 0;              ///< axial force on the wall from the particles, this step [N]
  double travel_since_build = 0; ///< |Δposition| since the last neighbour build [m]
  double position_before = 0;    ///< position at the start of the current step [m]

  /// Inward normal component along the axis (+1 or −1).
  double inward() const { return -static_cast<double>(side); }
  /// Normal stress on the wall, compression positive [Pa]: the particles push the wall outwards.
  double normal_stress() const { return -inward() * force / area; }
};

}  // namespace gw::dem
