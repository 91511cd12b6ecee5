#pragma once
/// \file diagnostics.h
/// Read-only measurements of a System: energies, slab-averaged stress and kinematics, the contact
/// fabric. None of these touches contact history (design.md §3).
#include <array>
#include <cstdint>
#include <vector>

#include "dem/contact_sample.h"
#include "dem/system.h"

namespace gw::dem {

/// Energies of the current state [J].
struct Energies {
  double kinetic = 0;             ///< Σ ½ m v²
  double rotational = 0;          ///< Σ ½ I ω²
  double elastic_normal = 0;      ///< Σ ½ k_n δ² (pairs and walls)
  double elastic_tangential = 0;  ///< Σ ½ k_t |ξ|² (pairs and walls)
  double total() const { return kinetic + rotational + elastic_normal + elastic_tangential; }
};
Energies compute_energies(const System& s);
/// The energies from a force pass's sample (elastic parts) and the particles (kinetic parts).
Energies energies_from_sample(const System& s, const ContactSample& sample);

/// Slabs normal to `axis` for averaging: slab k covers [edges[k], edges[k+1]).
struct Slabs {
  int axis = 2;
  std::vector<double> edges;  ///< n_slabs + 1 increasing positions [m]
  double cross_section = 0;   ///< area normal to the axis [m²]
  std::size_t size() const { return edges.empty() ? 0 : edges.size() - 1; }
  double centre(std::size_t k) const { return 0.5 * (edges[k] + edges[k + 1]); }
  double thickness(std::size_t k) const { return edges[k + 1] - edges[k]; }
  /// Slab of a coordinate, or -1 outside (NaN included).
  int find(double coordinate) const;
  /// The same, trying slab `hint` first (a particle's slab of the previous sample).
  int find(double coordinate, int hint) const;
};

/// Slab averages at one instant.
struct SlabAverages {
  std::vector<std::array<double, 6>> stress;   ///< Voigt xx,yy,zz,yz,xz,xy, compression positive [Pa]
  std::vector<Vec3> displacement;              ///< mean of minimum_image(x − x0) [m]
  std::vector<Vec3> velocity;                  ///< [m/s]
  std::vector<Vec3> angular_velocity;          ///< [rad/s] (zero in non-rotating scenes)
};

/// Stress per slab after Luding (2004), "Micro-macro transition for anisotropic, frictional granular
/// packings", Int. J. Solids Struct. 41:5821, Eq. (8): σ = (1/V) Σ_{p∈V} w_p [ m_p v'_p ⊗ v'_p +
/// Σ_c f^c ⊗ (x_p − x^c) ], with compression positive, the contact point x^c mid-overlap, v' the velocity
/// fluctuation about the slab mean, and w_p = 1 for the slab holding the particle's centre (each particle's
/// share is given wholly to one slab, exact for layered packings whose slabs are the layers).
/// `position0` gives the reference for displacements. Contact forces are evaluated from the stored springs
/// and the current velocities (contact_sums).
SlabAverages slab_averages(const System& s, const Slabs& slabs, const std::vector<Vec3>& position0);
/// The same with the contact part from a force pass's per-particle sums (`sample` at kSampleStress;
/// with empty stress arrays only the kinetic part): one pass over the particles. `slab_hint`, if given,
/// holds each particle's slab of the previous call (or is empty) and receives this call's.
SlabAverages slab_averages(const System& s, const Slabs& slabs, const std::vector<Vec3>& position0,
                           const ContactSample& sample, std::vector<int>* slab_hint = nullptr);
/// The read-only contact sums of the current state (kSampleStress), as a force pass would give them with
/// the current velocities in the dashpots and the stored springs.
ContactSample contact_sums(const System& s);

/// One particle–particle contact of the fabric (see docs/hdf5_schema.md, /fabric).
struct FabricContact {
  std::uint32_t i, j;
  Vec3 branch, normal, f_t;
  double overlap, f_n;
  bool sliding;
  double k_n = 0, k_t = 0;          ///< the law's incremental stiffnesses here [N/m] (contact_eval.h)
  double gamma_n = 0, gamma_t = 0;  ///< its dashpots here [kg/s]
};
/// One particle–wall contact.
struct FabricWallContact {
  std::uint32_t particle, wall;
  Vec3 normal;
  double overlap, f_n;
  bool sliding = false;  ///< at the Coulomb limit (frictional scenes)
  double k_n = 0, k_t = 0;          ///< the law's incremental stiffnesses here [N/m]
  double gamma_n = 0, gamma_t = 0;  ///< its dashpots here [kg/s]
};
/// The current contact network with forces (read-only evaluation).
struct Fabric {
  std::vector<FabricContact> contacts;
  std::vector<FabricWallContact> wall_contacts;
};
Fabric extract_fabric(const System& s);

}  // namespace gw::dem
