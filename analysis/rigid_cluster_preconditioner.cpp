#include "analysis/rigid_cluster_preconditioner.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "common/errors.h"

namespace gw::analysis {
namespace {

/// Pseudo-inverse of a diagonal block of H on its kept DOFs: eigenvalues ≤ 1e-12 of the largest are the
/// particle's own zero modes (motions of the particle alone that stretch no spring, exact null vectors
/// of H) and are left out, so that round-off along them is not amplified.
Eigen::MatrixXd block_inverse(const Eigen::MatrixXd& block, const std::vector<std::uint8_t>& kept) {
  std::vector<Eigen::Index> local;
  for (std::size_t d = 0; d < kept.size(); ++d)
    if (kept[d]) local.push_back(static_cast<Eigen::Index>(d));
  const auto n = static_cast<Eigen::Index>(local.size());
  Eigen::MatrixXd inv = Eigen::MatrixXd::Zero(block.rows(), block.cols());
  if (n == 0) return inv;
  Eigen::MatrixXd b(n, n);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < n; ++c) b(r, c) = block(local[static_cast<std::size_t>(r)], local[static_cast<std::size_t>(c)]);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(b);
  const double cut = 1e-12 * es.eigenvalues().maxCoeff();
  const Eigen::VectorXd inv_ev = es.eigenvalues().unaryExpr([cut](double e) { return e > cut ? 1.0 / e : 0.0; });
  const Eigen::MatrixXd bi = es.eigenvectors() * inv_ev.asDiagonal() * es.eigenvectors().transpose();
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < n; ++c) inv(local[static_cast<std::size_t>(r)], local[static_cast<std::size_t>(c)]) = bi(r, c);
  return inv;
}

/// Groups of ≈ target particles: the cells of a grid over the box; returns the group of each particle
/// and sets n_groups (empty cells get no group).
std::vector<std::int32_t> grid_groups(const std::vector<Eigen::Vector3d>& position, const Eigen::Vector3d& lo,
                                      const Eigen::Vector3d& hi, int target, std::size_t& n_groups) {
  const std::size_t n = position.size();
  const Eigen::Vector3d extent = hi - lo;
  const double edge = std::cbrt(target * extent.prod() / static_cast<double>(n));  // (m V / N)^(1/3)
  std::array<long, 3> cells{};
  for (int k = 0; k < 3; ++k) cells[static_cast<std::size_t>(k)] = std::max(1L, std::lround(extent[k] / edge));
  std::vector<std::int32_t> id(static_cast<std::size_t>(cells[0] * cells[1] * cells[2]), -1), group(n);
  n_groups = 0;
  for (std::size_t p = 0; p < n; ++p) {
    long c = 0;
    for (int a = 2; a >= 0; --a) {
      const long na = cells[static_cast<std::size_t>(a)];
      const double s = (position[p][a] - lo[a]) / extent[a] * static_cast<double>(na);
      c = c * na + std::clamp(static_cast<long>(std::floor(s)), 0L, na - 1);
    }
    std::int32_t& g = id[static_cast<std::size_t>(c)];
    if (g < 0) g = static_cast<std::int32_t>(n_groups++);
    group[p] = g;
  }
  return group;
}

/// Prolongation of one particle, q_p = P_p (t_A, ω_A): P_p = [[I, −[d]×], [0, I]], d = x_p − x_A.
Matrix6 prolongation(const Eigen::Vector3d& d) {
  Matrix6 p = Matrix6::Identity();
  p.block<3, 3>(0, 3) << 0, d[2], -d[1], -d[2], 0, d[0], d[1], -d[0], 0;  // −[d]× ω = ω × d
  return p;
}

}  // namespace

RigidClusterPreconditioner::RigidClusterPreconditioner(const ContactHessian& h, const std::vector<Matrix6>& blocks,
                                                       const std::vector<std::uint8_t>& kept,
                                                       const std::vector<Eigen::Vector3d>& position,
                                                       const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                                       const RigidClusterOptions& opt)
    : h_(h), omega_(opt.omega) {
  const std::size_t n = h.n_particles();
  mask_.resize(n);
  for (std::size_t p = 0; p < n; ++p)
    for (int d = 0; d < 6; ++d) mask_[p].row(d).setConstant(kept[6 * p + static_cast<std::size_t>(d)] ? 1.0 : 0.0);
  particle_inverse_.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const std::vector<std::uint8_t> k(&kept[6 * p], &kept[6 * p] + 6);
    particle_inverse_[p] = block_inverse(blocks[p], k);
  }
  if (opt.cluster_particles <= 0 || n < 2 * static_cast<std::size_t>(opt.cluster_particles)) return;
  const std::size_t cap = std::max<std::size_t>(1, static_cast<std::size_t>(std::max(opt.max_clusters, 1)));
  const int per_cluster = std::max(opt.cluster_particles, static_cast<int>((n + cap - 1) / cap));
  cluster_ = grid_groups(position, lo, hi, per_cluster, n_clusters_);
  build_coarse(position);
}

void RigidClusterPreconditioner::build_coarse(const std::vector<Eigen::Vector3d>& position) {
  std::vector<Eigen::Vector3d> centre(n_clusters_, Eigen::Vector3d::Zero());
  std::vector<double> count(n_clusters_, 0.0);
  for (std::size_t p = 0; p < cluster_.size(); ++p) {
    centre[static_cast<std::size_t>(cluster_[p])] += position[p];
    count[static_cast<std::size_t>(cluster_[p])] += 1;
  }
  for (std::size_t c = 0; c < n_clusters_; ++c) centre[c] /= count[c];
  offset_.resize(cluster_.size());
  for (std::size_t p = 0; p < cluster_.size(); ++p) offset_[p] = position[p] - centre[static_cast<std::size_t>(cluster_[p])];
  // H_c = Σ_c (B_c P)ᵀ K_c (B_c P), P without the rows of dropped and pinned DOFs: inside a cluster
  // B_c P = 0 up to round-off (a rigid motion) unless the contact crosses a periodic face or touches a
  // pinned DOF.
  const auto masked_prolongation = [this](std::size_t p) -> Matrix6 {
    return mask_[p].col(0).asDiagonal() * prolongation(offset_[p]);
  };
  std::vector<Eigen::Triplet<double>> t;
  // Cluster 0 is left out of the coarse space (its 6 DOFs decoupled, identity): this removes the rigid
  // motions of the whole packing (translations of a periodic packing), exact zero modes of H_c whose
  // round-off the factorization would otherwise amplify, and costs 6 of 6 n_clusters coarse DOFs.
  const auto add = [&t](std::int32_t a, std::int32_t b, const Matrix6& m) {
    if (a == 0 || b == 0) return;
    for (int r = 0; r < 6; ++r)
      for (int s = 0; s < 6; ++s) t.emplace_back(6 * a + r, 6 * b + s, m(r, s));
  };
  for (int d = 0; d < 6; ++d) t.emplace_back(d, d, 1.0);
  for (const HessianContact& c : h_.contacts()) {
    const Eigen::Matrix3d k = contact_spring(c.n, c.k_n, c.k_t);
    const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    const Eigen::Matrix<double, 3, 6> gi = contact_map(c.n, c.alpha_i, 1.0) * masked_prolongation(i);
    const Eigen::Matrix<double, 3, 6> gj = contact_map(c.n, c.alpha_j, -1.0) * masked_prolongation(j);
    const std::int32_t a = cluster_[i], b = cluster_[j];
    if (a == b) {
      const Eigen::Matrix<double, 3, 6> g = gi + gj;
      if (g.norm() > 1e-9 * gi.norm()) add(a, a, g.transpose() * k * g);
      continue;
    }
    add(a, a, gi.transpose() * k * gi);
    add(a, b, gi.transpose() * k * gj);
    add(b, a, gj.transpose() * k * gi);
    add(b, b, gj.transpose() * k * gj);
  }
  for (const HessianWall& w : h_.walls()) {
    const auto p = static_cast<std::size_t>(w.p);
    const Eigen::Matrix<double, 3, 6> g = contact_map(w.n, w.arm, 1.0) * masked_prolongation(p);
    add(cluster_[p], cluster_[p], g.transpose() * contact_spring(w.n, w.k_n, w.k_t) * g);
  }
  const auto nc = 6 * static_cast<Eigen::Index>(n_clusters_);
  Eigen::SparseMatrix<double> hc(nc, nc);
  hc.setFromTriplets(t.begin(), t.end());
  const double d_max = hc.diagonal().maxCoeff();
  for (Eigen::Index d = 6; d < nc; ++d) {  // other zero modes: H_c + 1e-6 diag(H_c); empty rows (loose DOFs): d_max
    const double v = hc.coeff(d, d);
    hc.coeffRef(d, d) = v > 1e-14 * d_max ? v * (1 + 1e-6) : d_max;
  }
  coarse_.compute(hc);
  if (coarse_.info() != Eigen::Success) throw NumericalError("relaxed stiffness: LDLT of the coarse cluster matrix failed");
}

void RigidClusterPreconditioner::mask(DofColumns& x) const {
  for (std::size_t p = 0; p < x.size(); ++p) x[p].array() *= mask_[p].array();
}

void RigidClusterPreconditioner::smooth(const DofColumns& r, DofColumns& z, double scale) const {
  for (std::size_t p = 0; p < r.size(); ++p) z[p].noalias() += scale * (particle_inverse_[p] * r[p]);
}

void RigidClusterPreconditioner::coarse_correct(const DofColumns& r, DofColumns& z) const {
  Eigen::MatrixXd rc = Eigen::MatrixXd::Zero(6 * static_cast<Eigen::Index>(n_clusters_), 6);
  for (std::size_t p = 0; p < r.size(); ++p)  // Pᵀ r: (Σ r_u, Σ d × r_u + r_θ)
    rc.middleRows<6>(6 * cluster_[p]).noalias() += prolongation(offset_[p]).transpose() * mask_[p].cwiseProduct(r[p]);
  rc.topRows<6>().setZero();  // cluster 0: not in the coarse space
  const Eigen::MatrixXd xc = coarse_.solve(rc);
  for (std::size_t p = 0; p < z.size(); ++p)
    z[p].noalias() += mask_[p].cwiseProduct(prolongation(offset_[p]) * xc.middleRows<6>(6 * cluster_[p]));
}

void RigidClusterPreconditioner::apply(const DofColumns& r, DofColumns& z) const {
  z.resize(r.size());
  if (n_clusters_ == 0) {  // block Jacobi alone: z = S r (CG is invariant to the scale ω)
    for (std::size_t p = 0; p < r.size(); ++p) z[p].noalias() = particle_inverse_[p] * r[p];
    return;
  }
  std::fill(z.begin(), z.end(), DofBlock::Zero());
  smooth(r, z, omega_);

  auto& res = scratch_r_;
  auto& hz = scratch_y_;
  res.resize(r.size());
  h_.apply(z, hz);
  for (std::size_t p = 0; p < r.size(); ++p) res[p] = mask_[p].cwiseProduct(r[p] - hz[p]);
  coarse_correct(res, z);
  h_.apply(z, hz);
  for (std::size_t p = 0; p < r.size(); ++p) res[p] = mask_[p].cwiseProduct(r[p] - hz[p]);
  smooth(res, z, omega_);
}

}  // namespace gw::analysis
