#include "analysis/relaxed_stiffness.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include "analysis/contact_hessian.h"
#include "common/contact_geometry.h"
#include "common/errors.h"

namespace gw::analysis {
namespace {

using Row6 = Eigen::Matrix<double, 1, 6>;
using SparseMatrix = Eigen::SparseMatrix<double>;

/// The right-hand sides and the affine matrices (header comment), particles in the operator's order.
struct Assembly {
  Matrix6 a_weighted = Matrix6::Zero();  ///< A_w = Σ w_c L_cᵀ K_c L_c
  DofColumns xi;                         ///< Ξ = Σ B_cᵀ K_c L_c
  DofColumns xi_weighted;                ///< Ξ_w = Σ w_c B_cᵀ K_c L_c
  Row6 xi_scale = Row6::Zero();          ///< per column √(Σ_c ‖B_cᵀK_cL_c‖²): the size of Ξ without cancellations
  bool uniform = true;                   ///< every weight is 1: Ξ_w = Ξ, the energy form applies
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

/// Adds the part B_pᵀ K L of one contact end (particle p, kinematic map b) with weight w.
void add_end(Assembly& as, std::int32_t p, const Eigen::Matrix<double, 3, 6>& b, const Eigen::Matrix3d& k,
             const Eigen::Matrix<double, 3, 6>& l, double w) {
  const Matrix6 xi_c = b.transpose() * k * l;
  as.xi[static_cast<std::size_t>(p)] += xi_c;
  as.xi_weighted[static_cast<std::size_t>(p)] += w * xi_c;
  as.xi_scale += xi_c.colwise().squaredNorm();
}

Assembly assemble(const Fabric& fab, const VolumeSelection& sel, const std::vector<std::int32_t>& order,
                  bool normal_only, bool prestress) {
  Assembly as;
  as.xi.assign(fab.n_particles(), DofBlock::Zero());
  as.xi_weighted = as.xi;
  for (std::size_t c = 0; c < fab.n_contacts(); ++c) {
    const Contact& k = fab.contacts[c];
    const double w = sel.weight[c];
    const double a_i = pair_lever_arm(fab.radius[static_cast<std::size_t>(k.i)], k.overlap);  // α = a − δ/2
    const double a_j = pair_lever_arm(fab.radius[static_cast<std::size_t>(k.j)], k.overlap);
    const std::array<double, 3> n{{k.normal[0], k.normal[1], k.normal[2]}};
    const Eigen::Matrix3d kc = contact_spring(n, k.k_n, (normal_only || k.sliding) ? 0.0 : k.k_t);
    const Eigen::Matrix<double, 3, 6> l = strain_map(k.branch);
    as.a_weighted += w * l.transpose() * kc * l;
    add_end(as, order[static_cast<std::size_t>(k.i)], contact_map(n, a_i, 1.0), kc, l, w);
    add_end(as, order[static_cast<std::size_t>(k.j)], contact_map(n, a_j, -1.0), kc, l, w);
    as.uniform = as.uniform && w == 1.0;
    if (!prestress) continue;
    const double f_over_l = k.f_n / k.branch.norm();
    // C^f: Lᵀ (f_n/ℓ) n⊗n L (the Mandel form of (1/V) f_n ℓ n n n n, since n·E_I·l = ℓ (n⊗n)_I); the
    // geometric spring k_g P = −(f_n/ℓ) P on d = u_i − u_j + ε·l couples the translations to ε (header).
    as.a_weighted += w * f_over_l * l.transpose() * contact_spring(n, 1.0, 0.0) * l;
    const Eigen::Matrix3d kg = contact_spring(n, 0.0, -f_over_l);
    const Eigen::Matrix<double, 3, 6> u_map = contact_map(n, 0.0, 1.0);  // B_u: the translation of i
    add_end(as, order[static_cast<std::size_t>(k.i)], u_map, kg, l, w);
    add_end(as, order[static_cast<std::size_t>(k.j)], -u_map, kg, l, w);
  }
  for (std::size_t c = 0; c < fab.wall_contacts.size(); ++c) {
    // The wall follows the affine strain and does not relax: Δ = ε·l + u_p + (a − δ) n×θ_p, l = (a − δ) n.
    const WallContact& wc = fab.wall_contacts[c];
    const double w = sel.wall_weight[c];
    const std::array<double, 3> n{{wc.normal[0], wc.normal[1], wc.normal[2]}};
    const Eigen::Matrix3d kc = contact_spring(n, wc.k_n, (normal_only || wc.sliding) ? 0.0 : wc.k_t);
    const Eigen::Matrix<double, 3, 6> l = strain_map(wc.branch());
    as.a_weighted += w * l.transpose() * kc * l;
    add_end(as, order[static_cast<std::size_t>(wc.particle)], contact_map(n, wc.arm, 1.0), kc, l, w);
    as.uniform = as.uniform && w == 1.0;
  }
  as.xi_scale = as.xi_scale.cwiseSqrt();
  return as;
}

/// Kept DOFs (1) and dropped ones (0: exact zero rows of H, diagonal ≤ 1e-14 of the largest).
std::vector<std::uint8_t> kept_dofs(const std::vector<Matrix6>& blocks, RelaxedStiffness& out) {
  double d_max = 0;
  for (const Matrix6& b : blocks) d_max = std::max(d_max, b.diagonal().maxCoeff());
  std::vector<std::uint8_t> kept(6 * blocks.size(), 0);
  for (std::size_t p = 0; p < blocks.size(); ++p) {
    for (int d = 0; d < 6; ++d) kept[6 * p + static_cast<std::size_t>(d)] = blocks[p](d, d) > 1e-14 * d_max;
    if (!kept[6 * p] && !kept[6 * p + 1] && !kept[6 * p + 2]) ++out.n_rattlers;
  }
  out.n_dof = static_cast<std::size_t>(std::count(kept.begin(), kept.end(), std::uint8_t{1}));
  out.n_dropped = kept.size() - out.n_dof;
  return kept;
}

/// Pins (marks as not kept) the tangential translations of the particles touching a pair of opposite
/// walls when either wall of the pair holds no tangential spring (header); returns the number pinned.
std::size_t pin_wall_particles(const ContactHessian& h, std::vector<std::uint8_t>& kept) {
  std::size_t n_pinned = 0;
  for (int a = 0; a < 3; ++a) {
    std::array<double, 2> count{}, k_t{};  // [0] lower wall (n along +a), [1] upper wall
    for (const HessianWall& w : h.walls())
      if (std::abs(w.n[static_cast<std::size_t>(a)]) > 0.5) {
        const std::size_t side = w.n[static_cast<std::size_t>(a)] > 0 ? 0 : 1;
        count[side] += 1;
        k_t[side] += w.k_t;
      }
    if (count[0] == 0 || count[1] == 0 || (k_t[0] > 0 && k_t[1] > 0)) continue;
    for (const HessianWall& w : h.walls()) {
      if (!(std::abs(w.n[static_cast<std::size_t>(a)]) > 0.5)) continue;
      for (int t = 0; t < 3; ++t) {
        std::uint8_t& k = kept[6 * static_cast<std::size_t>(w.p) + static_cast<std::size_t>(t)];
        if (t != a && k) k = 0, ++n_pinned;  // q_t = 0: the particle follows the affine displacement along the wall
      }
    }
  }
  return n_pinned;
}

/// Column-wise dot products aᵀb of two sets of six columns.
Row6 dots(const DofColumns& a, const DofColumns& b) {
  Row6 s = Row6::Zero();
  for (std::size_t p = 0; p < a.size(); ++p) s += a[p].cwiseProduct(b[p]).colwise().sum();
  return s;
}

/// The six columns' Gram matrix aᵀb.
Matrix6 gram(const DofColumns& a, const DofColumns& b) {
  Matrix6 s = Matrix6::Zero();
  for (std::size_t p = 0; p < a.size(); ++p) s.noalias() += a[p].transpose() * b[p];
  return s;
}

/// The operator of the CG loop: q = H p, z = M⁻¹ r. M⁻¹ is zero on the dropped and pinned DOFs (rows and
/// columns), so z, p and x stay zero there; r may collect values there, which no product reads.
struct Operator {
  const ContactHessian& h;
  const RigidClusterPreconditioner& pre;

  void hessian(const DofColumns& p, DofColumns& q) const { h.apply(p, q); }
  void precondition(const DofColumns& r, DofColumns& z) const { pre.apply(r, z); }
};

/// Energy-norm error of block CG (header): the sum S of each column's last kWindow decrements of
/// ‖e_c‖²_H, extrapolated by the ratio q of two successive window sums, S/(1 − q) (a geometric tail).
class ErrorEstimate {
 public:
  static constexpr int kWindow = 10;
  void push(const Row6& term) {
    terms_.push_back(term);
    if (terms_.size() > 2 * kWindow) terms_.pop_front();
  }
  /// Estimated ‖e‖²_H per column (infinite until two windows are filled).
  Row6 value() const {
    if (terms_.size() < 2 * kWindow) return Row6::Constant(std::numeric_limits<double>::infinity());
    Row6 prev = Row6::Zero(), last = Row6::Zero();
    for (std::size_t j = 0; j < terms_.size(); ++j) (j < kWindow ? prev : last) += terms_[j];
    Row6 e;
    for (int c = 0; c < 6; ++c) {
      const double q = prev[c] > 0 ? std::min(last[c] / prev[c], 0.99) : 0.0;
      e[c] = last[c] / (1 - q);
    }
    return e;
  }

 private:
  std::deque<Row6> terms_;
};

/// Pseudo-inverse of a symmetric positive semidefinite 6×6 matrix (eigenvalues ≤ 1e-13 of the largest: 0).
/// Throws gw::NumericalError for an eigenvalue below −1e-10 of the largest: PᵀHP of an indefinite H (a
/// packing that the prestress makes unstable), whose directions of negative curvature the cut would
/// otherwise drop silently (round-off of a semidefinite H stays near −1e-16).
Matrix6 pseudo_inverse(const Matrix6& a) {
  const Eigen::SelfAdjointEigenSolver<Matrix6> es(a);
  if (es.eigenvalues().minCoeff() < -1e-10 * std::abs(es.eigenvalues().maxCoeff()))
    throw NumericalError("relaxed stiffness: the Hessian has negative curvature (eigenvalue ratio " +
                         std::to_string(es.eigenvalues().minCoeff() / std::abs(es.eigenvalues().maxCoeff())) +
                         "): with the prestress the packing is unstable at fixed strain, the relaxed tensor is undefined");
  const double cut = 1e-13 * std::max(es.eigenvalues().maxCoeff(), 0.0);
  const Vector6 inv = es.eigenvalues().unaryExpr([cut](double e) { return e > cut ? 1.0 / e : 0.0; });
  return es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

/// y_p ← y_p + x_p m for every particle (six columns mixed by the 6×6 matrix m).
void add_product(DofColumns& y, const DofColumns& x, const Matrix6& m) {
  for (std::size_t i = 0; i < y.size(); ++i) y[i].noalias() += x[i] * m;
}

/// P ← an orthonormal basis of span(P) (Euclidean), dependent directions replaced by zero columns:
/// P W with W = D V Λ^(−½), D scaling each column to unit length and D PᵀP D = V Λ Vᵀ (eigenvalues ≤
/// 1e-12 of the largest dropped). The scaling D makes the rank decision about linear dependence only, not
/// about the columns' sizes, which differ by orders of magnitude once some columns have converged.
void orthonormalize(DofColumns& p) {
  const Matrix6 g = gram(p, p);
  Vector6 d;
  for (int c = 0; c < 6; ++c) d[c] = g(c, c) > 0 ? 1.0 / std::sqrt(g(c, c)) : 0.0;
  const Eigen::SelfAdjointEigenSolver<Matrix6> es(d.asDiagonal() * g * d.asDiagonal());
  const double cut = 1e-12 * std::max(es.eigenvalues().maxCoeff(), 0.0);
  const Vector6 s = es.eigenvalues().unaryExpr([cut](double e) { return e > cut ? 1.0 / std::sqrt(e) : 0.0; });
  const Matrix6 w = d.asDiagonal() * es.eigenvectors() * s.asDiagonal();
  for (DofBlock& b : p) b = (b * w).eval();
}

/// Block preconditioned conjugate gradients on the six columns together (O'Leary 1980, Linear Algebra
/// Appl. 29, 293; breakdown-free form with an orthonormalized search block, Ji & Li 2017, Comput. Math.
/// Appl. 73, 1482): the search space of every column is the block Krylov space of all six, which resolves
/// isolated small eigenvalues of the preconditioned H up to six at a time. H is singular but the system is
/// consistent (Ξ lies in the range of H, header). Galerkin: Xᵀ R = 0, hence Eᵀ H E = Bᵀ X* − Bᵀ X and the
/// step k lowers it by (PᵀR)ᵀ (PᵀHP)⁺ (PᵀR); the diagonal of that decrement feeds ErrorEstimate, and the
/// loop stops when every column's estimated ‖e_c‖²_H is ≤ target_c (returned in `energy_error`).
DofColumns block_pcg(const Operator& op, const DofColumns& b, const Row6& target, std::size_t n_dof,
                     Row6& energy_error, RelaxedStiffness& out) {
  DofColumns x(b.size(), DofBlock::Zero()), r = b, z, q;
  op.precondition(r, z);
  DofColumns p = z;
  orthonormalize(p);
  const std::size_t max_iterations = std::max<std::size_t>(1000, 10 * n_dof);
  ErrorEstimate estimate;
  std::size_t it = 0;
  energy_error = Row6::Constant(std::numeric_limits<double>::infinity());
  const auto converged = [&] { return (energy_error.array() <= target.array()).all(); };
  if (gram(p, p).trace() == 0) energy_error.setZero();  // B = 0: X = 0
  for (; it < max_iterations && !converged(); ++it) {
    op.hessian(p, q);
    const Matrix6 ptq_inv = pseudo_inverse(gram(p, q));
    const Matrix6 ptr = gram(p, r);
    const Matrix6 alpha = ptq_inv * ptr;  // α = (PᵀHP)⁺ PᵀR
    add_product(x, p, alpha);
    add_product(r, q, -alpha);
    estimate.push((ptr.transpose() * alpha).diagonal().transpose());  // decrement of ‖e_c‖²_H
    energy_error = estimate.value();
    op.precondition(r, z);
    const Matrix6 beta = -ptq_inv * gram(q, z);  // β = −(PᵀHP)⁺ (HP)ᵀZ: P_new ⊥_H P
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = z[i] + p[i] * beta;
    orthonormalize(p);
  }
  out.iterations = static_cast<int>(it);
  if (!converged())
    throw NumericalError("relaxed stiffness: CG did not converge (energy error " +
                         std::to_string((energy_error.array() / target.array()).maxCoeff()) + " of the target after " +
                         std::to_string(it) + " iterations)");
  return x;
}

/// Particle positions in the operator's order [m].
std::vector<Eigen::Vector3d> ordered_positions(const Fabric& fab, const std::vector<std::int32_t>& order) {
  std::vector<Eigen::Vector3d> pos(fab.n_particles());
  for (std::size_t p = 0; p < pos.size(); ++p) pos[static_cast<std::size_t>(order[p])] = fab.position[p];
  return pos;
}

/// Largest ‖b_c − H x_c‖ / s_c.
double relative_residual(const DofColumns& b, const DofColumns& hx, const Row6& scale) {
  Row6 r2 = Row6::Zero();
  for (std::size_t p = 0; p < b.size(); ++p) r2 += (b[p] - hx[p]).colwise().squaredNorm();
  double worst = 0;
  for (int c = 0; c < 6; ++c)
    if (scale[c] > 0) worst = std::max(worst, std::sqrt(r2[c]) / scale[c]);
  return worst;
}

/// V × the correction by CG: the energy form for uniform weights, Ξ_wᵀX otherwise (header, accuracy).
Matrix6 correction_cg(const Fabric& fab, const ContactHessian& h, const Assembly& as, const DofColumns& b,
                      const std::vector<Matrix6>& blocks, const std::vector<std::uint8_t>& kept,
                      const std::vector<std::int32_t>& order,
                      const RelaxOptions& opt, RelaxedStiffness& out) {
  const RigidClusterPreconditioner pre(h, blocks, kept, ordered_positions(fab, order), fab.lo, fab.hi,
                                       opt.preconditioner);
  out.n_clusters = pre.n_clusters();
  const Operator op{h, pre};
  const double a_max = as.a_weighted.diagonal().maxCoeff();
  const double eps = opt.tolerance;
  const Row6 target = Row6::Constant((as.uniform ? eps : eps * eps) * a_max);  // ‖e_c‖²_H ≤ ε A_max or ε² A_max
  Row6 energy_error;
  const DofColumns x = block_pcg(op, b, target, out.n_dof, energy_error, out);
  DofColumns hx;
  op.hessian(x, hx);
  pre.mask(hx);  // H x on the fluctuation space (kept DOFs)
  out.residual = relative_residual(b, hx, as.xi_scale);
  if (!(a_max > 0)) return gram(as.xi_weighted, x);
  if (as.uniform) {
    out.error_estimate = energy_error.maxCoeff() / a_max;  // |ΔC_ab| ≤ ‖e_a‖_H ‖e_b‖_H / V
    return gram(x, b) + gram(b, x) - gram(x, hx);           // Ξᵀ X + Xᵀ Ξ − Xᵀ H X
  }
  out.error_estimate = std::sqrt(energy_error.maxCoeff() / a_max);  // |ΔC_ab| ≤ (A_w,aa)^½ ‖e_b‖_H / V
  return gram(as.xi_weighted, x);
}

/// The kept rows of six columns (or of one 6N vector) as a dense matrix.
Eigen::MatrixXd kept_rows(const DofColumns& x, const std::vector<std::uint8_t>& kept) {
  Eigen::MatrixXd m(std::count(kept.begin(), kept.end(), std::uint8_t{1}), 6);
  Eigen::Index r = 0;
  for (std::size_t d = 0; d < kept.size(); ++d)
    if (kept[d]) m.row(r++) = x[d / 6].row(static_cast<Eigen::Index>(d % 6));
  return m;
}

/// V × the correction by sparse LDLᵀ of the kept part of H + η diag(H).
Matrix6 correction_ldlt(const ContactHessian& h, const Assembly& as, const DofColumns& b,
                        const std::vector<std::uint8_t>& kept, const RelaxOptions& opt, RelaxedStiffness& out) {
  const auto n_kept = static_cast<Eigen::Index>(out.n_dof);
  std::vector<Eigen::Triplet<double>> sel;
  for (std::size_t d = 0, r = 0; d < kept.size(); ++d)
    if (kept[d]) sel.emplace_back(static_cast<Eigen::Index>(r++), static_cast<Eigen::Index>(d), 1.0);
  SparseMatrix s(n_kept, static_cast<Eigen::Index>(kept.size()));
  s.setFromTriplets(sel.begin(), sel.end());
  const SparseMatrix full = h.assemble();
  SparseMatrix hr = s * full * s.transpose();
  for (Eigen::Index d = 0; d < n_kept; ++d) hr.coeffRef(d, d) *= 1.0 + opt.regularization;  // H + η diag(H)
  const Eigen::SimplicialLDLT<SparseMatrix> ldlt(hr);
  if (ldlt.info() != Eigen::Success) throw NumericalError("relaxed stiffness: LDLT factorization of H failed");
  // An indefinite H (the prestress making the packing unstable, see pseudo_inverse()) has a negative pivot.
  if (ldlt.vectorD().minCoeff() < -1e-10 * ldlt.vectorD().cwiseAbs().maxCoeff())
    throw NumericalError("relaxed stiffness: the Hessian has a negative pivot: with the prestress the packing is "
                         "unstable at fixed strain, the relaxed tensor is undefined");
  const Eigen::MatrixXd br = kept_rows(b, kept);
  const Eigen::MatrixXd x = ldlt.solve(br);
  const Eigen::MatrixXd res = br - hr * x;
  for (int c = 0; c < 6; ++c)
    if (as.xi_scale[c] > 0) out.residual = std::max(out.residual, res.col(c).norm() / as.xi_scale[c]);
  return kept_rows(as.xi_weighted, kept).transpose() * x;
}

}  // namespace

RelaxedStiffness relaxed_stiffness(const Fabric& fab, const AveragingVolume& vol, const RelaxOptions& opt) {
  if (fab.contacts.empty()) throw InputError("", "fabric", "the packing has no contacts");
  const VolumeSelection sel = select_volume(fab, vol);
  const std::vector<std::int32_t> order = spatial_order(fab);
  const ContactHessian h(fab, opt.normal_only, order, opt.prestress);
  const Assembly as = assemble(fab, sel, order, opt.normal_only, opt.prestress);
  RelaxedStiffness out;
  if (opt.prestress) out.initial_stress = initial_stress(fab, sel);
  out.volume = sel.volume;
  out.rho_bulk = sel.mass / sel.volume;  // ρ_bulk = Σ m / V
  const std::vector<Matrix6> blocks = h.diagonal_blocks();
  std::vector<std::uint8_t> kept = kept_dofs(blocks, out);
  if (opt.pin_walls) out.n_pinned = pin_wall_particles(h, kept);
  out.n_dof -= out.n_pinned;
  // Right-hand side b = Ξ on the kept DOFs; columns below 1e-12 of their scale are round-off of an
  // exactly balanced strain (Bravais lattices): x = 0.
  DofColumns b = as.xi;
  for (std::size_t p = 0; p < b.size(); ++p)
    for (int d = 0; d < 6; ++d)
      if (!kept[6 * p + static_cast<std::size_t>(d)]) b[p].row(d).setZero();
  const Row6 b_norm = dots(b, b).cwiseSqrt();
  for (int c = 0; c < 6; ++c)
    if (b_norm[c] <= 1e-12 * as.xi_scale[c])
      for (DofBlock& blk : b) blk.col(c).setZero();
  Matrix6 corr = Matrix6::Zero();
  if (out.n_dof > 0)
    corr = opt.solver == RelaxSolver::kLdlt ? correction_ldlt(h, as, b, kept, opt, out)
                                            : correction_cg(fab, h, as, b, blocks, kept, order, opt, out);
  corr /= sel.volume;  // (1/V) Ξ_wᵀ H⁺ Ξ
  out.correction = 0.5 * (corr + corr.transpose());
  const Matrix6 affine = as.a_weighted / sel.volume;  // C_affine = A_w / V (Mandel)
  out.affine = from_mandel(affine);
  out.relaxed = from_mandel(affine - out.correction);
  return out;
}

}  // namespace gw::analysis
