#include "dem/engine.h"

#include <algorithm>

#include <cmath>
#include <type_traits>

#include "dem/contact_forces.h"

namespace gw::dem {
namespace {

/// Forces (and torques) of the step; with half_kick > 0 and no walls the pair kernel may apply the
/// closing half kick too (returns whether it did).
template <bool kFriction, bool kWalls, bool kWriteHistory, int kSample = kSampleNone>
bool compute_forces(System& s, double dt, double half_kick = 0, ContactSample* smp = nullptr) {
  StepCounters c;
  if constexpr (kSample > kSampleNone) smp->reset(s.particles.size());
  // Sets the forces (and torques); the walls add theirs, so with walls the kick waits.
  const bool kicked = pair_forces<kFriction, kWriteHistory, kSample>(s, dt, c, kWalls ? 0.0 : half_kick, smp);
  if constexpr (kWalls) wall_forces<kFriction, kWriteHistory, kSample>(s, dt, c, smp);
  s.counters = c;
  return kicked;
}

/// Particles within reach (a_i + skin) of each wall, rebuilt with the neighbour list.
void build_wall_candidates(System& s) {
  s.wall_candidates.assign(s.walls.size(), {});
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    Wall& wall = s.walls[w];
    for (std::uint32_t i = 0; i < s.particles.size(); ++i) {
      const double dist = (s.particles.position[i][wall.axis] - wall.position) * wall.inward();
      if (dist < s.particles.radius[i] + s.list.skin()) s.wall_candidates[w].push_back(i);
    }
    wall.travel_since_build = 0;
  }
}

void rebuild_with(System& s, bool frictional) {
  for (auto& x : s.particles.position) x = s.box.wrap(x);
  s.list.build(s.particles.position, s.particles.radius, s.box, frictional ? &s.pair_spring.edit() : nullptr);
  build_wall_candidates(s);
}

/// Wall motion for the drift from t to t + dt; returns nothing, accumulates the wall work.
void move_walls(System& s, double dt) {
  for (Wall& w : s.walls) {
    const double old = w.position;
    w.position_before = old;
    if (w.kind == Wall::Kind::kMoving) {
      w.position = w.position0 + w.inward() * w.trajectory->value(s.time + dt);
      w.velocity = w.inward() * w.trajectory->derivative(s.time + 0.5 * dt);  // mid-step, like the particles
      w.velocity_pred = w.inward() * w.trajectory->derivative(s.time + dt);
    } else if (w.kind == Wall::Kind::kStress) {
      w.position += dt * w.velocity;
    }
    w.travel_since_build += std::abs(w.position - old);
    // Work on the particles: the axial force on them is −w.force (midpoint rule with the old force; the
    // second half is added after the force evaluation).
    s.wall_work += -0.5 * w.force * (w.position - old);
  }
}

/// Half kick of a stress-controlled wall: M ẍ = F + inward σ_t A − γ_w ẋ.
void kick_stress_walls(System& s, double half_dt) {
  for (Wall& w : s.walls) {
    if (w.kind != Wall::Kind::kStress) continue;
    const double f_total = w.force + w.inward() * w.target_stress * w.area - w.damping * w.velocity;
    w.velocity += half_dt * f_total / w.mass;
    w.velocity_pred = w.velocity + half_dt * f_total / w.mass;  // used after the first half kick
  }
}

/// Half kick v += (dt/2) F/m (and ω += (dt/2) T/I). Raw pointers: through the vectors GCC would reload
/// the data pointers after every store and not vectorise.
template <bool kFriction>
void kick(Particles& P, double half_dt) {
  const std::size_t n = P.size();
  Vec3* __restrict v = P.velocity.data();
  const Vec3* __restrict f = P.force.data();
  const double* __restrict inv_m = P.inv_mass.data();
  for (std::size_t i = 0; i < n; ++i) v[i] += (half_dt * inv_m[i]) * f[i];
  if constexpr (kFriction) {
    Vec3* __restrict w = P.omega.data();
    const Vec3* __restrict t = P.torque.data();
    const double* __restrict inv_i = P.inv_inertia.data();
    for (std::size_t i = 0; i < n; ++i) w[i] += (half_dt * inv_i[i]) * t[i];
  }
}

/// The first half of a step in one pass over the particles: half kick, the predicted velocities for the
/// dashpots and the drift, x += dt v(t + dt/2) (and the half kick of the rotations). Returns whether the
/// list is due for a rebuild (some particle beyond `limit2` from its position at the last build,
/// NeighbourList::rebuild_limit2), tested in the same pass so that the positions are read once.
/// Dashpots are evaluated with the predicted end-of-step velocity v(t+dt) ≈ v(t+dt/2) + (dt/2) F(t)/m
/// instead of the mid-step one, which would lag by dt/2 and shorten the contact by a relative η0 dt/2
/// (first order in dt); with the prediction the error is second order (velocity Verlet with a predicted
/// velocity for dissipative forces, Groot & Warren 1997, J. Chem. Phys. 107:4423, λ = 1/2).
template <bool kFriction>
bool kick_predict_drift(Particles& P, double dt, const NeighbourList& list, double limit2) {
  const std::size_t n = P.size();
  const double h = 0.5 * dt;
  const bool due = list.reference().size() != n || limit2 < 0;
  Vec3* __restrict x = P.position.data();
  Vec3* __restrict v = P.velocity.data();
  const Vec3* __restrict f = P.force.data();
  const double* __restrict inv_m = P.inv_mass.data();
  Vec3* __restrict u = P.velocity_pred.size() == n ? P.velocity_pred.data() : nullptr;
  // Four loops (predicted velocity or not, test or not) so that each vectorises; the test is a count
  // without an early exit.
  std::size_t n_moved = 0;
  auto drift = [&](auto predict, auto test) {
    const Vec3* __restrict ref = list.reference().data();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 a = (h * inv_m[i]) * f[i];
      v[i] += a;
      if constexpr (decltype(predict)::value) u[i] = v[i] + a;
      x[i] += dt * v[i];
      if constexpr (decltype(test)::value) n_moved += static_cast<std::size_t>(norm2(x[i] - ref[i]) > limit2);
    }
  };
  using Yes = std::true_type;
  using No = std::false_type;
  if (u && !due) drift(Yes{}, Yes{});
  else if (u) drift(Yes{}, No{});
  else if (!due) drift(No{}, Yes{});
  else drift(No{}, No{});
  if constexpr (kFriction) {
    Vec3* __restrict w = P.omega.data();
    const Vec3* __restrict t = P.torque.data();
    const double* __restrict inv_i = P.inv_inertia.data();
    Vec3* __restrict q = P.omega_pred.size() == n ? P.omega_pred.data() : nullptr;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 a = (h * inv_i[i]) * t[i];
      w[i] += a;
      if (q) q[i] = w[i] + a;
    }
  }
  return due || n_moved > 0;
}

template <bool kFriction, bool kWalls, int kSample>
void step_impl(System& s, double dt, ContactSample* smp) {
  Particles& P = s.particles;
  const double h = 0.5 * dt;
  // The walls first: their kick and motion do not depend on the particles' drift, and their travel
  // enters the rebuild test made during the drift.
  if constexpr (kWalls) kick_stress_walls(s, h);
  double wall_travel = 0;
  if constexpr (kWalls) {
    move_walls(s, dt);
    for (const Wall& w : s.walls) wall_travel = std::max(wall_travel, w.travel_since_build);
  }
  if (kick_predict_drift<kFriction>(P, dt, s.list, s.list.rebuild_limit2(wall_travel))) rebuild_with(s, kFriction);
  const bool kicked = compute_forces<kFriction, kWalls, true, kSample>(s, dt, h, smp);
  if constexpr (kSample >= kSampleDissipation) {
    Dissipation& d = s.dissipation;
    d.dashpot += h * (d.power + smp->dashpot_power);  // trapezoidal rule (system.h)
    d.power = smp->dashpot_power;
    d.sliding += smp->sliding_loss;
  }
  if constexpr (kWalls)
    for (const Wall& w : s.walls) s.wall_work += -0.5 * w.force * (w.position - w.position_before);
  if (!kicked) kick<kFriction>(P, h);
  if constexpr (kWalls) kick_stress_walls(s, h);
  s.time += dt;
  ++s.step;
}

template <bool kFriction, bool kWalls>
void set_kernels(void (*fn[kSampleLevels])(System&, double, ContactSample*)) {
  fn[kSampleNone] = step_impl<kFriction, kWalls, kSampleNone>;
  fn[kSampleDissipation] = step_impl<kFriction, kWalls, kSampleDissipation>;
  fn[kSampleEnergy] = step_impl<kFriction, kWalls, kSampleEnergy>;
  fn[kSampleStress] = step_impl<kFriction, kWalls, kSampleStress>;
}

/// The read-only evaluation at one sampling level.
template <int kSample>
void readonly_forces(System& s, double dt, ContactSample* smp) {
  const bool fr = s.frictional() && s.particles.has_rotation();
  const bool wl = s.has_walls();
  if (fr && wl) compute_forces<true, true, false, kSample>(s, dt, 0, smp);
  else if (fr) compute_forces<true, false, false, kSample>(s, dt, 0, smp);
  else if (wl) compute_forces<false, true, false, kSample>(s, dt, 0, smp);
  else compute_forces<false, false, false, kSample>(s, dt, 0, smp);
}

}  // namespace

Engine::Engine(System& system, double dt) : system_(&system), dt_(dt) {
  System& s = system;
  const bool fr = s.frictional();
  s.particles.enable_rotation(fr);
  const bool damped = s.params.gamma_n > 0 || (fr && s.params.gamma_t > 0);
  s.particles.velocity_pred.assign(damped ? s.particles.size() : 0, Vec3{});
  // The predicted angular velocity only matters for a tangential dashpot (the normal relative velocity
  // does not depend on ω), so a scene with γ_t = 0 (the seed's) neither stores nor gathers it.
  s.particles.omega_pred.assign(fr && s.params.gamma_t > 0 ? s.particles.size() : 0, Vec3{});
  // Tangential springs that arrive with the system, one per pair of its list (a frictional packing
  // preparation's, or a packing file's, dem/packing_file.h), are the contacts' history: they are kept
  // (and carried through the rebuild), so that the packing starts in the equilibrium it was relaxed to.
  // Anything else starts from xi = 0.
  const bool carry = fr && s.has_list_springs();
  const bool carry_walls = fr && s.wall_spring.size() == s.walls.size() &&
                           std::all_of(s.wall_spring.begin(), s.wall_spring.end(),
                                       [&](const std::vector<Vec3>& w) { return w.size() == s.particles.size(); });
  if (!carry) s.pair_spring.edit().clear();
  if (!carry_walls) s.wall_spring.assign(fr ? s.walls.size() : 0, std::vector<Vec3>(fr ? s.particles.size() : 0));
  rebuild_with(s, carry);
  if (fr && !carry) s.pair_spring.edit().assign(s.list.n_pairs(), Vec3{});
  choose_kernel();
  evaluate_forces_readonly(s, 0.0);  // F(0) from ξ(0): no spring increment at t = 0
}

Engine::Engine(System& system, double dt, Resume) : system_(&system), dt_(dt) { choose_kernel(); }

void Engine::choose_kernel() {
  const bool fr = system_->frictional(), wl = system_->has_walls();
  // The one dispatch point: scene physics -> one of the supported kernels (each in its three sampling
  // levels, contact_sample.h).
  if (fr && wl) set_kernels<true, true>(step_fn_), kernel_name_ = "frictional+walls";
  else if (fr) set_kernels<true, false>(step_fn_), kernel_name_ = "frictional+periodic";
  else if (wl) set_kernels<false, true>(step_fn_), kernel_name_ = "frictionless+walls";
  else set_kernels<false, false>(step_fn_), kernel_name_ = "frictionless+periodic";
}

void rebuild_lists(System& s) { rebuild_with(s, s.frictional() && s.particles.has_rotation()); }

StepCounters evaluate_forces_readonly(System& s, double dt, ContactSample* sample) {
  // Outside a step the dashpots see the current velocities.
  Particles& P = s.particles;
  if (P.velocity_pred.size() == P.size()) P.velocity_pred = P.velocity;
  if (P.omega_pred.size() == P.size()) P.omega_pred = P.omega;
  for (Wall& w : s.walls) w.velocity_pred = w.velocity;
  // At least the dashpot power, which the trapezoidal rule of the next step's dissipation starts from.
  ContactSample own;
  own.level = kSampleDissipation;
  ContactSample* smp = sample ? sample : &own;
  if (smp->level >= kSampleStress) readonly_forces<kSampleStress>(s, dt, smp);
  else if (smp->level >= kSampleEnergy) readonly_forces<kSampleEnergy>(s, dt, smp);
  else readonly_forces<kSampleDissipation>(s, dt, smp);
  s.dissipation.power = smp->dashpot_power;
  return s.counters;
}

}  // namespace gw::dem
