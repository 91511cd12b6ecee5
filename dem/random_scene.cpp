#include "dem/random_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>

#include "common/errors.h"
#include "common/provenance.h"
#include "dem/contact_params.h"
#include "dem/packing_file.h"
#include "dem/scene_setup.h"

namespace gw::dem {
namespace {

const Range kPos = Range::positive();

RadiusDistribution read_radii(Scene& sc) {
  RadiusDistribution d;
  d.file = sc.file();
  const std::string kind = sc.get_string("packing.radii.distribution", "uniform", {"uniform", "gaussian", "list"});
  if (kind == "uniform") {
    d.kind = RadiusDistribution::Kind::kUniform;
    d.a_min = sc.require_double("packing.radii.min", Range{}, "m");
    d.a_max = sc.get_double("packing.radii.max", d.a_min, Range{}, "m");
  } else if (kind == "gaussian") {
    d.kind = RadiusDistribution::Kind::kGaussian;
    d.mean = sc.require_double("packing.radii.mean", Range{}, "m");
    d.width = sc.require_double("packing.radii.width", Range{}, "m");
    d.cutoff = sc.get_double("packing.radii.cutoff", 2.0, Range{}, "widths");
  } else {
    d.kind = RadiusDistribution::Kind::kList;
    d.values = sc.get_double_list("packing.radii.values", {}, Range{}, "m");
    d.fractions = sc.get_double_list("packing.radii.fractions", std::vector<double>(d.values.size(), 1.0), Range{}, "1");
  }
  d.validate();
  return d;
}

Vec3 read_vec3(Scene& sc, const std::string& key, const Vec3& fallback, const char* unit) {
  const auto v = sc.get_double_list(key, {fallback.x, fallback.y, fallback.z}, kPos, unit);
  if (v.size() != 3) sc.fail(key, std::string("expected three values [x, y, z] (") + unit + ", > 0)");
  return {v[0], v[1], v[2]};
}

PreparationSpec read_preparation(Scene& sc, const System& s, double t_c) {
  const std::string k = "packing.preparation.";
  PreparationSpec p;
  p.walls = sc.get_string(k + "boundary", "periodic", {"periodic", "walls"}) == "walls";
  p.method = sc.get_string(k + "method", "fire", {"fire", "damped"}) == "fire" ? PreparationSpec::Method::kFire
                                                                               : PreparationSpec::Method::kDamped;
  const auto pressure = sc.find_double(k + "pressure", kPos, "Pa");
  const auto phi = sc.find_double(k + "volume_fraction", {0.0, 0.74048, true, false}, "1");
  if (pressure && phi) sc.fail(k + "volume_fraction", "give either a pressure or a volume fraction target, not both");
  if (!pressure && !phi) sc.fail(k + "pressure", "required key is missing (Pa, > 0), or give volume_fraction");
  p.pressure = pressure.value_or(0.0);
  p.volume_fraction = phi.value_or(0.0);
  p.stress_ratio = read_vec3(sc, k + "stress_ratio", {1, 1, 1}, "1");
  if (phi && sc.has(k + "stress_ratio")) sc.fail(k + "stress_ratio", "a stress anisotropy needs a pressure target");
  p.mu = sc.get_double(k + "mu", 0.0, Range::closed(0.0, 100.0), "1");
  if (p.mu > 0 && !(s.params.k_t > 0)) sc.fail(k + "mu", "friction during preparation needs material.k_t > 0");
  p.dt = sc.get_double(k + "dt", t_c / 50.0, kPos, "s");
  p.skin = sc.get_double(k + "skin", 2.0 * s.list.skin(), kPos, "m");
  p.strain_rate = sc.get_double(k + "strain_rate", 0.01 / t_c, kPos, "1/s");
  p.background_damping = sc.get_double(k + "background_damping", 0.4 / t_c, Range::non_negative(), "1/s");
  p.tol_kinetic = sc.get_double(k + "tol_kinetic", p.tol_kinetic, kPos, "1");
  p.tol_force = sc.get_double(k + "tol_force", p.tol_force, kPos, "1");
  p.tol_pressure = sc.get_double(k + "tol_pressure", p.tol_pressure, kPos, "1");
  p.max_steps = sc.get_int(k + "max_steps", p.max_steps, 1, 1LL << 40);
  p.check_every = static_cast<int>(sc.get_int(k + "check_every", p.check_every, 1, 1000000));
  p.max_cycles = static_cast<int>(sc.get_int(k + "max_cycles", p.max_cycles, 1, 1000000));
  p.wall_mass = sc.get_double(k + "wall_mass", 0.0, Range::non_negative(), "kg");
  p.wall_damping = sc.get_double(k + "wall_damping", 0.0, Range::non_negative(), "kg/s");
  return p;
}

/// One "name = v1 v2 ..." line of numbers, printed to round-trip exactly.
std::string line(const char* name, std::initializer_list<double> values) {
  std::string out = name;
  out += " =";
  for (double v : values) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " %.17g", v);
    out += buf;
  }
  return out + "\n";
}

/// Everything the placement and preparation depend on, as text: two scenes with the same text make
/// the same packing bit for bit with the same build (the code's version is part of it; other compiler
/// flags or another CPU may round differently), so packing.reuse may take a packing stored with that
/// text instead of preparing it again.
std::string preparation_inputs(const std::vector<double>& radii, std::uint64_t seed, const PlacementSpec& place,
                               const PreparationSpec& p, const System& s) {
  std::string radii_bytes(reinterpret_cast<const char*>(radii.data()), radii.size() * sizeof(double));
  std::string out = std::string("code = ") + version_string() + " " + git_describe() + "\n";
  out += "radii = " + std::to_string(radii.size()) + " spheres, hash " + fnv1a64_hex(radii_bytes) + "\n";
  out += "seed = " + std::to_string(seed) + "\n";
  out += line("placement (phi0, aspect, periodic)",
              {place.volume_fraction, place.aspect.x, place.aspect.y, place.aspect.z, double(place.periodic[0]),
               double(place.periodic[1]), double(place.periodic[2])});
  const ContactParams& c = s.params;
  out += line("material (density, k_n, k_t, gamma_n, gamma_t, tension clip)",
              {s.density, c.k_n, c.k_t, c.gamma_n, c.gamma_t, double(c.tension == DashpotTension::kClip)});
  if (c.hertz_mindlin())
    out += line("hertz_mindlin (E*, G*, damping)", {c.hm.e_star, c.hm.g_star, c.hm.damping});
  out += line("neighbour skin (run, preparation)", {s.list.skin(), p.skin});
  out += line("preparation (fire, walls, pressure, volume_fraction, stress_ratio, mu, dt, strain_rate)",
              {double(p.method == PreparationSpec::Method::kFire), double(p.walls), p.pressure, p.volume_fraction,
               p.stress_ratio.x, p.stress_ratio.y, p.stress_ratio.z, p.mu, p.dt, p.strain_rate});
  out += line("preparation (background_damping, tol_kinetic, tol_force, tol_pressure, max_steps, check_every, "
              "max_cycles, wall_mass, wall_damping)",
              {p.background_damping, p.tol_kinetic, p.tol_force, p.tol_pressure, double(p.max_steps),
               double(p.check_every), double(p.max_cycles), p.wall_mass, p.wall_damping});
  return out;
}

}  // namespace

RandomPackingScene::RandomPackingScene(Scene& sc, double density, double memory_bytes) {
  const std::size_t n = static_cast<std::size_t>(sc.require_int("packing.n_particles", 1, 100000000));
  check_memory(sc.file(), "packing.n_particles", double(n) * kBytesPerParticle, memory_bytes,
               std::to_string(n) + " spheres x " + std::to_string(int(kBytesPerParticle)) + " B");
  seed_ = static_cast<std::uint64_t>(sc.get_int("packing.seed", 1, 0, (1LL << 62)));
  PackingRng rng(seed_);
  radii_ = sample_radii(read_radii(sc), n, rng);
  const double a_min = *std::min_element(radii_.begin(), radii_.end());
  reference_mass_ = density * (4.0 / 3.0) * M_PI * a_min * a_min * a_min;
}

double RandomPackingScene::build(Scene& sc, System& s, bool prepare) {
  const double t_c = contact_time(s.params.k_n, s.params.gamma_n, 0.5 * reference_mass_);
  if (!std::isfinite(t_c)) sc.fail("material.gamma_n", "the contact is overdamped (gamma_n^2 >= 4 k_n m_ij): no t_c");
  const double a_min = *std::min_element(radii_.begin(), radii_.end());
  s.list = NeighbourList(sc.get_double("neighbour.skin", 0.2 * a_min, kPos, "m"));
  const PreparationSpec prep = read_preparation(sc, s, t_c);
  PlacementSpec place;
  place.file = sc.file();
  place.volume_fraction = sc.get_double("packing.volume_fraction0", 0.3, {0.0, 1.0, true, true}, "1");
  place.aspect = read_vec3(sc, "packing.aspect", {1, 1, 1}, "1");
  place.periodic = {true, true, !prep.walls};
  // A stream independent of the radii's (same seed, different sequence): placement does not shift
  // when the radius distribution changes.
  PackingRng rng(seed_ ^ 0x9E3779B97F4A7C15ULL);
  const std::string save = sc.get_string("packing.save", "");
  const std::string reuse = sc.get_string("packing.reuse", "");
  if (!save.empty() && !reuse.empty())
    sc.fail("packing.reuse", "give packing.save or packing.reuse, not both (packing.reuse writes the packing it prepares)");
  if (!prepare) {
    place_random(radii_, place, s.density, rng, s);
    if (prep.walls) add_walls(s);
    return prep.pressure;
  }
  const std::string inputs = preparation_inputs(radii_, seed_, place, prep, s);
  if (!reuse.empty() && std::ifstream(reuse).good()) {
    const PackingOrigin stored = read_packing_origin(reuse, sc.file(), "packing.reuse");
    if (stored.inputs == inputs) {
      read_packing_file(reuse, s.density, s, sc.file(), "packing.reuse");
      summary_ = stored.summary + " [read from " + reuse + ", prepared earlier from the same inputs]";
      return prep.pressure;
    }
  }
  place_random(radii_, place, s.density, rng, s);
  const PreparationReport rep = prepare_packing(s, prep);
  if (!rep.converged) {
    char msg[400];
    std::snprintf(msg, sizeof msg,
                  "the preparation did not reach its criteria in %lld steps / %d cycles: kinetic ratio %.2e (tol %.1e), "
                  "force ratio %.2e (tol %.1e), stress error %.2e (tol %.1e); raise max_steps or loosen the tolerances",
                  static_cast<long long>(rep.n_steps), rep.n_cycles, rep.kinetic_ratio, prep.tol_kinetic, rep.force_ratio,
                  prep.tol_force, rep.pressure_error, prep.tol_pressure);
    throw InputError(sc.file(), "packing.preparation.max_steps", msg);
  }
  summary_ = preparation_summary(rep);
  if (!save.empty()) write_packing_file(save, s, rep.stats, sc.file(), sc.text(), {inputs, summary_});
  if (!reuse.empty()) {
    // Written, then read back: a run that prepared and one that reuses start from the same numbers.
    write_packing_file(reuse, s, rep.stats, sc.file(), sc.text(), {inputs, summary_});
    read_packing_file(reuse, s.density, s, sc.file(), "packing.reuse");
  }
  return prep.pressure;
}

void load_packing_from_scene(Scene& sc, System& s) {
  std::string path = sc.get_string("packing.file", "");
  if (path.empty()) sc.fail("packing.file", "required for packing.type = \"file\": the packing .h5 to load");
  const std::string& scene = sc.file();
  const auto slash = scene.find_last_of('/');
  if (path[0] != '/' && slash != std::string::npos) path = scene.substr(0, slash + 1) + path;
  read_packing_file(path, s.density, s, scene, "packing.file");
}

std::string preparation_summary(const PreparationReport& r) {
  const PackingStats& st = r.stats;
  char buf[900];
  std::snprintf(buf, sizeof buf,
                "packing: %zu spheres prepared by %s in %lld steps (%lld compressing, %d cycles, %.2f s); "
                "phi = %.4f, Z = %.3f (%.3f without %zu rattlers, < %d contacts), p = %.1f Pa, q/p = %.4f, "
                "fabric F = [%.4f %.4f %.4f | %.4f %.4f %.4f] (anisotropy %.4f), <f_n> = %.4e N; "
                "kinetic ratio %.1e, force ratio %.1e, stress error %.1e",
                st.n_particles, r.method.c_str(), static_cast<long long>(r.n_steps),
                static_cast<long long>(r.n_compression_steps), r.n_cycles, r.seconds, st.volume_fraction,
                st.coordination, st.coordination_no_rattlers, st.n_rattlers, st.min_contacts, st.pressure,
                st.stress_anisotropy, st.fabric[0], st.fabric[1], st.fabric[2], st.fabric[3], st.fabric[4],
                st.fabric[5], st.fabric_anisotropy, st.mean_normal_force, r.kinetic_ratio, r.force_ratio,
                r.pressure_error);
  return buf;
}

}  // namespace gw::dem
