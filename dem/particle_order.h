#pragma once
/// \file particle_order.h
/// The numbering of the spheres. The pair kernel is fastest when a sphere's partners are near it in
/// memory and when consecutive spheres have partners at the same index offset (translation runs,
/// pair_runs.h): a lattice numbered row by row has both, a random packing numbered as it was placed
/// has neither. strip_order() gives a random packing a numbering of that kind, renumber() applies a
/// numbering to a System with everything indexed by sphere.
#include <cstdint>
#include <vector>

#include "dem/box.h"
#include "dem/particles.h"
#include "dem/system.h"

namespace gw::dem {

/// Width of the strips of strip_order() in mean diameters: narrow enough that a strip is nearly a
/// single file of spheres, wide enough that few strips are empty at a packing's density.
constexpr double kStripWidth = 0.9;

/// A spatial numbering: the box cut into strips parallel to x of about kStripWidth mean diameters
/// square (a whole number of them across y and z), strips taken in order of their (y, z) index, z
/// slowest, and the spheres of a strip by x. Neighbours in one strip are then consecutive, and the
/// spheres of two adjacent strips pair up at a nearly constant index offset, as the rows of a
/// lattice do. Returns `order` for renumber(): sphere k becomes the former sphere order[k].
std::vector<std::uint32_t> strip_order(const Particles& p, const Box& box);

/// Renumbers the spheres of `s`: sphere k becomes the former sphere order[k] (a permutation). What is
/// indexed by sphere follows: the particle arrays, the wall springs, the pair springs (each stays with
/// its pair, negated where the pair's orientation i < j flips: ξ is odd under i ↔ j), and the
/// neighbour list and wall candidates, which are rebuilt. The forces on each sphere are those before,
/// to round-off (the sums run in another order). Records of a run (positions at t = 0, probes) refer to
/// the numbering they were taken in: renumber before a run, not during one. `new_skin` > 0 also replaces
/// the neighbour list by one with that skin (the pair springs carried over to its pairs all the same).
void renumber(System& s, const std::vector<std::uint32_t>& order, double new_skin = 0);

/// A tangential spring by the particles of its pair: i < j, ξ on i relative to j (odd under i <-> j).
struct PairSpring {
  std::uint32_t i, j;
  Vec3 xi;
  bool operator<(const PairSpring& o) const { return i != o.i ? i < o.i : j < o.j; }
};

/// Puts `springs` on the pairs of s.list as it stands (negated where a pair is listed as j, i), zero for
/// the pairs not among them; what is not a pair of the list is dropped.
void assign_springs_by_pair(System& s, std::vector<PairSpring> springs);

}  // namespace gw::dem
