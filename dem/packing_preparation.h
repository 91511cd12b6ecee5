#pragma once
/// \file packing_preparation.h
/// Random packings, second stage: compression of a loose packing to a target pressure P0 (or volume
/// fraction) and relaxation to static equilibrium, by damped dynamics or by FIRE (fire.h); rattlers and
/// packing statistics (docs/scene_keys.md, [packing.preparation]).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/system.h"

namespace gw::dem {

/// How a loose packing is compressed and relaxed.
struct PreparationSpec {
  enum class Method { kDamped, kFire };
  Method method = Method::kFire;
  bool walls = false;             ///< z between a fixed bottom wall and a top wall (else fully periodic)
  double pressure = 0;            ///< target mean stress P0 [Pa], compression positive (> 0: pressure target)
  double volume_fraction = 0;     ///< target φ when pressure == 0 [1]
  Vec3 stress_ratio{1, 1, 1};     ///< target σ_aa ∝ ratio_a, normalised so that the mean is P0
  double mu = 0;                  ///< Coulomb friction during the preparation [1] (the run keeps its own μ)
  double dt = 0;                  ///< MD step [s] (FIRE's initial step)
  double skin = 0;                ///< neighbour-list skin during the preparation [m] (0: the system's)
  double strain_rate = 0;         ///< loose compression rate [1/s], slowed ∝ (1 − 2P/P0) until P ≥ P0/2
  double background_damping = 0;  ///< η_b [1/s], damped method: v ← v exp(−η_b dt) after each step
  double tol_kinetic = 1e-6;      ///< (E_kin + E_rot)/N below tol × the mean elastic energy per contact ½k⟨δ²⟩
  double tol_force = 1e-3;        ///< max_i |F_i, T_i/a_i| below tol × the mean normal contact force
  double tol_pressure = 0.02;     ///< |σ_aa − target_a| ≤ tol P0 on every axis (and on the top wall)
  std::int64_t max_steps = 4000000;  ///< total step budget
  int check_every = 50;           ///< steps between measurements (and box updates)
  int max_cycles = 2000;          ///< relax–correct cycles (a safety net; max_steps is the budget)
  double wall_mass = 0;           ///< top wall mass [kg] (0: the mass of one layer of spheres)
  double wall_damping = 0;        ///< top wall dashpot [kg/s] (0: critical for the wall on its layer)
};

/// Statistics of a packing (reported in the summary and stored with a saved packing).
struct PackingStats {
  std::size_t n_particles = 0, n_contacts = 0, n_wall_contacts = 0, n_rattlers = 0;
  int min_contacts = 4;                ///< rattler rule used: fewer contacts than this
  double volume = 0;                   ///< box (or between walls) [m³]
  double volume_fraction = 0;          ///< Σ (4/3)π a³ / V [1]
  double coordination = 0;             ///< Z = (2 N_c + N_wc) / N, all particles
  double coordination_no_rattlers = 0; ///< the same over non-rattlers and the contacts among them
  double pressure = 0;                 ///< p = tr σ / 3 [Pa]
  std::array<double, 6> stress{};      ///< Luding (2004) σ = (1/V) Σ_c f^c ⊗ l^c, Voigt, compression positive [Pa]
  double stress_anisotropy = 0;        ///< q/p, q = sqrt(3/2 s:s), s = σ − p I [1]
  std::array<double, 6> fabric{};      ///< F = (1/N_c) Σ_c n ⊗ n over particle pairs, Voigt, tr F = 1 [1]
  double fabric_anisotropy = 0;        ///< sqrt(3/2 F':F') / (tr F / 3), F' = F − (tr F/3) I [1]
  double mean_normal_force = 0;        ///< ⟨f_n⟩ over pair contacts [N]
};

/// Outcome of a preparation.
struct PreparationReport {
  bool converged = false;
  std::string method;                 ///< "damped" or "fire"
  std::int64_t n_steps = 0, n_compression_steps = 0, n_fire_restarts = 0;
  int n_cycles = 0;                   ///< relax–correct cycles
  double seconds = 0;                 ///< wall-clock time
  double kinetic_ratio = 0, force_ratio = 0, pressure_error = 0;  ///< the criteria at the end
  PackingStats stats;
};

/// Rattlers: particles with fewer than `min_contacts` contacts (walls count), removed iteratively, since
/// removing a rattler can leave a neighbour below the threshold. Rule (docs/scene_keys.md): d + 1 = 4
/// frictionless (a sphere is stable only if its contact normals span space with 4 forces), 2 frictional.
std::vector<bool> find_rattlers(const System& s, int min_contacts);

/// Measures the statistics of the current state (read-only: contact forces from the stored springs).
/// Precondition: the neighbour list is built for the current positions (an Engine was constructed).
PackingStats packing_stats(const System& s, int min_contacts);

/// Compresses and relaxes `s` (a loose packing from place_random) to the target, leaving it at rest with
/// s.params unchanged (the preparation uses spec.mu), time and counters reset. Walls mode adds walls
/// "bottom" (fixed) and "top" (fixed after preparation) normal to z. Not converged within the budget:
/// report.converged = false (the caller decides).
PreparationReport prepare_packing(System& s, const PreparationSpec& spec);

/// Adds the walls of a preparation between walls: "bottom" (fixed) and "top" at the ends of the box along
/// z (prepare_packing() adds them when `s` has none).
void add_walls(System& s);

}  // namespace gw::dem
