#include "analysis/group_velocity.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "analysis/christoffel.h"
#include "analysis/relaxed_stiffness.h"

namespace gw::analysis {

GroupVelocityBound max_group_velocity(const LatticeCell& cell, const Eigen::Vector3d& direction, int dof, int n_k,
                                      double min_share) {
  const Eigen::Vector3d dir = direction.normalized();
  double h = HUGE_VAL;
  for (const LatticeBond& b : cell.bonds) {
    const double p = std::abs(b.branch.dot(dir));
    if (p > 1e-9 * b.branch.norm()) h = std::min(h, p);
  }
  if (!std::isfinite(h)) throw std::invalid_argument("max_group_velocity: no bond has a component along the direction");
  const double k_period = 2.0 * M_PI / h, dk = k_period / n_k;
  // ω of every band and whether the DOF sees it, at k_q = q dk.
  std::vector<std::vector<double>> omega(static_cast<std::size_t>(n_k) + 1);
  std::vector<std::vector<bool>> seen(omega.size());
  for (int q = 0; q <= n_k; ++q) {
    for (const BlochMode& m : bloch_modes(cell, (q * dk) * dir, dir)) {
      omega[q].push_back(m.omega);
      seen[q].push_back(m.dof_share[static_cast<std::size_t>(dof)] >= min_share);
    }
  }
  GroupVelocityBound out;
  for (int q = 1; q < n_k; ++q)
    for (std::size_t b = 0; b < omega[q].size(); ++b) {
      if (!seen[q][b]) continue;
      const double v = std::abs(omega[q + 1][b] - omega[q - 1][b]) / (2.0 * dk);  // central difference
      if (v > out.v_max) out = {v, q * dk, omega[q][b]};
    }
  return out;
}

}  // namespace gw::analysis

namespace gw::analysis {

int signal_dof(ProbeField field, int component, int axis) {
  switch (field) {
    case ProbeField::kAngularVelocity: return 3 + component;
    case ProbeField::kStress: return component < 3 ? axis : (component == 4 ? 0 : 1);  // Voigt xx yy zz yz xz
    default: return component;
  }
}

namespace {
double lattice_bound(const Fabric& fabric, int axis, int dof);
}  // namespace

double lattice_speed_bound(const Fabric& fabric, int axis, int dof) {
  // A degenerate cell (e.g. the fabric a run left after its contacts slid apart: no bond along the axis)
  // has no lattice bound: 0, the estimates unlabelled, rather than an error that ends the tool outside
  // its exit-code contract after the run.
  try {
    return lattice_bound(fabric, axis, dof);
  } catch (const std::invalid_argument&) {
    return 0.0;
  }
}

namespace {
/// lattice_speed_bound() without the guard.
double lattice_bound(const Fabric& fabric, int axis, int dof) {
  if (fabric.n_particles() == 0 || fabric.contacts.empty()) return 0.0;
  Eigen::Vector3d dir = Eigen::Vector3d::Zero();
  dir[axis] = 1.0;
  if (is_bravais(fabric)) return max_group_velocity(primitive_cell(fabric, 0), dir, dof).v_max;
  // A lattice between walls: monodisperse, and the central particle's contact count shared by ≥ 90 %.
  const auto [a_min, a_max] = std::minmax_element(fabric.radius.begin(), fabric.radius.end());
  if (*a_max - *a_min > 1e-9 * *a_max) return 0.0;
  std::vector<std::size_t> z(fabric.n_particles(), 0);
  for (const Contact& c : fabric.contacts) ++z[static_cast<std::size_t>(c.i)], ++z[static_cast<std::size_t>(c.j)];
  const Eigen::Vector3d centre = 0.5 * (fabric.lo + fabric.hi);
  std::size_t p = 0;
  for (std::size_t i = 1; i < fabric.n_particles(); ++i)
    if ((fabric.position[i] - centre).norm() < (fabric.position[p] - centre).norm()) p = i;
  const auto n_same = static_cast<double>(std::count(z.begin(), z.end(), z[p]));
  if (n_same < 0.9 * static_cast<double>(z.size())) return 0.0;
  Fabric bulk = fabric;  // the bulk lattice: the cell is read off particle p's own contacts
  bulk.periodic = {true, true, true};
  bulk.wall_contacts.clear();
  return max_group_velocity(primitive_cell(bulk, p), dir, dof).v_max;
}
}  // namespace

double disordered_speed_bound(const Fabric& fabric, int axis, int dof) {
  if (dof > 2 || fabric.contacts.empty()) return 0.0;
  // Held by walls the fabric does not carry: its relaxed tensor over the box would be a free column's.
  if (!fabric.periodic[static_cast<std::size_t>(axis)] && fabric.wall_contacts.empty()) return 0.0;
  AveragingVolume vol;
  vol.walls = !fabric.wall_contacts.empty();  // as stiffness_from_fabric's auto volume
  try {
    const RelaxedStiffness rs = relaxed_stiffness(fabric, vol);
    Eigen::Vector3d dir = Eigen::Vector3d::Zero();
    dir[axis] = 1.0;
    const ChristoffelWaves cw = christoffel(rs.relaxed, rs.rho_bulk, dir);
    const Wave* seen = &cw.waves[0];
    for (const Wave& w : cw.waves)
      if (std::abs(w.polarization[dof]) > std::abs(seen->polarization[dof])) seen = &w;
    return 1.02 * seen->speed;  // margin: header
  } catch (const std::exception&) {
    return 0.0;  // no relaxed tensor (e.g. CG not converged): no bound, the estimates stay unlabelled
  }
}

void bound_pair_speeds(std::vector<ProbePair>& pairs, const Fabric& fabric, const PairSpec& spec, int axis) {
  if (pairs.empty()) return;
  const int dof = signal_dof(spec.signal.field, spec.signal.component, axis);
  const double v_layer = lattice_speed_bound(fabric, axis, dof);
  const double v_wall = lattice_speed_bound(fabric, axis, axis);
  double u_layer = 0, u_wall = 0;  // precursor bounds of a packing that is not a lattice
  if (v_layer == 0 || v_wall == 0) {
    u_layer = v_layer == 0 ? disordered_speed_bound(fabric, axis, dof) : 0.0;
    u_wall = v_wall == 0 ? (dof == axis ? u_layer : disordered_speed_bound(fabric, axis, axis)) : 0.0;
  }
  for (ProbePair& p : pairs) {
    const bool wall = p.signal.rfind("wall", 0) == 0;
    p.v_max = wall ? v_wall : v_layer;
    p.v_precursor = wall ? u_wall : u_layer;
  }
}

}  // namespace gw::analysis
