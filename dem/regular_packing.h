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

/// Fills `system.particles` and `system.box` (and, without z periodicity, two fixed z walls named
/// "bottom" and "top" placed so that the wall contacts carry the same stress P0). `k_n` [N/m] is needed
/// to compute the equilibrium overlap.
void build_regular_packing(const RegularPackingSpec& spec, double k_n, System& system);

}  // namespace gw::dem
