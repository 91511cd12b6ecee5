#pragma once
/// \file hertz_fcc.h
/// Closed form of the seed's regular packing (dem/regular_packing.cpp: square layers of spacing d, each in
/// the holes of the one below, layer height d/√2; an FCC lattice with its cube axis along z) of identical
/// Hertz–Mindlin spheres (analysis/effective_medium.h) under the isotropic pressure P: the overlap, the
/// contact stiffnesses, the cubic elastic constants with and without the prestress term, the bulk density
/// and the long-wave speeds.
///
/// Geometry. Radius a, 12 contacts of length d = 2a − δ per sphere. In the cube frame the bond directions
/// are the 12 permutations of (±1, ±1, 0)/√2; the packing frame is that frame turned by 45° about z (its
/// x, y are the cube's face diagonals [110], [−110]), so the cube's [111] is (0, √2, 1)/√3 in the packing.
/// Volume per sphere V_p = d³/√2, hence ρ_bulk = ρ_s (4/3) π a³ √2 / d³.
///
/// Force balance (static stress, stiffness_tensor.h: σ = (1/V) Σ f l ⊗ n): with 6 bonds per sphere (pairs
/// once) and Σ_6 n⊗n = 2 I, P = 2 f_n d / V_p = 2√2 f_n / d². With f_n = (4/3) E* √R* δ^{3/2}, R* = a/2,
/// E* = E / (2 (1 − ν²)) (hertz_pair() of two equal spheres) this is solved for δ by Newton's method on
///   g(δ) = (4/3) E* √R* δ^{3/2} − P (2a − δ)² / (2√2),   g'(δ) = k_n + P (2a − δ)/√2 > 0,
/// exactly (not to first order in δ/a). Then k_n = 2 E* √(R* δ), k_t = 8 G* √(R* δ), G* = G / (2 (2 − ν)).
///
/// Elastic constants (stiffness_tensor.h, per bond C^n = (1/V) k_n ℓ² nnnn, C^t its ¼-symmetrized
/// tangential form, C^f = (1/V) f_n ℓ nnnn). Sums over the 6 bonds of one sphere in the cube frame:
///   Σ n_x⁴ = 1 (8 of the 12 bonds have n_x² = ½),  Σ n_x² n_y² = ½ (4 bonds),  Σ n_x² = 2,
/// so with 1/V_p = √2/d³ and ℓ = d:
///   C11 = √2 (k_n + k_t)/d,   C12 = (k_n − k_t)/(√2 d),   C44 = (k_n + k_t)/(√2 d)       (no prestress)
/// (C^t_xxxx = (1 − n_x²) n_x², C^t_xxyy = −n_x² n_y², C^t_yzyz = ¼ (n_y² + n_z² − 4 n_y² n_z²) per bond), and
/// the prestress adds C^f: ΔC11 = √2 f_n/d², ΔC12 = ΔC44 = f_n/(√2 d²) (C^η, the Green–Lagrange tensor).
/// The wave tensor C^η + δ_ik σ⁰_jl with σ⁰ = −P I adds −P to every Christoffel eigenvalue, the same as
/// the fully symmetric tensor with C11 − P, C12 + P, C44 − P (`wave`). Speeds (cube frame):
///   [001]: ρ v_P² = C11, ρ v_S² = C44 (two S waves);   [111]: ρ v_P² = (C11 + 2 C12 + 4 C44)/3,
///   ρ v_S² = (C11 − C12 + C44)/3.
///
/// Nothing relaxes (affine = relaxed). Under a uniform strain ε the force on a sphere, Σ_c (K_c + k_g P_c) ε·l_c,
/// cancels bond by bond with the opposite bond −l (each sphere an inversion centre). The torque, Σ_c
/// α ℓ k_t m × (ε m) over the 12 directions m, is even under m → −m, so inversion does not remove it; it
/// vanishes because Σ_c m⊗m = 4 I: its components ε_{ija} ε_{ab} Σ m_j m_b = 4 ε_{ija} ε_{aj} = 0 (ε
/// symmetric; ε_{ija} the permutation symbol). So Ξ = 0, the fluctuation is zero and C_relaxed = C_affine,
/// with or without the prestress (its term acts on translations only and is odd too).
///
/// Pressure exponent. At low pressure δ ∝ P^{2/3}, k ∝ P^{1/3}, so C ∝ P^{1/3} and v ∝ P^{1/6};
/// pressure_exponents() gives d ln v / d ln P of the exact closed form, whose deviation from 1/6 comes from
/// d = 2a − δ (density and bond length) and, with the prestress, from the terms in f_n/d² and P.
#include <array>

#include "analysis/effective_medium.h"
#include "analysis/fabric.h"
#include "analysis/tensor4.h"

namespace gw::analysis {

/// Cubic elastic constants in the cube frame [Pa].
struct CubicConstants {
  double c11 = 0;  ///< C_xxxx
  double c12 = 0;  ///< C_xxyy
  double c44 = 0;  ///< C_yzyz
};

/// Long-wave speeds along one direction [m/s].
struct AxisSpeeds {
  double p = 0;  ///< longitudinal
  double s = 0;  ///< transverse (both S waves: degenerate along [001] and [111])
};

/// The closed-form state of the packing at one pressure.
struct HertzFcc {
  double radius = 0;          ///< a [m]
  double pressure = 0;        ///< P [Pa]
  double overlap = 0;         ///< δ [m]
  double spacing = 0;         ///< d = 2a − δ [m]
  double force = 0;           ///< f_n [N]
  double k_n = 0;             ///< 2 E* √(R* δ) [N/m]
  double k_t = 0;             ///< 8 G* √(R* δ) [N/m]
  double rho_bulk = 0;        ///< ρ_s (4/3) π a³ √2 / d³ [kg/m³]
  double particle_mass = 0;   ///< ρ_s (4/3) π a³ [kg]
  CubicConstants plain;       ///< C^n + C^t (no prestress)
  CubicConstants lagrangian;  ///< C^η = plain + C^f
  CubicConstants wave;        ///< C11 − P, C12 + P, C44 − P: the wave tensor's Christoffel-equivalent
  AxisSpeeds z_plain;         ///< along [001] from `plain`
  AxisSpeeds z_prestress;     ///< along [001] from `wave`
  AxisSpeeds d111_plain;      ///< along the cube's [111] from `plain`
  AxisSpeeds d111_prestress;  ///< along [111] from `wave`
};

/// The closed form for grains `g` of density `density` [kg/m³] and radius `radius` [m] at `pressure` [Pa].
/// Throws std::invalid_argument for a non-positive pressure, density or radius, or a bad grain, and
/// gw::NumericalError if Newton's method does not converge.
HertzFcc hertz_fcc(const ElasticGrain& g, double density, double radius, double pressure);

/// The cubic tensor with constants `c` in the cube frame, turned into the packing frame (45° about z) [Pa].
Tensor4 packing_frame_tensor(const CubicConstants& c);

/// The cube's [111] in the packing frame, (0, √2, 1)/√3.
Eigen::Vector3d packing_d111();

/// The regular_layers_fabric() packing of spacing d = state.spacing with `cells` cells per axis (x, y;
/// 2 × ⌈cells/2⌉ layers), radius a, mass state.particle_mass, and every contact carrying the closed form's
/// δ, f_n, k_n and k_t: the fabric a Hertzian DEM run of this packing writes.
Fabric hertz_fcc_fabric(const HertzFcc& state, int cells);

/// d ln v / d ln P at `pressure` of the four [001] speeds, {P plain, S plain, P prestress, S prestress},
/// by central differences in ln P (step 0.02 and 0.01, Richardson: truncation O(10⁻⁸)) [1].
std::array<double, 4> pressure_exponents(const ElasticGrain& g, double density, double radius, double pressure);

}  // namespace gw::analysis
