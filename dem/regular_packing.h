#pragma once
/// \file regular_packing.h
/// The seed's regular monodisperse packing (Mouraille & Luding §2.2, Fig. 1): square layers in x–y with
/// in-plane spacing d, each layer in the holes of the one below (offset (d/2, d/2), height d/√2). This is
/// FCC seen along [001]: 12 touching neighbours, volume fraction π/(3√2) ≈ 0.7405 at d = 2a.
#include "dem/system.h"

namespace gw::dem {

/// Geometry of a regular packing.
struct RegularPackingSpec {
  int n_x = 10, n_y = 10, n_layers = 60;  ///< particles per row, rows per layer, layers
  double radius = 1e-3;                   ///< a [m]
  double density = 2000;                  ///< ρ [kg/m³]
  double pressure = 0;                    ///< P0 [Pa]: uniform compression in static equilibrium (0: touching)
  bool periodic_z = false;                ///< periodic along z (needs an even n_layers) or walls at both ends
};

/// Overlap δ of every contact of the regular packing under isotropic pressure P0 [m]:
/// σ = (1/V_p) ½ Σ_12 k δ d n⊗n = 2√2 k δ / d² · I with d = 2a − δ (V_p = d³/√2, Σ n⊗n = 4 I),
/// so P0 (2a − δ)² = 2√2 k δ, solved for the small root.
double regular_packing_overlap(double radius, double k_n, double pressure);

/// The same for Hertz contacts (hertz_mindlin_law.h, R* = a/2): P0 (2a − δ)² = 2√2 (4/3) E* √(a/2) δ^{3/2},
/// solved by Newton's method (the left side falls and the right rises with δ: one root in (0, 2a)).
double regular_packing_overlap_hertz(double radius, double e_star, double pressure);

/// The overlaps of the regular packing under `spec.pressure` with the contact law of `p`.
struct RegularOverlaps {
  double pair = 0;  ///< δ of every pair contact [m]
  double wall = 0;  ///< δ_w of a wall contact, which carries the 4 upper contacts' 2√2 f (walls only) [m]
};
RegularOverlaps regular_packing_overlaps(const RegularPackingSpec& spec, const ContactParams& p);

/// Fills `system.particles` and `system.box` (and, without z periodicity, two fixed z walls named
/// "bottom" and "top" placed so that the wall contacts carry the same stress P0). The contact law `p`
/// gives the equilibrium overlaps.
void build_regular_packing(const RegularPackingSpec& spec, const ContactParams& p, System& system);
/// build_regular_packing() for the linear law of stiffness `k_n` [N/m].
void build_regular_packing(const RegularPackingSpec& spec, double k_n, System& system);

}  // namespace gw::dem
