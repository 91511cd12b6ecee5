#pragma once
/// \file group_velocity.h
/// The largest group velocity dω/dk of the lattice branches that a probe of one degree of freedom sees
/// along a direction: no part of a pulse carried by those branches travels faster, so it bounds the
/// speed a time of flight may report (anything faster times a precursor, not a wave).
#include <Eigen/Core>

#include "analysis/lattice_dynamics.h"
#include "analysis/probe_pairs.h"

namespace gw::analysis {

/// Group velocities of the branches seen by one DOF.
struct GroupVelocityBound {
  double v_max = 0;   ///< largest |dω/dk| over the seen branches [m/s]
  double k_at = 0;    ///< wave number where it is reached [rad/m]
  double omega_at = 0;  ///< frequency there [rad/s]
};

/// max |dω/dk| along `direction` over the branches whose modes give DOF `dof` (0..5: u_x, u_y, u_z,
/// θ_x, θ_y, θ_z) a kinetic-energy share ≥ `min_share` (frequencies_seen_by), for k in one period
/// [0, 2π/h] of the dynamical matrix, h the smallest non-zero projection of a bond on the direction
/// (every e^{−ik·l} repeats within it). Central differences of the ascending bands on `n_k` + 1
/// points; where two seen bands cross, the sorted bands swap slopes, so the maximum is still a slope
/// of a branch. Throws std::invalid_argument for a cell without bonds along the direction.
GroupVelocityBound max_group_velocity(const LatticeCell& cell, const Eigen::Vector3d& direction, int dof,
                                      int n_k = 512, double min_share = 1e-6);

}  // namespace gw::analysis

namespace gw::analysis {

/// The lattice DOF a layer signal of probe_pairs.h reads along `axis`: the displacement or velocity
/// component it names, u_axis for σ_axis,axis, u_x / u_y for σ_xz / σ_yz, θ_c (3 + c) for ω_c.
int signal_dof(ProbeField field, int component, int axis);

/// max_group_velocity along `axis` for `dof` of the packing in `fabric`, when it is a lattice: a
/// Bravais lattice (is_bravais, the one-particle primitive_cell), or a monodisperse packing between
/// walls whose bulk is one (the particle nearest the box centre has as many contacts as ≥ 90 % of the
/// particles; only the walls' neighbours differ), whose primitive cell is read off that particle.
/// 0 when the packing is not a lattice (a random packing: its bands fold into the box's zone, 6N of
/// them, out of reach here).
double lattice_speed_bound(const Fabric& fabric, int axis, int dof);

/// The precursor bound of a packing that is not a lattice, for `dof` (0..2; 0 for a rotation): 1.02 times
/// the Christoffel speed, along `axis`, of the relaxed tensor's wave whose polarization has the largest
/// `dof` component (relaxed_stiffness.h over the box, or over the walls' volume when the fabric has wall
/// contacts; 0 when the solve fails, and for a column bounded along `axis` whose fabric lacks the wall
/// contacts that hold it, as dem_run's own fabric does).
///
/// Why the relaxed speed, and what it bounds. The affine tensor is a proven upper bound of the long-wave
/// stiffness (C_relaxed = C_affine − Ξᵀ H⁺ Ξ/V with a positive semidefinite correction; the affine
/// field is one trial field of the minimum-energy principle, Voigt's bound), so the affine Christoffel
/// speeds bound the long-wave speeds; but nothing proves that they bound a precursor (a front can run
/// ahead through the stiffest contact chains), and a precursor can be slower than them (random_column's
/// threshold estimate lies between its relaxed and affine P speeds, docs/seed_experiments.md). The
/// relaxed speed is the long-wave speed itself (the DEM's mode fits k → 0 agree with it), and a
/// disordered packing only slows and scatters the shorter waves (its pulse's peak and cross-correlation
/// speeds lie below it, the transfer function falls with frequency), so no coherent part of a pulse is
/// faster: an estimate above it times a precursor, not the wave. The 2 % margin covers the relaxed
/// tensor's own errors against the DEM's long-wave limit (the mode fits' few 1e-3, the prestress
/// stiffness it neglects, O(δ/ℓ)). It is a label, not a window: unlike a lattice's group velocity it is
/// no proven speed limit.
double disordered_speed_bound(const Fabric& fabric, int axis, int dof);

/// Sets every pair's v_max (probe_speeds.h) to lattice_speed_bound of `fabric` along `axis` for the
/// DOF its signal reads (spec.signal for layer pairs, u_axis for the walls' σ_n); 0 where not a lattice,
/// and there v_precursor to disordered_speed_bound.
void bound_pair_speeds(std::vector<ProbePair>& pairs, const Fabric& fabric, const PairSpec& spec, int axis);

}  // namespace gw::analysis
