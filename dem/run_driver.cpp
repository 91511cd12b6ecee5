#include "dem/run_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <sstream>

#include "common/errors.h"
#include "dem/contact_eval.h"
#include "dem/contact_point.h"
#include "dem/engine.h"
#include "dem/perturbation.h"

namespace gw::dem {
namespace {

void sample_energy(const System& s, const Energies& e, RunRecord& r) {
  r.energy_time.push_back(s.time);
  r.kinetic.push_back(e.kinetic);
  r.rotational.push_back(e.rotational);
  r.elastic_normal.push_back(e.elastic_normal);
  r.elastic_tangential.push_back(e.elastic_tangential);
  r.wall_work.push_back(s.wall_work);
  r.dissipated_dashpot.push_back(s.dissipation.dashpot);
  r.dissipated_sliding.push_back(s.dissipation.sliding);
}

/// The probes of the current state; `sample` holds the contact stresses of the force pass that ended the
/// step (null: evaluated read-only, at t = 0).
void sample_probes(const System& s, const RunSettings& rs, RunRecord& r, const ContactSample* sample,
                   std::vector<int>* slab_hint = nullptr) {
  r.probe_time.push_back(s.time);
  for (const Wall& w : s.walls) {
    r.wall_stress.push_back(w.normal_stress());
    r.wall_position.push_back(w.position);
  }
  if (rs.slabs.size() == 0) return;
  const SlabAverages av =
      sample ? slab_averages(s, rs.slabs, r.position0, *sample, slab_hint) : slab_averages(s, rs.slabs, r.position0);
  for (std::size_t k = 0; k < rs.slabs.size(); ++k) {
    r.layer_stress.insert(r.layer_stress.end(), av.stress[k].begin(), av.stress[k].end());
    for (int d = 0; d < 3; ++d) {
      r.layer_displacement.push_back(av.displacement[k][d]);
      r.layer_velocity.push_back(av.velocity[k][d]);
      r.layer_angular_velocity.push_back(av.angular_velocity[k][d]);
    }
  }
}

/// Non-finite values anywhere in the particle state.
bool state_finite(const System& s) {
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const Vec3& x = s.particles.position[i];
    const Vec3& v = s.particles.velocity[i];
    if (!std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z)) return false;
  }
  return true;
}

/// The blow-up check after step `k` with the energy `e` [J]: energy created from nothing. Dashpots and
/// sliding only remove energy, so E − E0 − W_walls stays at the integrator's O((ω dt)²) error of the wave
/// energy when stable and grows without bound when not. Sets res.blew_up and the message.
bool blown_up(const System& s, const RunSettings& rs, std::int64_t k, double e, double e_scale, RunResult& res) {
  const double e_wave = (res.energy_initial - res.energy_static) + std::abs(s.wall_work) + e_scale;
  const double created = e - res.energy_initial - s.wall_work;
  if (state_finite(s) && std::isfinite(e) && created <= rs.blowup_factor * e_wave) return false;
  std::ostringstream m;
  m << "numerical blow-up detected at step " << k << " (t = " << s.time << " s): the energy grew by "
    << created << " J without a source, more than " << rs.blowup_factor << " x the wave energy "
    << e_wave << " J (or became non-finite); dt = " << rs.dt << " s is probably above the stability limit";
  res.blew_up = true;
  res.message = m.str();
  return true;
}

/// The Hertz–Mindlin law stiffens with the overlap (k_n = 2 E* √(R* δ)): at a check the largest
/// ω² ~ k_n / m* over the contacts is compared with the one dt_critical was estimated for (the reference
/// pair of contact_params.h), and the limit scaled by √(ω²_ref / ω²_max). Sets res.blew_up and the message
/// when dt is above it (a run that would go unstable stops with its output kept, unless allowed).
bool stiffened_beyond_dt(const System& s, const RunSettings& rs, std::int64_t k, RunResult& res) {
  if (!s.params.hertz_mindlin() || rs.dt_critical <= 0 || rs.allow_unstable_dt) return false;
  const Particles& P = s.particles;
  const double m_ref = 0.5 * *std::min_element(P.mass.begin(), P.mass.end());
  const double w2_ref = s.params.k_n / m_ref;
  double w2 = 0, delta_at = 0;
  const auto& start = s.list.row_start();
  for (std::uint32_t i = 0; i < P.size(); ++i)
    for (std::uint32_t e = start[i]; e < start[i + 1]; ++e) {
      const std::uint32_t j = s.list.partner()[e];
      const Vec3 l = pair_branch(P.position[i], P.position[j], s.list.shift(s.list.shift_code()[e]));
      const double delta = P.radius[i] + P.radius[j] - norm(l);
      if (delta <= 0) continue;
      const double k_n = evaluate_pair(s.params, P.radius[i], P.radius[j], delta, 0.0, {}, {}, {}, false).k_n;
      const double w = k_n * (P.inv_mass[i] + P.inv_mass[j]);  // k / m*
      if (w > w2) w2 = w, delta_at = delta;
    }
  for (std::size_t wi = 0; wi < s.walls.size(); ++wi)
    for (std::uint32_t i : s.wall_candidates[wi]) {
      const double delta = wall_overlap(s.walls[wi], P.position[i], P.radius[i]);
      if (delta <= 0) continue;
      const double w = evaluate_wall(s.params, P.radius[i], delta, 0.0, {}, {}, {}, false).k_n * P.inv_mass[i];
      if (w > w2) w2 = w, delta_at = delta;
    }
  if (w2 <= w2_ref) return false;
  const double limit = rs.dt_critical * std::sqrt(w2_ref / w2);
  if (rs.dt <= limit) return false;
  std::ostringstream m;
  m << "the Hertz-Mindlin packing stiffened at step " << k << " (t = " << s.time << " s): its stiffest contact "
    << "(overlap " << delta_at << " m) is " << std::sqrt(w2 / w2_ref) << " x faster than the one dt was checked for, "
    << "so the stable dt is now " << limit << " s < dt = " << rs.dt
    << " s; lower time.dt, or set time.allow_unstable_dt = true to go on";
  res.blew_up = true;
  res.message = m.str();
  return true;
}

/// Sizes of the whole series, so that a long record is not copied as it grows.
void reserve_series(const System& s, const RunSettings& rs, RunRecord& r) {
  if (rs.probe_every <= 0) return;
  const auto n_t = static_cast<std::size_t>(rs.n_steps / rs.probe_every + 1), n_l = rs.slabs.size();
  r.probe_time.reserve(n_t);
  r.wall_stress.reserve(n_t * s.walls.size()), r.wall_position.reserve(n_t * s.walls.size());
  r.layer_stress.reserve(n_t * n_l * 6);
  for (auto* v : {&r.layer_displacement, &r.layer_velocity, &r.layer_angular_velocity}) v->reserve(n_t * n_l * 3);
}

/// The same for the snapshots (all of them are kept until the run file is written).
void reserve_snapshots(const System& s, const RunSettings& rs, RunRecord& r) {
  const std::size_t n_s = n_snapshots(rs.n_steps, rs.snapshot_every), n = s.particles.size();
  SnapshotRecord& q = r.snapshots;
  q.time.reserve(n_s);
  for (auto* v : {&q.position, &q.velocity, &q.angular_velocity, &q.displacement}) v->reserve(n_s * n * 3);
  q.stress.reserve(n_s * n * 9);
}

/// Steps k = res.steps_done + 1 .. n_steps with their samples, checks and hooks; `res` carries the
/// outcome so far in and the outcome out.
void time_loop(Engine& engine, const RunSettings& rs, RunRecord& r, RunResult& res, const RunHooks& hooks) {
  System& s = engine.system();
  const std::size_t rebuilds_before = res.n_rebuilds, builds_before = s.list.n_builds();
  const double a_min = *std::min_element(s.particles.radius.begin(), s.particles.radius.end());
  const double e_scale = 0.5 * s.params.k_n * std::pow(1e-6 * a_min, 2) * static_cast<double>(s.particles.size());
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t progress_every = std::max<std::int64_t>(1, rs.n_steps / 200);
  // A sampled step's force pass accumulates what its samples need (contact_sample.h): the energies for
  // the energy series and the blow-up check, each particle's contact stress for the slab probes; the
  // other steps run the plain kernel, or, when the energy series is kept, the dissipation-only one (its
  // dashpot and sliding work are integrated over every step).
  ContactSample sample, dissipation_only;
  dissipation_only.level = kSampleDissipation;
  std::vector<int> slab_hint;  // each particle's slab at the previous probe (a search hint only)
  const bool slab_probes = rs.slabs.size() > 0;
  for (std::int64_t k = res.steps_done + 1; k <= rs.n_steps; ++k) {
    const bool check = k % rs.check_every == 0 || k == rs.n_steps;
    const bool energy = rs.energy_every > 0 && k % rs.energy_every == 0;
    const bool probe = rs.probe_every > 0 && k % rs.probe_every == 0;
    const bool snapshot = rs.snapshot_every > 0 && k % rs.snapshot_every == 0;
    if (check || energy || probe || snapshot) {
      sample.level = (probe && slab_probes) || snapshot ? kSampleStress : kSampleEnergy;
      engine.step(sample);
    } else if (rs.energy_every > 0) {
      engine.step(dissipation_only);
    } else {
      engine.step();
    }
    const StepCounters& c = s.counters;
    const std::size_t n_c = c.n_contacts + c.n_wall_contacts;
    res.n_contacts_min = std::min(res.n_contacts_min, n_c);
    res.n_contacts_max = std::max(res.n_contacts_max, n_c);
    res.n_sliding_max = std::max(res.n_sliding_max, c.n_sliding);
    res.n_tension_max = std::max(res.n_tension_max, c.n_tension);
    res.steps_done = k;
    res.n_rebuilds = rebuilds_before + (s.list.n_builds() - builds_before);
    const Energies e_k = check || energy ? energies_from_sample(s, sample) : Energies{};
    if (check && blown_up(s, rs, k, e_k.total(), e_scale, res)) break;
    if (check && stiffened_beyond_dt(s, rs, k, res)) break;
    if (energy) sample_energy(s, e_k, r);
    if (probe) sample_probes(s, rs, r, &sample, &slab_hint);
    if (snapshot) record_snapshot(s, r.position0, sample, r.snapshots);
    if (hooks.progress && (k % progress_every == 0 || k == rs.n_steps)) hooks.progress(k, rs.n_steps);
    if (hooks.stop_requested && k < rs.n_steps)
      if (const int sig = hooks.stop_requested()) {
        res.stop_signal = sig;
        const char* name = sig == SIGINT ? " (SIGINT)" : sig == SIGTERM ? " (SIGTERM)" : "";
        res.message = "stopped by signal " + std::to_string(sig) + name + " after step " + std::to_string(k) + " of " +
                      std::to_string(rs.n_steps) + " (t = " + std::to_string(s.time) + " s)";
        break;
      }
    if (hooks.checkpoint && hooks.checkpoint_every > 0 && k % hooks.checkpoint_every == 0 && k < rs.n_steps)
      hooks.checkpoint(res);
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.energy_final = compute_energies(s).total();
}

}  // namespace

RunResult run_simulation(System& s, const RunSettings& rs, RunRecord& r, const RunHooks& hooks) {
  RunResult res;
  s.dissipation = Dissipation{};  // D(t) counts from the start of the run, like the energy series
  Engine engine(s, rs.dt);
  const std::size_t builds_at_start = s.list.n_builds();
  r.position0 = s.particles.position;
  reserve_series(s, rs, r);
  reserve_snapshots(s, rs, r);
  res.energy_static = compute_energies(s).total();  // before the perturbation
  if (rs.perturbation.kind != LayerPerturbation::Kind::kNone) {
    const double ratio = opening_ratio(s, rs.slabs, rs.perturbation);
    if (rs.require_linear && ratio >= 1.0)
      throw InputError(rs.scene_file, "perturbation.amplitude",
                       "would open contacts (largest overlap change " + std::to_string(ratio) +
                           " x the overlap); lower the amplitude or set perturbation.linear = false");
    apply_perturbation(s, rs.slabs, rs.perturbation);
    evaluate_forces_readonly(s, 0.0);  // F(0) of the perturbed state; springs stay at zero
  }
  res.n_contacts_initial = res.n_contacts_min = res.n_contacts_max = s.counters.n_contacts + s.counters.n_wall_contacts;
  res.n_rebuilds = s.list.n_builds() - builds_at_start;
  res.energy_initial = compute_energies(s).total();
  if (rs.energy_every > 0) sample_energy(s, compute_energies(s), r);
  if (rs.probe_every > 0) sample_probes(s, rs, r, nullptr);
  if (rs.snapshot_every > 0) record_snapshot(s, r.position0, contact_sums(s), r.snapshots);
  time_loop(engine, rs, r, res, hooks);
  return res;
}

RunResult run_simulation(System& s, const RunSettings& rs, RunRecord& r, const ProgressFn& progress) {
  RunHooks hooks;
  hooks.progress = progress;
  return run_simulation(s, rs, r, hooks);
}

RunResult resume_simulation(System& s, const RunSettings& rs, RunRecord& r, const RunResult& so_far,
                            const RunHooks& hooks) {
  RunResult res = so_far;
  res.stop_signal = 0;
  res.message.clear();
  Engine engine(s, rs.dt, Engine::Resume{});
  reserve_series(s, rs, r);
  reserve_snapshots(s, rs, r);
  time_loop(engine, rs, r, res, hooks);
  return res;
}

}  // namespace gw::dem
