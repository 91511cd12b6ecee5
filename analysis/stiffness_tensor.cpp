#include "analysis/stiffness_tensor.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/errors.h"

namespace gw::analysis {
namespace {

/// Fraction of [a, b] (either order) inside [lo, hi).
double overlap_fraction(double a, double b, double lo, double hi) {
  const double s = std::min(a, b), e = std::max(a, b);
  const double inside = std::max(0.0, std::min(e, hi) - std::max(s, lo));
  return inside / (e - s);
}

/// Adds one contact's normal and tangential parts (see the header for the formulas).
void add_contact(const Eigen::Vector3d& n, double len2_w_kn, double len2_w_kt, Tensor4& cn, Tensor4& ct) {
  const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() - n * n.transpose();  // P = δ − n⊗n
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          // C^n_ijkl = w k_n ℓ² n_i n_j n_k n_l (Luding 2004)
          cn(i, j, k, l) += len2_w_kn * n[i] * n[j] * n[k] * n[l];
          // C^t_ijkl = w k_t ℓ² ¼ [P_ik n_j n_l + P_jk n_i n_l + P_il n_j n_k + P_jl n_i n_k]
          // (Kruyt & Rothenburg 1998; the minor-symmetrized form of the energy, header comment)
          ct(i, j, k, l) += len2_w_kt * 0.25 *
                            (p(i, k) * n[j] * n[l] + p(j, k) * n[i] * n[l] + p(i, l) * n[j] * n[k] + p(j, l) * n[i] * n[k]);
        }
}

/// The wall-enclosed volume: box extents, replaced on each wall's axis by the mean plane position of
/// its contacts x_c = x_p − (a − δ) n (lower walls have n along +axis).
void select_walls(const Fabric& fab, VolumeSelection& s) {
  if (fab.wall_contacts.empty())
    throw InputError("", "volume", "'walls' volume but the fabric has no wall contacts (use box or layers:i..j)");
  std::vector<double> sum, count;
  std::vector<int> axis;
  for (const WallContact& w : fab.wall_contacts) {
    const auto k = static_cast<std::size_t>(w.wall);
    if (k >= sum.size()) sum.resize(k + 1, 0.0), count.resize(k + 1, 0.0), axis.resize(k + 1, 0);
    Eigen::Index a = 0;
    w.normal.cwiseAbs().maxCoeff(&a);
    axis[k] = (w.normal[a] > 0 ? 1 : -1) * (static_cast<int>(a) + 1);  // +: lower wall, −: upper wall
    sum[k] += fab.position[static_cast<std::size_t>(w.particle)][a] - w.arm * w.normal[a];
    count[k] += 1;
  }
  for (std::size_t k = 0; k < sum.size(); ++k) {
    if (count[k] == 0) continue;
    const int a = std::abs(axis[k]) - 1;
    (axis[k] > 0 ? s.lo : s.hi)[a] = sum[k] / count[k];
  }
  s.wall_weight.assign(fab.wall_contacts.size(), 1.0);
}

}  // namespace

VolumeSelection select_volume(const Fabric& fab, const AveragingVolume& vol) {
  VolumeSelection s;
  s.weight.assign(fab.n_contacts(), 0.0);
  s.wall_weight.assign(fab.wall_contacts.size(), 0.0);
  s.lo = fab.lo;
  s.hi = fab.hi;
  if (vol.walls && !vol.slab) {
    select_walls(fab, s);
    s.volume = (s.hi - s.lo).prod();
    if (!(s.volume > 0)) throw InputError("", "volume", "the walls enclose no volume");
    for (std::size_t p = 0; p < fab.n_particles(); ++p)
      if ((fab.position[p].array() >= s.lo.array()).all() && (fab.position[p].array() <= s.hi.array()).all())
        s.mass += fab.mass[p];
    std::fill(s.weight.begin(), s.weight.end(), 1.0);
    s.n_contacts = fab.n_contacts();
    return s;
  }
  if (!vol.slab) {
    s.volume = fab.box_volume();
    for (double m : fab.mass) s.mass += m;
    std::fill(s.weight.begin(), s.weight.end(), 1.0);
    s.n_contacts = fab.n_contacts();
    if (!(s.volume > 0)) throw InputError("", "volume", "the box has zero volume");
    return s;
  }
  const double lo = std::max(vol.z_lo, fab.lo[2]), hi = std::min(vol.z_hi, fab.hi[2]);
  if (!(hi > lo))
    throw InputError("", "volume", "empty slab: z in [" + std::to_string(vol.z_lo) + ", " + std::to_string(vol.z_hi) +
                                       ") does not intersect the box");
  s.lo[2] = lo;
  s.hi[2] = hi;
  s.volume = (fab.hi[0] - fab.lo[0]) * (fab.hi[1] - fab.lo[1]) * (hi - lo);
  for (std::size_t p = 0; p < fab.n_particles(); ++p)
    if (fab.position[p][2] >= lo && fab.position[p][2] < hi) s.mass += fab.mass[p];
  for (std::size_t c = 0; c < fab.n_contacts(); ++c) {
    const Contact& k = fab.contacts[c];
    const double zi = fab.position[static_cast<std::size_t>(k.i)][2];
    const double zj = zi - k.branch[2];
    const double w = std::abs(k.branch[2]) < 1e-12 * k.branch.norm() ? (zi >= lo && zi < hi ? 1.0 : 0.0)
                                                                   : overlap_fraction(zj, zi, lo, hi);
    s.weight[c] = w;
    if (w > 0) ++s.n_contacts;
  }
  if (s.n_contacts == 0) throw InputError("", "volume", "the slab contains no contacts");
  return s;
}

namespace {

/// The affine sum over `vol` with the per-contact coefficients (normal, tangential) that `coeff` picks:
/// (k_n, k_t) for the stiffness, (γ_n, γ_t) for the viscosity (header).
template <class Coeff>
AffineStiffness affine_sum(const Fabric& fab, const AveragingVolume& vol, bool normal_only, Coeff coeff) {
  if (fab.contacts.empty()) throw InputError("", "fabric", "the packing has no contacts");
  const VolumeSelection sel = select_volume(fab, vol);
  AffineStiffness out;
  out.volume = sel.volume;
  out.rho_bulk = sel.mass / sel.volume;  // ρ_bulk = Σ m / V
  out.n_contacts = sel.n_contacts;
  for (std::size_t c = 0; c < fab.n_contacts(); ++c) {
    if (sel.weight[c] <= 0) continue;
    const Contact& k = fab.contacts[c];
    const double len2_w = k.branch.squaredNorm() * sel.weight[c] / sel.volume;
    const auto [x_n, x_t] = coeff(k);
    const double t = (normal_only || k.sliding) ? 0.0 : x_t;  // sliding contacts: no tangential response
    add_contact(k.normal, len2_w * x_n, len2_w * t, out.normal, out.tangential);
  }
  for (std::size_t c = 0; c < fab.wall_contacts.size(); ++c) {
    if (sel.wall_weight[c] <= 0) continue;
    const WallContact& w = fab.wall_contacts[c];
    const double len2_w = w.arm * w.arm * sel.wall_weight[c] / sel.volume;  // l = (a − δ) n
    const auto [x_n, x_t] = coeff(w);
    const double t = (normal_only || w.sliding) ? 0.0 : x_t;
    add_contact(w.normal, len2_w * x_n, len2_w * t, out.normal, out.tangential);
    ++out.n_wall_contacts;
  }
  out.total = out.normal;
  out.total += out.tangential;
  return out;
}

}  // namespace

AffineStiffness affine_stiffness(const Fabric& fab, const AveragingVolume& vol, bool normal_only, bool prestress) {
  AffineStiffness out =
      affine_sum(fab, vol, normal_only, [](const auto& c) { return std::pair<double, double>(c.k_n, c.k_t); });
  if (!prestress) return out;
  const VolumeSelection sel = select_volume(fab, vol);
  out.prestress = prestress_tensor(fab, sel);
  out.total += out.prestress;  // C^η = C^n + C^t + C^f (header)
  out.initial_stress = initial_stress(fab, sel);
  return out;
}

Eigen::Matrix3d initial_stress(const Fabric& fab, const VolumeSelection& sel) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (std::size_t c = 0; c < fab.n_contacts(); ++c) {
    const Contact& k = fab.contacts[c];
    s -= sel.weight[c] * k.f_n * k.branch.norm() * k.normal * k.normal.transpose();  // σ⁰ = −(1/V) Σ w f_n ℓ n⊗n
  }
  return s / sel.volume;
}

Tensor4 prestress_tensor(const Fabric& fab, const VolumeSelection& sel) {
  Tensor4 cf, unused;
  for (std::size_t c = 0; c < fab.n_contacts(); ++c) {
    const Contact& k = fab.contacts[c];
    if (sel.weight[c] <= 0) continue;
    // C^f_ijkl = (w/V) f_n ℓ n_i n_j n_k n_l: add_contact's normal part with f_n/ℓ in place of k_n (header)
    add_contact(k.normal, k.branch.squaredNorm() * sel.weight[c] / sel.volume * k.f_n / k.branch.norm(), 0.0, cf, unused);
  }
  return cf;
}

Tensor4 wave_tensor(const Tensor4& c, const Eigen::Matrix3d& s) {
  Tensor4 a = c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < 3; ++l) a(i, j, i, l) += s(j, l);  // A_ijkl = C_ijkl + δ_ik σ⁰_jl (Wallace 1970)
  return a;
}

AffineStiffness affine_viscosity(const Fabric& fab, const AveragingVolume& vol, bool normal_only) {
  return affine_sum(fab, vol, normal_only,
                    [](const auto& c) { return std::pair<double, double>(c.gamma_n, c.gamma_t); });
}

Eigen::Matrix3d fabric_stress(const Fabric& fab, const AveragingVolume& vol) {
  const VolumeSelection sel = select_volume(fab, vol);
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
  for (std::size_t c = 0; c < fab.n_contacts(); ++c) {
    const Contact& k = fab.contacts[c];
    sigma += sel.weight[c] * (k.f_n * k.normal + k.f_t) * k.branch.transpose();  // σ = (1/V) Σ w f ⊗ l
  }
  for (std::size_t c = 0; c < fab.wall_contacts.size(); ++c) {
    const WallContact& w = fab.wall_contacts[c];
    sigma += sel.wall_weight[c] * w.f_n * w.normal * w.branch().transpose();
  }
  return sigma / sel.volume;
}

AveragingVolume slab_from_layers(const std::vector<double>& z, const std::vector<double>& thickness, int i, int j) {
  const int n = static_cast<int>(z.size());
  if (thickness.size() != z.size()) throw InputError("", "layers", "layer z and thickness sizes differ");
  if (i < 0 || j < i || j >= n)
    throw InputError("", "volume", "layers " + std::to_string(i) + ".." + std::to_string(j) + " not in 0.." +
                                       std::to_string(n - 1));
  AveragingVolume v;
  v.slab = true;
  v.z_lo = z[static_cast<std::size_t>(i)] - 0.5 * thickness[static_cast<std::size_t>(i)];
  v.z_hi = z[static_cast<std::size_t>(j)] + 0.5 * thickness[static_cast<std::size_t>(j)];
  return v;
}

}  // namespace gw::analysis
