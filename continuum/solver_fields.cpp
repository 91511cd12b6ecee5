/// \file solver_fields.cpp
/// Field-level parts of the column solver: the lumped projection of the initial field and the start
/// of the recursion, plane probes, the discrete energy and L2 norms (see solver_impl.h).
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "continuum/solver_impl.h"

namespace gw::continuum {

using internal::PlanePiece;
using internal::Vector;
using internal::WallDof;

namespace {

/// Gauss points and weights of one cell, in reference coordinates, with the z interval [0, 1] split at
/// the reference positions `cuts` (sorted, inside (0, 1)): exact for a polynomial times a field that is
/// smooth between the cuts.
dealii::Quadrature<kDim> split_quadrature(unsigned n, const std::vector<double>& cuts) {
  const dealii::QGauss<1> g(n);
  std::vector<double> edges{0.0};
  edges.insert(edges.end(), cuts.begin(), cuts.end());
  edges.push_back(1.0);
  std::vector<dealii::Point<kDim>> points;
  std::vector<double> weights;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    const double a = edges[k], len = edges[k + 1] - edges[k];
    for (unsigned l = 0; l < n; ++l)
      for (unsigned j = 0; j < n; ++j)
        for (unsigned i = 0; i < n; ++i) {
          points.emplace_back(g.point(i)[0], g.point(j)[0], a + len * g.point(l)[0]);
          weights.push_back(g.weight(i) * g.weight(j) * g.weight(l) * len);
        }
  }
  return dealii::Quadrature<kDim>(points, weights);
}

}  // namespace

void ElasticWaveSolver::Impl::project(const VectorField& f, Vector& out) {
  Vector& rhs = tmp_a;
  rhs = 0.0;
  const unsigned n_q = problem.degree + 2;
  const dealii::FEValuesExtractors::Vector disp(0);
  std::vector<dealii::types::global_dof_index> indices(fe.n_dofs_per_cell());
  dealii::Vector<double> local(fe.n_dofs_per_cell());
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    const double za = cell->vertex(0)[2], zb = cell->vertex(7)[2];
    std::vector<double> cuts;
    for (double z : problem.initial.z_breaks)
      if (z > za + 1e-12 * (zb - za) && z < zb - 1e-12 * (zb - za)) cuts.push_back((z - za) / (zb - za));
    std::sort(cuts.begin(), cuts.end());
    dealii::FEValues<kDim> fv(mapping, fe, split_quadrature(n_q, cuts),
                              dealii::update_values | dealii::update_quadrature_points | dealii::update_JxW_values);
    fv.reinit(cell);
    local = 0.0;
    for (unsigned q = 0; q < fv.n_quadrature_points; ++q) {
      const dealii::Point<kDim>& x = fv.quadrature_point(q);
      const std::array<double, 3> v = f({{x[0], x[1], x[2]}});
      dealii::Tensor<1, kDim> vt;
      for (unsigned c = 0; c < kDim; ++c) vt[c] = v[c];
      for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
        local[i] += problem.rho * (fv[disp].value(i, q) * vt) * fv.JxW(q);
    }
    cell->get_dof_indices(indices);
    constraints.distribute_local_to_global(local, indices, rhs);
  }
  rhs.compress(dealii::VectorOperation::add);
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

void ElasticWaveSolver::Impl::setup_planes() {
  const dealii::QGauss<1> gauss(problem.degree + 1);  // exact for the degree-p lateral polynomials
  const double tol = 1e-10 * (problem.hi[2] - problem.lo[2]);
  planes.resize(problem.probe_z.size());
  for (std::size_t k = 0; k < problem.probe_z.size(); ++k) {
    const double z0 = problem.probe_z[k];
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      const dealii::Point<kDim> a = cell->vertex(0), b = cell->vertex(7);
      if (z0 < a[2] - tol || z0 > b[2] + tol) continue;
      const double zeta = std::min(1.0, std::max(0.0, (z0 - a[2]) / (b[2] - a[2])));
      std::vector<dealii::Point<kDim>> points;
      PlanePiece piece;
      for (unsigned j = 0; j < gauss.size(); ++j)
        for (unsigned i = 0; i < gauss.size(); ++i) {
          points.emplace_back(gauss.point(i)[0], gauss.point(j)[0], zeta);
          piece.weights.push_back(gauss.weight(i) * gauss.weight(j) * (b[0] - a[0]) * (b[1] - a[1]));
        }
      piece.cell = cell;
      piece.values = std::make_unique<dealii::FEValues<kDim>>(mapping, fe, dealii::Quadrature<kDim>(points),
                                                              dealii::update_values | dealii::update_gradients);
      planes[k].push_back(std::move(piece));
    }
  }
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
  constexpr unsigned kStride = 13;  // area, strain (6), displacement (3), velocity (3)
  const std::size_t n_planes = planes.size();
  std::vector<double> local(n_planes * kStride, 0.0), global(n_planes * kStride, 0.0);
  const dealii::FEValuesExtractors::Vector disp(0);
  for (std::size_t k = 0; k < n_planes; ++k) {
    double* acc = &local[k * kStride];
    for (const PlanePiece& piece : planes[k]) {
      dealii::FEValues<kDim>& fv = *piece.values;
      fv.reinit(piece.cell);
      const unsigned nq = fv.n_quadrature_points;
      std::vector<dealii::Tensor<1, kDim>> uq(nq), vq(nq);
      std::vector<dealii::SymmetricTensor<2, kDim>> eq(nq);
      fv[disp].get_function_values(ghost_a, uq);
      fv[disp].get_function_symmetric_gradients(ghost_a, eq);
      fv[disp].get_function_values(ghost_b, vq);
      for (unsigned q = 0; q < nq; ++q) {
        const double wq = piece.weights[q];
        acc[0] += wq;
        const double e[6] = {eq[q][0][0], eq[q][1][1], eq[q][2][2], 2 * eq[q][1][2], 2 * eq[q][0][2], 2 * eq[q][0][1]};
        for (int j = 0; j < 6; ++j) acc[1 + j] += wq * e[j];
        for (unsigned c = 0; c < kDim; ++c) {
          acc[7 + c] += wq * uq[q][c];
          acc[10 + c] += wq * vq[q][c];
        }
      }
    }
  }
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
    for (unsigned c = 0; c < kDim; ++c) {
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
  if (m.problem.degree != o.problem.degree || m.problem.n_cells != o.problem.n_cells || n_dofs() != other.n_dofs())
    throw InputError("", "", "l2_difference needs two solvers on the same mesh and degree");
  m.tmp_a.equ(1.0, m.u);
  m.tmp_a.add(-1.0, o.u);
  m.ghosted_copy(m.ghost_a, m.tmp_a);
  return m.l2_norm_of_ghosted([](const std::array<double, 3>&) { return std::array<double, 3>{}; })[0];
}

std::array<double, 3> ElasticWaveSolver::mass_moment() const {
  const Impl& m = *impl_;
  m.ghosted_copy(m.ghost_a, m.u);
  const dealii::QGauss<kDim> quadrature(m.problem.degree + 1);  // exact for the degree-p field
  dealii::FEValues<kDim> fv(m.mapping, m.fe, quadrature, dealii::update_values | dealii::update_JxW_values);
  std::vector<dealii::Tensor<1, kDim>> uq(quadrature.size());
  const dealii::FEValuesExtractors::Vector disp(0);
  std::array<double, 3> sum{};
  for (const auto& cell : m.dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fv.reinit(cell);
    fv[disp].get_function_values(m.ghost_a, uq);
    for (unsigned q = 0; q < quadrature.size(); ++q)
      for (unsigned c = 0; c < kDim; ++c) sum[c] += m.problem.rho * uq[q][c] * fv.JxW(q);
  }
  for (double& x : sum) x = dealii::Utilities::MPI::sum(x, m.comm);
  return sum;
}

std::array<double, 2> ElasticWaveSolver::l2_error(const VectorField& exact) const {
  const Impl& m = *impl_;
  m.ghosted_copy(m.ghost_a, m.u);
  return m.l2_norm_of_ghosted(exact);
}

std::array<double, 2> ElasticWaveSolver::Impl::l2_norm_of_ghosted(const VectorField& exact) const {
  const Impl& m = *this;
  const dealii::QGauss<kDim> quadrature(m.problem.degree + 2);
  dealii::FEValues<kDim> fv(m.mapping, m.fe, quadrature,
                            dealii::update_values | dealii::update_quadrature_points | dealii::update_JxW_values);
  std::vector<dealii::Tensor<1, kDim>> uq(quadrature.size());
  const dealii::FEValuesExtractors::Vector disp(0);
  double sums[2] = {0.0, 0.0};  // |u_h - u|^2, |u|^2 integrated
  for (const auto& cell : m.dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fv.reinit(cell);
    fv[disp].get_function_values(m.ghost_a, uq);
    for (unsigned q = 0; q < quadrature.size(); ++q) {
      const dealii::Point<kDim>& x = fv.quadrature_point(q);
      const std::array<double, 3> ex = exact({{x[0], x[1], x[2]}});
      for (unsigned c = 0; c < kDim; ++c) {
        sums[0] += (uq[q][c] - ex[c]) * (uq[q][c] - ex[c]) * fv.JxW(q);
        sums[1] += ex[c] * ex[c] * fv.JxW(q);
      }
    }
  }
  return {{std::sqrt(dealii::Utilities::MPI::sum(sums[0], m.comm)),
           std::sqrt(dealii::Utilities::MPI::sum(sums[1], m.comm))}};
}

}  // namespace gw::continuum
