#pragma once
/// \file elastic_operator.h
/// Internal to continuum/: the matrix-free stiffness operator K and the lumped (Gauss–Lobatto) mass,
/// behind a degree-independent interface so that only elastic_operator.cpp instantiates FEEvaluation.
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <memory>

#include "continuum/voigt_stiffness.h"

namespace gw::continuum::internal {

/// The distributed vector type of the solver.
using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

/// K and M of rho u_tt = div(C : grad u) on a DoFHandler with constraints (periodicity only).
class ElasticOperator {
public:
  virtual ~ElasticOperator() = default;
  /// Sizes `v` with the matrix-free partitioner (owned + ghosts needed by the cell loop).
  virtual void initialize_dof_vector(Vector& v) const = 0;
  /// dst = K src with K_ij = int C : eps(phi_i) : eps(phi_j) dx (constrained rows stay zero).
  virtual void apply_stiffness(Vector& dst, const Vector& src) const = 0;
  /// diag = M 1 with M_ij = int rho phi_i . phi_j dx under Gauss–Lobatto quadrature: diagonal, so the
  /// row sum is the matrix (Cohen, Higher-Order Numerical Methods for Transient Wave Equations, ch. 8).
  virtual void lumped_mass(Vector& diag) const = 0;
};

/// Builds the operator for FESystem(FE_Q(QGaussLobatto(p+1)), 3) with p = `degree` in {1, 2, 4}.
std::unique_ptr<ElasticOperator> make_elastic_operator(unsigned degree, const dealii::DoFHandler<3>& dof_handler,
                                                       const dealii::AffineConstraints<double>& constraints,
                                                       const VoigtStiffness& stiffness, double rho);

}  // namespace gw::continuum::internal
