#pragma once
/// \file solver_impl.h
/// Internal to continuum/: the state of ElasticWaveSolver (pimpl), shared by elastic_wave_solver.cpp
/// (mesh, DoFs, time step, stepping) and solver_fields.cpp (initial field, probes, energy, L2 norms).
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <memory>
#include <vector>

#include "continuum/elastic_operator.h"
#include "continuum/elastic_wave_solver.h"

namespace gw::continuum {

constexpr unsigned kDim = 3;

namespace internal {

/// A Dirichlet degree of freedom: local index in the owned range and its vector component.
struct WallDof {
  unsigned local;
  unsigned component;
};

/// One cell's share of a probe plane: FEValues on points (xi, eta, zeta_plane) and area weights.
struct PlanePiece {
  dealii::DoFHandler<kDim>::active_cell_iterator cell;
  std::unique_ptr<dealii::FEValues<kDim>> values;
  std::vector<double> weights;  // Gauss weight times the cell's lateral area [m^2]
};

}  // namespace internal

struct ElasticWaveSolver::Impl {
  explicit Impl(const ColumnProblem& p);
  void make_mesh();
  void setup_dofs();
  std::vector<internal::WallDof> wall_dofs(dealii::types::boundary_id id) const;
  void setup_planes();
  /// Rayleigh quotient of M^-1 A after 100 power iterations (A = K or D) [1/s^2 or 1/s].
  double power_iteration(const internal::ElasticOperator& a);
  void choose_dt();
  void set_wall_values(internal::Vector& v, double t) const;
  void ghosted_copy(internal::Vector& ghosted, const internal::Vector& v) const;
  /// out = (1/m_i) int rho phi_i f dx on free rows (lumped L2 projection), 0 elsewhere.
  void project(const VectorField& f, internal::Vector& out);
  /// u^0 and u^{-1} from problem.initial (Taylor expansion to the scheme's order), walls re-imposed.
  void apply_initial_field();
  /// r += D v^n with v^n predicted to second order (see the definition).
  void add_damping_force();
  void fill_sample(ProbeSample& s, const std::array<double, 2>& wall_force) const;
  double interior_dot(const internal::Vector& a, const internal::Vector& b, const internal::Vector& weight) const;
  /// {||ghost_a - exact||, ||exact||} in L2 with QGauss(p + 2).
  std::array<double, 2> l2_norm_of_ghosted(const VectorField& exact) const;

  ColumnProblem problem;
  MPI_Comm comm = MPI_COMM_WORLD;
  dealii::parallel::distributed::Triangulation<kDim> tria;
  dealii::FESystem<kDim> fe;
  dealii::MappingQ<kDim> mapping{1};
  dealii::DoFHandler<kDim> dof_handler;
  dealii::AffineConstraints<double> constraints;
  dealii::IndexSet owned, relevant;
  std::unique_ptr<internal::ElasticOperator> op, visc;  // K, and D (Kelvin–Voigt) when damped
  internal::Vector u_prev, u, u_next, r, w, s, mass, minv, vel;  // minv: 1/m on free rows, 0 elsewhere
  mutable internal::Vector ghost_a, ghost_b, tmp_a, tmp_b;
  std::vector<internal::WallDof> drive_dofs, fixed_dofs;
  std::vector<std::vector<internal::PlanePiece>> planes;
  double area = 0.0, lambda = 0.0, lambda_d = 0.0, dt_crit = 0.0, dt_crit_elastic = 0.0, dt = 0.0, t = 0.0, work = 0.0;
};

}  // namespace gw::continuum
