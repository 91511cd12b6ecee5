#include "analysis/relaxed_stiffness.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include "common/errors.h"

namespace gw::analysis {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Block12x6 = Eigen::Matrix<double, 12, 6>;

/// The assembled quadratic form of the contact energy (header comment), on all 6N DOFs.
struct Assembly {
  Matrix6 a_weighted = Matrix6::Zero();  ///< A_w = Σ w_c L_cᵀ K_c L_c
  Eigen::MatrixXd xi;                    ///< Ξ = Σ B_cᵀ K_c L_c, 6N × 6
  Eigen::MatrixXd xi_weighted;           ///< Ξ_w = Σ w_c B_cᵀ K_c L_c, 6N × 6
  std::vector<Eigen::Triplet<double>> h; ///< H = Σ B_cᵀ K_c B_c
  Eigen::VectorXd diag;                  ///< diag(H), 6N
  double xi_scale = 0;                   ///< √(Σ_c ‖B_cᵀK_cL_c‖²): the size of Ξ without cancellations
};

/// L_c: column I is E_I·l with E_I the orthonormal (Mandel) basis of symmetric tensors.
Eigen::Matrix<double, 3, 6> strain_map(const Eigen::Vector3d& l) {
  Eigen::Matrix<double, 3, 6> m = Eigen::Matrix<double, 3, 6>::Zero();
  const double r = 1.0 / std::sqrt(2.0);
  for (int index = 0; index < 6; ++index) {
    const auto [i, j] = voigt_pair(index);
    if (i == j) {
      m(i, index) = l[i];
    } else {  // E = (e_i⊗e_j + e_j⊗e_i)/√2
      m(i, index) = r * l[j];
      m(j, index) = r * l[i];
    }
  }
  return m;
}

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& n) {
  Eigen::Matrix3d x;
  x << 0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0;  // [n]× v = n × v
  return x;
}

Assembly assemble(const Fabric& fab, const VolumeSelection& sel, bool normal_only) {
  const Eigen::Index n_dof = 6 * static_cast<Eigen::Index>(fab.n_particles());
  Assembly as;
  as.xi = Eigen::MatrixXd::Zero(n_dof, 6);
  as.xi_weighted = Eigen::MatrixXd::Zero(n_dof, 6);
  as.diag = Eigen::VectorXd::Zero(n_dof);
  as.h.reserve(144 * fab.n_contacts());
  for (std::size_t c = 0; c < fab.n_contacts(); ++c) {
    const Contact& k = fab.contacts[c];
    const Eigen::Vector3d& n = k.normal;
    const double k_t = (normal_only || k.sliding) ? 0.0 : k.k_t;
    // K_c = k_n n⊗n + k_t (δ − n⊗n)
    const Eigen::Matrix3d kc = k.k_n * n * n.transpose() + k_t * (Eigen::Matrix3d::Identity() - n * n.transpose());
    const auto i = static_cast<std::size_t>(k.i), j = static_cast<std::size_t>(k.j);
    // Arms α = a − δ/2 to the mid-overlap contact point; α_i + α_j = ℓ (header comment).
    const double alpha_i = fab.radius[i] - 0.5 * k.overlap, alpha_j = fab.radius[j] - 0.5 * k.overlap;
    Eigen::Matrix<double, 3, 12> b;  // B_c q = u_i − u_j + α_i n×θ_i + α_j n×θ_j
    b << Eigen::Matrix3d::Identity(), alpha_i * cross_matrix(n), -Eigen::Matrix3d::Identity(), alpha_j * cross_matrix(n);
    const Eigen::Matrix<double, 3, 6> l = strain_map(k.branch);
    const double w = sel.weight[c];
    as.a_weighted += w * l.transpose() * kc * l;
    const Block12x6 xi_c = b.transpose() * kc * l;
    as.xi_scale += xi_c.squaredNorm();
    const Eigen::Matrix<double, 12, 12> h_c = b.transpose() * kc * b;
    const Eigen::Index base[2] = {6 * static_cast<Eigen::Index>(i), 6 * static_cast<Eigen::Index>(j)};
    for (int bi = 0; bi < 2; ++bi) {
      as.xi.middleRows<6>(base[bi]) += xi_c.middleRows<6>(6 * bi);
      as.xi_weighted.middleRows<6>(base[bi]) += w * xi_c.middleRows<6>(6 * bi);
      for (int bj = 0; bj < 2; ++bj)
        for (int r = 0; r < 6; ++r)
          for (int s = 0; s < 6; ++s) {
            const double v = h_c(6 * bi + r, 6 * bj + s);
            if (v != 0.0) as.h.emplace_back(base[bi] + r, base[bj] + s, v);
          }
      as.diag.segment<6>(base[bi]) += h_c.diagonal().segment<6>(6 * bi);
    }
  }
  as.xi_scale = std::sqrt(as.xi_scale);
  return as;
}

/// Maps full DOF indices to kept ones (−1 = dropped: an exact zero row of H).
std::vector<Eigen::Index> keep_map(const Eigen::VectorXd& diag, RelaxedStiffness& out) {
  const double d_max = diag.size() ? diag.maxCoeff() : 0.0;
  std::vector<Eigen::Index> map(static_cast<std::size_t>(diag.size()), -1);
  Eigen::Index n_kept = 0;
  for (Eigen::Index d = 0; d < diag.size(); ++d)
    if (diag[d] > 1e-14 * d_max) map[static_cast<std::size_t>(d)] = n_kept++;
  out.n_dof = static_cast<std::size_t>(n_kept);
  out.n_dropped = map.size() - out.n_dof;
  for (std::size_t p = 0; 6 * p < map.size(); ++p)
    if (map[6 * p] < 0 && map[6 * p + 1] < 0 && map[6 * p + 2] < 0) ++out.n_rattlers;
  return map;
}

Eigen::MatrixXd reduce_rows(const Eigen::MatrixXd& m, const std::vector<Eigen::Index>& map, Eigen::Index n_kept) {
  Eigen::MatrixXd r(n_kept, m.cols());
  for (std::size_t d = 0; d < map.size(); ++d)
    if (map[d] >= 0) r.row(map[d]) = m.row(static_cast<Eigen::Index>(d));
  return r;
}

/// Solves H x = Ξ column by column; fills iterations and the residual of the unregularized H.
/// Columns below 1e-12 of `scale` are round-off of an exactly balanced strain (Bravais lattices): x = 0.
Eigen::MatrixXd solve(const SparseMatrix& h, Eigen::MatrixXd rhs, double scale, const RelaxOptions& opt,
                      RelaxedStiffness& out) {
  for (Eigen::Index col = 0; col < rhs.cols(); ++col)
    if (rhs.col(col).norm() <= 1e-12 * scale) rhs.col(col).setZero();
  Eigen::MatrixXd x(rhs.rows(), rhs.cols());
  if (opt.solver == RelaxSolver::kLdlt) {
    SparseMatrix hr = h;
    for (Eigen::Index d = 0; d < hr.rows(); ++d) hr.coeffRef(d, d) *= 1.0 + opt.regularization;  // H + η diag(H)
    Eigen::SimplicialLDLT<SparseMatrix> ldlt(hr);
    if (ldlt.info() != Eigen::Success) throw NumericalError("relaxed stiffness: LDLT factorization of H failed");
    x = ldlt.solve(rhs);
  } else {
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper> cg(h);
    cg.setTolerance(opt.tolerance);
    cg.setMaxIterations(std::max<Eigen::Index>(1000, 10 * h.rows()));
    for (Eigen::Index col = 0; col < rhs.cols(); ++col) {
      x.col(col) = cg.solve(rhs.col(col));
      out.iterations = std::max(out.iterations, static_cast<int>(cg.iterations()));
      if (cg.info() != Eigen::Success && cg.error() > 1e3 * opt.tolerance)
        throw NumericalError("relaxed stiffness: CG did not converge (relative residual " +
                             std::to_string(cg.error()) + " after " + std::to_string(cg.iterations()) + " iterations)");
    }
  }
  for (Eigen::Index col = 0; col < rhs.cols(); ++col) {
    const double b = rhs.col(col).norm();
    if (b > 0) out.residual = std::max(out.residual, (h * x.col(col) - rhs.col(col)).norm() / b);
  }
  return x;
}

}  // namespace

RelaxedStiffness relaxed_stiffness(const Fabric& fab, const AveragingVolume& vol, const RelaxOptions& opt) {
  if (fab.contacts.empty()) throw InputError("", "fabric", "the packing has no contacts");
  const VolumeSelection sel = select_volume(fab, vol);
  const Assembly as = assemble(fab, sel, opt.normal_only);
  RelaxedStiffness out;
  out.volume = sel.volume;
  out.rho_bulk = sel.mass / sel.volume;  // ρ_bulk = Σ m / V
  const std::vector<Eigen::Index> map = keep_map(as.diag, out);
  const auto n_kept = static_cast<Eigen::Index>(out.n_dof);
  std::vector<Eigen::Triplet<double>> kept;
  kept.reserve(as.h.size());
  for (const auto& t : as.h) {
    const Eigen::Index r = map[static_cast<std::size_t>(t.row())], s = map[static_cast<std::size_t>(t.col())];
    if (r >= 0 && s >= 0) kept.emplace_back(r, s, t.value());
  }
  SparseMatrix h(n_kept, n_kept);
  h.setFromTriplets(kept.begin(), kept.end());
  const Eigen::MatrixXd xi = reduce_rows(as.xi, map, n_kept);
  const Eigen::MatrixXd xi_w = reduce_rows(as.xi_weighted, map, n_kept);
  Matrix6 corr = Matrix6::Zero();
  if (n_kept > 0) {
    const Eigen::MatrixXd x = solve(h, xi, as.xi_scale, opt, out);
    corr = xi_w.transpose() * x / sel.volume;  // (1/V) Ξ_wᵀ H⁺ Ξ
  }
  out.correction = 0.5 * (corr + corr.transpose());
  const Matrix6 affine = as.a_weighted / sel.volume;  // C_affine = A_w / V (Mandel)
  out.affine = from_mandel(affine);
  out.relaxed = from_mandel(affine - out.correction);
  return out;
}

}  // namespace gw::analysis
