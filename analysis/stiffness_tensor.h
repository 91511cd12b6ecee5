#pragma once
/// \file stiffness_tensor.h
/// The affine (uniform-strain) stiffness tensor of a contact network, split into its normal and
/// tangential contact parts, averaged over the whole box or a z-slab.
///
/// Every particle follows the homogeneous strain ε, u_p = ε·x_p, without rotating, so the relative
/// displacement at a contact is ε·l. The linear springs (k_n along n, k_t in the tangent plane via
/// the projector P = δ − n⊗n, the full projector, not one tangent direction) store the energy density
///   W = (1/2V) Σ_c w_c [k_n (n·ε·l)² + k_t |P·ε·l|²]                (Kruyt & Rothenburg 1998; Luding 2004)
/// and C = ∂²W/∂ε∂ε over symmetric strains. With l = ℓ n this is, per contact,
///   C^n_ijkl = (w/V) k_n ℓ² n_i n_j n_k n_l                          (Luding 2004, Int. J. Solids Struct. 41, 5821)
///   C^t_ijkl = (w/V) k_t ℓ² ¼ [P_ik n_j n_l + P_jk n_i n_l + P_il n_j n_k + P_jl n_i n_k].
/// The raw tangential term k_t ℓ² P_ik n_j n_l (stress σ = (1/V) Σ f⊗l) is not minor-symmetric; the
/// bracket is its symmetrization over (i, j) and (k, l), which is what the energy W defines; it is
/// then also major-symmetric. Sliding contacts (Coulomb limit) carry no tangential stiffness.
/// Stress is taken tension positive here; with the granular compression-positive convention of
/// docs/hdf5_schema.md both stress and strain change sign and C is the same tensor.
///
/// Prestress (on request). A pair contact carrying the repulsive force f_n n, n turning with the branch,
/// answers a relative displacement d = u_i − u_j of the centres (and Δ at the contact point) with
///   δf = k_n (n·Δ) n + k_t P Δ − (f_n/ℓ) P d,   P = δ − n⊗n,
/// the last term from δn = P d / ℓ (the geometric stiffness k_g = −f_n/ℓ of lattice_dynamics.h; Alexander
/// 1998, Phys. Rep. 296, 65). Under a displacement gradient F = ∇u (d = F·l; the particles rotating with
/// the material, θ = the axial vector of F's skew part, so Δ = ε·l) the energy density is ½ F_ij A_ijkl F_kl,
///   A_ijkl = C_ijkl + (1/V) Σ w (−f_n/ℓ) P_ik l_j l_l = C^η_ijkl + δ_ik σ⁰_jl,
///   C^η_ijkl = C^n_ijkl + C^t_ijkl + C^f_ijkl,   C^f_ijkl = (w/V) f_n ℓ n_i n_j n_k n_l,
///   σ⁰_jl = −(1/V) Σ w f_n ℓ n_j n_l                                   (tension positive)
/// (split with P_ik = δ_ik − n_i n_k). C^η has the minor and major symmetries: it is the second
/// derivative of the energy per volume with respect to the Green–Lagrange strain at the loaded state,
/// (1/V) Σ [V''(ℓ) − V'(ℓ)/ℓ] l l l l with V' = −f_n, V'' = k_n. A is major- but not minor-symmetric:
/// it is the tensor of the wave equation on a prestressed medium, ρ ü_i = A_ijkl u_k,jl, whose
/// Christoffel matrix Γ_ik = A_ijkl n_j n_l = C^η_ijkl n_j n_l + δ_ik (n·σ⁰·n) gives the long-wave speeds of
/// lattice_dynamics.h with LatticeOptions::prestress (Wallace 1970, Solid State Phys. 25, 301: the
/// coefficients C + δσ of small-amplitude waves in a stressed crystal). With prestress, `total` is C^η
/// (stored and rotated like any elastic tensor) and `initial_stress` σ⁰; wave_tensor() forms A. Only the
/// pair contacts' normal forces enter (as in lattice_dynamics.h): a flat wall's normal does not turn, and
/// the tangential forces' geometric terms are neglected, so σ⁰ equals the static stress of fabric_stress()
/// (with the opposite sign) only when f_t = 0 and the volume is the box.
#include <string>
#include <vector>

#include "analysis/fabric.h"
#include "analysis/tensor4.h"

namespace gw::analysis {

/// The averaging volume: the whole box, a slab z_lo ≤ z < z_hi spanning the box in x and y, or the
/// volume enclosed by the walls.
///
/// Wall contacts (a wall is a partner of infinite mass, its contact point on the wall plane) always
/// take part in the relaxation (they hold the particles); they count in the average only for `walls`.
/// With `walls`, V spans the box on the axes without walls and the wall planes x_c = x_p − (a − δ) n on
/// the others, and the wall contacts enter with the branch l = (a − δ) n: then σ = (1/V) Σ f ⊗ l over pair
/// and wall contacts is exactly the static stress of the enclosed packing (virial theorem with the wall
/// tractions as the boundary forces), whereas the box of a wall-bounded run adds the wall gaps.
struct AveragingVolume {
  bool slab = false;   ///< true: the slab [z_lo, z_hi), pair contacts only
  double z_lo = 0;     ///< slab bottom [m]
  double z_hi = 0;     ///< slab top [m]
  bool walls = false;  ///< true (and slab false): the volume enclosed by the walls, wall contacts included
};

/// Contact weights, volume and mass of an averaging volume.
struct VolumeSelection {
  double volume = 0;            ///< V [m³]
  double mass = 0;              ///< Σ m of particles whose centre lies in V [kg]
  std::vector<double> weight;   ///< per contact: fraction of its branch segment x_j → x_i inside V [1]
  std::size_t n_contacts = 0;   ///< contacts with a positive weight
  std::vector<double> wall_weight;  ///< per wall contact: 1 for a `walls` volume, else 0 [1]
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();  ///< lower corner of V [m]
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();  ///< upper corner of V [m]
};

/// Weights and volume of `vol`: for the box every weight is 1; for a slab, the fraction of the z-extent
/// of the branch segment from x_i − l to x_i inside [z_lo, z_hi) (a contact with l_z = 0 counts fully
/// when z_i is inside), cf. the branch-vector share of Luding 2004 / Weinhart et al. 2012.
/// For `walls`, see AveragingVolume. Throws gw::InputError for an empty slab or one without contacts,
/// and for a `walls` volume of a fabric without wall contacts.
VolumeSelection select_volume(const Fabric& fabric, const AveragingVolume& vol);

/// The affine tensor with its normal and tangential parts (a stiffness [Pa], or a viscosity [Pa s] from
/// affine_viscosity()).
struct AffineStiffness {
  Tensor4 normal;      ///< Σ over contacts of the normal-spring part [Pa]
  Tensor4 tangential;  ///< the tangential-spring part (zero with normal_only) [Pa]
  Tensor4 total;       ///< normal + tangential (+ prestress) [Pa]
  Tensor4 prestress;   ///< C^f of the header with the prestress, else zero [Pa]
  Eigen::Matrix3d initial_stress = Eigen::Matrix3d::Zero();  ///< σ⁰ (tension positive) with the prestress, else 0 [Pa]
  double volume = 0;   ///< averaging volume V [m³]
  double rho_bulk = 0; ///< bulk density Σ m / V [kg/m³]
  std::size_t n_contacts = 0;  ///< contacts that contributed
  std::size_t n_wall_contacts = 0;  ///< wall contacts that contributed
};

/// Affine stiffness of the fabric over `vol`; `normal_only` drops the tangential springs (the seed's
/// comparison), `prestress` adds C^f and σ⁰ (header). Throws gw::InputError for a fabric without
/// contacts or an empty volume.
AffineStiffness affine_stiffness(const Fabric& fabric, const AveragingVolume& vol, bool normal_only = false,
                                 bool prestress = false);

/// σ⁰ = −(1/V) Σ_c w_c f_n ℓ n⊗n over the pair contacts of `sel` (header; tension positive) [Pa].
Eigen::Matrix3d initial_stress(const Fabric& fabric, const VolumeSelection& sel);

/// C^f = (1/V) Σ_c w_c f_n ℓ n⊗n⊗n⊗n over the pair contacts of `sel` (header) [Pa].
Tensor4 prestress_tensor(const Fabric& fabric, const VolumeSelection& sel);

/// The wave-equation tensor A_ijkl = C_ijkl + δ_ik σ⁰_jl of a prestressed medium (header): its Christoffel
/// matrix A_ijkl n_j n_l gives the small-amplitude wave speeds. Major- but not minor-symmetric, so its
/// Voigt and Mandel forms are not meaningful; pass it to christoffel() only [Pa].
Tensor4 wave_tensor(const Tensor4& c, const Eigen::Matrix3d& initial_stress);

/// The affine (uniform strain-rate) viscosity tensor η of the contact dashpots over `vol`, in the same
/// way as the stiffness with γ in place of k: every particle follows u̇_p = ε̇·x_p without rotating, the
/// dashpots (γ_n along n, γ_t on P·ε̇·l) dissipate D = (1/2V) Σ_c w_c [γ_n (n·ε̇·l)² + γ_t |P·ε̇·l|²], so
///   η^n_ijkl = (w/V) γ_n ℓ² n_i n_j n_k n_l,
///   η^t_ijkl = (w/V) γ_t ℓ² ¼ [P_ik n_j n_l + P_jk n_i n_l + P_il n_j n_k + P_jl n_i n_k]
/// (the formulas of the header comment with k → γ), the viscous stress σ_v = η : ε̇ of a Kelvin–Voigt
/// continuum [Pa s]. Sliding contacts carry no tangential dashpot force increment (the Coulomb cap
/// holds the tangential force). It is an affine estimate: the non-affine fluctuation velocities, which
/// lower the relaxed stiffness of a disordered packing, are not applied to the dashpots.
AffineStiffness affine_viscosity(const Fabric& fabric, const AveragingVolume& vol, bool normal_only = false);

/// The static stress of the fabric over `vol`, σ = (1/V) Σ_c w_c f^c ⊗ l^c over pair contacts
/// (f = f_n n + f_t) and, for a `walls` volume, wall contacts (f = f_n n, l = (a − δ) n), compression
/// positive (docs/hdf5_schema.md; Luding 2004, Eq. 8 without the kinetic part) [Pa].
Eigen::Matrix3d fabric_stress(const Fabric& fabric, const AveragingVolume& vol);

/// The slab from layer i to layer j (inclusive) of layers with centres `z` and thicknesses
/// `thickness` (run.h5 /probes/layers): [z_i − t_i/2, z_j + t_j/2). Throws gw::InputError on bad indices.
AveragingVolume slab_from_layers(const std::vector<double>& z, const std::vector<double>& thickness, int i, int j);

}  // namespace gw::analysis
