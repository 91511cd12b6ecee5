#pragma once
/// \file effective_medium.h
/// Hertz–Mindlin contacts of elastic spheres and the effective-medium (affine) moduli of a packing of
/// them: the closed forms a Hertzian DEM packing is verified against.
///
/// Contacts (Johnson 1985, *Contact Mechanics*, §4.2 and §7.2). Two spheres of radii R₁, R₂, Young's
/// moduli E₁, E₂, Poisson ratios ν₁, ν₂ and shear moduli G = E / (2 (1 + ν)) pressed together by the
/// overlap δ (the sum of both approaches, as the DEM's δ = a_i + a_j − |l|) touch on a disc of radius
///   a_c = √(R* δ),   R* = R₁R₂ / (R₁ + R₂),
/// carry the Hertz force F = (4/3) E* √R* δ^{3/2}, 1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂, and have the
/// incremental stiffnesses
///   k_n = dF/dδ = 2 E* a_c,   k_t = 8 G* a_c (Mindlin 1949, no slip),   1/G* = (2 − ν₁)/G₁ + (2 − ν₂)/G₂.
///
/// Packings. For identical spheres (radius R) with coordination Z and volume fraction φ under the
/// isotropic pressure P, the static stress σ = (1/V) Σ f ⊗ l with |l| = 2R and N_c / V = 3 Z φ / (8 π R³)
/// contacts per volume gives the mean contact force f = 4 π R² P / (Z φ) (for fcc, Z = 12 and
/// φ = π/(3√2): f = √2 P R²). Straining every contact affinely, an isotropic fabric
/// (⟨n_i n_j n_k n_l⟩ = (δ_ij δ_kl + δ_ik δ_jl + δ_il δ_jk)/15) has the bulk and shear moduli
///   K = Z φ k_n / (6 π R),   G = Z φ (2 k_n + 3 k_t) / (20 π R)
/// (the affine tensor of analysis/stiffness_tensor.h averaged over directions; Makse et al. 2004, PRE
/// 70:061302, Eqs. 10–11, with their overlap ξ = δ/2). With Hertz–Mindlin contacts at the mean force these
/// are Walton's (1987, J. Mech. Phys. Solids 35:213) moduli for infinitely rough spheres,
///   K = (1/6) [3 Z² φ² P / (π⁴ B²)]^{1/3},   G = (3/5) K (5B + A)/(2B + A),
///   A = (1/4π) (1/G_s − 1/(G_s + λ_s)),   B = (1/4π) (1/G_s + 1/(G_s + λ_s)),
/// so K, G ∝ P^{1/3} and the long-wave speeds ∝ P^{1/6}. With k_t = 0 (frictionless grains) G = 3K/5.
namespace gw::analysis {

/// An isotropic elastic grain material.
struct ElasticGrain {
  double youngs_modulus = 0;  ///< E [Pa]
  double poisson_ratio = 0;   ///< ν [1], in (−1, 0.5)
  /// G = E / (2 (1 + ν)) [Pa].
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// The effective moduli and radius of a pair of spheres.
struct HertzPair {
  double e_star = 0;  ///< E* [Pa]
  double g_star = 0;  ///< G* [Pa]
  double r_star = 0;  ///< R* [m]
};

/// E*, G*, R* of spheres (`a`, radius r_a) and (`b`, radius r_b); throws std::invalid_argument for a
/// non-positive modulus or radius or a Poisson ratio outside (−1, 0.5).
HertzPair hertz_pair(const ElasticGrain& a, double r_a, const ElasticGrain& b, double r_b);

/// One Hertz–Mindlin contact at overlap δ > 0.
struct HertzContact {
  double contact_radius = 0;  ///< a_c = √(R* δ) [m]
  double force = 0;           ///< F = (4/3) E* √R* δ^{3/2} [N]
  double k_n = 0;             ///< dF/dδ = 2 E* a_c [N/m]
  double k_t = 0;             ///< Mindlin's no-slip 8 G* a_c [N/m]
};

/// The contact at overlap `delta` [m] (0 for δ ≤ 0: no contact).
HertzContact hertz_contact(const HertzPair& p, double delta);

/// The overlap at which the Hertz force is `force` [N]: δ = (3F / (4 E* √R*))^{2/3}.
double hertz_overlap(const HertzPair& p, double force);

/// The mean contact force f = 4 π R² P / (Z φ) [N] of identical spheres under the pressure P [Pa].
double mean_contact_force(double pressure, double radius, double coordination, double volume_fraction);

/// Bulk and shear moduli of an isotropic medium [Pa].
struct IsotropicModuli {
  double bulk = 0;   ///< K
  double shear = 0;  ///< G
};

/// The affine moduli of an isotropic fabric of identical spheres (radius R) with contact stiffnesses
/// k_n, k_t: K = Z φ k_n / (6 π R), G = Z φ (2 k_n + 3 k_t) / (20 π R).
IsotropicModuli affine_isotropic_moduli(double k_n, double k_t, double radius, double coordination,
                                        double volume_fraction);

/// Walton's no-slip moduli at pressure P: the affine moduli of Hertz–Mindlin contacts of grains `g`
/// at the mean contact force (identical spheres of radius R, coordination Z, volume fraction φ).
IsotropicModuli walton_moduli(const ElasticGrain& g, double radius, double coordination, double volume_fraction,
                              double pressure);

}  // namespace gw::analysis
