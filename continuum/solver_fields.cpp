/// \file solver_fields.cpp
/// Field-level parts of the column solver: the lumped projection of the initial field and the start
/// of the recursion, plane probes, the discrete energy and L2 norms (see solver_impl.h); the integrals
/// over the mesh are the ColumnSpace's.
#include <deal.II/base/mpi.h>

#include <cmath>

#include "common/errors.h"
#include "continuum/solver_impl.h"

namespace gw::continuum {

using internal::Vector;

void ElasticWaveSolver::Impl::project(const VectorField& f, Vector& out) {
  Vector& rhs = tmp_a;
  space->assemble_projection(f, problem.initial.z_breaks, problem.rho, rhs);
  for (unsigned i = 0; i < out.locally_owned_size(); ++i) out.local_element(i) = minv.local_element(i) * rhs.local_element(i);
}

void ElasticWaveSolver::Impl::apply_initial_field() {
  const InitialField& init = problem.initial;
  if (!init.displacement && !init.velocity) return;
  // u^{-1} = u0 - dt v0 + dt^2/2 a(u0, v0) [- dt^3/6 A v0 + dt^4/24 A^2 u0 for the fourth-order scheme],
  // A = M^-1 K, a = -M^-1 (K u0 + D v0): the Taylor series to the scheme's order. For v0 = 0 and u0 an
  // eigenvector it is exactly cos(Omega dt) u0 of the discrete recursion (leapfrog: cos = 1 - z/2;
  // fourth order: 1 - z/2 + z^2/24), so the discrete solution is a pure standing mode.
  Vector& v0 = vel;
  u = 0.0;
  v0 = 0.0;
  if (init.displacement) project(init.displacement, u);
  if (init.velocity) project(init.velocity, v0);
  const auto accel = [this](Vector& out, const Vector& x) {  // out = -M^-1 K x (tmp_b as scratch)
    op->apply_stiffness(tmp_b, x);
    out.equ(-1.0, tmp_b);
    out.scale(minv);
  };
  const double dt2 = dt * dt;
  accel(w, u);
  u_prev.equ(1.0, u);
  u_prev.add(-dt, v0, 0.5 * dt2, w);
  if (visc) {
    visc->apply_stiffness(tmp_b, v0);
    tmp_b.scale(minv);
    u_prev.add(-0.5 * dt2, tmp_b);
  }
  if (problem.scheme == TimeScheme::kFourthOrder) {
    accel(s, w);  // A^2 u0
    u_prev.add(dt2 * dt2 / 24.0, s);
    accel(s, v0);  // -A v0
    u_prev.add(-dt2 * dt / 6.0, s);
  }
  set_wall_values(u_prev, -dt);
  set_wall_values(u, 0.0);
}

void ElasticWaveSolver::Impl::fill_sample(ProbeSample& smp, const std::array<double, 2>& wall_force) const {
  smp.time = t;
  // Compression positive (docs/hdf5_schema.md): the z_lo wall pushes along +z, the z_hi wall along -z.
  smp.wall_sigma_n.clear();
  smp.wall_position.clear();
  if (!problem.periodic_z) {
    smp.wall_sigma_n.push_back(wall_force[0] / area);
    smp.wall_position.push_back(problem.lo[2] + problem.drive(t) * problem.drive_direction[2]);
  }
  if (!problem.periodic_z && problem.far_end == FarEnd::kFixed) {
    smp.wall_sigma_n.push_back(-wall_force[1] / area);
    smp.wall_position.push_back(problem.hi[2]);
  }
  ghosted_copy(ghost_a, u);
  tmp_a.equ(0.5 / dt, u_next);  // centred velocity (u^{n+1} - u^{n-1}) / (2 dt)
  tmp_a.add(-0.5 / dt, u_prev);
  ghosted_copy(ghost_b, tmp_a);
  constexpr unsigned kStride = internal::kPlaneStride;  // area, strain (6), displacement (3), velocity (3)
  const std::size_t n_planes = problem.probe_z.size();
  const std::vector<double> local = space->plane_integrals(ghost_a, ghost_b);
  std::vector<double> global(local.size(), 0.0);
  dealii::Utilities::MPI::sum(local, comm, global);
  smp.stress.assign(n_planes, {});
  smp.displacement.assign(n_planes, {});
  smp.velocity.assign(n_planes, {});
  for (std::size_t k = 0; k < n_planes; ++k) {
    const double* acc = &global[k * kStride];
    for (int i = 0; i < 6; ++i) {
      double sigma = 0.0;  // sigma_I = C_IJ e_J of the plane-averaged strain (C is homogeneous)
      for (int j = 0; j < 6; ++j) sigma += problem.stiffness.c[i][j] * acc[1 + j] / acc[0];
      smp.stress[k][i] = -sigma;
    }
    for (unsigned c = 0; c < 3; ++c) {
      smp.displacement[k][c] = acc[7 + c] / acc[0];
      smp.velocity[k][c] = acc[10 + c] / acc[0];
    }
  }
}

double ElasticWaveSolver::energy() const {
  const Impl& m = *impl_;
  m.tmp_a.equ(1.0 / m.dt, m.u);
  m.tmp_a.add(-1.0 / m.dt, m.u_prev);
  double kinetic = 0.0;
  for (unsigned i = 0; i < m.tmp_a.locally_owned_size(); ++i)
    kinetic += 0.5 * m.mass.local_element(i) * m.tmp_a.local_element(i) * m.tmp_a.local_element(i);
  kinetic = dealii::Utilities::MPI::sum(kinetic, m.comm);
  m.op->apply_stiffness(m.tmp_b, m.u_prev);
  double potential = 0.5 * (m.u * m.tmp_b);
  if (m.problem.scheme == TimeScheme::kFourthOrder) {
    // K_eff = K - dt^2/12 K M^-1 K on the free rows: the leapfrog energy of the modified operator.
    m.op->apply_stiffness(m.tmp_a, m.u);
    potential -= m.dt * m.dt / 24.0 * m.interior_dot(m.tmp_a, m.tmp_b, m.minv);
  }
  return kinetic + potential;
}

double ElasticWaveSolver::l2_difference(const ElasticWaveSolver& other) const {
  const Impl& m = *impl_;
  const Impl& o = *other.impl_;
  if (m.problem.degree != o.problem.degree || m.problem.n_cells != o.problem.n_cells ||
      m.problem.lateral != o.problem.lateral || n_dofs() != other.n_dofs())
    throw InputError("", "", "l2_difference needs two solvers on the same mesh, degree and lateral model");
  m.tmp_a.equ(1.0, m.u);
  m.tmp_a.add(-1.0, o.u);
  m.ghosted_copy(m.ghost_a, m.tmp_a);
  return m.l2_norm_of_ghosted([](const std::array<double, 3>&) { return std::array<double, 3>{}; })[0];
}

std::array<double, 3> ElasticWaveSolver::mass_moment() const {
  const Impl& m = *impl_;
  m.ghosted_copy(m.ghost_a, m.u);
  std::array<double, 3> sum = m.space->integral(m.ghost_a);
  for (double& x : sum) x = m.problem.rho * dealii::Utilities::MPI::sum(x, m.comm);
  return sum;
}

std::array<double, 2> ElasticWaveSolver::l2_error(const VectorField& exact) const {
  const Impl& m = *impl_;
  m.ghosted_copy(m.ghost_a, m.u);
  return m.l2_norm_of_ghosted(exact);
}

std::array<double, 2> ElasticWaveSolver::Impl::l2_norm_of_ghosted(const VectorField& exact) const {
  const std::array<double, 2> sums = space->l2_squares(ghost_a, exact);  // |u_h - u|^2, |u|^2 integrated
  return {{std::sqrt(dealii::Utilities::MPI::sum(sums[0], comm)), std::sqrt(dealii::Utilities::MPI::sum(sums[1], comm))}};
}

}  // namespace gw::continuum
