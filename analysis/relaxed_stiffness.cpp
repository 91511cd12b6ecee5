#include "analysis/relaxed_stiffness.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>
#include <Eigen/SparseCholesky>

#include "common/errors.h"

namespace gw::analysis {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// The assembled quadratic form of the contact energy (header comment), on all 6N DOFs.
struct Assembly {
  Matrix6 a_weighted = Matrix6::Zero();  ///< A_w = Σ w_c L_cᵀ K_c L_c
  Eigen::MatrixXd xi;                    ///< Ξ = Σ B_cᵀ K_c L_c, 6N × 6
  Eigen::MatrixXd xi_weighted;           ///< Ξ_w = Σ w_c B_cᵀ K_c L_c, 6N × 6
  std::vector<Eigen::Triplet<double>> h; ///< H = Σ B_cᵀ K_c B_c
  Eigen::VectorXd diag;                  ///< diag(H), 6N
  Vector6 xi_scale = Vector6::Zero();    ///< per column √(Σ_c ‖B_cᵀK_cL_c‖²): the size of Ξ without cancellations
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

/// Adds one contact of the particles `ids` (one for a wall contact: the wall is fixed, infinite mass)
/// with the 3 × 6·ids.size() kinematic map `b`, spring K_c `kc`, strain map `l` and weight `w`.
template <int NCols>
void add_contact(Assembly& as, const std::array<std::size_t, NCols / 6>& ids, const Eigen::Matrix<double, 3, NCols>& b,
                 const Eigen::Matrix3d& kc, const Eigen::Matrix<double, 3, 6>& l, double w) {
  as.a_weighted += w * l.transpose() * kc * l;
  const Eigen::Matrix<double, NCols, 6> xi_c = b.transpose() * kc * l;
  as.xi_scale += xi_c.colwise().squaredNorm().transpose();
  const Eigen::Matrix<double, NCols, NCols> h_c = b.transpose() * kc * b;
  for (std::size_t bi = 0; bi < ids.size(); ++bi) {
    const auto base_i = 6 * static_cast<Eigen::Index>(ids[bi]);
    as.xi.middleRows<6>(base_i) += xi_c.template middleRows<6>(6 * static_cast<Eigen::Index>(bi));
    as.xi_weighted.middleRows<6>(base_i) += w * xi_c.template middleRows<6>(6 * static_cast<Eigen::Index>(bi));
    as.diag.segment<6>(base_i) += h_c.diagonal().template segment<6>(6 * static_cast<Eigen::Index>(bi));
    for (std::size_t bj = 0; bj < ids.size(); ++bj)
      for (int r = 0; r < 6; ++r)
        for (int s = 0; s < 6; ++s) {
          const double v = h_c(6 * static_cast<int>(bi) + r, 6 * static_cast<int>(bj) + s);
          if (v != 0.0) as.h.emplace_back(base_i + r, 6 * static_cast<Eigen::Index>(ids[bj]) + s, v);
        }
  }
}

/// K_c = k_n n⊗n + k_t (δ − n⊗n)
Eigen::Matrix3d spring(const Eigen::Vector3d& n, double k_n, double k_t) {
  return k_n * n * n.transpose() + k_t * (Eigen::Matrix3d::Identity() - n * n.transpose());
}

Assembly assemble(const Fabric& fab, const VolumeSelection& sel, bool normal_only) {
  const Eigen::Index n_dof = 6 * static_cast<Eigen::Index>(fab.n_particles());
  Assembly as;
  as.xi = Eigen::MatrixXd::Zero(n_dof, 6);
  as.xi_weighted = Eigen::MatrixXd::Zero(n_dof, 6);
  as.diag = Eigen::VectorXd::Zero(n_dof);
  as.h.reserve(144 * fab.n_contacts() + 36 * fab.wall_contacts.size());
  for (std::size_t c = 0; c < fab.n_contacts(); ++c) {
    const Contact& k = fab.contacts[c];
    const Eigen::Vector3d& n = k.normal;
    const auto i = static_cast<std::size_t>(k.i), j = static_cast<std::size_t>(k.j);
    // Arms α = a − δ/2 to the mid-overlap contact point; α_i + α_j = ℓ (header comment).
    const double alpha_i = fab.radius[i] - 0.5 * k.overlap, alpha_j = fab.radius[j] - 0.5 * k.overlap;
    Eigen::Matrix<double, 3, 12> b;  // B_c q = u_i − u_j + α_i n×θ_i + α_j n×θ_j
    b << Eigen::Matrix3d::Identity(), alpha_i * cross_matrix(n), -Eigen::Matrix3d::Identity(), alpha_j * cross_matrix(n);
    const double k_t = (normal_only || k.sliding) ? 0.0 : k.k_t;
    add_contact<12>(as, {i, j}, b, spring(n, k.k_n, k_t), strain_map(k.branch), sel.weight[c]);
  }
  for (std::size_t c = 0; c < fab.wall_contacts.size(); ++c) {
    const WallContact& w = fab.wall_contacts[c];
    // The wall follows the affine strain and does not relax: Δ = ε·l + u_p + (a − δ) n×θ_p, l = (a − δ) n.
    Eigen::Matrix<double, 3, 6> b;
    b << Eigen::Matrix3d::Identity(), w.arm * cross_matrix(w.normal);
    const double k_t = (normal_only || w.sliding) ? 0.0 : w.k_t;
    add_contact<6>(as, {static_cast<std::size_t>(w.particle)}, b, spring(w.normal, w.k_n, k_t), strain_map(w.branch()),
                   sel.wall_weight[c]);
  }
  as.xi_scale = as.xi_scale.cwiseSqrt();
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

/// Block-Jacobi preconditioner: per particle, the inverse of H's diagonal block restricted to the
/// particle's kept DOFs, its eigenvalues clamped at 1e-10 of the largest so that it stays positive
/// definite. Unlike the scalar Jacobi, it is invariant under a rotation of the frame and couples each
/// particle's translations with its rotations (whose diagonal entries scale as α² k).
struct BlockJacobi {
  std::vector<Eigen::Index> offset;  ///< first kept DOF of each block
  std::vector<int> size;             ///< kept DOFs of each block (≤ 6)
  std::vector<Matrix6> inverse;      ///< top-left size × size used

  /// z = M⁻¹ r, column by column.
  void apply(const Eigen::MatrixXd& r, Eigen::MatrixXd& z) const {
    for (std::size_t b = 0; b < size.size(); ++b) {
      const int n = size[b];
      z.middleRows(offset[b], n).noalias() = inverse[b].topLeftCorner(n, n) * r.middleRows(offset[b], n);
    }
  }
};

BlockJacobi block_jacobi(const std::vector<Matrix6>& blocks, const std::vector<Eigen::Index>& map) {
  BlockJacobi pre;
  for (std::size_t p = 0; p < blocks.size(); ++p) {
    std::array<int, 6> local{};
    int n = 0;
    for (int d = 0; d < 6; ++d)
      if (map[6 * p + static_cast<std::size_t>(d)] >= 0) local[static_cast<std::size_t>(n++)] = d;
    if (n == 0) continue;
    Eigen::MatrixXd blk(n, n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) blk(a, b) = blocks[p](local[static_cast<std::size_t>(a)], local[static_cast<std::size_t>(b)]);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(blk);
    const Eigen::VectorXd ev = es.eigenvalues().cwiseMax(1e-10 * es.eigenvalues().maxCoeff());
    Matrix6 inv = Matrix6::Zero();
    inv.topLeftCorner(n, n) = es.eigenvectors() * ev.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
    pre.offset.push_back(map[6 * p + static_cast<std::size_t>(local[0])]);
    pre.size.push_back(n);
    pre.inverse.push_back(inv);
  }
  return pre;
}

/// Preconditioned conjugate gradients (Saad 2003, Alg. 9.1) on all six columns in lock step, so that H
/// is streamed once per iteration for all of them (H·P with P n × 6). H is singular but the system is
/// consistent (Ξ lies in the range of H, header), so CG converges to a solution (at most 10 n iterations;
/// a stagnating residual below 1e3·tol is accepted, as near-floppy networks need); column c stops when
/// ‖r_c‖ ≤ tol·s_c with s_c the size of Ξ's column before cancellations (Assembly::xi_scale), which
/// bounds the error of C relative to the affine scale instead of relative to a nearly cancelled ‖b‖.
Eigen::MatrixXd block_pcg(const SparseMatrix& h, const Eigen::MatrixXd& b, const Vector6& scale,
                          const BlockJacobi& pre, double tol, RelaxedStiffness& out) {
  const Eigen::Index n = b.rows(), m = b.cols();
  // Row-major H and search directions: the product streams each row of H once for all six columns.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> h_rows = h;
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, m), r = b, z(n, m);
  pre.apply(r, z);
  RowMatrix p = z, q(n, m);
  std::array<double, 6> rz{};
  std::array<bool, 6> done{};
  for (Eigen::Index c = 0; c < m; ++c) {
    rz[static_cast<std::size_t>(c)] = r.col(c).dot(z.col(c));
    done[static_cast<std::size_t>(c)] = r.col(c).norm() <= tol * scale[c];
    if (done[static_cast<std::size_t>(c)]) p.col(c).setZero();
  }
  const auto all_done = [&] { return std::all_of(done.begin(), done.begin() + m, [](bool d) { return d; }); };
  const Eigen::Index max_iterations = std::max<Eigen::Index>(1000, 10 * n);
  Eigen::Index it = 0;
  for (; it < max_iterations && !all_done(); ++it) {
    q.noalias() = h_rows * p;
    for (Eigen::Index c = 0; c < m; ++c) {
      const auto k = static_cast<std::size_t>(c);
      if (done[k]) continue;
      const double pq = p.col(c).dot(q.col(c));
      if (!(pq > 0)) {  // p in the null space of H: nothing left to reduce along it
        done[k] = true;
        continue;
      }
      const double alpha = rz[k] / pq;  // α = (r·z)/(p·Hp)
      x.col(c) += alpha * p.col(c);
      r.col(c) -= alpha * q.col(c);
      if (r.col(c).norm() <= tol * scale[c]) done[k] = true;
    }
    pre.apply(r, z);
    for (Eigen::Index c = 0; c < m; ++c) {
      const auto k = static_cast<std::size_t>(c);
      if (done[k]) {
        p.col(c).setZero();
        continue;
      }
      const double rz_new = r.col(c).dot(z.col(c));
      p.col(c) = z.col(c) + (rz_new / rz[k]) * p.col(c);  // β = (r·z)_new/(r·z)_old
      rz[k] = rz_new;
    }
  }
  out.iterations = static_cast<int>(it);
  double worst = 0;
  for (Eigen::Index c = 0; c < m; ++c) worst = std::max(worst, r.col(c).norm() / scale[c]);
  if (!all_done() && worst > 1e3 * tol) {  // stagnation within 1e3 tol (near-floppy networks) is accepted
    throw NumericalError("relaxed stiffness: CG did not converge (residual " + std::to_string(worst) +
                         " of the scale of Xi after " + std::to_string(it) + " iterations)");
  }
  return x;
}

/// Solves H x = Ξ; fills iterations and the residual ‖H x − Ξ‖ relative to the scale of Ξ.
/// Columns below 1e-12 of their scale are round-off of an exactly balanced strain (Bravais lattices): x = 0.
Eigen::MatrixXd solve(const SparseMatrix& h, Eigen::MatrixXd rhs, const Vector6& scale, const BlockJacobi& pre,
                      const RelaxOptions& opt, RelaxedStiffness& out) {
  for (Eigen::Index col = 0; col < rhs.cols(); ++col)
    if (rhs.col(col).norm() <= 1e-12 * scale[col]) rhs.col(col).setZero();
  Eigen::MatrixXd x(rhs.rows(), rhs.cols());
  if (opt.solver == RelaxSolver::kLdlt) {
    SparseMatrix hr = h;
    for (Eigen::Index d = 0; d < hr.rows(); ++d) hr.coeffRef(d, d) *= 1.0 + opt.regularization;  // H + η diag(H)
    Eigen::SimplicialLDLT<SparseMatrix> ldlt(hr);
    if (ldlt.info() != Eigen::Success) throw NumericalError("relaxed stiffness: LDLT factorization of H failed");
    x = ldlt.solve(rhs);
  } else {
    x = block_pcg(h, rhs, scale, pre, opt.tolerance, out);
  }
  for (Eigen::Index col = 0; col < rhs.cols(); ++col)
    if (scale[col] > 0) out.residual = std::max(out.residual, (h * x.col(col) - rhs.col(col)).norm() / scale[col]);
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
  std::vector<Matrix6> blocks(fab.n_particles(), Matrix6::Zero());  // H's diagonal 6×6 blocks
  for (const auto& t : as.h) {
    const Eigen::Index r = map[static_cast<std::size_t>(t.row())], s = map[static_cast<std::size_t>(t.col())];
    if (r >= 0 && s >= 0) kept.emplace_back(r, s, t.value());
    if (t.row() / 6 == t.col() / 6) blocks[static_cast<std::size_t>(t.row() / 6)](t.row() % 6, t.col() % 6) += t.value();
  }
  SparseMatrix h(n_kept, n_kept);
  h.setFromTriplets(kept.begin(), kept.end());
  const Eigen::MatrixXd xi = reduce_rows(as.xi, map, n_kept);
  const Eigen::MatrixXd xi_w = reduce_rows(as.xi_weighted, map, n_kept);
  Matrix6 corr = Matrix6::Zero();
  if (n_kept > 0) {
    const BlockJacobi pre = opt.solver == RelaxSolver::kLdlt ? BlockJacobi{} : block_jacobi(blocks, map);
    const Eigen::MatrixXd x = solve(h, xi, as.xi_scale, pre, opt, out);
    corr = xi_w.transpose() * x / sel.volume;  // (1/V) Ξ_wᵀ H⁺ Ξ
  }
  out.correction = 0.5 * (corr + corr.transpose());
  const Matrix6 affine = as.a_weighted / sel.volume;  // C_affine = A_w / V (Mandel)
  out.affine = from_mandel(affine);
  out.relaxed = from_mandel(affine - out.correction);
  return out;
}

}  // namespace gw::analysis
