#pragma once
/// \file damped_waves.h
/// Exact plane-wave references for attenuation and dispersion at a real angular frequency ω: the complex
/// wave number k(ω) of (i) the layer chain a regular packing is along a high-symmetry axis, with the
/// contact dashpots, and (ii) the Kelvin–Voigt continuum with the homogenized stiffness and viscosity.
///
/// Convention: u ∝ exp(i(k z − ω t)) with Im k ≥ 0, a wave travelling and decaying towards +z: the
/// amplitude falls as exp(−α z), α = Im k [Np/m]; the phase velocity is ω / Re k, the group velocity
/// (d Re k / dω)⁻¹.
///
/// Layer chain. Along z of the seed's regular packing (square layers, each in the holes of the one below)
/// a laterally uniform axial wave moves whole layers rigidly: by the fourfold symmetry of each particle's
/// contacts, u_z couples neither to u_x, u_y nor to the rotations. Each particle column is then the chain
///   m ü_l = K (u_{l+1} − 2 u_l + u_{l−1}) + G (u̇_{l+1} − 2 u̇_l + u̇_{l−1}),
/// with K = ½ Σ_c K_c,zz and G = ½ Σ_c G_c,zz summed over the particle's contacts with the layers above
/// and below (each layer bond is shared by two particles' sums: the ½), K_c = k_n n⊗n + k_t (I − n⊗n),
/// G_c = γ_n n⊗n + γ_t (I − n⊗n) (the linear law, dem/contact_law.h). Inserting the plane wave gives
///   m ω² = 4 (K − i ω G) sin²(k h / 2)     (Brillouin 1946, Wave Propagation in Periodic Structures, §2)
/// so k = (2/h) asin( (ω/2) √(m / (K − i ω G)) ), the branch with Re k ∈ [0, π/h] and Im k ≥ 0. Without
/// dashpots α = 0 below the zone edge ω_max = 2 √(K/m) and the chain is the lattice's P branch exactly
/// (tests/unit/analysis: against bloch_modes()).
///
/// Kelvin–Voigt continuum, σ = C ε + η ε̇ along z (C, η the zz·zz entries for P, the xz·xz for S):
///   ρ ω² = (C − i ω η) k²,  k = ω √(ρ / (C − i ω η))
/// (e.g. Carcione 2015, Wave Fields in Real Media, §2.4), for ω η ≪ C: α ≈ ω² η / (2 ρ c³), c = √(C/ρ).
#include <cstddef>

namespace gw::analysis {

struct Fabric;

/// A plane wave of the references above at one real angular frequency.
struct DampedWave {
  double omega = 0;           ///< angular frequency ω [rad/s]
  double wavenumber = 0;      ///< Re k [rad/m]
  double alpha = 0;           ///< Im k [Np/m]
  double phase_velocity = 0;  ///< ω / Re k [m/s]
  double group_velocity = 0;  ///< (d Re k / dω)⁻¹ [m/s] (central difference, relative step 1e-5)
};

/// The layer chain of a particle column (file comment).
struct LayerChain {
  double mass = 0;       ///< m [kg]
  double stiffness = 0;  ///< K [N/m]
  double damping = 0;    ///< G [kg/s]
  double spacing = 0;    ///< h, the layer spacing along the axis [m]
  /// ω_max = 2 √(K/m), the zone-edge frequency [rad/s].
  double omega_max() const;
  /// The long-wave speed h √(K/m) [m/s].
  double long_wave_speed() const;
};

/// The chain of `particle` along `axis` (0, 1, 2) read off its pair contacts in `fabric`: contacts with
/// |l · e| > 1e-3 |l| are layer bonds (the others lie in the particle's own layer and do not stretch
/// under a uniform axial motion), h = their |l · e|. Throws gw::InputError when the particle has no layer
/// bond, when the layer bonds' |l · e| differ by more than 1e-6 h, or when they do not balance (Σ n_e n_t
/// K over the bonds ≠ 0: the axial motion would couple to a transverse one, not a chain).
LayerChain layer_chain(const Fabric& fabric, std::size_t particle, int axis);

/// The chain's wave at ω (0 < ω; above ω_max without dashpots the wave is evanescent, Re k = π/h).
DampedWave chain_wave(const LayerChain& chain, double omega);

/// The Kelvin–Voigt continuum's wave at ω for modulus `modulus` [Pa], viscosity `eta` [Pa s] and density
/// `rho` [kg/m³].
DampedWave kelvin_voigt_wave(double modulus, double eta, double rho, double omega);

}  // namespace gw::analysis
