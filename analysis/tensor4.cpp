#include "analysis/tensor4.h"

#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

namespace gw::analysis {
namespace {

constexpr std::array<std::array<int, 2>, 6> kPairs{{{{0, 0}}, {{1, 1}}, {{2, 2}}, {{1, 2}}, {{0, 2}}, {{0, 1}}}};

double mandel_weight(int index) { return index < 3 ? 1.0 : std::sqrt(2.0); }

/// Mandel matrix with ones at (a, b) and (b, a) for every pair in `entries`.
Matrix6 pattern(std::initializer_list<std::array<int, 2>> entries) {
  Matrix6 m = Matrix6::Zero();
  for (const auto& e : entries) {
    m(e[0], e[1]) = 1.0;
    m(e[1], e[0]) = 1.0;
  }
  return m;
}

/// Orthogonal projection of m onto span(basis) in the Frobenius inner product (Gram–Schmidt first).
Matrix6 project(const Matrix6& m, std::vector<Matrix6> basis) {
  for (std::size_t a = 0; a < basis.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) basis[a] -= (basis[a].cwiseProduct(basis[b]).sum()) * basis[b];
    basis[a] /= basis[a].norm();
  }
  Matrix6 p = Matrix6::Zero();
  for (const Matrix6& e : basis) p += m.cwiseProduct(e).sum() * e;
  return p;
}

}  // namespace

Tensor4& Tensor4::operator+=(const Tensor4& o) {
  for (std::size_t a = 0; a < c.size(); ++a) c[a] += o.c[a];
  return *this;
}

double Tensor4::norm() const {
  double s = 0;
  for (double v : c) s += v * v;
  return std::sqrt(s);
}

Tensor4 operator-(const Tensor4& a, const Tensor4& b) {
  Tensor4 d = a;
  for (std::size_t k = 0; k < d.c.size(); ++k) d.c[k] -= b.c[k];
  return d;
}

std::array<int, 2> voigt_pair(int index) { return kPairs[static_cast<std::size_t>(index)]; }

Matrix6 to_voigt(const Tensor4& c) {
  Matrix6 v;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) v(a, b) = c(kPairs[a][0], kPairs[a][1], kPairs[b][0], kPairs[b][1]);
  return v;
}

Matrix6 to_mandel(const Tensor4& c) {
  Matrix6 m = to_voigt(c);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) m(a, b) *= mandel_weight(a) * mandel_weight(b);
  return m;
}

Tensor4 from_mandel(const Matrix6& m_in) {
  const Matrix6 m = 0.5 * (m_in + m_in.transpose());
  Tensor4 c;
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < 6; ++b) {
      const double v = m(a, b) / (mandel_weight(a) * mandel_weight(b));
      const int i = kPairs[a][0], j = kPairs[a][1], k = kPairs[b][0], l = kPairs[b][1];
      c(i, j, k, l) = c(j, i, k, l) = c(i, j, l, k) = c(j, i, l, k) = v;
    }
  }
  return c;
}

Tensor4 rotate(const Tensor4& c, const Eigen::Matrix3d& q) {
  // C'_ijkl = Q_ia Q_jb Q_kc Q_ld C_abcd, done one index at a time (4 · 3⁵ products).
  Tensor4 in = c, out;
  for (int slot = 0; slot < 4; ++slot) {
    out = Tensor4{};
    for (int idx = 0; idx < 81; ++idx) {
      std::array<int, 4> ix{{idx / 27, (idx / 9) % 3, (idx / 3) % 3, idx % 3}};
      const int i_new = ix[static_cast<std::size_t>(slot)];
      for (int a = 0; a < 3; ++a) {
        ix[static_cast<std::size_t>(slot)] = a;
        out.c[static_cast<std::size_t>(idx)] += q(i_new, a) * in(ix[0], ix[1], ix[2], ix[3]);
      }
    }
    in = out;
  }
  return out;
}

Tensor4 isotropic_tensor(double lambda, double mu) {
  Tensor4 c;
  auto delta = [](int a, int b) { return a == b ? 1.0 : 0.0; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l)
          c(i, j, k, l) = lambda * delta(i, j) * delta(k, l) + mu * (delta(i, k) * delta(j, l) + delta(i, l) * delta(j, k));
  return c;
}

Vector6 mandel_eigenvalues(const Tensor4& c) {
  const Matrix6 m = to_mandel(c);
  Eigen::SelfAdjointEigenSolver<Matrix6> es(0.5 * (m + m.transpose()), Eigen::EigenvaluesOnly);
  return es.eigenvalues();
}

SymmetryReport symmetry_report(const Tensor4& c) {
  const Matrix6 m = to_mandel(c);
  // Isotropic basis: J = (1/3) 1⊗1 and I (Mandel identity); C = 3K J + 2μ (I − J).
  Matrix6 j_mat = Matrix6::Zero();
  j_mat.topLeftCorner<3, 3>().setConstant(1.0 / 3.0);
  const Matrix6 iso = project(m, {j_mat, Matrix6::Identity()});
  // Cubic (axes x, y, z): C11 on the normal diagonal, C12 off it, C44 on the shear diagonal.
  const Matrix6 cub = project(m, {pattern({{{0, 0}}, {{1, 1}}, {{2, 2}}}), pattern({{{0, 1}}, {{0, 2}}, {{1, 2}}}),
                                  pattern({{{3, 3}}, {{4, 4}}, {{5, 5}}})});
  // Transversely isotropic about z: C11 = C22, C12, C33, C13 = C23, C44 = C55 and the Mandel
  // M66 = 2 C66 = C11 − C12 tying the in-plane shear to the in-plane normal entries.
  Matrix6 b11 = pattern({{{0, 0}}, {{1, 1}}, {{5, 5}}});
  Matrix6 b12 = pattern({{{0, 1}}});
  b12(5, 5) = -1.0;
  const Matrix6 ti = project(m, {b11, b12, pattern({{{2, 2}}}), pattern({{{0, 2}}, {{1, 2}}}),
                                 pattern({{{3, 3}}, {{4, 4}}})});
  SymmetryReport r;
  const double n = m.norm() > 0 ? m.norm() : 1.0;
  r.rel_dist_isotropic = (m - iso).norm() / n;
  r.rel_dist_cubic = (m - cub).norm() / n;
  r.rel_dist_transverse_z = (m - ti).norm() / n;
  r.lambda = iso(0, 1);
  r.mu = 0.5 * (iso(0, 0) - iso(0, 1));
  r.nearest_isotropic = from_mandel(iso);
  r.nearest_cubic = from_mandel(cub);
  r.nearest_transverse_z = from_mandel(ti);
  return r;
}

}  // namespace gw::analysis
