#pragma once
/// \file lattice_dynamics.h
/// Bloch-wave lattice dynamics of a periodic packing with 6 degrees of freedom per particle
/// (translation u_p and rotation θ_p), built from the packing's own contacts.
///
/// Kinematics (the same as relaxed_stiffness.h). Bond b joins particle i to the image j' of particle j,
/// l = x_i − x_j' (minimum image), n = l/|l|. The contact point lies at the arms −α_i n from x_i and
/// +α_j n from x_j', α = a − δ/2, and the relative displacement of the two material points there is
///   Δ_b = u_i − u_j' + α_i n×θ_i + α_j n×θ_j'                      (Suiker, Metrikine & de Borst 2001, IJSS 38, 1563)
/// stretched by K_b = k_n n⊗n + k_t (I − n⊗n) (k_t = 0 for sliding contacts). The prestress (geometric)
/// stiffness −f_n/ℓ (I − n⊗n), an O(δ/ℓ) effect, is neglected by default as in relaxed_stiffness.h, and
/// added on request (LatticeOptions::prestress; the tensors' counterpart is RelaxOptions::prestress, whose
/// wave tensor gives this lattice's long-wave slopes): then Φ is the exact linearization of the DEM's forces
/// (tests/cross_model: DEM and lattice frequencies agree to ~1e-6 with it, ~5e-4 without).
///
/// Bloch waves (Born & Huang 1954, §25; Kittel, Introduction to Solid State Physics, ch. 4). With the
/// convention q_p(t) = Re{Q_p e^{i(k·x_p − ωt)}} the image j' carries Q_j e^{ik·x_i} e^{−ik·l}, so
///   Δ_b = e^{ik·x_i} β_b Q,   β_b Q = [I, α_i [n]×] Q_i + e^{−ik·l} [−I, α_j [n]×] Q_j
/// and the energy per cell is ½ Σ_b (β_b Q)ᴴ K_b (β_b Q). The equation of motion M Q̈ = −Φ(k) Q with
///   Φ(k) = Σ_b β_bᴴ K_b β_b,   M = diag(m, m, m, I, I, I) per particle, I = (2/5) m a²
/// gives ω² as the eigenvalues of the Hermitian D(k) = M^{−1/2} Φ(k) M^{−1/2}. Only the bonds' branch
/// vectors enter, never the box: a cell may be the whole periodic box (6N branches, the bands folded
/// into its zone) or, for a Bravais lattice, one particle bonded to its own images (i = j).
///
/// Long waves: β_b vanishes for rigid motions (u = ω×x, θ = ω), so at k → 0 the three acoustic
/// branches have slopes equal to the Christoffel speeds of the relaxed stiffness tensor (internal DOFs
/// and rotations relaxed) with ρ_bulk = Σ m / V_cell.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "analysis/fabric.h"

namespace gw::analysis {

/// One spring bond of a periodic cell.
struct LatticeBond {
  std::size_t i = 0;        ///< particle of the cell carrying arm α_i
  std::size_t j = 0;        ///< particle of the cell whose image j' is bonded to i (may equal i)
  Eigen::Vector3d branch;   ///< l = x_i − x_j' [m]
  Eigen::Vector3d normal;   ///< n = l/|l| [1]
  double k_n = 0;           ///< normal stiffness [N/m]
  double k_t = 0;           ///< tangential stiffness (0 when sliding) [N/m]
  double arm_i = 0;         ///< α_i = a_i − δ/2 [m]
  double arm_j = 0;         ///< α_j = a_j − δ/2 [m]
  double k_geometric = 0;   ///< −f_n/ℓ with LatticeOptions::prestress, else 0 [N/m]
};

/// A periodic cell: particles (masses and moments of inertia), bonds and the cell volume.
struct LatticeCell {
  std::vector<double> mass;        ///< m_p [kg]
  std::vector<double> inertia;     ///< I_p = (2/5) m_p a_p² [kg m²]
  std::vector<LatticeBond> bonds;  ///< every bond once
  double volume = 0;               ///< cell volume [m³]
  /// Number of particles in the cell.
  std::size_t n_particles() const { return mass.size(); }
  /// ρ_bulk = Σ m / V [kg/m³].
  double rho_bulk() const;
};

/// Options of the cell builders.
struct LatticeOptions {
  bool normal_only = false;  ///< drop the tangential springs (k_t = 0)
  /// Add the geometric stiffness of the loaded contacts, −(f_n/ℓ)(I − n⊗n) on the centres' relative
  /// displacement u_i − u_j' (a repulsive central force turning with the branch vector; e.g. Alexander
  /// 1998, Phys. Rep. 296, 65). Off by default, like the tensors (whose RelaxOptions::prestress adds it).
  bool prestress = false;
};

/// The whole periodic box of `fabric` as the cell: one bond per contact, V = box volume.
/// Throws gw::InputError unless the box is periodic on all three axes and the fabric has contacts.
LatticeCell lattice_cell(const Fabric& fabric, const LatticeOptions& options = {});

/// The one-particle primitive cell of a Bravais lattice, read off `particle`'s contacts in `fabric`:
/// each of its contacts becomes a bond of the particle to its own image with branch ±l (as seen from the
/// particle) at half stiffness; l and −l then together count once, since β_{−l} = −e^{ik·l} β_l gives
/// the same Φ(k). V = box volume / N. Valid only when every particle is equivalent (a Bravais
/// lattice, monodisperse); throws gw::InputError for a non-periodic box or a particle without contacts.
LatticeCell primitive_cell(const Fabric& fabric, std::size_t particle, const LatticeOptions& options = {});

/// True when the box is periodic on all three axes, the particles have one radius and every particle sees
/// the same set of branch vectors as particle 0, to `rel_tol` of the radius: a Bravais lattice, whose
/// one-particle primitive_cell() is exact. (The default tolerance accepts a lattice carrying a small
/// wave, |u| ≪ 1e-3 a, as the fabric snapshot at the end of a wave run does.)
bool is_bravais(const Fabric& fabric, double rel_tol = 1e-3);

/// Φ(k) of the file comment, 6N × 6N Hermitian, DOF order (u_x, u_y, u_z, θ_x, θ_y, θ_z) per particle
/// [N/m for the translation block]. `k` is the wave vector [rad/m].
Eigen::MatrixXcd force_constant_matrix(const LatticeCell& cell, const Eigen::Vector3d& k);

/// D(k) = M^{−1/2} Φ(k) M^{−1/2} [rad²/s²].
Eigen::MatrixXcd dynamical_matrix(const LatticeCell& cell, const Eigen::Vector3d& k);

/// What a Bloch mode mostly is, from the shares of its kinetic energy.
enum class ModeKind {
  kLongitudinal,  ///< P: translation along k dominates
  kTransverse,    ///< S: translation normal to k dominates
  kRotational     ///< rotation carries at least half the kinetic energy (optical/rotational branch)
};

/// One Bloch mode.
struct BlochMode {
  double omega = 0;             ///< angular frequency √max(λ, 0) [rad/s]
  double longitudinal = 0;      ///< share of kinetic energy in translation along k̂ [1]
  double transverse = 0;        ///< share in translation normal to k̂ [1]
  double rotational = 0;        ///< share in rotation [1]; the three shares sum to 1
  ModeKind kind = ModeKind::kLongitudinal;  ///< rotational if rotational ≥ ½, else the larger translation share
  std::array<double, 6> dof_share{};  ///< share per DOF (u_x, u_y, u_z, θ_x, θ_y, θ_z) summed over the cell [1]
  Eigen::VectorXcd amplitude;   ///< Q = M^{−1/2} e with e the unit eigenvector of D (6N) [m, rad]
};

/// All 6N modes at wave vector `k` [rad/m], ascending in ω. At k = 0 the shares use the direction
/// `reference_direction` (normalized here) for "along k".
std::vector<BlochMode> bloch_modes(const LatticeCell& cell, const Eigen::Vector3d& k,
                                   const Eigen::Vector3d& reference_direction = Eigen::Vector3d::UnitZ());

/// Dispersion along one direction, with the lowest branch of each kind picked out.
struct LatticeDispersion {
  Eigen::Vector3d direction;                 ///< unit propagation direction [1]
  std::vector<double> k;                     ///< wave numbers |k| [rad/m]
  std::vector<std::vector<BlochMode>> modes;  ///< all modes per k, ascending ω
  std::vector<double> p;                     ///< lowest longitudinal mode per k [rad/s] (NaN if none)
  std::vector<double> s_fast;                ///< faster of the two lowest transverse modes (Christoffel S1) [rad/s]
  std::vector<double> s_slow;                ///< slower of the two lowest transverse modes (S2) [rad/s]
  std::vector<double> rotational;            ///< lowest rotational mode per k [rad/s] (NaN if none)
};

/// bloch_modes() at k·direction for every k in `k` [rad/m]; `direction` is normalized here.
LatticeDispersion lattice_dispersion(const LatticeCell& cell, const Eigen::Vector3d& direction,
                                     const std::vector<double>& k);

/// Frequencies of the modes whose dof_share[dof] is at least `min_share`, ascending [rad/s]: the
/// frequencies a layer probe of that DOF sees along a high-symmetry axis of a one-particle cell (e.g.
/// along z of the regular packing: u_z only P; u_x the S branch and the θ_y-rotational one it couples to).
std::vector<double> frequencies_seen_by(const std::vector<BlochMode>& modes, int dof, double min_share = 1e-6);

/// Slopes ω/k of the three lowest modes at the small wave number `k_small` [rad/m] along `direction`,
/// fastest first [m/s]. For k ℓ ≪ 1 they approach the long-wave (Christoffel) speeds with a relative
/// error O((k ℓ)²) (lattice dispersion, e.g. ω = v k (1 − (kℓ)²/24 + …) for the chain). The cell must have
/// no other zero modes (no rattlers; with k_t = 0 the free rotations are zero modes and come first).
std::array<double, 3> long_wave_speeds(const LatticeCell& cell, const Eigen::Vector3d& direction, double k_small);

/// The long-wave speeds extrapolated to k → 0: Richardson on long_wave_speeds() at k_small and k_small/2,
/// v0 = (4 v(k/2) − v(k))/3, which removes the O((kℓ)²) term (ω² is even in k), leaving O((kℓ)⁴) and the
/// eigenvalue round-off ε‖D‖/ω² ∝ (kℓ)⁻² amplified by 5/3; k ℓ = 4e-3 gives ~1e-10 relative [m/s].
std::array<double, 3> long_wave_limit(const LatticeCell& cell, const Eigen::Vector3d& direction, double k_small);

}  // namespace gw::analysis
