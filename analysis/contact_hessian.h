#pragma once
/// \file contact_hessian.h
/// The stiffness (Hessian) matrix H = Σ_c B_cᵀ K_c B_c of a contact network (relaxed_stiffness.h),
/// applied without assembling it to six columns at once (the six strain modes of the relaxation).
///
/// Per contact, with q = (u, θ) per particle and the six columns side by side (Y = H X):
///   Δ = u_i − u_j + n × (α_i θ_i + α_j θ_j)         (B_c X, the relative displacement at the contact point)
///   f = k_t Δ + (k_n − k_t) n (n·Δ)                 (K_c Δ, K_c = k_n n⊗n + k_t (δ − n⊗n))
///   Y_i += (f, −α_i n × f),  Y_j += (−f, −α_j n × f) (B_cᵀ f)
/// and per wall contact (an infinite-mass partner) Δ = u_p + (a − δ) n × θ_p, Y_p += (f, −(a − δ) n × f).
/// With the prestress (geometric) stiffness on request, a pair contact adds on the centres' relative
/// displacement d = u_i − u_j the force g = k_g (δ − n⊗n) d, k_g = −f_n/ℓ: Y_i += (g, 0), Y_j += (−g, 0)
/// (the linearized turn of the central force f_n n with the branch, lattice_dynamics.h; a flat wall's
/// normal does not turn, so wall contacts have none).
/// A contact stores 2 indices and 7 numbers (64 bytes) against the 2 × 36 off-diagonal and 2 × 36 diagonal
/// entries (≈ 1.7 kB with indices) it adds to an assembled H, and the product costs ≈ 45 flops per
/// contact and column instead of 288: the operator is streamed once per CG iteration for all six columns.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "analysis/fabric.h"
#include "analysis/tensor4.h"

namespace gw::analysis {

/// Six columns of particle DOFs: row d of block p is DOF d of particle p (u_x, u_y, u_z, θ_x, θ_y, θ_z),
/// its six entries the six columns [m or rad per unit strain].
using DofBlock = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
/// One DofBlock per particle.
using DofColumns = std::vector<DofBlock>;

/// A particle–particle spring of the operator (indices in the operator's particle order).
struct HessianContact {
  std::int32_t i = 0;              ///< first particle
  std::int32_t j = 0;              ///< second particle
  std::array<double, 3> n{};       ///< unit normal from j to i [1]
  double alpha_i = 0;              ///< arm from the centre of i to the contact point, a_i − δ/2 [m]
  double alpha_j = 0;              ///< arm from the centre of j, a_j − δ/2 [m]
  double k_n = 0;                  ///< normal stiffness [N/m]
  double k_t = 0;                  ///< tangential stiffness (0 when sliding or normal_only) [N/m]
  double k_g = 0;                  ///< geometric stiffness −f_n/ℓ with the prestress, else 0 [N/m]
};

/// A particle–wall spring of the operator.
struct HessianWall {
  std::int32_t p = 0;              ///< particle
  std::array<double, 3> n{};       ///< unit normal from the wall into the particle [1]
  double arm = 0;                  ///< a − δ [m]
  double k_n = 0;                  ///< normal stiffness [N/m]
  double k_t = 0;                  ///< tangential stiffness (0 when sliding or normal_only) [N/m]
};

/// Matrix-free H of a fabric, particles renumbered by `order` (order[old] = new).
class ContactHessian {
 public:
  /// Springs of `fabric` (pair and wall contacts); `normal_only` drops every tangential spring,
  /// `prestress` adds the geometric stiffness of the loaded pair contacts (file comment).
  ContactHessian(const Fabric& fabric, bool normal_only, const std::vector<std::int32_t>& order,
                 bool prestress = false);

  /// y = H x for the six columns (y is resized).
  void apply(const DofColumns& x, DofColumns& y) const;
  /// The 6×6 diagonal blocks H_pp, one per particle [N/m, N, N·m].
  std::vector<Matrix6> diagonal_blocks() const;
  /// The assembled H (6N × 6N, both triangles) for direct solvers on small packings.
  Eigen::SparseMatrix<double> assemble() const;

  /// Number of particles.
  std::size_t n_particles() const { return n_particles_; }
  /// The pair springs.
  const std::vector<HessianContact>& contacts() const { return contacts_; }
  /// The wall springs.
  const std::vector<HessianWall>& walls() const { return walls_; }

 private:
  std::size_t n_particles_ = 0;
  std::vector<HessianContact> contacts_;
  std::vector<HessianWall> walls_;
};

/// 3 × 6 kinematic map of one side of a pair contact, [s·I, α [n]×] with s = +1 for i and −1 for j,
/// or of a wall contact (s = +1, α = a − δ): B q = s u + α n × θ.
Eigen::Matrix<double, 3, 6> contact_map(const std::array<double, 3>& n, double alpha, double sign);

/// K_c = k_n n⊗n + k_t (δ − n⊗n) [N/m].
Eigen::Matrix3d contact_spring(const std::array<double, 3>& n, double k_n, double k_t);

/// The 6×6 blocks (i i, i j; j i = i jᵀ, j j = i i) that the geometric stiffness k_g (δ − n⊗n) of a pair
/// contact adds to H: ±k_g (δ − n⊗n) in the translation rows and columns, zero elsewhere [N/m].
Matrix6 geometric_block(const std::array<double, 3>& n, double k_g);

/// A cache-friendly particle order: particles sorted by the cell (edge ≈ 2 mean diameters) of a
/// z-major grid over the box, order[old] = new. Neighbours in space get nearby indices, so the contact
/// loop of ContactHessian::apply() touches nearby memory.
std::vector<std::int32_t> spatial_order(const Fabric& fabric);

}  // namespace gw::analysis
