#pragma once
/// \file voigt_stiffness.h
/// A homogeneous anisotropic stiffness tensor in Voigt 6x6 form (order xx, yy, zz, yz, xz, xy;
/// engineering shear strains, so sigma_I = sum_J C_IJ e_J with e = (e_xx, e_yy, e_zz, 2e_yz, 2e_xz, 2e_xy)).
/// No deal.II types: the apps and tests use this header directly.
#include <array>
#include <string>

namespace gw::continuum {

/// A symmetric 6x6 Voigt stiffness [Pa] (or a Kelvin–Voigt viscosity [Pa s]); 21 independent constants.
struct VoigtStiffness {
  std::array<std::array<double, 6>, 6> c{};  ///< C_IJ [Pa], symmetric

  /// The isotropic tensor: C11 = C22 = C33 = lambda + 2 mu, C12 = C13 = C23 = lambda, C44 = C55 = C66 = mu.
  static VoigtStiffness isotropic(double lambda, double mu);
  /// From 36 row-major entries (a 6x6 dataset); symmetrizes and throws gw::InputError naming `source`
  /// when the asymmetry exceeds 1e-8 of the largest entry.
  static VoigtStiffness from_row_major(const double* values, const std::string& source);

  /// True when C is symmetric positive definite (Cholesky succeeds with pivots > 1e-12 max|C_II|).
  bool is_positive_definite() const;
  /// True when C is symmetric positive semidefinite up to round-off (eigenvalues >= -1e-10 max|C_II|);
  /// what a viscosity needs (dissipation eps_dot : eta : eps_dot >= 0). The zero tensor qualifies.
  bool is_positive_semidefinite() const;
  /// True when every entry is exactly zero (e.g. a viscosity from dashpots gamma = 0).
  bool is_zero() const;
  /// Christoffel matrix for propagation along z: Gamma_ik = C_i3k3 (rows x, y, z) [Pa].
  std::array<std::array<double, 3>, 3> christoffel_z() const;
  /// The three phase speeds along z [m/s], ascending: sqrt(eig(Gamma) / rho).
  std::array<double, 3> speeds_z(double rho) const;
};

}  // namespace gw::continuum
