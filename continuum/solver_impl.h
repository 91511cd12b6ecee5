#pragma once
/// \file solver_impl.h
/// Internal to continuum/: the state of ElasticWaveSolver (pimpl), shared by elastic_wave_solver.cpp
/// (vectors, walls, time step, stepping) and solver_fields.cpp (initial field, probes, energy, L2 norms).
/// The mesh and FE space are the ColumnSpace's (column_space.h): this state is the same for the 3-D
/// box and the 1-D plane-wave column.
#include <memory>
#include <vector>

#include "continuum/column_space.h"
#include "continuum/elastic_operator.h"
#include "continuum/elastic_wave_solver.h"

namespace gw::continuum {

struct ElasticWaveSolver::Impl {
  explicit Impl(const ColumnProblem& p);
  void setup_vectors();
  /// Rayleigh quotient of M^-1 A after 100 power iterations (A = K or D) [1/s^2 or 1/s].
  double power_iteration(const internal::ElasticOperator& a);
  void choose_dt();
  void set_wall_values(internal::Vector& v, double t) const;
  void ghosted_copy(internal::Vector& ghosted, const internal::Vector& v) const { space->ghosted_copy(ghosted, v); }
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
  std::unique_ptr<internal::ColumnSpace> space;
  MPI_Comm comm;
  std::unique_ptr<internal::ElasticOperator> op, visc;  // K, and D (Kelvin–Voigt) when damped
  internal::Vector u_prev, u, u_next, r, w, s, mass, minv, vel;  // minv: 1/m on free rows, 0 elsewhere
  mutable internal::Vector ghost_a, ghost_b, tmp_a, tmp_b;
  std::vector<internal::WallDof> drive_dofs, fixed_dofs;
  double area = 0.0, lambda = 0.0, lambda_d = 0.0, dt_crit = 0.0, dt_crit_elastic = 0.0, dt = 0.0, t = 0.0, work = 0.0;
};

}  // namespace gw::continuum
