/// \file elastic_operator.cpp
/// Matrix-free cell kernels (sum factorization, FEEvaluation) for the anisotropic stiffness and the
/// Gauss–Lobatto mass; explicitly instantiated for p = 1, 2, 4 in 3-D and 1-D (the only FEEvaluation TU).
#include "continuum/elastic_operator.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/matrix_free/fe_evaluation.h>
#include <deal.II/matrix_free/matrix_free.h>

#include "common/errors.h"

namespace gw::continuum::internal {
namespace {

using dealii::VectorizedArray;
using VArray = VectorizedArray<double>;

/// The operator for a compile-time dimension and degree; quadrature QGaussLobatto(p+1) (collocated with
/// the nodes).
template <int dim, int degree>
class ElasticOperatorImpl final : public ElasticOperator {
public:
  ElasticOperatorImpl(const dealii::DoFHandler<dim>& dof_handler, const dealii::AffineConstraints<double>& constraints,
                      const VoigtStiffness& stiffness, double rho)
      : c_(stiffness.c), rho_(rho) {
    typename dealii::MatrixFree<dim, double>::AdditionalData data;
    data.tasks_parallel_scheme = dealii::MatrixFree<dim, double>::AdditionalData::none;
    data.mapping_update_flags = dealii::update_gradients | dealii::update_JxW_values;
    matrix_free_.reinit(dealii::MappingQ<dim>(1), dof_handler, constraints, dealii::QGaussLobatto<1>(degree + 1), data);
  }

  void initialize_dof_vector(Vector& v) const override { matrix_free_.initialize_dof_vector(v); }

  void apply_stiffness(Vector& dst, const Vector& src) const override {
    matrix_free_.cell_loop(&ElasticOperatorImpl::stiffness_kernel, this, dst, src, true);
  }

  void lumped_mass(Vector& diag) const override {
    Vector ones;
    initialize_dof_vector(ones);
    ones = 1.0;
    matrix_free_.cell_loop(&ElasticOperatorImpl::mass_kernel, this, diag, ones, true);
  }

private:
  using Evaluator = dealii::FEEvaluation<dim, degree, degree + 1, 3, double>;

  /// sigma = C : eps(u) at every quadrature point, tested with eps(v) (the weak form of div sigma).
  void stiffness_kernel(const dealii::MatrixFree<dim, double>& mf, Vector& dst, const Vector& src,
                        const std::pair<unsigned int, unsigned int>& cells) const {
    Evaluator phi(mf);
    for (unsigned int cell = cells.first; cell < cells.second; ++cell) {
      phi.reinit(cell);
      phi.gather_evaluate(src, dealii::EvaluationFlags::gradients);
      if constexpr (dim == 1) {
        line_stresses(phi);
      } else {
        box_stresses(phi);
      }
      phi.integrate_scatter(dealii::EvaluationFlags::gradients, dst);
    }
  }

  /// 3-D: the full strain, sigma tested with eps(v).
  void box_stresses(Evaluator& phi) const {
    for (unsigned int q = 0; q < phi.n_q_points; ++q) {
      const auto eps = phi.get_symmetric_gradient(q);
      // Voigt strain with engineering shears: e = (e_xx, e_yy, e_zz, 2 e_yz, 2 e_xz, 2 e_xy).
      const VArray e[6] = {eps[0][0], eps[1][1], eps[2][2], 2.0 * eps[1][2], 2.0 * eps[0][2], 2.0 * eps[0][1]};
      VArray s[6];
      for (int i = 0; i < 6; ++i) {
        s[i] = c_[i][0] * e[0];
        for (int j = 1; j < 6; ++j) s[i] += c_[i][j] * e[j];
      }
      dealii::SymmetricTensor<2, 3, VArray> sigma;
      sigma[0][0] = s[0];
      sigma[1][1] = s[1];
      sigma[2][2] = s[2];
      sigma[1][2] = s[3];
      sigma[0][2] = s[4];
      sigma[0][1] = s[5];
      phi.submit_symmetric_gradient(sigma, q);
    }
  }

  /// 1-D (u = u(z)): Voigt strain e = (0, 0, u_z', u_y', u_x', 0), so only C_IJ with I, J in {2, 3, 4}
  /// enter; sigma : grad v = sigma_cz v_c' tests the traction sigma e_z = (s_xz, s_yz, s_zz) = (s4, s3, s2).
  void line_stresses(Evaluator& phi) const {
    for (unsigned int q = 0; q < phi.n_q_points; ++q) {
      auto g = phi.get_gradient(q);  // g[c][0] = du_c/dz
      const VArray e2 = g[2][0], e3 = g[1][0], e4 = g[0][0];
      VArray s[3];
      for (int i = 0; i < 3; ++i) s[i] = c_[2 + i][2] * e2 + c_[2 + i][3] * e3 + c_[2 + i][4] * e4;
      g[0][0] = s[2];
      g[1][0] = s[1];
      g[2][0] = s[0];
      phi.submit_gradient(g, q);
    }
  }

  /// rho u . v with the Gauss–Lobatto rule.
  void mass_kernel(const dealii::MatrixFree<dim, double>& mf, Vector& dst, const Vector& src,
                   const std::pair<unsigned int, unsigned int>& cells) const {
    Evaluator phi(mf);
    for (unsigned int cell = cells.first; cell < cells.second; ++cell) {
      phi.reinit(cell);
      phi.gather_evaluate(src, dealii::EvaluationFlags::values);
      for (unsigned int q = 0; q < phi.n_q_points; ++q) phi.submit_value(rho_ * phi.get_value(q), q);
      phi.integrate_scatter(dealii::EvaluationFlags::values, dst);
    }
  }

  dealii::MatrixFree<dim, double> matrix_free_;
  std::array<std::array<double, 6>, 6> c_;  // [Pa]
  double rho_;                               // [kg/m^3]
};

}  // namespace

template <int dim>
std::unique_ptr<ElasticOperator> make_elastic_operator(unsigned degree, const dealii::DoFHandler<dim>& dof_handler,
                                                       const dealii::AffineConstraints<double>& constraints,
                                                       const VoigtStiffness& stiffness, double rho) {
  switch (degree) {
    case 1: return std::make_unique<ElasticOperatorImpl<dim, 1>>(dof_handler, constraints, stiffness, rho);
    case 2: return std::make_unique<ElasticOperatorImpl<dim, 2>>(dof_handler, constraints, stiffness, rho);
    case 4: return std::make_unique<ElasticOperatorImpl<dim, 4>>(dof_handler, constraints, stiffness, rho);
    default: throw InputError("", "continuum.degree", "degree " + std::to_string(degree) + " is not built (1, 2 or 4)");
  }
}

template std::unique_ptr<ElasticOperator> make_elastic_operator<1>(unsigned, const dealii::DoFHandler<1>&,
                                                                   const dealii::AffineConstraints<double>&,
                                                                   const VoigtStiffness&, double);
template std::unique_ptr<ElasticOperator> make_elastic_operator<3>(unsigned, const dealii::DoFHandler<3>&,
                                                                   const dealii::AffineConstraints<double>&,
                                                                   const VoigtStiffness&, double);

}  // namespace gw::continuum::internal
