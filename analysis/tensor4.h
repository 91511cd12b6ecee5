#pragma once
/// \file tensor4.h
/// Rank-four elastic tensors: storage, Voigt and Mandel 6×6 forms, rotation, the isotropic tensor and
/// a symmetry report (distance from the nearest isotropic / transversely isotropic / cubic tensor).
///
/// Index pairs map to one 6-index in the order xx, yy, zz, yz, xz, xy (docs/hdf5_schema.md).
/// Voigt stiffness form: V_IJ = C_ijkl (no factors; σ_V = V ε_V with engineering shear strains).
/// Mandel form: M_IJ = w_I w_J C_ijkl with w = (1, 1, 1, √2, √2, √2); M is the matrix of C in an
/// orthonormal basis of symmetric tensors, so its eigenvalues are the tensor's and ‖M‖_F = ‖C‖_F.
#include <array>

#include <Eigen/Core>

namespace gw::analysis {

/// 6×6 matrix form of a rank-four tensor (Voigt or Mandel, see the file comment) [Pa].
using Matrix6 = Eigen::Matrix<double, 6, 6>;
/// A 6-vector (Mandel strain/stress, eigenvalues).
using Vector6 = Eigen::Matrix<double, 6, 1>;

/// A rank-four tensor C_ijkl (3⁴ entries, row-major in i, j, k, l) [Pa].
struct Tensor4 {
  std::array<double, 81> c{};  ///< entries, index ((i·3 + j)·3 + k)·3 + l
  /// Entry C_ijkl.
  double& operator()(int i, int j, int k, int l) { return c[((i * 3 + j) * 3 + k) * 3 + l]; }
  /// Entry C_ijkl.
  double operator()(int i, int j, int k, int l) const { return c[((i * 3 + j) * 3 + k) * 3 + l]; }
  /// Entry-wise sum.
  Tensor4& operator+=(const Tensor4& o);
  /// Frobenius norm √(Σ C_ijkl²).
  double norm() const;
};

/// Entry-wise difference.
Tensor4 operator-(const Tensor4& a, const Tensor4& b);

/// The (i, j) pair of the 6-index I in the order xx, yy, zz, yz, xz, xy.
std::array<int, 2> voigt_pair(int index);

/// Voigt stiffness matrix V_IJ = C_ijkl.
Matrix6 to_voigt(const Tensor4& c);
/// Mandel matrix M_IJ = w_I w_J C_ijkl.
Matrix6 to_mandel(const Tensor4& c);
/// The minor- and major-symmetric tensor of a Mandel matrix (the matrix is symmetrized first).
Tensor4 from_mandel(const Matrix6& m);

/// Rotated tensor C'_ijkl = Q_ia Q_jb Q_kc Q_ld C_abcd.
Tensor4 rotate(const Tensor4& c, const Eigen::Matrix3d& q);

/// Isotropic tensor C_ijkl = λ δ_ij δ_kl + μ (δ_ik δ_jl + δ_il δ_jk) [Pa].
Tensor4 isotropic_tensor(double lambda, double mu);

/// Eigenvalues of the Mandel matrix (of its symmetric part), ascending [Pa]; all > 0 ⇔ positive definite.
Vector6 mandel_eigenvalues(const Tensor4& c);

/// How far a tensor is from three symmetry classes. Each nearest tensor is the orthogonal projection,
/// in the Frobenius inner product of Mandel matrices (= Σ C_ijkl D_ijkl), onto the linear subspace of
/// tensors of that class with the axes x, y, z (isotropic: 2-D; transversely isotropic about z: 5-D;
/// cubic with axes x, y, z: 3-D). Distances are relative: ‖C − P(C)‖_F / ‖C‖_F.
struct SymmetryReport {
  double rel_dist_isotropic = 0;   ///< from the nearest isotropic tensor [1]
  double rel_dist_transverse_z = 0;  ///< from the nearest transversely isotropic tensor about z [1]
  double rel_dist_cubic = 0;       ///< from the nearest cubic tensor with axes x, y, z [1]
  double lambda = 0;               ///< Lamé λ of the nearest isotropic tensor [Pa]
  double mu = 0;                   ///< shear modulus μ of the nearest isotropic tensor [Pa]
  Tensor4 nearest_isotropic;       ///< the isotropic projection [Pa]
  Tensor4 nearest_transverse_z;    ///< the transversely isotropic (about z) projection [Pa]
  Tensor4 nearest_cubic;           ///< the cubic projection [Pa]
};

/// Projects the (minor-symmetric) tensor onto the three symmetry classes, see SymmetryReport.
SymmetryReport symmetry_report(const Tensor4& c);

}  // namespace gw::analysis
