#include "dem/diagnostics.h"

#include <algorithm>
#include <cmath>

#include "dem/contact_eval.h"
#include "dem/contact_point.h"

namespace gw::dem {
namespace {

/// Visits every closed contact with its force on i (f = f_n n + f_t) and the contact geometry, evaluated
/// by the scene's law (contact_eval.h). Tangential forces come from the stored springs: f_t = −K ξ − γ_t
/// v_t capped at μ f_n (dt = 0).
template <class PairFn, class WallFn>
void for_each_contact(const System& s, PairFn&& on_pair, WallFn&& on_wall) {
  const Particles& P = s.particles;
  const bool fr = s.frictional() && P.has_rotation();
  const auto& start = s.list.row_start();
  const std::vector<Vec3>& springs = s.pair_spring.list();
  for (std::uint32_t i = 0; i < P.size(); ++i)
    for (std::uint32_t e = start[i]; e < start[i + 1]; ++e) {
      const std::uint32_t j = s.list.partner()[e];
      const Vec3 l = pair_branch(P.position[i], P.position[j], s.list.shift(s.list.shift_code()[e]));
      const double r = norm(l), sum = P.radius[i] + P.radius[j];
      if (r >= sum) continue;
      const Vec3 n = (1.0 / r) * l;
      const double delta = sum - r;
      const Vec3 dv = P.velocity[i] - P.velocity[j];
      const Vec3 vt = fr ? pair_tangential_velocity(dv, n, delta, P.radius[i], P.omega[i], P.radius[j], P.omega[j]) : Vec3{};
      const ContactEval c = evaluate_pair(s.params, P.radius[i], P.radius[j], delta, -dot(dv, n), n, vt,
                                          springs.empty() ? Vec3{} : springs[e], fr);
      on_pair(i, j, e, l, n, delta, c);
    }
  for (std::uint32_t w = 0; w < s.walls.size(); ++w) {
    const Wall& wall = s.walls[w];
    const Vec3 n = wall_normal(wall);
    for (std::uint32_t i : s.wall_candidates[w]) {
      const double delta = wall_overlap(wall, P.position[i], P.radius[i]);
      if (delta <= 0) continue;
      Vec3 dv = P.velocity[i];
      dv[wall.axis] -= wall.velocity;
      const Vec3 vt = fr ? wall_tangential_velocity(dv, n, delta, P.radius[i], P.omega[i]) : Vec3{};
      const ContactEval c = evaluate_wall(s.params, P.radius[i], delta, -dot(dv, n), n, vt,
                                          s.wall_spring.empty() ? Vec3{} : s.wall_spring[w][i], fr);
      on_wall(i, w, n, delta, c);
    }
  }
}

void add_outer(std::array<double, 6>& s, const Vec3& f, const Vec3& l, double w) {
  // Voigt xx,yy,zz,yz,xz,xy of the symmetric part of f ⊗ l.
  s[0] += w * f.x * l.x;
  s[1] += w * f.y * l.y;
  s[2] += w * f.z * l.z;
  s[3] += w * 0.5 * (f.y * l.z + f.z * l.y);
  s[4] += w * 0.5 * (f.x * l.z + f.z * l.x);
  s[5] += w * 0.5 * (f.x * l.y + f.y * l.x);
}

}  // namespace

Energies compute_energies(const System& s) {
  Energies e;
  const Particles& P = s.particles;
  for (std::size_t i = 0; i < P.size(); ++i) e.kinetic += 0.5 * P.mass[i] * norm2(P.velocity[i]);
  if (P.has_rotation())
    for (std::size_t i = 0; i < P.size(); ++i) e.rotational += 0.5 * norm2(P.omega[i]) / P.inv_inertia[i];
  auto pair = [&](auto, auto, std::uint32_t, const Vec3&, const Vec3&, double, const ContactEval& c) {
    e.elastic_normal += c.energy_n;
    e.elastic_tangential += c.energy_t;
  };
  auto wall = [&](std::uint32_t, std::uint32_t, const Vec3&, double, const ContactEval& c) {
    e.elastic_normal += c.energy_n;
    e.elastic_tangential += c.energy_t;
  };
  for_each_contact(s, pair, wall);
  return e;
}

int Slabs::find(double c) const {
  // Written so that NaN (a state that blew up) is outside too.
  if (edges.empty() || !(c >= edges.front() && c < edges.back())) return -1;
  return static_cast<int>(std::upper_bound(edges.begin(), edges.end(), c) - edges.begin()) - 1;
}

Energies energies_from_sample(const System& s, const ContactSample& sample) {
  Energies e;
  const Particles& P = s.particles;
  for (std::size_t i = 0; i < P.size(); ++i) e.kinetic += 0.5 * P.mass[i] * norm2(P.velocity[i]);
  if (P.has_rotation())
    for (std::size_t i = 0; i < P.size(); ++i) e.rotational += 0.5 * norm2(P.omega[i]) / P.inv_inertia[i];
  e.elastic_normal = sample.elastic_normal;
  e.elastic_tangential = sample.elastic_tangential;
  return e;
}

ContactSample contact_sums(const System& s) {
  ContactSample out;
  out.level = kSampleStress;
  out.reset(s.particles.size());
  const Particles& P = s.particles;
  auto pair = [&](std::uint32_t i, std::uint32_t j, std::uint32_t, const Vec3&, const Vec3& n, double delta,
                  const ContactEval& c) {
    const Vec3 f = c.f_n * n + c.t.force;  // force on i
    const double fv[3] = {f.x, f.y, f.z}, nv[3] = {n.x, n.y, n.z};
    add_sym_outer(out.stress, i, fv, nv, pair_lever_arm(P.radius[i], delta));
    add_sym_outer(out.stress, j, fv, nv, pair_lever_arm(P.radius[j], delta));
    out.elastic_normal += c.energy_n;
    out.elastic_tangential += c.energy_t;
  };
  auto wall = [&](std::uint32_t i, std::uint32_t, const Vec3& n, double delta, const ContactEval& c) {
    const Vec3 f = c.f_n * n + c.t.force;
    const double fv[3] = {f.x, f.y, f.z}, nv[3] = {n.x, n.y, n.z};
    add_sym_outer(out.stress, i, fv, nv, wall_lever_arm(P.radius[i], delta));
    out.elastic_normal += c.energy_n;
    out.elastic_tangential += c.energy_t;
  };
  for_each_contact(s, pair, wall);
  return out;
}

SlabAverages slab_averages(const System& s, const Slabs& slabs, const std::vector<Vec3>& position0) {
  return slab_averages(s, slabs, position0, contact_sums(s));
}

int Slabs::find(double c, int hint) const {
  if (hint >= 0 && static_cast<std::size_t>(hint) + 1 < edges.size() && c >= edges[static_cast<std::size_t>(hint)] &&
      c < edges[static_cast<std::size_t>(hint) + 1])
    return hint;
  return find(c);
}

namespace {

/// What one pass over the particles sums per slab: count, Σ u, Σ v, Σ ω, Σ m, Σ m v, Σ m v ⊗ v (Voigt) and
/// the contact stress sums.
struct SlabSums {
  double n = 0, m = 0;
  Vec3 u, v, w, mv;
  std::array<double, 6> mvv{0, 0, 0, 0, 0, 0}, contact{0, 0, 0, 0, 0, 0};
  void add(const SlabSums& o) {
    n += o.n, m += o.m, u += o.u, v += o.v, w += o.w, mv += o.mv;
    for (std::size_t q = 0; q < 6; ++q) mvv[q] += o.mvv[q], contact[q] += o.contact[q];
  }
};

}  // namespace

SlabAverages slab_averages(const System& s, const Slabs& slabs, const std::vector<Vec3>& position0,
                           const ContactSample& sample, std::vector<int>* slab_hint) {
  const Particles& P = s.particles;
  const std::size_t n_s = slabs.size();
  std::vector<int> own;
  std::vector<int>& slab_of = slab_hint ? *slab_hint : own;
  if (slab_of.size() != P.size()) slab_of.assign(P.size(), -1);
  const int ax = slabs.axis;
  const bool periodic = s.box.periodic[static_cast<std::size_t>(ax)], rot = P.has_rotation();
  const bool has_contacts = sample.has_stress(P.size());
  const double lo = s.box.lo[ax], len = s.box.length(ax);
  // One pass. A stretch of particles in one slab (a layer of a regular packing is contiguous) is summed in
  // registers and added to its slab when the slab changes (adding into the slab's entry particle by
  // particle would wait on the previous store to it).
  std::vector<SlabSums> slab(n_s);
  SlabSums run;
  int k_run = -1;
  for (std::size_t i = 0; i < P.size(); ++i) {
    double c = P.position[i][ax];  // wrapped along the slab axis only (Box::wrap)
    if (periodic) c -= len * std::floor((c - lo) / len);
    const int k = slab_of[i] = slabs.find(c, slab_of[i]);
    if (k < 0) continue;
    if (k != k_run) {
      if (k_run >= 0) slab[static_cast<std::size_t>(k_run)].add(run);
      run = SlabSums{}, k_run = k;
    }
    const Vec3& v = P.velocity[i];
    const double m = P.mass[i];
    run.n += 1, run.m += m, run.u += s.box.minimum_image(P.position[i] - position0[i]), run.v += v, run.mv += m * v;
    if (rot) run.w += P.omega[i];
    add_outer(run.mvv, m * v, v, 1.0);
    if (has_contacts)
      for (std::size_t q = 0; q < 6; ++q) run.contact[q] += sample.stress[q][i];
  }
  if (k_run >= 0) slab[static_cast<std::size_t>(k_run)].add(run);
  SlabAverages out;
  out.stress.assign(n_s, {0, 0, 0, 0, 0, 0});
  out.displacement.assign(n_s, {});
  out.velocity.assign(n_s, {});
  out.angular_velocity.assign(n_s, {});
  for (std::size_t k = 0; k < n_s; ++k) {
    const SlabSums& t = slab[k];
    if (t.n == 0) continue;
    const Vec3 vbar = (1.0 / t.n) * t.v;
    out.displacement[k] = (1.0 / t.n) * t.u, out.velocity[k] = vbar, out.angular_velocity[k] = (1.0 / t.n) * t.w;
    // Σ m (v − v̄) ⊗ (v − v̄) = Σ m v ⊗ v − v̄ ⊗ Σ m v − Σ m v ⊗ v̄ + (Σ m) v̄ ⊗ v̄, symmetric (add_outer's order).
    std::array<double, 6> kin = t.mvv;
    add_outer(kin, vbar, t.mv, -2.0);
    add_outer(kin, t.m * vbar, vbar, 1.0);
    const double inv_vol = 1.0 / (slabs.thickness(k) * slabs.cross_section);
    for (std::size_t q = 0; q < 6; ++q) out.stress[k][q] = inv_vol * (kin[q] + t.contact[q]);
  }
  return out;
}

Fabric extract_fabric(const System& s) {
  Fabric fab;
  auto pair = [&](std::uint32_t i, std::uint32_t j, std::uint32_t, const Vec3& l, const Vec3& n, double delta,
                  const ContactEval& c) {
    const bool sliding = s.frictional() && norm(c.t.force) >= s.params.mu * c.f_n * (1.0 - 1e-12) && c.f_n > 0;
    fab.contacts.push_back({i, j, l, n, c.t.force, delta, c.f_n, sliding, c.k_n, c.k_t, c.gamma_n, c.gamma_t});
  };
  auto wall = [&](std::uint32_t i, std::uint32_t w, const Vec3& n, double delta, const ContactEval& c) {
    const bool sliding = s.frictional() && norm(c.t.force) >= s.params.mu * c.f_n * (1.0 - 1e-12) && c.f_n > 0;
    fab.wall_contacts.push_back({i, w, n, delta, c.f_n, sliding, c.k_n, c.k_t, c.gamma_n, c.gamma_t});
  };
  for_each_contact(s, pair, wall);
  return fab;
}

}  // namespace gw::dem
