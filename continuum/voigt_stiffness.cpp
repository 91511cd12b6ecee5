/// \file voigt_stiffness.cpp
/// Voigt stiffness helpers: isotropic construction, positive definiteness, Christoffel speeds.
#include "continuum/voigt_stiffness.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/errors.h"

namespace gw::continuum {

VoigtStiffness VoigtStiffness::isotropic(double lambda, double mu) {
  VoigtStiffness s;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) s.c[i][j] = lambda;
    s.c[i][i] = lambda + 2.0 * mu;
    s.c[i + 3][i + 3] = mu;
  }
  return s;
}

VoigtStiffness VoigtStiffness::from_row_major(const double* values, const std::string& source) {
  VoigtStiffness s;
  double scale = 0.0;
  for (int i = 0; i < 36; ++i) scale = std::max(scale, std::abs(values[i]));
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double a = values[6 * i + j], b = values[6 * j + i];
      if (std::abs(a - b) > 1e-8 * scale) {
        std::ostringstream msg;
        msg << "stiffness tensor is not symmetric: C" << i + 1 << j + 1 << " = " << a << " but C" << j + 1
            << i + 1 << " = " << b;
        throw InputError(source, "", msg.str());
      }
      s.c[i][j] = 0.5 * (a + b);
    }
  }
  return s;
}

namespace {

/// Cholesky factorization of C + shift I (Golub & Van Loan, Alg. 4.2.1); true when every pivot exceeds
/// `min_pivot` (positive pivots <=> SPD).
bool cholesky_ok(const std::array<std::array<double, 6>, 6>& c, double shift, double min_pivot) {
  std::array<std::array<double, 6>, 6> l{};
  for (int j = 0; j < 6; ++j) {
    double d = c[j][j] + shift;
    for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
    if (!(d > min_pivot)) return false;
    l[j][j] = std::sqrt(d);
    for (int i = j + 1; i < 6; ++i) {
      double v = c[i][j];
      for (int k = 0; k < j; ++k) v -= l[i][k] * l[j][k];
      l[i][j] = v / l[j][j];
    }
  }
  return true;
}

double diagonal_scale(const std::array<std::array<double, 6>, 6>& c) {
  double scale = 0.0;
  for (int i = 0; i < 6; ++i) scale = std::max(scale, std::abs(c[i][i]));
  return scale;
}

}  // namespace

bool VoigtStiffness::is_positive_definite() const {
  const double scale = diagonal_scale(c);
  return scale > 0.0 && cholesky_ok(c, 0.0, 1e-12 * scale);
}

bool VoigtStiffness::is_positive_semidefinite() const {
  // C + 1e-10 max|C_II| I positive definite: eigenvalues >= -1e-10 max|C_II| (round-off of a singular
  // tensor such as the normal-only viscosity of a packing with few contacts). The zero tensor qualifies.
  const double scale = diagonal_scale(c);
  if (!std::isfinite(scale)) return false;
  return scale == 0.0 || cholesky_ok(c, 1e-10 * scale, 0.0);
}

bool VoigtStiffness::is_zero() const {
  for (const auto& row : c)
    for (double v : row)
      if (v != 0.0) return false;
  return true;
}

std::array<std::array<double, 3>, 3> VoigtStiffness::christoffel_z() const {
  // Gamma_ik = C_i3k3 with the Voigt map (1,3) -> xz = 4, (2,3) -> yz = 3, (3,3) -> zz = 2 (0-based).
  constexpr int kMap[3] = {4, 3, 2};
  std::array<std::array<double, 3>, 3> g{};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) g[i][k] = c[kMap[i]][kMap[k]];
  return g;
}

std::array<double, 3> VoigtStiffness::speeds_z(double rho) const {
  // Eigenvalues of the symmetric 3x3 Christoffel matrix by cyclic Jacobi rotations
  // (Golub & Van Loan, Alg. 8.5.2); v = sqrt(eig / rho) (Auld, Acoustic Fields and Waves, ch. 7).
  auto a = christoffel_z();
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    if (off < 1e-30 * (a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2])) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = 0.5 * (a[q][q] - a[p][p]) / a[p][q];
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double cs = 1.0 / std::sqrt(t * t + 1.0), sn = t * cs;
        for (int k = 0; k < 3; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = cs * akp - sn * akq;
          a[k][q] = sn * akp + cs * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = cs * apk - sn * aqk;
          a[q][k] = sn * apk + cs * aqk;
        }
      }
    }
  }
  std::array<double, 3> v{{a[0][0], a[1][1], a[2][2]}};
  std::sort(v.begin(), v.end());
  for (double& x : v) x = std::sqrt(std::max(x, 0.0) / rho);
  return v;
}

}  // namespace gw::continuum
