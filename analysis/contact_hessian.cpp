#include "analysis/contact_hessian.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/contact_geometry.h"

namespace gw::analysis {
namespace {

using Rows3 = Eigen::Matrix<double, 3, 6, Eigen::RowMajor>;

/// n × w for the six columns of w (3 × 6): row-wise cross product.
Rows3 cross_rows(const std::array<double, 3>& n, const Rows3& w) {
  Rows3 c;
  c.row(0) = n[1] * w.row(2) - n[2] * w.row(1);
  c.row(1) = n[2] * w.row(0) - n[0] * w.row(2);
  c.row(2) = n[0] * w.row(1) - n[1] * w.row(0);
  return c;
}

/// f = K Δ = k_t Δ + (k_n − k_t) n (n·Δ) for the six columns.
Rows3 spring_force(const std::array<double, 3>& n, double k_n, double k_t, const Rows3& d) {
  const Eigen::Matrix<double, 1, 6> s = (k_n - k_t) * (n[0] * d.row(0) + n[1] * d.row(1) + n[2] * d.row(2));
  Rows3 f;
  for (int a = 0; a < 3; ++a) f.row(a) = k_t * d.row(a) + n[static_cast<std::size_t>(a)] * s;
  return f;
}

}  // namespace

ContactHessian::ContactHessian(const Fabric& fab, bool normal_only, const std::vector<std::int32_t>& order,
                               bool prestress)
    : n_particles_(fab.n_particles()) {
  contacts_.reserve(fab.n_contacts());
  for (const Contact& k : fab.contacts) {
    HessianContact c;
    c.i = order[static_cast<std::size_t>(k.i)];
    c.j = order[static_cast<std::size_t>(k.j)];
    c.n = {k.normal[0], k.normal[1], k.normal[2]};
    // Arms α = a − δ/2 to the mid-overlap contact point (common/contact_geometry.h).
    c.alpha_i = pair_lever_arm(fab.radius[static_cast<std::size_t>(k.i)], k.overlap);
    c.alpha_j = pair_lever_arm(fab.radius[static_cast<std::size_t>(k.j)], k.overlap);
    c.k_n = k.k_n;
    c.k_t = (normal_only || k.sliding) ? 0.0 : k.k_t;
    if (prestress) c.k_g = -k.f_n / k.branch.norm();  // δf = −(f_n/ℓ) P d: a repulsive force turning with l
    contacts_.push_back(c);
  }
  // Pair springs in the order of their first particle: the loop then walks memory nearly linearly.
  std::stable_sort(contacts_.begin(), contacts_.end(), [](const HessianContact& a, const HessianContact& b) {
    return std::min(a.i, a.j) < std::min(b.i, b.j);
  });
  for (const WallContact& w : fab.wall_contacts) {
    HessianWall h;
    h.p = order[static_cast<std::size_t>(w.particle)];
    h.n = {w.normal[0], w.normal[1], w.normal[2]};
    h.arm = w.arm;
    h.k_n = w.k_n;
    h.k_t = (normal_only || w.sliding) ? 0.0 : w.k_t;
    walls_.push_back(h);
  }
}

void ContactHessian::apply(const DofColumns& x, DofColumns& y) const {
  y.resize(n_particles_);
  for (DofBlock& b : y) b.setZero();
  for (const HessianContact& c : contacts_) {
    const DofBlock& xi = x[static_cast<std::size_t>(c.i)];
    const DofBlock& xj = x[static_cast<std::size_t>(c.j)];
    const Rows3 w = c.alpha_i * xi.bottomRows<3>() + c.alpha_j * xj.bottomRows<3>();
    const Rows3 d = xi.topRows<3>() - xj.topRows<3>() + cross_rows(c.n, w);  // Δ = u_i − u_j + n × (α_i θ_i + α_j θ_j)
    const Rows3 f = spring_force(c.n, c.k_n, c.k_t, d);
    const Rows3 g = cross_rows(c.n, f);
    DofBlock& yi = y[static_cast<std::size_t>(c.i)];
    DofBlock& yj = y[static_cast<std::size_t>(c.j)];
    yi.topRows<3>() += f;  // B_cᵀ f = (f, −α_i n × f | −f, −α_j n × f)
    yi.bottomRows<3>() -= c.alpha_i * g;
    yj.topRows<3>() -= f;
    yj.bottomRows<3>() -= c.alpha_j * g;
    if (c.k_g != 0) {  // k_g (δ − n⊗n)(u_i − u_j) on the translations only
      const Rows3 t = spring_force(c.n, 0.0, c.k_g, xi.topRows<3>() - xj.topRows<3>());
      yi.topRows<3>() += t;
      yj.topRows<3>() -= t;
    }
  }
  for (const HessianWall& h : walls_) {
    DofBlock& yp = y[static_cast<std::size_t>(h.p)];
    const DofBlock& xp = x[static_cast<std::size_t>(h.p)];
    const Rows3 d = xp.topRows<3>() + cross_rows(h.n, h.arm * xp.bottomRows<3>());  // Δ = u_p + (a − δ) n × θ_p
    const Rows3 f = spring_force(h.n, h.k_n, h.k_t, d);
    yp.topRows<3>() += f;
    yp.bottomRows<3>() -= h.arm * cross_rows(h.n, f);
  }
}

Eigen::Matrix<double, 3, 6> contact_map(const std::array<double, 3>& n, double alpha, double sign) {
  Eigen::Matrix<double, 3, 6> b;
  Eigen::Matrix3d x;
  x << 0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0;  // [n]× v = n × v
  b << sign * Eigen::Matrix3d::Identity(), alpha * x;
  return b;
}

Eigen::Matrix3d contact_spring(const std::array<double, 3>& n, double k_n, double k_t) {
  const Eigen::Vector3d v(n[0], n[1], n[2]);
  return k_n * v * v.transpose() + k_t * (Eigen::Matrix3d::Identity() - v * v.transpose());
}

Matrix6 geometric_block(const std::array<double, 3>& n, double k_g) {
  Matrix6 g = Matrix6::Zero();
  g.topLeftCorner<3, 3>() = contact_spring(n, 0.0, k_g);  // k_g (δ − n⊗n)
  return g;
}

std::vector<Matrix6> ContactHessian::diagonal_blocks() const {
  std::vector<Matrix6> d(n_particles_, Matrix6::Zero());
  for (const HessianContact& c : contacts_) {
    const Eigen::Matrix3d k = contact_spring(c.n, c.k_n, c.k_t);
    const Eigen::Matrix<double, 3, 6> bi = contact_map(c.n, c.alpha_i, 1.0), bj = contact_map(c.n, c.alpha_j, -1.0);
    const Matrix6 g = geometric_block(c.n, c.k_g);
    d[static_cast<std::size_t>(c.i)] += bi.transpose() * k * bi + g;
    d[static_cast<std::size_t>(c.j)] += bj.transpose() * k * bj + g;
  }
  for (const HessianWall& h : walls_) {
    const Eigen::Matrix<double, 3, 6> b = contact_map(h.n, h.arm, 1.0);
    d[static_cast<std::size_t>(h.p)] += b.transpose() * contact_spring(h.n, h.k_n, h.k_t) * b;
  }
  return d;
}

Eigen::SparseMatrix<double> ContactHessian::assemble() const {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(144 * contacts_.size() + 36 * walls_.size());
  const auto add_block = [&t](std::int32_t r, std::int32_t s, const Matrix6& m) {
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b)
        if (m(a, b) != 0.0) t.emplace_back(6 * r + a, 6 * s + b, m(a, b));
  };
  for (const HessianContact& c : contacts_) {
    const Eigen::Matrix3d k = contact_spring(c.n, c.k_n, c.k_t);
    const Eigen::Matrix<double, 3, 6> bi = contact_map(c.n, c.alpha_i, 1.0), bj = contact_map(c.n, c.alpha_j, -1.0);
    const Matrix6 g = geometric_block(c.n, c.k_g);
    add_block(c.i, c.i, bi.transpose() * k * bi + g);
    add_block(c.i, c.j, bi.transpose() * k * bj - g);
    add_block(c.j, c.i, bj.transpose() * k * bi - g);
    add_block(c.j, c.j, bj.transpose() * k * bj + g);
  }
  for (const HessianWall& h : walls_) {
    const Eigen::Matrix<double, 3, 6> b = contact_map(h.n, h.arm, 1.0);
    add_block(h.p, h.p, b.transpose() * contact_spring(h.n, h.k_n, h.k_t) * b);
  }
  const auto n = 6 * static_cast<Eigen::Index>(n_particles_);
  Eigen::SparseMatrix<double> h(n, n);
  h.setFromTriplets(t.begin(), t.end());
  return h;
}

std::vector<std::int32_t> spatial_order(const Fabric& fab) {
  const std::size_t n = fab.n_particles();
  double mean_radius = 0;
  for (double a : fab.radius) mean_radius += a / static_cast<double>(std::max<std::size_t>(n, 1));
  const Eigen::Vector3d extent = fab.hi - fab.lo;
  std::array<long, 3> cells{};
  for (int k = 0; k < 3; ++k)
    cells[static_cast<std::size_t>(k)] =
        mean_radius > 0 ? std::clamp(static_cast<long>(extent[k] / (4 * mean_radius)), 1L, 1L << 20) : 1L;
  std::vector<long> key(n);
  for (std::size_t p = 0; p < n; ++p) {
    long k = 0;
    for (int a = 2; a >= 0; --a) {  // z-major: cell index (c_z · n_y + c_y) · n_x + c_x
      const auto na = cells[static_cast<std::size_t>(a)];
      const double s = extent[a] > 0 ? (fab.position[p][a] - fab.lo[a]) / extent[a] : 0.0;
      k = k * na + std::clamp(static_cast<long>(std::floor(s * static_cast<double>(na))), 0L, na - 1);
    }
    key[p] = k;
  }
  std::vector<std::int32_t> by_cell(n);
  std::iota(by_cell.begin(), by_cell.end(), 0);
  std::stable_sort(by_cell.begin(), by_cell.end(), [&key](std::int32_t a, std::int32_t b) {
    return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
  });
  std::vector<std::int32_t> order(n);
  for (std::size_t r = 0; r < n; ++r) order[static_cast<std::size_t>(by_cell[r])] = static_cast<std::int32_t>(r);
  return order;
}

}  // namespace gw::analysis
