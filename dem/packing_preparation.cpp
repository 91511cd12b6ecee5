#include "dem/packing_preparation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "dem/contact_eval.h"
#include "dem/contact_law.h"
#include "dem/contact_point.h"
#include "dem/diagnostics.h"
#include "dem/engine.h"
#include "dem/fire.h"
#include "dem/particle_order.h"

namespace gw::dem {
namespace {

void add_outer(std::array<double, 6>& t, const Vec3& u, const Vec3& v, double w) {
  t[0] += w * u.x * v.x, t[1] += w * u.y * v.y, t[2] += w * u.z * v.z;
  t[3] += w * 0.5 * (u.y * v.z + u.z * v.y), t[4] += w * 0.5 * (u.x * v.z + u.z * v.x);
  t[5] += w * 0.5 * (u.x * v.y + u.y * v.x);
}

const Wall* find_wall(const System& s, const char* name) {
  for (const Wall& w : s.walls)
    if (w.name == name) return &w;
  return nullptr;
}

double packing_volume(const System& s) {
  const Wall* bottom = find_wall(s, "bottom");
  const Wall* top = find_wall(s, "top");
  if (bottom && top) return s.box.length(0) * s.box.length(1) * (top->position - bottom->position);
  return s.box.volume();
}

double solid_volume(const System& s) {
  double v = 0;
  for (double a : s.particles.radius) v += (4.0 / 3.0) * M_PI * a * a * a;
  return v;
}

/// The contact measurements that drive the preparation.
struct Measure {
  std::array<double, 6> stress{};  ///< Luding (2004) Eq. (8), static part, compression positive [Pa]
  double c[3][3] = {};             ///< affine stiffness dσ_aa/dε_b = (1/V) Σ_c k_n |l|² n_a² n_b² [Pa]
  double mean_fn = 0, mean_elastic = 0;  ///< ⟨f_n⟩ [N], ½ k_n ⟨δ²⟩ [J] over pair contacts
  std::size_t n_contacts = 0;
  double pressure() const { return (stress[0] + stress[1] + stress[2]) / 3.0; }
};

/// Calls on_pair(i, j, e, l, r, δ) for every pair of the list in contact (δ > 0), l = x_i − x_j + shift.
template <class Fn>
void for_each_pair_contact(const System& s, Fn&& on_pair) {
  const Particles& P = s.particles;
  const auto& start = s.list.row_start();
  for (std::uint32_t i = 0; i < P.size(); ++i)
    for (std::uint32_t e = start[i]; e < start[i + 1]; ++e) {
      const std::uint32_t j = s.list.partner()[e];
      const Vec3 l = pair_branch(P.position[i], P.position[j], s.list.shift(s.list.shift_code()[e]));
      const double sum = P.radius[i] + P.radius[j], r2 = norm2(l);
      if (r2 > 1.000001 * sum * sum) continue;  // surely apart (the skin's pairs): no square root
      const double r = std::sqrt(r2), delta = sum - r;
      if (delta > 0) on_pair(i, j, e, l, r, delta);
    }
}

/// One pass over the pair list (no allocation, unlike extract_fabric) plus the wall contacts; forces
/// from the stored springs, as in diagnostics.h (read-only). Without the affine stiffness, which only
/// a correction needs (affine_stiffness): it is most of the arithmetic per contact.
Measure measure(const System& s) {
  const Particles& P = s.particles;
  const double inv_v = 1.0 / packing_volume(s);
  const bool fr = s.frictional() && P.has_rotation();
  Measure m;
  const std::vector<Vec3>& springs = s.pair_spring.list();
  for_each_pair_contact(s, [&](std::uint32_t i, std::uint32_t j, std::uint32_t e, const Vec3& l, double r, double delta) {
    const Vec3 n = (1.0 / r) * l, dv = P.velocity[i] - P.velocity[j];
    const Vec3 vt = fr ? pair_tangential_velocity(dv, n, delta, P.radius[i], P.omega[i], P.radius[j], P.omega[j]) : Vec3{};
    const ContactEval c =
        evaluate_pair(s.params, P.radius[i], P.radius[j], delta, -dot(dv, n), n, vt, fr ? springs[e] : Vec3{}, fr);
    const Vec3 f = c.f_n * n + c.t.force;
    add_outer(m.stress, f, l, inv_v);  // σ = (1/V) Σ f ⊗ l (Luding 2004, Eq. 8, static part)
    m.mean_fn += c.f_n;
    m.mean_elastic += c.energy_n;
    ++m.n_contacts;
  });
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const Wall& wall = s.walls[w];
    for (std::uint32_t i : s.wall_candidates[w]) {
      const double delta = wall_overlap(wall, P.position[i], P.radius[i]);
      if (delta <= 0) continue;
      const Vec3 n = wall_normal(wall);
      const double f_el = evaluate_wall(s.params, P.radius[i], delta, 0.0, n, {}, {}, false).f_n;  // elastic part
      add_outer(m.stress, f_el * n, wall_lever_arm(P.radius[i], delta) * n, inv_v);  // centre to contact
    }
  }
  if (m.n_contacts) m.mean_fn /= double(m.n_contacts), m.mean_elastic /= double(m.n_contacts);
  return m;
}

/// Fills m.c, the affine stiffness over the pair contacts of the current state.
void affine_stiffness(const System& s, Measure& m) {
  const double inv_v = 1.0 / packing_volume(s);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) m.c[a][b] = 0;
  const Particles& P = s.particles;
  for_each_pair_contact(s, [&](std::uint32_t i, std::uint32_t j, std::uint32_t, const Vec3& l, double r, double delta) {
    const Vec3 n = (1.0 / r) * l;
    const double k_n = evaluate_pair(s.params, P.radius[i], P.radius[j], delta, 0.0, n, {}, {}, false).k_n;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m.c[a][b] += inv_v * k_n * r * r * n[a] * n[a] * n[b] * n[b];
  });
}

/// After an external change of positions or box: the spheres renumbered in strip order
/// (particle_order.h; the pair kernel's runs follow the packing as it rearranges), which rebuilds the
/// lists, then the walls' areas.
void rebuild_for_new_box(System& s) {
  renumber(s, strip_order(s.particles, s.box));
  for (Wall& wall : s.walls) wall.area = s.box.length(0) * s.box.length(1);
}

/// Affine rescaling x_a ← o_a + f_a (x_a − o_a) of positions and box (origin: box.lo; along z between
/// walls, the bottom wall, and the top wall moves with the particles when it is not stress-controlled).
void rescale(System& s, const Vec3& f) {
  Vec3 o = s.box.lo;
  const Wall* bottom = find_wall(s, "bottom");
  if (bottom) o.z = bottom->position;
  for (auto& x : s.particles.position)
    for (int a = 0; a < 3; ++a) x[a] = o[a] + f[a] * (x[a] - o[a]);
  for (int a = 0; a < 3; ++a) s.box.hi[a] = o[a] + f[a] * (s.box.hi[a] - o[a]);
  for (Wall& w : s.walls)
    if (w.name == "top" && w.kind != Wall::Kind::kStress) w.position = w.position0 = o.z + f.z * (w.position - o.z);
  rebuild_for_new_box(s);
}

/// One step of the chosen method.
class Stepper {
public:
  Stepper(System& s, const PreparationSpec& spec) : s_(&s) {
    if (spec.method == PreparationSpec::Method::kFire) fire_ = std::make_unique<FireMinimiser>(s, spec.dt);
    else engine_ = std::make_unique<Engine>(s, spec.dt);
    damp_ = std::exp(-spec.background_damping * spec.dt);
  }
  void step() {
    if (fire_) return fire_->step();
    engine_->step();
    if (damp_ == 1.0) return;
    for (auto& v : s_->particles.velocity) v *= damp_;  // background damping, operator split
    for (auto& w : s_->particles.omega) w *= damp_;
  }
  void changed() {
    if (fire_) fire_->restart();
  }
  std::int64_t restarts() const { return fire_ ? fire_->n_restarts() : 0; }

private:
  System* s_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<FireMinimiser> fire_;
  double damp_ = 1.0;
};

/// Targets σ_aa [Pa]: P0 ratio_a with the ratios normalised to mean 1.
Vec3 stress_targets(const PreparationSpec& spec) {
  const Vec3& r = spec.stress_ratio;
  return (3.0 * spec.pressure / (r.x + r.y + r.z)) * r;
}

}  // namespace

std::vector<bool> find_rattlers(const System& s, int min_contacts) {
  const Fabric fab = extract_fabric(s);
  const std::size_t n = s.particles.size();
  std::vector<int> count(n, 0);
  std::vector<std::vector<std::uint32_t>> partners(n);
  for (const FabricContact& c : fab.contacts) {
    ++count[c.i], ++count[c.j];
    partners[c.i].push_back(c.j);
    partners[c.j].push_back(c.i);
  }
  for (const FabricWallContact& c : fab.wall_contacts) ++count[c.particle];
  std::vector<bool> rattler(n, false);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t i = 0; i < n; ++i)
    if (count[i] < min_contacts) rattler[i] = true, queue.push_back(i);
  while (!queue.empty()) {  // removing a rattler removes its contacts from its partners
    const std::uint32_t i = queue.back();
    queue.pop_back();
    for (std::uint32_t j : partners[i])
      if (!rattler[j] && --count[j] < min_contacts) rattler[j] = true, queue.push_back(j);
  }
  return rattler;
}

PackingStats packing_stats(const System& s, int min_contacts) {
  PackingStats st;
  const Fabric fab = extract_fabric(s);
  const std::vector<bool> rattler = find_rattlers(s, min_contacts);
  const Measure m = measure(s);
  st.n_particles = s.particles.size();
  st.n_contacts = fab.contacts.size();
  st.n_wall_contacts = fab.wall_contacts.size();
  st.n_rattlers = static_cast<std::size_t>(std::count(rattler.begin(), rattler.end(), true));
  st.min_contacts = min_contacts;
  st.volume = packing_volume(s);
  st.volume_fraction = solid_volume(s) / st.volume;
  std::size_t ends_kept = 0;
  for (const FabricContact& c : fab.contacts) {
    add_outer(st.fabric, c.normal, c.normal, 1.0 / double(st.n_contacts));  // F = ⟨n ⊗ n⟩
    if (!rattler[c.i] && !rattler[c.j]) ends_kept += 2;
  }
  for (const FabricWallContact& c : fab.wall_contacts) ends_kept += rattler[c.particle] ? 0 : 1;
  const double n = double(st.n_particles), kept = n - double(st.n_rattlers);
  st.coordination = (2.0 * double(st.n_contacts) + double(st.n_wall_contacts)) / n;
  st.coordination_no_rattlers = kept > 0 ? double(ends_kept) / kept : 0.0;
  st.stress = m.stress;
  st.pressure = m.pressure();
  st.mean_normal_force = m.mean_fn;
  // q = sqrt(3/2 s:s) with the off-diagonals counted twice.
  auto deviator_norm = [](const std::array<double, 6>& t) {
    const double p = (t[0] + t[1] + t[2]) / 3.0;
    const double ss = (t[0] - p) * (t[0] - p) + (t[1] - p) * (t[1] - p) + (t[2] - p) * (t[2] - p) +
                      2.0 * (t[3] * t[3] + t[4] * t[4] + t[5] * t[5]);
    return std::sqrt(1.5 * ss);
  };
  st.stress_anisotropy = st.pressure > 0 ? deviator_norm(st.stress) / st.pressure : 0.0;
  st.fabric_anisotropy = st.n_contacts ? deviator_norm(st.fabric) * 3.0 : 0.0;
  return st;
}

namespace {

/// The running preparation: system, spec, stepper, budget and the measured criteria.
struct Prep {
  System& s;
  const PreparationSpec& spec;
  Stepper stepper;
  Vec3 target;
  std::int64_t steps = 0;
  double kinetic_ratio = 0, force_ratio = 0;
  bool loose = false;  ///< the last relaxation stopped early, at the loose force criterion
  bool isotropic = true;  ///< the stress targets are equal on every controlled axis

  bool budget_left() const { return steps < spec.max_steps; }
  void run(int n) {
    for (int k = 0; k < n; ++k) stepper.step();
    steps += n;
  }
  /// The relaxation criteria on the current state (docs/scene_keys.md).
  bool relaxed(const Measure& m) {
    // The kinetic energies as compute_energies() sums them, without its pass over the contacts.
    const Particles& P = s.particles;
    double kinetic = 0, rotational = 0;
    for (std::size_t i = 0; i < P.size(); ++i) kinetic += 0.5 * P.mass[i] * norm2(P.velocity[i]);
    if (P.has_rotation())
      for (std::size_t i = 0; i < P.size(); ++i) rotational += 0.5 * norm2(P.omega[i]) / P.inv_inertia[i];
    double f_max = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      double f2 = norm2(P.force[i]);
      if (P.has_rotation()) f2 += norm2(P.torque[i]) / (P.radius[i] * P.radius[i]);
      f_max = std::max(f_max, f2);
    }
    // Scales without contacts (a gas below a volume-fraction target): overlaps of 1e-6 ā.
    double a_mean = 0;
    for (double a : P.radius) a_mean += a / double(P.size());
    const double d_floor = 1e-6 * a_mean;
    const double e_ref = std::max(m.mean_elastic, 0.5 * s.params.k_n * d_floor * d_floor);
    const double f_ref = std::max(m.mean_fn, s.params.k_n * d_floor);
    kinetic_ratio = (kinetic + rotational) / double(P.size()) / e_ref;
    force_ratio = std::sqrt(f_max) / f_ref;
    return kinetic_ratio < spec.tol_kinetic && force_ratio < spec.tol_force;
  }
  /// Largest relative stress error over the controlled axes and the top wall.
  double stress_error(const Measure& m) const {
    if (spec.pressure <= 0) return 0;
    double err = 0;
    for (int a = 0; a < (spec.walls ? 2 : 3); ++a) err = std::max(err, std::abs(m.stress[a] - target[a]) / spec.pressure);
    if (const Wall* top = find_wall(s, "top"))
      err = std::max(err, std::abs(top->normal_stress() - target.z) / spec.pressure);
    return err;
  }
};

/// Compression at the scene's strain rate, slowed ∝ (1 − 2P/P0), until P ≥ P0/2 (or φ reaches its target).
void compress(Prep& pr) {
  const PreparationSpec& sp = pr.spec;
  const double phi_solid = solid_volume(pr.s);
  double a_mean = 0;
  for (double a : pr.s.particles.radius) a_mean += a / double(pr.s.particles.size());
  while (pr.budget_left()) {
    pr.run(sp.check_every);
    double eps = sp.strain_rate * sp.check_every * sp.dt;
    if (sp.pressure > 0) {
      const double p = measure(pr.s).pressure();
      if (p >= 0.5 * sp.pressure) return;  // the relax–correct cycles take over (Newton steps on σ)
      eps *= std::max(0.05, 1.0 - 2.0 * p / sp.pressure);
      // Once a contact network carries stress, steps stay below half the strain of the target overlap,
      // δ0 / 2a with δ0 ≈ P0 (2a)² / (2√2 k) (the FCC estimate of regular_packing.h).
      if (p > 1e-3 * sp.pressure) eps = std::min(eps, 0.5 * sp.pressure * 2.0 * a_mean / (2.0 * std::sqrt(2.0) * pr.s.params.k_n));
      if (pr.s.params.hertz_mindlin()) {
        // Hertz contacts stiffen with the overlap (F ∝ δ^{3/2}): a packing jammed by one large step
        // overshoots its pressure by orders of magnitude and FIRE's steps, sized for the target, become
        // unstable (300 glass beads to 10 kPa reached 2 GPa). Near random close packing (φ ≈ 0.64) a
        // step closes at most half of the remaining gap in φ, and once a contact carries stress no more
        // than half the target's overlap strain δ0/(2ā) (δ0: the Hertz overlap at the mean force, a
        // quarter of the reference overlap taken at 8 times it, scene_setup.cpp).
        const double eps_overlap = 0.5 * (0.25 * pr.s.params.hm.reference_overlap) / (2.0 * a_mean);
        const double phi = phi_solid / packing_volume(pr.s);
        eps = std::min(eps, p > 0 ? eps_overlap : std::max(eps_overlap, 0.5 * (0.64 - phi) / (3.0 * 0.64)));
      }
    } else {
      const double phi = phi_solid / packing_volume(pr.s);
      if (phi >= sp.volume_fraction * (1 - 1e-12)) return;
      eps = std::min(eps, 1.0 - std::cbrt(phi / sp.volume_fraction));  // the last step lands on φ exactly
    }
    rescale(pr.s, {1 - eps, 1 - eps, 1 - eps});  // between walls the top wall is strain-controlled here
    pr.stepper.changed();
  }
}

/// Largest force imbalance (relative to the mean contact force) at which a relaxation far from the target
/// stress may stop for a correction.
constexpr double kLooseForce = 0.05;

/// Relaxes at fixed box until the criteria hold (or, with a pressure target, P falls below P0/2, or P is
/// far from P0 and the forces are balanced well enough for a correction: pr.loose); returns the last
/// measurement.
Measure relax(Prep& pr) {
  pr.loose = false;
  for (;;) {
    pr.run(pr.spec.check_every);
    const Measure m = measure(pr.s);
    if (pr.relaxed(m) || !pr.budget_left()) return m;
    if (pr.spec.pressure <= 0) continue;
    // Far below the target the stress is corrected at once: relaxing near unjamming is slow and useless.
    if (m.pressure() < 0.5 * pr.spec.pressure) return m;
    // Far from the target pressure, relaxing to the final tolerance is wasted (the next correction
    // disturbs the packing again): the relaxation stops once the force imbalance, relative to its
    // tolerance, is below the pressure error relative to its own (and below kLooseForce). Only the mean
    // stress is corrected from such a state (cycles()).
    // Isotropic targets only: with a stress anisotropy the deviator needs corrections that only a fully
    // relaxed state gives, and mean-only corrections from loose states let it wander (the anisotropic
    // verification test missed its criteria in 4e6 steps that way in an ASan build).
    const double err = std::abs(m.pressure() - pr.spec.pressure) / (pr.spec.tol_pressure * pr.spec.pressure);
    if (pr.isotropic && err > 2.0 && pr.force_ratio < std::min(kLooseForce, pr.spec.tol_force * err))
      return pr.loose = true, m;
  }
}

/// Splits the first `n` diagonal entries of t into their mean and the rest.
void split(const double* t, int n, double* mean, double dev[3]) {
  *mean = 0;
  for (int a = 0; a < n; ++a) *mean += t[a] / n;
  for (int a = 0; a < 3; ++a) dev[a] = a < n ? t[a] - *mean : 0.0;
}

/// Affine strain ε (compression positive) with C ε = Δ_mean/ρ_0 + Δ_dev/ρ_1 on the first `n` axes, Δ the
/// stress error split into its mean and deviator, by Gaussian elimination; C is the affine stiffness and
/// ρ the measured ratios of relaxed to affine response (the deviatoric one → 0 at jamming: the relaxed
/// shear modulus vanishes there while the bulk modulus does not, O'Hern et al. 2003, PRE 68:011306).
/// `mean_only`: the deviator of the error is left out.
Vec3 correction(const Measure& m, const Vec3& target, int n, const double rho[2], bool mean_only) {
  double err[3] = {target[0] - m.stress[0], target[1] - m.stress[1], target[2] - m.stress[2]}, mean, dev[3];
  split(err, n, &mean, dev);
  if (mean_only) dev[0] = dev[1] = dev[2] = 0.0;
  double a[3][4] = {};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) a[i][j] = m.c[i][j];
    a[i][3] = mean / rho[0] + dev[i] / rho[1];
  }
  for (int k = 0; k < n; ++k) {
    int piv = k;
    for (int i = k + 1; i < n; ++i) piv = std::abs(a[i][k]) > std::abs(a[piv][k]) ? i : piv;
    for (int j = 0; j < 4; ++j) std::swap(a[k][j], a[piv][j]);
    if (std::abs(a[k][k]) < 1e-300) return {};
    for (int i = k + 1; i < n; ++i) {
      const double f = a[i][k] / a[k][k];
      for (int j = k; j < 4; ++j) a[i][j] -= f * a[k][j];
    }
  }
  Vec3 eps;
  for (int i = n - 1; i >= 0; --i) {
    double r = a[i][3];
    for (int j = i + 1; j < n; ++j) r -= a[i][j] * eps[j];
    eps[i] = r / a[i][i];
  }
  return eps;
}

/// Lower bound of the measured relaxed/affine ratio of the mean stress. Just above unjamming the relaxed
/// response to a compression is far below the affine one (rearrangements take most of it back), and a
/// larger bound makes the corrections too small: the pressure then creeps up over many cycles.
constexpr double kMinBulkRatio = 0.05;

/// Secant update of ρ from the last correction: measured change over the affine prediction, separately
/// for the mean and the deviator (unless `mean_only`), when the predicted change is above the noise
/// `floor` [Pa].
void update_ratios(const Measure& m, const Measure& prev, const Vec3& predicted, int n, double floor, bool mean_only,
                   double rho[2]) {
  double got[3], want[3], got_m, want_m, got_d[3], want_d[3];
  for (int a = 0; a < 3; ++a) got[a] = m.stress[a] - prev.stress[a], want[a] = predicted[a];
  split(got, n, &got_m, got_d);
  split(want, n, &want_m, want_d);
  if (std::abs(want_m) > 3 * floor) rho[0] = std::clamp(got_m / want_m, kMinBulkRatio, 1.0);
  const double num = got_d[0] * want_d[0] + got_d[1] * want_d[1] + got_d[2] * want_d[2];
  const double den = want_d[0] * want_d[0] + want_d[1] * want_d[1] + want_d[2] * want_d[2];
  // A deviatoric response against the prediction (num < 0) is a rearrangement, not a soft elastic
  // response: clamping its ratio to the floor would raise the gain 1/ρ_dev to its largest, and the next
  // corrections ran the box shape away (anisotropic targets, 300 spheres: 2 of 5 seeds collapsed the
  // box along z or ran out of steps). Fall back to the affine estimate instead.
  if (!mean_only && std::sqrt(den) > floor) rho[1] = num > 0 ? std::clamp(num / den, 0.1, 1.0) : 1.0;
}

/// Turns the top wall into a stress-controlled one with the target σ_zz, its mass (one layer of spheres
/// unless given) and a critical dashpot for the wall on its contacts, 2 sqrt(n_w k_n M).
void release_top_wall(System& s, const PreparationSpec& spec, double sigma_zz) {
  Wall* top = nullptr;
  for (Wall& w : s.walls) top = w.name == "top" ? &w : top;
  const Wall* bottom = find_wall(s, "bottom");
  double mass = 0, a_sum = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) mass += s.particles.mass[i], a_sum += s.particles.radius[i];
  const double layer = 2.0 * a_sum / double(s.particles.size()) / (top->position - bottom->position);
  top->kind = Wall::Kind::kStress;
  top->target_stress = sigma_zz;
  top->mass = spec.wall_mass > 0 ? spec.wall_mass : layer * mass;
  const double n_w = std::max(1.0, layer * double(s.particles.size()));
  top->damping = spec.wall_damping > 0 ? spec.wall_damping : 2.0 * std::sqrt(n_w * s.params.k_n * top->mass);
  top->velocity = 0;
}

/// Leaves the packing at rest with the run's parameters; the top wall becomes fixed where it stands.
void finish(System& s, const ContactParams& run_params) {
  for (auto& v : s.particles.velocity) v = Vec3{};
  for (auto& w : s.particles.omega) w = Vec3{};
  for (Wall& w : s.walls) {
    w.kind = Wall::Kind::kFixed;
    w.position0 = w.position;
    w.velocity = w.velocity_pred = 0;
  }
  s.params = run_params;
  s.time = 0;
  s.step = 0;
  s.wall_work = 0;
}

/// Relax–correct cycles: relax, compare σ with the targets, rescale affinely by the predicted strain.
void cycles(Prep& pr, PreparationReport& rep) {
  const PreparationSpec& sp = pr.spec;
  const int n_axes = sp.walls ? 2 : 3;
  double rho[2] = {1.0, 0.1};  // relaxed/affine response: mean stress, deviator (soft near jamming)
  Measure prev;
  Vec3 predicted;
  bool have_prev = false, prev_mean_only = false;
  for (rep.n_cycles = 0; rep.n_cycles < sp.max_cycles && pr.budget_left();) {
    Measure m = relax(pr);
    ++rep.n_cycles;
    rep.pressure_error = pr.stress_error(m);
    const bool still = pr.relaxed(m);
    if (still && (sp.pressure <= 0 || rep.pressure_error <= sp.tol_pressure)) return void(rep.converged = true);
    if (sp.pressure <= 0) continue;
    if (m.pressure() < 0.02 * sp.pressure) {  // unjammed: compress again
      compress(pr);
      have_prev = false;
      continue;
    }
    // After an early (loose) stop only the mean stress is trusted: the deviator of a state still relaxing
    // is not, and its correction, amplified by 1/ρ_dev, would drive the shape the wrong way.
    const bool mean_only = pr.loose;
    affine_stiffness(pr.s, m);
    if (have_prev)
      update_ratios(m, prev, predicted, n_axes, sp.tol_pressure * sp.pressure, mean_only || prev_mean_only, rho);
    Vec3 eps = correction(m, pr.target, n_axes, rho, mean_only);
    for (int a = 0; a < 3; ++a) eps[a] = std::clamp(eps[a], -0.01, 0.01);
    predicted = Vec3{};
    for (int a = 0; a < n_axes; ++a)
      for (int b = 0; b < n_axes; ++b) predicted[a] += m.c[a][b] * eps[b];
    prev = m;
    have_prev = true;
    prev_mean_only = mean_only;
    rescale(pr.s, {1 - eps.x, 1 - eps.y, 1 - eps.z});
    pr.stepper.changed();
  }
}

}  // namespace

void add_walls(System& s) {
  for (int side : {-1, 1}) {
    Wall w;
    w.name = side < 0 ? "bottom" : "top";
    w.axis = 2;
    w.side = side;
    w.position = w.position0 = side < 0 ? s.box.lo.z : s.box.hi.z;
    w.area = s.box.length(0) * s.box.length(1);
    s.walls.push_back(w);
  }
}

PreparationReport prepare_packing(System& s, const PreparationSpec& spec) {
  const auto t0 = std::chrono::steady_clock::now();
  const ContactParams run_params = s.params;
  const double run_skin = s.list.skin();
  if (spec.skin > 0) s.list = NeighbourList(spec.skin);
  s.params.mu = spec.mu;
  if (spec.walls && s.walls.empty()) add_walls(s);
  renumber(s, strip_order(s.particles, s.box));  // memory locality and runs from the start
  PreparationReport rep;
  rep.method = spec.method == PreparationSpec::Method::kFire ? "fire" : "damped";
  Prep pr{s, spec, Stepper(s, spec), stress_targets(spec)};
  pr.isotropic = pr.target.x == pr.target.y && pr.target.y == pr.target.z;
  compress(pr);
  rep.n_compression_steps = pr.steps;
  if (spec.walls && spec.pressure > 0) release_top_wall(s, spec, pr.target.z);
  cycles(pr, rep);
  rep.n_steps = pr.steps;
  rep.n_fire_restarts = pr.stepper.restarts();
  rep.kinetic_ratio = pr.kinetic_ratio;
  rep.force_ratio = pr.force_ratio;
  // The packing leaves numbered for the pair kernel (particle_order.h; the last relaxation moved the
  // spheres away from the order of the last rescale), with the run's skin, and with the tangential
  // springs it was relaxed with (a frictional preparation's stress balance includes them; the Engine
  // of the run keeps springs that match its list, engine.h).
  renumber(s, strip_order(s.particles, s.box), run_skin);
  rep.stats = packing_stats(s, s.frictional() ? 2 : 4);
  finish(s, run_params);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace gw::dem
