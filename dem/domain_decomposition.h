#pragma once
/// \file domain_decomposition.h
/// The spatial domain decomposition of a DEM box over ranks: a Cartesian grid of equal subdomains, the
/// owner of a position, and the ranks that need a ghost copy of a particle near a subdomain face.
///
/// Geometry only (no communication): the MPI run's exchange and migration are built on it. Conventions:
/// - The grid is chosen from the box shape (choose_rank_grid): the factorisation n = n_x n_y n_z that
///   minimises the ghost volume per rank, so a long column is cut across its length only.
/// - Ghosts live in a box-shaped halo of width h (the largest contact distance plus the neighbour-list
///   skin): a particle within h of a face (or edge, or corner) is copied to the neighbouring
///   subdomain(s) there, with the periodic shift that places it beside that neighbour. Every subdomain
///   is at least h long on each cut axis, so ghosts only ever come from adjacent subdomains.
/// - An axis that is not cut (n_a = 1) is not exchanged across: its periodic images are the rank's own,
///   found by the minimum-image convention of the local neighbour list as in a serial run.
/// - The decomposition assumes a roughly uniform packing (equal subdomains, no load balancing).
#include <array>
#include <vector>

#include "dem/box.h"

namespace gw::dem {

/// Ranks per axis.
using RankGrid = std::array<int, 3>;

/// The grid of `n_ranks` subdomains over `box` with the smallest ghost volume per rank (the subdomain
/// widened by `halo` on both sides of each cut axis, less itself; ties go to fewer cut axes), among the grids whose
/// subdomains are at least `halo` long on every cut axis; throws std::invalid_argument when none is.
RankGrid choose_rank_grid(int n_ranks, const Box& box, double halo);

/// A ghost copy of a particle: the rank that needs it and the shift added to its position there.
struct GhostTarget {
  int rank = 0;
  Vec3 shift;  ///< a multiple of the box lengths on the periodic cut axes [m]
};

/// One rank's view of the decomposition.
class Decomposition {
public:
  /// Throws std::invalid_argument for a grid whose product is not the number of ranks it implies, a
  /// rank outside it, or a subdomain shorter than `halo` on a cut axis.
  Decomposition(const Box& box, const RankGrid& grid, int rank, double halo);

  int rank() const { return rank_; }
  int n_ranks() const { return grid_[0] * grid_[1] * grid_[2]; }
  const RankGrid& grid() const { return grid_; }
  double halo() const { return halo_; }
  /// Grid coordinates of `rank`, and back (x fastest).
  std::array<int, 3> coords(int rank) const;
  int rank_at(const std::array<int, 3>& c) const { return c[0] + grid_[0] * (c[1] + grid_[1] * c[2]); }
  /// The subdomain [lo, hi) of `rank`.
  Vec3 lo(int rank) const;
  Vec3 hi(int rank) const;
  /// The rank owning position x (wrapped on periodic axes; clamped into the box on the others).
  int owner(const Vec3& x) const;
  /// The ghost copies this rank sends of a particle it owns at x (appended to `out`).
  void ghost_targets(const Vec3& x, std::vector<GhostTarget>& out) const;

private:
  Box box_;
  RankGrid grid_;
  int rank_;
  double halo_;
};

}  // namespace gw::dem
