#pragma once
/// \file elastic_operator.h
/// Internal to continuum/: the matrix-free stiffness operator K and the lumped (Gauss–Lobatto) mass,
/// behind a degree- and dimension-independent interface so that only elastic_operator.cpp instantiates
/// FEEvaluation. dim = 3: the box; dim = 1: the plane-wave column, whose three displacement components
/// depend on z alone (column_space.h).
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <memory>

#include "continuum/voigt_stiffness.h"

namespace gw::continuum::internal {

/// The distributed vector type of the solver.
using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

/// K and M of rho u_tt = div(C : grad u) on a DoFHandler with constraints (periodicity only). In 1-D the
/// coordinate is z and grad u = u' e_z^T, so C : eps(u) : eps(v) = v_i' C_i3j3 u_j' (Voigt: C_IJ of
/// I, J in {zz, yz, xz}).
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

/// Builds the operator for FESystem(FE_Q(QGaussLobatto(p+1)), 3) in `dim` = 1 or 3 with p = `degree` in
/// {1, 2, 4}.
template <int dim>
std::unique_ptr<ElasticOperator> make_elastic_operator(unsigned degree, const dealii::DoFHandler<dim>& dof_handler,
                                                       const dealii::AffineConstraints<double>& constraints,
                                                       const VoigtStiffness& stiffness, double rho);

}  // namespace gw::continuum::internal
