#include "dem/run_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "dem/engine.h"

namespace gw::dem {
namespace {

void sample_energy(const System& s, RunRecord& r) {
  const Energies e = compute_energies(s);
  r.energy_time.push_back(s.time);
  r.kinetic.push_back(e.kinetic);
  r.rotational.push_back(e.rotational);
  r.elastic_normal.push_back(e.elastic_normal);
  r.elastic_tangential.push_back(e.elastic_tangential);
  r.wall_work.push_back(s.wall_work);
}

void sample_probes(const System& s, const RunSettings& rs, RunRecord& r) {
  r.probe_time.push_back(s.time);
  for (const Wall& w : s.walls) {
    r.wall_stress.push_back(w.normal_stress());
    r.wall_position.push_back(w.position);
  }
  if (rs.slabs.size() == 0) return;
  const SlabAverages av = slab_averages(s, rs.slabs, r.position0);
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

}  // namespace

RunResult run_simulation(System& s, const RunSettings& rs, RunRecord& r, const ProgressFn& progress) {
  RunResult res;
  Engine engine(s, rs.dt);
  const std::size_t builds_before = s.list.n_builds();
  r.position0 = s.particles.position;
  res.n_contacts_initial = res.n_contacts_min = res.n_contacts_max = s.counters.n_contacts + s.counters.n_wall_contacts;
  const double a_min = *std::min_element(s.particles.radius.begin(), s.particles.radius.end());
  const double e_scale = 0.5 * s.params.k_n * std::pow(1e-3 * a_min, 2) * static_cast<double>(s.particles.size());
  res.energy_initial = compute_energies(s).total();
  if (rs.energy_every > 0) sample_energy(s, r);
  if (rs.probe_every > 0) sample_probes(s, rs, r);
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t progress_every = std::max<std::int64_t>(1, rs.n_steps / 200);
  for (std::int64_t k = 1; k <= rs.n_steps; ++k) {
    engine.step();
    const StepCounters& c = s.counters;
    const std::size_t n_c = c.n_contacts + c.n_wall_contacts;
    res.n_contacts_min = std::min(res.n_contacts_min, n_c);
    res.n_contacts_max = std::max(res.n_contacts_max, n_c);
    res.n_sliding_max = std::max(res.n_sliding_max, c.n_sliding);
    res.n_tension_max = std::max(res.n_tension_max, c.n_tension);
    res.steps_done = k;
    if (k % rs.check_every == 0 || k == rs.n_steps) {
      const double e = compute_energies(s).total();
      const double bound = rs.blowup_factor * (res.energy_initial + std::abs(s.wall_work) + e_scale);
      if (!state_finite(s) || !std::isfinite(e) || e > bound) {
        std::ostringstream m;
        m << "numerical blow-up detected at step " << k << " (t = " << s.time << " s): total energy " << e
          << " J exceeds " << rs.blowup_factor << " x the energy budget " << bound / rs.blowup_factor
          << " J or is not finite; dt = " << rs.dt << " s is probably above the stability limit";
        res.blew_up = true;
        res.message = m.str();
        break;
      }
    }
    if (rs.energy_every > 0 && k % rs.energy_every == 0) sample_energy(s, r);
    if (rs.probe_every > 0 && k % rs.probe_every == 0) sample_probes(s, rs, r);
    if (progress && (k % progress_every == 0 || k == rs.n_steps)) progress(k, rs.n_steps);
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.n_rebuilds = s.list.n_builds() - builds_before;  // rebuilds during the run, after the initial build
  res.energy_final = compute_energies(s).total();
  return res;
}

}  // namespace gw::dem
