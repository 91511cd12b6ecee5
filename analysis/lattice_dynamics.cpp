#include "analysis/lattice_dynamics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Eigenvalues>

#include "common/contact_geometry.h"
#include "common/errors.h"

namespace gw::analysis {
namespace {

using Complex = std::complex<double>;

void require_periodic(const Fabric& fab, const char* what) {
  if (!(fab.periodic[0] && fab.periodic[1] && fab.periodic[2]))
    throw InputError("", "fabric", std::string(what) + ": Bloch waves need a box periodic on x, y and z");
  if (fab.contacts.empty()) throw InputError("", "fabric", std::string(what) + ": the packing has no contacts");
}

/// Masses and I = (2/5) m a² (solid sphere) of every particle of `fab`.
void fill_particles(const Fabric& fab, LatticeCell& cell) {
  cell.mass = fab.mass;
  cell.inertia.resize(fab.n_particles());
  for (std::size_t p = 0; p < fab.n_particles(); ++p) cell.inertia[p] = 0.4 * fab.mass[p] * fab.radius[p] * fab.radius[p];
}

LatticeBond bond_of(const Fabric& fab, const Contact& c, const LatticeOptions& opt) {
  LatticeBond b;
  b.i = static_cast<std::size_t>(c.i);
  b.j = static_cast<std::size_t>(c.j);
  b.branch = c.branch;
  b.normal = c.normal;
  b.k_n = c.k_n;
  b.k_t = (opt.normal_only || c.sliding) ? 0.0 : c.k_t;
  b.arm_i = pair_lever_arm(fab.radius[b.i], c.overlap);  // α = a − δ/2: mid-overlap contact point
  b.arm_j = pair_lever_arm(fab.radius[b.j], c.overlap);
  if (opt.prestress) b.k_geometric = -c.f_n / c.branch.norm();  // repulsive f_n softens transverse motion
  return b;
}

Eigen::Matrix3cd cross_matrix(const Eigen::Vector3d& n) {
  Eigen::Matrix3cd x;
  x << 0, -n[2], n[1], n[2], 0, -n[0], -n[1], n[0], 0;  // [n]× v = n × v
  return x;
}

ModeKind classify(double longitudinal, double transverse, double rotational) {
  if (rotational >= 0.5) return ModeKind::kRotational;
  return longitudinal >= transverse ? ModeKind::kLongitudinal : ModeKind::kTransverse;
}

}  // namespace

double LatticeCell::rho_bulk() const {
  double m = 0;
  for (double x : mass) m += x;
  return m / volume;
}

LatticeCell lattice_cell(const Fabric& fab, const LatticeOptions& opt) {
  require_periodic(fab, "lattice_cell");
  LatticeCell cell;
  fill_particles(fab, cell);
  cell.volume = fab.box_volume();
  cell.bonds.reserve(fab.n_contacts());
  for (const Contact& c : fab.contacts) cell.bonds.push_back(bond_of(fab, c, opt));
  return cell;
}

bool is_bravais(const Fabric& fab, double rel_tol) {
  const std::size_t n = fab.n_particles();
  if (n == 0 || !(fab.periodic[0] && fab.periodic[1] && fab.periodic[2]) || !fab.wall_contacts.empty()) return false;
  const double a = fab.radius[0], tol = rel_tol * a;
  for (double r : fab.radius)
    if (std::abs(r - a) > tol) return false;
  std::vector<std::vector<Eigen::Vector3d>> seen(n);  // branch vectors as seen from each particle
  for (const Contact& c : fab.contacts) {
    seen[c.i].push_back(c.branch);
    seen[c.j].push_back(-c.branch);
  }
  // Lexicographic order on coordinates rounded to a grid g = 0.37 a: distinct contacts of touching
  // spheres differ by more than g, and lattice coordinates (multiples of a/2, a√2/2, ...) are not near
  // the grid's half points, so equal sets sort alike and are then compared to the tolerance.
  const double g = 0.37 * a;
  const auto key = [g](const Eigen::Vector3d& v) {
    return std::array<long long, 3>{std::llround(v.x() / g), std::llround(v.y() / g), std::llround(v.z() / g)};
  };
  const auto by_key = [&key](const Eigen::Vector3d& u, const Eigen::Vector3d& v) { return key(u) < key(v); };
  for (auto& s : seen) std::sort(s.begin(), s.end(), by_key);
  for (std::size_t p = 1; p < n; ++p) {
    if (seen[p].size() != seen[0].size()) return false;
    for (std::size_t b = 0; b < seen[p].size(); ++b)
      if ((seen[p][b] - seen[0][b]).lpNorm<Eigen::Infinity>() > 2 * tol) return false;
  }
  return !seen[0].empty();
}

LatticeCell primitive_cell(const Fabric& fab, std::size_t particle, const LatticeOptions& opt) {
  require_periodic(fab, "primitive_cell");
  if (particle >= fab.n_particles()) throw InputError("", "particle", "primitive_cell: no such particle");
  LatticeCell cell;
  cell.mass = {fab.mass[particle]};
  cell.inertia = {0.4 * fab.mass[particle] * fab.radius[particle] * fab.radius[particle]};
  cell.volume = fab.box_volume() / static_cast<double>(fab.n_particles());
  for (const Contact& c : fab.contacts) {
    const bool as_i = static_cast<std::size_t>(c.i) == particle, as_j = static_cast<std::size_t>(c.j) == particle;
    if (!as_i && !as_j) continue;
    LatticeBond b = bond_of(fab, c, opt);
    if (as_j) {  // seen from the particle the neighbour lies at +l: branch −l
      b.branch = -b.branch;
      b.normal = -b.normal;
      std::swap(b.arm_i, b.arm_j);
    }
    b.i = b.j = 0;
    b.k_n *= 0.5;  // ±l both present: half stiffness each (header comment)
    b.k_t *= 0.5;
    b.k_geometric *= 0.5;
    cell.bonds.push_back(b);
  }
  if (cell.bonds.empty()) throw InputError("", "particle", "primitive_cell: the particle has no contacts");
  return cell;
}

Eigen::MatrixXcd force_constant_matrix(const LatticeCell& cell, const Eigen::Vector3d& k) {
  const Eigen::Index n = 6 * static_cast<Eigen::Index>(cell.n_particles());
  Eigen::MatrixXcd phi = Eigen::MatrixXcd::Zero(n, n);
  const Eigen::Matrix3cd identity = Eigen::Matrix3cd::Identity();
  for (const LatticeBond& b : cell.bonds) {
    const Eigen::Matrix3d nn = b.normal * b.normal.transpose();
    // K_b = k_n n⊗n + k_t (I − n⊗n)
    const Eigen::Matrix3cd kb = (b.k_n * nn + b.k_t * (Eigen::Matrix3d::Identity() - nn)).cast<Complex>();
    const Complex phase = std::exp(Complex(0.0, -k.dot(b.branch)));  // e^{−ik·l} of the image j'
    const Eigen::Matrix3cd nx = cross_matrix(b.normal);
    // β_b = [I, α_i [n]×] at i and e^{−ik·l} [−I, α_j [n]×] at j (both blocks add when i = j)
    Eigen::Matrix<Complex, 3, 6> beta_i, beta_j;
    beta_i << identity, b.arm_i * nx;
    beta_j << -phase * identity, phase * b.arm_j * nx;
    const Eigen::Index bi = 6 * static_cast<Eigen::Index>(b.i), bj = 6 * static_cast<Eigen::Index>(b.j);
    const Eigen::Matrix<Complex, 3, 6> kbi = kb * beta_i, kbj = kb * beta_j;
    phi.block<6, 6>(bi, bi) += beta_i.adjoint() * kbi;
    phi.block<6, 6>(bi, bj) += beta_i.adjoint() * kbj;
    phi.block<6, 6>(bj, bi) += beta_j.adjoint() * kbi;
    phi.block<6, 6>(bj, bj) += beta_j.adjoint() * kbj;
    if (b.k_geometric != 0) {  // k_g (I − n⊗n) on u_i − e^{−ik·l} u_j
      const Eigen::Matrix3cd kg = (b.k_geometric * (Eigen::Matrix3d::Identity() - nn)).cast<Complex>();
      phi.block<3, 3>(bi, bi) += kg;
      phi.block<3, 3>(bi, bj) -= phase * kg;
      phi.block<3, 3>(bj, bi) -= std::conj(phase) * kg;
      phi.block<3, 3>(bj, bj) += kg;
    }
  }
  return phi;
}

Eigen::MatrixXcd dynamical_matrix(const LatticeCell& cell, const Eigen::Vector3d& k) {
  Eigen::MatrixXcd d = force_constant_matrix(cell, k);
  Eigen::VectorXd inv_sqrt_m(d.rows());
  for (std::size_t p = 0; p < cell.n_particles(); ++p)
    for (int r = 0; r < 6; ++r)
      inv_sqrt_m[static_cast<Eigen::Index>(6 * p) + r] = 1.0 / std::sqrt(r < 3 ? cell.mass[p] : cell.inertia[p]);
  d = inv_sqrt_m.asDiagonal() * d * inv_sqrt_m.asDiagonal();  // D = M^{−1/2} Φ M^{−1/2}
  return 0.5 * (d + d.adjoint());  // exactly Hermitian for the eigensolver
}

std::vector<BlochMode> bloch_modes(const LatticeCell& cell, const Eigen::Vector3d& k,
                                   const Eigen::Vector3d& reference_direction) {
  const Eigen::MatrixXcd d = dynamical_matrix(cell, k);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eig(d);
  if (eig.info() != Eigen::Success) throw NumericalError("bloch_modes: eigensolver failed");
  const double k_norm = k.norm();
  const Eigen::Vector3d khat = k_norm > 0 ? Eigen::Vector3d(k / k_norm) : reference_direction.normalized();
  std::vector<BlochMode> modes(static_cast<std::size_t>(d.rows()));
  for (Eigen::Index m = 0; m < d.rows(); ++m) {
    BlochMode& mode = modes[static_cast<std::size_t>(m)];
    mode.omega = std::sqrt(std::max(eig.eigenvalues()[m], 0.0));
    const Eigen::VectorXcd e = eig.eigenvectors().col(m);  // unit: Σ|e|² = 2 × kinetic energy / ω²
    mode.amplitude = e;
    for (std::size_t p = 0; p < cell.n_particles(); ++p) {
      const Eigen::Index base = static_cast<Eigen::Index>(6 * p);
      const Eigen::Vector3cd u = e.segment<3>(base);
      const double along = std::norm(u.dot(khat.cast<Complex>()));
      mode.longitudinal += along;
      mode.transverse += u.squaredNorm() - along;
      mode.rotational += e.segment<3>(base + 3).squaredNorm();
      for (int r = 0; r < 6; ++r) mode.dof_share[static_cast<std::size_t>(r)] += std::norm(e[base + r]);
      mode.amplitude.segment<3>(base) /= std::sqrt(cell.mass[p]);  // Q = M^{−1/2} e
      mode.amplitude.segment<3>(base + 3) /= std::sqrt(cell.inertia[p]);
    }
    mode.kind = classify(mode.longitudinal, mode.transverse, mode.rotational);
  }
  return modes;
}

LatticeDispersion lattice_dispersion(const LatticeCell& cell, const Eigen::Vector3d& direction,
                                     const std::vector<double>& k) {
  if (direction.norm() == 0) throw InputError("", "direction", "lattice_dispersion: zero direction");
  LatticeDispersion out;
  out.direction = direction.normalized();
  out.k = k;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double kk : k) {
    out.modes.push_back(bloch_modes(cell, kk * out.direction, out.direction));
    double p = nan, rot = nan;
    std::vector<double> s;
    for (const BlochMode& m : out.modes.back()) {  // ascending ω: the first of each kind is the lowest
      if (m.kind == ModeKind::kLongitudinal && std::isnan(p)) p = m.omega;
      if (m.kind == ModeKind::kRotational && std::isnan(rot)) rot = m.omega;
      if (m.kind == ModeKind::kTransverse && s.size() < 2) s.push_back(m.omega);
    }
    out.p.push_back(p);
    out.rotational.push_back(rot);
    out.s_slow.push_back(s.empty() ? nan : s.front());
    out.s_fast.push_back(s.size() < 2 ? nan : s[1]);
  }
  return out;
}

std::vector<double> frequencies_seen_by(const std::vector<BlochMode>& modes, int dof, double min_share) {
  if (dof < 0 || dof > 5) throw InputError("", "dof", "frequencies_seen_by: dof must be 0 .. 5");
  std::vector<double> omega;
  for (const BlochMode& m : modes)
    if (m.dof_share[static_cast<std::size_t>(dof)] >= min_share) omega.push_back(m.omega);
  std::sort(omega.begin(), omega.end());
  return omega;
}

std::array<double, 3> long_wave_speeds(const LatticeCell& cell, const Eigen::Vector3d& direction, double k_small) {
  if (!(k_small > 0)) throw InputError("", "k_small", "long_wave_speeds: the wave number must be positive");
  const std::vector<BlochMode> modes = bloch_modes(cell, k_small * direction.normalized(), direction);
  std::array<double, 3> v{};
  for (int b = 0; b < 3; ++b) v[static_cast<std::size_t>(b)] = modes[static_cast<std::size_t>(2 - b)].omega / k_small;
  return v;
}

std::array<double, 3> long_wave_limit(const LatticeCell& cell, const Eigen::Vector3d& direction, double k_small) {
  const std::array<double, 3> v1 = long_wave_speeds(cell, direction, k_small);
  const std::array<double, 3> v2 = long_wave_speeds(cell, direction, 0.5 * k_small);
  std::array<double, 3> v{};
  for (std::size_t b = 0; b < 3; ++b) v[b] = (4.0 * v2[b] - v1[b]) / 3.0;  // Richardson: the (kℓ)² term cancels
  return v;
}

}  // namespace gw::analysis
