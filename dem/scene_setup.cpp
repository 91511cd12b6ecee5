#include "dem/scene_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "common/pulse.h"
#include "common/step_count.h"
#include "dem/contact_params.h"
#include "dem/contact_point.h"
#include "dem/hertz_restitution.h"
#include "dem/particle_order.h"
#include "dem/regular_packing.h"
#include "dem/snapshots.h"
#include "dem/random_scene.h"

namespace gw::dem {
namespace {

const Range kPos = Range::positive();
const Range kNonNeg = Range::non_negative();

std::string fmt_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// [material] with law = "hertz_mindlin": youngs_modulus, poisson_ratio, restitution, mu, dashpot_tension.
/// The linear law's keys are refused; the reference linearization is set once the packing is known
/// (set_hertz_reference).
ContactParams read_hertz_mindlin(Scene& sc, double density) {
  for (const char* key : {"k_n", "k_t", "k_t_ratio", "gamma_n", "gamma_t", "t_c"})
    if (sc.has(std::string("material.") + key))
      sc.fail(std::string("material.") + key,
              "not a key of material.law = \"hertz_mindlin\": its stiffnesses follow from material.youngs_modulus "
              "and material.poisson_ratio, its dashpots from material.restitution");
  ContactParams p;
  p.law = ContactLawKind::kHertzMindlin;
  const double e = sc.require_double("material.youngs_modulus", kPos, "Pa");
  const double nu = sc.require_double("material.poisson_ratio", {-1.0, 0.5, true, true}, "1");
  const double g = e / (2.0 * (1.0 + nu));  // shear modulus
  p.hm.e_star = e / (2.0 * (1.0 - nu * nu));  // two identical grains (Johnson 1985, §4.2)
  p.hm.g_star = g / (2.0 * (2.0 - nu));       // (Johnson 1985, §7.2)
  p.hm.density = density;
  const std::string tension = sc.get_string("material.dashpot_tension", "allow", {"allow", "clip"});
  p.tension = tension == "clip" ? DashpotTension::kClip : DashpotTension::kAllow;
  const double r = sc.require_double("material.restitution", Range::closed(kHertzMinRestitution, 1.0), "1");
  p.hm.damping = hertz_damping(r, p.tension == DashpotTension::kClip);
  p.mu = sc.get_double("material.mu", 0.0, Range::closed(0.0, 100.0), "1");
  p.k_t = 1.0;  // a placeholder > 0 until set_hertz_reference: frictional() asks mu > 0 && k_t > 0
  return p;
}

/// k_n = 2 E* a_c, k_t = 8 G* a_c (a_c = √(R* δ)) and the dashpots c √(m* k) of the Hertz–Mindlin law at
/// overlap δ for the pair (R*, m*), into p (the reference linearization) and p.hm.reference_overlap.
void hertz_linearization(ContactParams& p, double r_star, double m_star, double delta) {
  p.hm.reference_overlap = delta;
  const double a_c = std::sqrt(r_star * delta);
  p.k_n = 2.0 * p.hm.e_star * a_c;
  p.k_t = 8.0 * p.hm.g_star * a_c;
  p.gamma_n = p.hm.damping * std::sqrt(m_star * p.k_n);
  p.gamma_t = p.hm.damping * std::sqrt(m_star * p.k_t);
}

/// The Hertz–Mindlin law's linearization at the reference overlap δ_ref of a pair of the smallest grains
/// (R* = a/2, m* = m/2), into p.k_n, γ_n, k_t, γ_t: what dt, t_c and r are derived from. δ_ref is the
/// stiffest static contact of the packing (a wall contact, R* = a, counts as the pair overlap 2 δ_w of the
/// same k_n), or if larger the overlap of a head-on collision at twice the fastest particle's speed,
/// δ_max = (15 m* v² / (16 E* √R*))^{2/5} (Johnson 1985, §11.1).
void set_hertz_reference(Scene& sc, System& s, double max_pair_overlap) {
  ContactParams& p = s.params;
  const Particles& P = s.particles;
  const std::size_t i_min = static_cast<std::size_t>(std::min_element(P.mass.begin(), P.mass.end()) - P.mass.begin());
  const double r_star = 0.5 * P.radius[i_min], m_star = 0.5 * P.mass[i_min];
  double delta = max_pair_overlap, v_max = 0;
  for (const Wall& w : s.walls)
    for (std::size_t i = 0; i < P.size(); ++i) delta = std::max(delta, 2.0 * wall_overlap(w, P.position[i], P.radius[i]));
  for (const Vec3& v : P.velocity) v_max = std::max(v_max, norm(v));
  const double v = 2.0 * v_max;
  delta = std::max(delta, std::pow(15.0 * m_star * v * v / (16.0 * p.hm.e_star * std::sqrt(r_star)), 0.4));
  if (!(delta > 0) && p.hm.reference_overlap > 0) return;  // a random packing not prepared (the validation pass)
  if (!(delta > 0))
    sc.fail("material.law", "a Hertz-Mindlin packing without overlaps or motion has no contact stiffness (k_n = 2 E* "
                            "sqrt(R* delta) vanishes at delta = 0): give packing.pressure > 0, overlaps or velocities");
  hertz_linearization(p, r_star, m_star, delta);
}

/// Before a random packing is prepared with the Hertz–Mindlin law, its reference (the preparation's
/// time step and the compression's step bounds) is taken at 8 times the mean contact force the target
/// pressure gives, f = 4π ā² P / (Z φ) (analysis/effective_medium.h; Z = 6, φ = 0.64, a frictionless
/// random packing near jamming), for a pair of the smallest grains: the largest forces of a random packing
/// reach several times the mean (an exponential tail, Radjai et al. 1996, PRL 77:274), its transients
/// during the preparation more, and FIRE's steps grow to 10 × the MD step (dem/fire.h), which the
/// stiffest contact must still allow (at the mean force itself FIRE went unstable: 300 glass beads at
/// 100 kPa overshot to 2 GPa). set_hertz_reference() retakes the reference from the prepared packing.
void set_hertz_preparation_reference(Scene& sc, ContactParams& p, const std::vector<double>& radii, double density) {
  const auto pressure = sc.find_double("packing.preparation.pressure", kPos, "Pa");
  if (!pressure)
    sc.fail("packing.preparation.pressure", "a random packing with material.law = \"hertz_mindlin\" is prepared to a "
                                            "pressure (Pa, > 0): its contact stiffness depends on it");
  double a_mean = 0;
  for (double a : radii) a_mean += a / double(radii.size());
  const double a_min = *std::min_element(radii.begin(), radii.end());
  const double f = 8.0 * 4.0 * M_PI * a_mean * a_mean * *pressure / (6.0 * 0.64);
  const double r_star = 0.5 * a_min, m_star = 0.5 * density * (4.0 / 3.0) * M_PI * a_min * a_min * a_min;
  hertz_linearization(p, r_star, m_star, std::pow(3.0 * f / (4.0 * p.hm.e_star * std::sqrt(r_star)), 2.0 / 3.0));
}

/// [material]: (k_n, k_t | k_t_ratio, gamma_n, gamma_t, mu) or (t_c, restitution, k_t_ratio, mu), or the
/// Hertz–Mindlin law's keys (read_hertz_mindlin).
ContactParams read_contact(Scene& sc, double reference_mass, double density) {
  if (sc.get_string("material.law", "linear", {"linear", "hertz_mindlin"}) == "hertz_mindlin")
    return read_hertz_mindlin(sc, density);
  ContactParams p;
  const bool by_time = sc.has("material.t_c");
  const auto k_n = sc.find_double("material.k_n", kPos, "N/m");
  const auto t_c = sc.find_double("material.t_c", kPos, "s");
  const auto r = sc.find_double("material.restitution", {0.0, 1.0, true, false}, "1");
  const auto g_n = sc.find_double("material.gamma_n", kNonNeg, "kg/s");
  if (by_time && (k_n || g_n)) sc.fail("material.t_c", "give either (k_n, gamma_n) or (t_c, restitution), not both");
  if (by_time) {
    if (!r) sc.fail("material.restitution", "required with material.t_c (a number in (0, 1])");
    stiffness_from_time(*t_c, *r, 0.5 * reference_mass, &p.k_n, &p.gamma_n);
  } else {
    if (!k_n) sc.fail("material.k_n", "required key is missing (N/m, > 0), or give material.t_c and restitution");
    if (r) sc.fail("material.restitution", "only allowed together with material.t_c");
    p.k_n = *k_n;
    p.gamma_n = g_n.value_or(0.0);
  }
  const auto k_t = sc.find_double("material.k_t", kNonNeg, "N/m");
  const auto ratio = sc.find_double("material.k_t_ratio", Range::closed(0.0, 10.0), "1");
  if (k_t && ratio) sc.fail("material.k_t", "give either k_t or k_t_ratio, not both");
  p.k_t = k_t ? *k_t : ratio.value_or(0.2) * p.k_n;
  p.gamma_t = sc.get_double("material.gamma_t", 0.0, kNonNeg, "kg/s");
  p.mu = sc.get_double("material.mu", 0.0, Range::closed(0.0, 100.0), "1");
  const std::string tension = sc.get_string("material.dashpot_tension", "allow", {"allow", "clip"});
  p.tension = tension == "clip" ? DashpotTension::kClip : DashpotTension::kAllow;
  if (p.mu > 0 && p.k_t == 0) sc.fail("material.mu", "friction needs a tangential spring: k_t or k_t_ratio > 0");
  return p;
}

/// [packing] type = "list": explicit spheres (for small experiments and tests).
void read_list_packing(Scene& sc, System& s) {
  const std::size_t n = sc.array_size("packing.particles");
  if (n == 0) sc.fail("packing.particles", "a list packing needs at least one [[packing.particles]] entry");
  for (std::size_t i = 0; i < n; ++i) {
    const std::string k = "packing.particles[" + std::to_string(i) + "]";
    const auto x = sc.get_double_list(k + ".position", {}, Range{}, "m");
    if (x.size() != 3) sc.fail(k + ".position", "expected [x, y, z] in m");
    s.particles.add({x[0], x[1], x[2]}, sc.require_double(k + ".radius", kPos, "m"), s.density);
    const auto v = sc.get_double_list(k + ".velocity", {0, 0, 0}, Range{}, "m/s");
    if (v.size() != 3) sc.fail(k + ".velocity", "expected [vx, vy, vz] in m/s");
    s.particles.velocity.back() = {v[0], v[1], v[2]};
  }
  const auto lo = sc.get_double_list("packing.box_lo", {}, Range{}, "m");
  const auto hi = sc.get_double_list("packing.box_hi", {}, Range{}, "m");
  if (lo.size() != 3) sc.fail("packing.box_lo", "required for a list packing: [x, y, z] in m");
  if (hi.size() != 3) sc.fail("packing.box_hi", "required for a list packing: [x, y, z] in m");
  s.box.lo = {lo[0], lo[1], lo[2]};
  s.box.hi = {hi[0], hi[1], hi[2]};
  for (int a = 0; a < 3; ++a)
    if (!(s.box.hi[a] > s.box.lo[a])) sc.fail("packing.box_hi", "box_hi must exceed box_lo on every axis");
  static const char* names[3] = {"boundary.x", "boundary.y", "boundary.z"};
  for (int a = 0; a < 3; ++a) s.box.periodic[a] = sc.get_string(names[a], "periodic", {"periodic", "open"}) == "periodic";
}

/// [walls.<name>]: kind and motion of the regular packing's "bottom" and "top" walls.
void read_walls(Scene& sc, System& s) {
  for (Wall& w : s.walls) {
    const std::string k = "walls." + w.name;
    const std::string kind = sc.get_string(k + ".kind", "fixed", {"fixed", "moving", "stress"});
    if (kind == "moving") {
      w.kind = Wall::Kind::kMoving;
      w.trajectory = Pulse::from_scene(sc, k + ".motion", "m");
    } else if (kind == "stress") {
      w.kind = Wall::Kind::kStress;
      w.target_stress = sc.require_double(k + ".stress", kNonNeg, "Pa");
      w.mass = sc.require_double(k + ".mass", kPos, "kg");
      w.damping = sc.get_double(k + ".damping", 0.0, kNonNeg, "kg/s");
    }
  }
}

/// The key that sets sphere `i`'s radius in a packing of `type`.
std::string radius_key(const std::string& type, std::size_t i) {
  if (type == "list") return "packing.particles[" + std::to_string(i) + "].radius";
  if (type == "random") return "packing.radii";
  return type == "file" ? "packing.file" : "packing.radius";
}

/// A radius must give a finite, positive sphere volume 4/3 π a³ (else the fault is the radius, not the
/// density that multiplies it) and, with the density, a finite positive mass.
void check_radius(Scene& sc, const std::string& key, double density, double a) {
  const double volume = (4.0 / 3.0) * M_PI * a * a * a;
  if (!(a > 0) || !(volume > 0) || !std::isfinite(volume))
    sc.fail(key, "radius " + fmt_number(a) + " m gives no finite positive sphere volume 4/3 pi a^3 (" +
                     fmt_number(volume) + " m^3); radii must lie in about [1e-100, 1e100] m");
  const double mass = density * volume;
  if (!(mass > 0) || !std::isfinite(mass))
    sc.fail("material.density", "density " + fmt_number(density) + " kg/m^3 times the sphere volume " +
                                    fmt_number(volume) + " m^3 gives no finite positive mass");
}

void check_particles(Scene& sc, const System& s, const std::string& type, double skin) {
  const Particles& P = s.particles;
  for (std::size_t i = 0; i < P.size(); ++i) check_radius(sc, radius_key(type, i), s.density, P.radius[i]);
  const double a_max = *std::max_element(P.radius.begin(), P.radius.end());
  for (int a = 0; a < 3; ++a) {
    const double need = s.box.periodic[a] ? 2.0 * (2.0 * a_max + skin) : 2.0 * a_max;
    if (s.box.length(a) <= need)
      sc.fail("packing", std::string("box length along ") + "xyz"[a] + " (" + std::to_string(s.box.length(a)) +
                             " m) must exceed " + std::to_string(need) + " m (" +
                             (s.box.periodic[a] ? "twice the neighbour cutoff on a periodic axis)" : "a particle diameter)"));
  }
}

/// Refuses initial overlaps beyond `max_fraction` of the smaller radius; returns the largest pair overlap.
double check_overlaps(Scene& sc, System& s, double max_fraction) {
  double largest = 0;
  NeighbourList probe(0.0);
  for (auto& x : s.particles.position) x = s.box.wrap(x);
  probe.build(s.particles.position, s.particles.radius, s.box);
  const auto& P = s.particles;
  for (std::uint32_t i = 0; i < P.size(); ++i)
    for (std::uint32_t e = probe.row_start()[i]; e < probe.row_start()[i + 1]; ++e) {
      const std::uint32_t j = probe.partner()[e];
      const double r = norm(P.position[i] - P.position[j] + probe.shift(probe.shift_code()[e]));
      const double delta = P.radius[i] + P.radius[j] - r;
      largest = std::max(largest, delta);
      if (delta > max_fraction * std::min(P.radius[i], P.radius[j]))
        sc.fail("packing", "particles " + std::to_string(i) + " and " + std::to_string(j) + " overlap by " +
                               std::to_string(delta / std::min(P.radius[i], P.radius[j])) +
                               " radii, more than packing.max_initial_overlap = " + std::to_string(max_fraction));
    }
  return largest;
}

/// Probe slabs of a packing without layers (random, file or list): `probes.n_slabs` slabs of equal
/// thickness along z between the walls, or over the periodic box; by default one slab per mean diameter
/// 2ā (random and file packings; list packings only when the key is given). A particle belongs wholly to
/// the slab of its centre (diagnostics.h), so slabs much thinner than a diameter would average few spheres.
void layerless_slabs(Scene& sc, const System& s, const std::string& type, RunSettings& rs) {
  const Particles& P = s.particles;
  double lo = s.box.lo.z, hi = s.box.hi.z;
  for (const Wall& w : s.walls)
    if (w.axis == 2) (w.side < 0 ? lo : hi) = w.position;
  double a_mean = 0;
  for (double a : P.radius) a_mean += a / double(P.size());
  const double length = hi - lo;
  const long long fallback = std::max(2LL, std::llround(length / (2.0 * a_mean)));
  if (type == "list" && !sc.has("probes.n_slabs")) return;
  const long long n = sc.get_int("probes.n_slabs", fallback, 2, std::max(2LL, std::llround(length / (0.5 * a_mean))));
  rs.slabs.axis = 2;
  rs.slabs.cross_section = s.box.length(0) * s.box.length(1);
  rs.slabs.edges.clear();
  for (long long k = 0; k <= n; ++k) rs.slabs.edges.push_back(lo + length * double(k) / double(n));
  rs.slabs.edges.back() = hi;
}

/// [perturbation] (layer perturbations of a periodic column) and [probes].
void read_perturbation_and_probes(Scene& sc, const System& s, RunSettings& rs) {
  using Kind = LayerPerturbation::Kind;
  const std::string type =
      sc.get_string("perturbation.type", "none", {"none", "layer_shift", "layer_kick", "layer_spin"});
  LayerPerturbation& p = rs.perturbation;
  if (type != "none") {
    if (!s.box.periodic[2] || rs.slabs.size() == 0)
      sc.fail("perturbation.type", "layer perturbations need a periodic column (boundary.z = \"periodic\", or "
                                   "packing.preparation.boundary = \"periodic\") with layers or probes.n_slabs; "
                                   "between walls, move a wall instead (walls.bottom.kind = \"moving\")");
    p.kind = type == "layer_shift" ? Kind::kShift : (type == "layer_kick" ? Kind::kKick : Kind::kSpin);
    p.layer = static_cast<int>(sc.get_int("perturbation.layer", 0, 0, static_cast<long long>(rs.slabs.size()) - 1));
    const std::string dir = sc.get_string("perturbation.direction", p.kind == Kind::kSpin ? "x" : "z", {"x", "y", "z"});
    p.direction = dir[0] - 'x';
    const char* unit = p.kind == Kind::kShift ? "m" : (p.kind == Kind::kKick ? "m/s" : "rad/s");
    p.amplitude = sc.require_double("perturbation.amplitude", {-1.0, 1.0, false, false}, unit);
    if (p.amplitude == 0.0) sc.fail("perturbation.amplitude", "must not be zero");
    const long long max_w = (static_cast<long long>(rs.slabs.size()) - 1) / 2;  // 2W + 1 layers fit the column
    p.half_width = static_cast<int>(sc.get_int("perturbation.half_width", 0, 0, max_w));
    if (p.kind == Kind::kSpin && !s.frictional())
      sc.fail("perturbation.type", "layer_spin needs friction (material.mu > 0 and k_t > 0): without tangential "
                                   "forces a spin is not transmitted");
    rs.require_linear = sc.get_bool("perturbation.linear", true);
  }
  rs.probe_positions = sc.get_double_list("probes.positions", {}, Range{}, "m");
  for (std::size_t k = 0; k < rs.probe_positions.size(); ++k) {
    const double z = rs.probe_positions[k];
    if (z < s.box.lo.z || z > s.box.hi.z)
      sc.fail("probes.positions[" + std::to_string(k) + "]", "probe at z = " + std::to_string(z) +
                                                             " m lies outside the box [" + std::to_string(s.box.lo.z) +
                                                             ", " + std::to_string(s.box.hi.z) + "] m");
  }
  if (rs.probe_positions.size() == 1) sc.fail("probes.positions", "give two positions (sender, receiver) or none");
  rs.probe_signal = sc.get_string("probes.signal", "auto",
                                  {"auto", "sigma_zz", "sigma_xz", "sigma_yz", "v_x", "v_y", "v_z", "omega_x", "omega_y",
                                   "omega_z"});
}

/// [packing] type = "regular": the FCC column of n_x × n_y × n_layers spheres and its layer slabs.
void read_regular_packing(Scene& sc, System& s, RunSettings& rs, double a_ref, const SetupLimits& limits) {
  RegularPackingSpec spec;
  spec.radius = a_ref;
  spec.density = s.density;
  spec.n_x = static_cast<int>(sc.get_int("packing.n_x", 10, 3, 100000));
  spec.n_y = static_cast<int>(sc.get_int("packing.n_y", 10, 3, 100000));
  spec.n_layers = static_cast<int>(sc.get_int("packing.n_layers", 60, 2, 1000000));
  spec.pressure = sc.get_double("packing.pressure", 0.0, kNonNeg, "Pa");
  const std::string bz = sc.get_string("boundary.z", "walls", {"walls", "periodic"});
  spec.periodic_z = bz == "periodic";
  if (spec.periodic_z && spec.n_layers % 2) sc.fail("packing.n_layers", "must be even with periodic z (ABAB stacking)");
  const double n = double(spec.n_x) * double(spec.n_y) * double(spec.n_layers);
  check_memory(sc.file(), "packing.n_x", n * kBytesPerParticle, limits.memory_bytes,
               fmt_number(n) + " spheres, packing.n_x x n_y x n_layers, x " + fmt_number(kBytesPerParticle) + " B");
  build_regular_packing(spec, s.params, s);
  read_walls(sc, s);
  rs.pressure = spec.pressure;
  const double h = (2.0 * spec.radius - regular_packing_overlaps(spec, s.params).pair) / std::sqrt(2.0);  // layer height d/√2
  rs.slabs.axis = 2;
  rs.slabs.cross_section = s.box.length(0) * s.box.length(1);
  for (int l = 0; l <= spec.n_layers; ++l) rs.slabs.edges.push_back(s.particles.position[0].z + (l - 0.5) * h);
}

/// The records the run keeps in memory (run_driver.h RunRecord) [bytes]: per probe sample the time, two
/// numbers per wall and 6 + 3 × 3 per slab; per energy sample 8 numbers (time, four energies, wall work,
/// the two dissipation integrals).
double record_bytes(const System& s, const RunSettings& rs) {
  const double n_probe = rs.probe_every ? double(rs.n_steps) / double(rs.probe_every) + 1.0 : 0.0;
  const double n_energy = rs.energy_every ? double(rs.n_steps) / double(rs.energy_every) + 1.0 : 0.0;
  return 8.0 * (n_probe * (1.0 + 2.0 * double(s.walls.size()) + 15.0 * double(rs.slabs.size())) + 8.0 * n_energy);
}

/// [time]: dt (default t_c/50), duration or n_steps, allow_unstable_dt.
void read_time(Scene& sc, double t_c, RunSettings& rs) {
  rs.dt = sc.get_double("time.dt", t_c / 50.0, kPos, "s");
  const auto duration = sc.find_double("time.duration", kPos, "s");
  const auto n_steps = sc.has("time.n_steps") ? std::optional<long long>(sc.require_int("time.n_steps", 0, 1LL << 40))
                                              : std::nullopt;
  if (duration && n_steps) sc.fail("time.n_steps", "give either time.duration or time.n_steps, not both");
  if (!duration && !n_steps) sc.fail("time.duration", "required key is missing (s, > 0), or give time.n_steps");
  if (duration) check_step_count(sc, *duration, rs.dt, "time.dt", t_c / 50.0);
  rs.n_steps = n_steps ? *n_steps : static_cast<std::int64_t>(std::llround(*duration / rs.dt));
  rs.allow_unstable_dt = sc.get_bool("time.allow_unstable_dt", false);
}

/// The validation pass (SetupLimits::prepare = false) over a fresh copy of `sc`, whose errors are the
/// scene's: every key is checked before any expensive work on `sc` starts.
void validate_copy(const Scene& sc, const SetupLimits& limits) {
  Scene copy = Scene::from_string(sc.text(), sc.file(), sc.overrides());
  System s_check;
  RunSettings rs_check;
  setup_from_scene(copy, s_check, rs_check, SetupLimits{limits.memory_bytes, false});
}

}  // namespace

void setup_from_scene(Scene& sc, System& s, RunSettings& rs, const SetupLimits& limits) {
  rs.name = sc.get_string("scene.name", "unnamed");
  rs.scene_file = sc.file();
  sc.declare("scene.description");
  s.density = sc.require_double("material.density", kPos, "kg/m^3");
  const std::string type = sc.get_string("packing.type", "regular", {"regular", "list", "random", "file"});
  // A random packing's preparation can take many seconds: first every key is read and checked (unknown
  // keys included) by a validation pass over a copy of the scene, the same reads without the preparation.
  if (type == "random" && limits.prepare) validate_copy(sc, limits);
  const double a_ref = type == "regular" ? sc.require_double("packing.radius", kPos, "m") : 0.0;
  if (type == "regular") check_radius(sc, "packing.radius", s.density, a_ref);
  double ref_mass = s.density * (4.0 / 3.0) * M_PI * a_ref * a_ref * a_ref;
  if (type == "list") read_list_packing(sc, s);
  // Random packings are prepared here (after the contact law is known), saved ones loaded.
  std::optional<RandomPackingScene> random;
  if (type == "random") {
    random.emplace(sc, s.density, limits.memory_bytes);
    const auto [a_lo, a_hi] = std::minmax_element(random->radii().begin(), random->radii().end());
    for (const double a : {*a_lo, *a_hi}) check_radius(sc, "packing.radii", s.density, a);
    ref_mass = random->reference_mass();
  }
  if (type == "file") load_packing_from_scene(sc, s);
  if (type == "list" || type == "file") {
    check_particles(sc, s, type, 0.0);
    ref_mass = *std::min_element(s.particles.mass.begin(), s.particles.mass.end());
  }
  s.params = read_contact(sc, ref_mass, s.density);
  if (s.params.hertz_mindlin() && random) set_hertz_preparation_reference(sc, s.params, random->radii(), s.density);
  if (s.params.hertz_mindlin() && type == "regular" && !(sc.get_double("packing.pressure", 0.0, kNonNeg, "Pa") > 0))
    sc.fail("packing.pressure", "must be > 0 with material.law = \"hertz_mindlin\": touching Hertz spheres carry no "
                                "stiffness (k_n = 2 E* sqrt(R* delta) = 0) and no sound");
  if (random) {
    rs.pressure = random->build(sc, s, limits.prepare);
    rs.preparation = random->summary();
  }
  if (type == "random" || type == "file") read_walls(sc, s);
  if (type == "regular") read_regular_packing(sc, s, rs, a_ref, limits);
  if (type != "regular") layerless_slabs(sc, s, type, rs);
  if (type == "regular" && sc.has("probes.n_slabs"))
    sc.fail("probes.n_slabs", "only for random, file and list packings: a regular packing's slabs are its layers (packing.n_layers)");
  const double a_min = *std::min_element(s.particles.radius.begin(), s.particles.radius.end());
  const double skin = sc.get_double("neighbour.skin", 0.2 * a_min, kPos, "m");
  if (s.has_list_springs()) {
    // A frictional preparation's (or packing file's) springs, carried over to the run's list (the
    // Engine keeps springs that match its list, engine.h): the numbering stays, the list is rebuilt.
    std::vector<std::uint32_t> same(s.particles.size());
    std::iota(same.begin(), same.end(), 0u);
    renumber(s, same, skin);
  } else {
    s.list = NeighbourList(skin);
  }
  check_particles(sc, s, type, skin);
  const double overlap =
      check_overlaps(sc, s, sc.get_double("packing.max_initial_overlap", 0.05, Range::closed(0.0, 1.0), "radii"));
  if (s.params.hertz_mindlin()) set_hertz_reference(sc, s, overlap);

  const double m_ij = 0.5 * ref_mass;
  const double t_c = contact_time(s.params.k_n, s.params.gamma_n, m_ij);
  if (!std::isfinite(t_c)) sc.fail("material.gamma_n", "the contact is overdamped (gamma_n^2 >= 4 k_n m_ij): no t_c");
  read_time(sc, t_c, rs);
  rs.energy_every = sc.get_int("output.energy_every", 100, 0, 1LL << 40);
  rs.check_every = sc.get_int("checks.every", 100, 1, 1LL << 40);
  rs.blowup_factor = sc.get_double("checks.blowup_factor", 1.0, {1.0, 1e300, true, false}, "1");
  read_perturbation_and_probes(sc, s, rs);
  // Probes every 5 steps by default when a perturbation starts a wave; 0 switches them off in every scene.
  const bool perturbed = rs.perturbation.kind != LayerPerturbation::Kind::kNone;
  rs.probe_every = sc.get_int("output.probe_every", perturbed ? 5 : 0, 0, 1LL << 40);
  rs.snapshot_every = sc.get_int("output.snapshot_every", 0, 0, 1LL << 40);
  sc.check_unknown_keys();
  const double n = double(s.particles.size()), records = record_bytes(s, rs);
  check_memory(sc.file(), "output.probe_every", n * kBytesPerParticle + records, limits.memory_bytes,
               fmt_number(n) + " spheres x " + fmt_number(kBytesPerParticle) + " B, and " + fmt_number(records) +
                   " B of probe and energy records over " + std::to_string(rs.n_steps) + " steps");
  // The snapshots stay in memory until the run file is written (and the checkpoint holds a copy).
  const double snaps = snapshot_bytes(s.particles.size(), rs.n_steps, rs.snapshot_every);
  check_memory(sc.file(), "output.snapshot_every", n * kBytesPerParticle + records + snaps, limits.memory_bytes,
               std::to_string(n_snapshots(rs.n_steps, rs.snapshot_every)) + " snapshots of " + fmt_number(n) +
                   " spheres x " + fmt_number(kSnapshotBytesPerParticle) + " B over " +
                   std::to_string(rs.n_steps) + " steps, with the run itself");
}

}  // namespace gw::dem
