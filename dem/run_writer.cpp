#include "dem/run_writer.h"

#include <string>

namespace gw::dem {
namespace {

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

void write_fabric(h5::File& f, const System& s) {
  const Fabric fab = extract_fabric(s);
  const std::size_t n = fab.contacts.size();
  std::vector<std::int64_t> ci, cj;
  std::vector<Vec3> branch, normal, ft;
  std::vector<double> overlap, fn;
  std::vector<std::uint8_t> sliding;
  for (const auto& c : fab.contacts) {
    ci.push_back(c.i);
    cj.push_back(c.j);
    branch.push_back(c.branch);
    normal.push_back(c.normal);
    ft.push_back(c.f_t);
    overlap.push_back(c.overlap);
    fn.push_back(c.f_n);
    sliding.push_back(c.sliding ? 1 : 0);
  }
  const bool fr = s.frictional();
  f.write("fabric/i", ci, {n});
  f.write("fabric/j", cj, {n});
  f.write("fabric/branch", flatten(branch), {n, 3}, "m");
  f.write("fabric/normal", flatten(normal), {n, 3}, "1");
  f.write("fabric/overlap", overlap, {n}, "m");
  f.write("fabric/f_n", fn, {n}, "N");
  f.write("fabric/f_t", flatten(ft), {n, 3}, "N");
  f.write("fabric/k_n", std::vector<double>(n, s.params.k_n), {n}, "N/m");
  f.write("fabric/k_t", std::vector<double>(n, fr ? s.params.k_t : 0.0), {n}, "N/m");
  f.write("fabric/gamma_n", std::vector<double>(n, s.params.gamma_n), {n}, "kg/s");
  f.write("fabric/gamma_t", std::vector<double>(n, fr ? s.params.gamma_t : 0.0), {n}, "kg/s");
  f.write("fabric/sliding", sliding, {n});
  const std::size_t nw = fab.wall_contacts.size();
  std::vector<std::int64_t> wp, ww;
  std::vector<Vec3> wn;
  std::vector<double> wo, wf;
  for (const auto& c : fab.wall_contacts) {
    wp.push_back(c.particle);
    ww.push_back(c.wall);
    wn.push_back(c.normal);
    wo.push_back(c.overlap);
    wf.push_back(c.f_n);
  }
  f.write("fabric/walls/particle", wp, {nw});
  f.write("fabric/walls/wall", ww, {nw});
  f.write("fabric/walls/normal", flatten(wn), {nw, 3}, "1");
  f.write("fabric/walls/overlap", wo, {nw}, "m");
  f.write("fabric/walls/f_n", wf, {nw}, "N");
  f.set_attr("fabric", "time", s.time);
}

void write_probes(h5::File& f, const System& s, const RunSettings& rs, const RunRecord& r) {
  const std::size_t nt = r.probe_time.size(), nw = s.walls.size(), nl = rs.slabs.size();
  f.write("probes/time", r.probe_time, {nt}, "s");
  f.set_attr("probes", "axis", std::string("xyz").substr(rs.slabs.axis, 1));
  if (nw) {
    f.write("probes/walls/sigma_n", r.wall_stress, {nt, nw}, "Pa");
    f.write("probes/walls/position", r.wall_position, {nt, nw}, "m");
    std::string names;
    for (const Wall& w : s.walls) names += (names.empty() ? "" : ",") + w.name;
    f.set_attr("probes/walls/sigma_n", "names", names);
    f.set_attr("probes/walls/sigma_n", "P0", rs.pressure);
  }
  if (nl) {
    std::vector<double> z, th;
    for (std::size_t k = 0; k < nl; ++k) {
      z.push_back(rs.slabs.centre(k));
      th.push_back(rs.slabs.thickness(k));
    }
    f.write("probes/layers/z", z, {nl}, "m");
    f.write("probes/layers/thickness", th, {nl}, "m");
    f.write("probes/layers/stress", r.layer_stress, {nt, nl, 6}, "Pa");
    f.write("probes/layers/displacement", r.layer_displacement, {nt, nl, 3}, "m");
    f.write("probes/layers/velocity", r.layer_velocity, {nt, nl, 3}, "m/s");
    f.write("probes/layers/angular_velocity", r.layer_angular_velocity, {nt, nl, 3}, "rad/s");
  }
}

}  // namespace

void write_run(h5::File& f, const System& s, const RunSettings& rs, const RunRecord& r, const RunResult& res,
               double t_c, double restitution) {
  f.set_attr("box", "lo", std::vector<double>{s.box.lo.x, s.box.lo.y, s.box.lo.z});
  f.set_attr("box", "hi", std::vector<double>{s.box.hi.x, s.box.hi.y, s.box.hi.z});
  f.set_attr("box", "periodic", std::vector<double>{double(s.box.periodic[0]), double(s.box.periodic[1]),
                                                    double(s.box.periodic[2])});
  f.set_attr("material", "density", s.density);
  f.set_attr("material", "k_n", s.params.k_n);
  f.set_attr("material", "k_t", s.params.k_t);
  f.set_attr("material", "gamma_n", s.params.gamma_n);
  f.set_attr("material", "gamma_t", s.params.gamma_t);
  f.set_attr("material", "mu", s.params.mu);
  f.set_attr("material", "t_c", t_c);
  f.set_attr("material", "restitution", restitution);
  f.set_attr("material", "dt", rs.dt);
  const std::size_t n = s.particles.size();
  f.write("particles/radius", s.particles.radius, {n}, "m");
  f.write("particles/mass", s.particles.mass, {n}, "kg");
  f.write("particles/position0", flatten(r.position0), {n, 3}, "m");
  std::vector<Vec3> wrapped;
  for (const Vec3& x : s.particles.position) wrapped.push_back(s.box.wrap(x));
  f.write("particles/position", flatten(wrapped), {n, 3}, "m");
  f.write("particles/velocity", flatten(s.particles.velocity), {n, 3}, "m/s");
  f.write("particles/angular_velocity",
          flatten(s.particles.has_rotation() ? s.particles.omega : std::vector<Vec3>(n)), {n, 3}, "rad/s");
  write_fabric(f, s);
  f.write("energy/time", r.energy_time, "s");
  f.write("energy/kinetic", r.kinetic, "J");
  f.write("energy/rotational", r.rotational, "J");
  f.write("energy/elastic_normal", r.elastic_normal, "J");
  f.write("energy/elastic_tangential", r.elastic_tangential, "J");
  f.write("energy/wall_work", r.wall_work, "J");
  std::vector<double> dissipated;
  const double e0 = r.kinetic.empty() ? 0.0 : r.kinetic[0] + r.rotational[0] + r.elastic_normal[0] + r.elastic_tangential[0];
  for (std::size_t k = 0; k < r.energy_time.size(); ++k)
    dissipated.push_back(e0 + r.wall_work[k] - (r.kinetic[k] + r.rotational[k] + r.elastic_normal[k] + r.elastic_tangential[k]));
  f.write("energy/dissipated", dissipated, "J");
  f.set_attr("energy/dissipated", "note", "inferred from the energy balance E0 + W_walls - E(t)");
  f.set_attr("/", "steps_done", static_cast<double>(res.steps_done));
  f.set_attr("/", "completed", res.blew_up ? "false" : "true");
  if (res.blew_up) f.set_attr("/", "stop_reason", res.message);
  if (rs.probe_every > 0) write_probes(f, s, rs, r);
}

}  // namespace gw::dem
