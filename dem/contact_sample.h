#pragma once
/// \file contact_sample.h
/// What the force pass of a sampled step accumulates for the probes and the energy series, so that a
/// sample needs no second pass over the contacts (design.md §3: diagnostics are read-only; these sums
/// are by-products of the pass that computes the forces, written nowhere else). Steps that are not
/// sampled instantiate the kernels with kSampleNone and pay nothing.
#include <array>
#include <vector>

namespace gw::dem {

/// How much a force pass accumulates (a template argument of the kernels).
inline constexpr int kSampleNone = 0;         ///< forces only
inline constexpr int kSampleDissipation = 1;  ///< + the dashpots' power and the sliding loss
inline constexpr int kSampleEnergy = 2;       ///< + the elastic energies
inline constexpr int kSampleStress = 3;       ///< + each particle's contact stress sum
inline constexpr int kSampleLevels = 4;       ///< number of levels

/// Sums of one force pass.
struct ContactSample {
  int level = kSampleEnergy;  ///< kSampleDissipation, kSampleEnergy or kSampleStress: what to accumulate
  /// Power of the dashpots in the state of the pass [W]: Σ (f_n − k_n δ) δ̇ + γ_t |v_t|² over closed pair
  /// and wall contacts, with the velocities the dashpots saw (the predicted ones in a step, engine.h).
  /// f_n − k_n δ is the normal dashpot's force (γ_n δ̇, or −k_n δ where DashpotTension::kClip cut f_n to
  /// 0); its power on the relative motion is that force times δ̇, the tangential one's γ_t |v_t|².
  double dashpot_power = 0;
  /// Elastic energy the tangential springs lost in the pass [J]: Σ ½ k_t (|ξ'|² − |ξ|²) over the
  /// contacts the Coulomb limit cut back from the trial spring ξ' to ξ on the cone (the work of sliding,
  /// contact_law.h), plus ½ k_t |ξ|² of each spring that an opening contact forgot.
  double sliding_loss = 0;
  double elastic_normal = 0;      ///< Σ ½ k_n δ² over closed pair and wall contacts [J]
  double elastic_tangential = 0;  ///< Σ ½ k_t |ξ|² over the springs after the pass [J]
  /// Per particle p (level kSampleStress), Σ_c f^c ⊗ (x_p − x^c) symmetrised, Voigt xx, yy, zz, yz,
  /// xz, xy, with f^c the force on p and x^c the contact point (x_p − x^c = arm n pointing from the
  /// contact to p, arm = a_p − δ/2 for a pair, a_p − δ for a wall: common/contact_geometry.h), so
  /// compression is positive [N m]; Luding (2004), Int. J. Solids
  /// Struct. 41:5821, Eq. (8), the contact part of σ before the division by the volume. Each array
  /// holds n + kStressPadding values, the last ones zero, so that a vector kernel's 8-wide access at
  /// i ≤ n − 1 stays inside it.
  std::array<std::vector<double>, 6> stress;
  static constexpr std::size_t kStressPadding = 8;

  /// Zeroes the sums for `n` particles (the stress arrays only at level kSampleStress).
  void reset(std::size_t n) {
    dashpot_power = sliding_loss = elastic_normal = elastic_tangential = 0;
    for (auto& a : stress) a.assign(level >= kSampleStress ? n + kStressPadding : 0, 0.0);
  }
  /// Whether the stress sums are there for `n` particles.
  bool has_stress(std::size_t n) const { return stress[0].size() == n + kStressPadding; }
};

/// Adds w · sym(f ⊗ n) in Voigt order to the six components at index i of `s`.
inline void add_sym_outer(std::array<std::vector<double>, 6>& s, std::size_t i, const double f[3],
                          const double n[3], double w) {
  s[0][i] += w * f[0] * n[0];
  s[1][i] += w * f[1] * n[1];
  s[2][i] += w * f[2] * n[2];
  s[3][i] += w * 0.5 * (f[1] * n[2] + f[2] * n[1]);
  s[4][i] += w * 0.5 * (f[0] * n[2] + f[2] * n[0]);
  s[5][i] += w * 0.5 * (f[0] * n[1] + f[1] * n[0]);
}

}  // namespace gw::dem
