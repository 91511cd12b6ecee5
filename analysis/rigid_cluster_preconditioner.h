#pragma once
/// \file rigid_cluster_preconditioner.h
/// Two-level preconditioner for the contact Hessian H (contact_hessian.h): a block-Jacobi smoother
/// and a coarse space of rigid clusters.
///
/// The particles are grouped into clusters A (cells of a grid over the box, ≈ cluster_particles each).
/// A coarse DOF is a rigid motion of one cluster, translation t_A and rotation ω_A about the cluster
/// centre x_A: u_p = t_A + ω_A × (x_p − x_A), θ_p = ω_A (the prolongation P). Rigid motions are the
/// near-null space of H (they leave every contact inside the cluster unstretched), the coarse space of
/// smoothed-aggregation multigrid for elasticity (Vaněk, Mandel & Brezina 1996, Computing 56, 179) and of
/// rigid-body-mode deflation (Jönsthövel et al. 2009, CMES 47, 97). The coarse matrix H_c = Pᵀ H P is
/// assembled from the contacts between clusters only (B_c P = 0 inside a cluster) and factored by sparse
/// LDLᵀ; the rigid motions of the whole packing are removed by leaving cluster 0 out, other zero modes
/// (loose clusters) are regularized by a relative diagonal shift of 1e-6 (a preconditioner needs no more).
/// One application (symmetric two-level cycle, Saad 2003, Iterative Methods for Sparse Linear Systems,
/// ch. 13):
///   z = ω S r;  z += P H_c⁻¹ Pᵀ (r − H z);  z += ω S (r − H z)
/// with S the pseudo-inverse of H's 6×6 diagonal blocks on the kept DOFs. H ≤ 2 D (per contact,
/// ‖K^½(B_i v_i + B_j v_j)‖² ≤ 2 ‖K^½B_i v_i‖² + 2 ‖K^½B_j v_j‖²), so ω < 1 makes the smoother
/// convergent and the cycle symmetric positive definite, as CG requires.
#include <cstdint>
#include <vector>

#include <Eigen/SparseCholesky>

#include "analysis/contact_hessian.h"

namespace gw::analysis {

/// Options of RigidClusterPreconditioner.
struct RigidClusterOptions {
  int cluster_particles = 64;  ///< target particles per cluster; ≤ 0 disables the coarse level (block Jacobi only) [1]
  /// Clusters grow beyond cluster_particles so that there are at most this many: the coarse matrix's
  /// simplicial LDLᵀ fills in like a 3-D grid's, and at 1728 clusters (100 000 particles, 64 each) its
  /// factorization and solves took 80 % of the time; 343 clusters of ~290 cost 5× less in all (40
  /// instead of 33 iterations; docs/benchmarks.md) [1]
  int max_clusters = 400;
  double omega = 0.9;          ///< smoother damping ω, in (0, 1) [1]
};

/// z = M⁻¹ r for the six columns; DOFs with kept[6p + d] == 0 (exact zero rows of H, pinned DOFs) stay zero.
class RigidClusterPreconditioner {
 public:
  /// Builds the smoother and (unless disabled) the coarse level. `position` in the operator's order [m].
  RigidClusterPreconditioner(const ContactHessian& h, const std::vector<Matrix6>& diagonal_blocks,
                             const std::vector<std::uint8_t>& kept, const std::vector<Eigen::Vector3d>& position,
                             const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const RigidClusterOptions& opt);

  /// z = M⁻¹ r.
  void apply(const DofColumns& r, DofColumns& z) const;
  /// Zeroes the DOFs that are not kept.
  void mask(DofColumns& x) const;
  /// Number of clusters (0: block Jacobi only).
  std::size_t n_clusters() const { return n_clusters_; }

 private:
  void smooth(const DofColumns& r, DofColumns& z, double scale) const;
  void coarse_correct(const DofColumns& r, DofColumns& z) const;
  void build_coarse(const std::vector<Eigen::Vector3d>& position);

  const ContactHessian& h_;
  std::vector<Matrix6> particle_inverse_;  ///< pseudo-inverse of each diagonal block on its kept DOFs
  std::vector<DofBlock> mask_;          ///< per particle: row d all ones if DOF d is kept, else zeros
  double omega_ = 0.9;
  std::size_t n_clusters_ = 0;
  std::vector<std::int32_t> cluster_;   ///< cluster of each particle
  std::vector<Eigen::Vector3d> offset_; ///< x_p − x_A [m]
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse_;
  mutable DofColumns scratch_r_, scratch_y_;
};

}  // namespace gw::analysis
