#include "dem/run_writer.h"

#include <cmath>
#include <string>

#include "common/fabric_schema.h"
#include "common/probe_schema.h"
#include "dem/energy_balance.h"

namespace gw::dem {
namespace {

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

void append(std::vector<double>& out, const Vec3& x) { out.insert(out.end(), {x.x, x.y, x.z}); }

void write_fabric(h5::File& f, const System& s, const std::string& p) {
  const Fabric fab = extract_fabric(s);
  const bool fr = s.frictional();
  // Each contact's incremental stiffnesses and dashpots as the law gives them there (the scene's constants
  // for the linear law, functions of the overlap for Hertz–Mindlin); walls reuse the pair law (design.md
  // §3). Without friction the tangential law does not act: k_t = γ_t = 0.
  const double t_on = fr ? 1.0 : 0.0;
  fabric_h5::Contacts c;
  for (const auto& k : fab.contacts) {
    c.i.push_back(k.i), c.j.push_back(k.j), c.sliding.push_back(k.sliding ? 1 : 0);
    append(c.branch, k.branch), append(c.normal, k.normal), append(c.f_t, k.f_t);
    c.overlap.push_back(k.overlap), c.f_n.push_back(k.f_n);
    c.k_n.push_back(k.k_n), c.k_t.push_back(t_on * k.k_t), c.gamma_n.push_back(k.gamma_n), c.gamma_t.push_back(t_on * k.gamma_t);
  }
  fabric_h5::write_contacts(f, c, p);
  fabric_h5::WallContacts w;
  for (const auto& k : fab.wall_contacts) {
    w.particle.push_back(k.particle), w.wall.push_back(k.wall), w.sliding.push_back(k.sliding ? 1 : 0);
    append(w.normal, k.normal);
    w.overlap.push_back(k.overlap), w.f_n.push_back(k.f_n);
    w.k_n.push_back(k.k_n), w.k_t.push_back(t_on * k.k_t), w.gamma_n.push_back(k.gamma_n), w.gamma_t.push_back(t_on * k.gamma_t);
  }
  fabric_h5::write_wall_contacts(f, w, p);
  f.set_attr(p + fabric_h5::kFabric, fabric_h5::kTime, s.time);
}

/// /walls: every wall's inward normal, position at t = 0 and at the end of the run (the fabric snapshot).
void write_walls(h5::File& f, const System& s, const std::string& p) {
  fabric_h5::WallPlanes out;
  for (const Wall& w : s.walls) {
    out.position0.push_back(w.position0);
    out.position.push_back(w.position);
    Vec3 n{};
    n[w.axis] = w.inward();
    append(out.normal, n);
    out.names.push_back(w.name);
  }
  fabric_h5::write_wall_planes(f, out, p);
}

void write_probes(h5::File& f, const System& s, const RunSettings& rs, const RunRecord& r, const std::string& p) {
  const std::size_t nt = r.probe_time.size(), nl = rs.slabs.size();
  const std::string g = probe_h5::group_path(p.empty() ? "" : p.substr(0, p.size() - 1));
  const bool sourced = rs.perturbation.kind != LayerPerturbation::Kind::kNone;
  probe_h5::write_time(f, g, r.probe_time, rs.slabs.axis, sourced ? rs.source_position() : std::nan(""));
  if (!s.walls.empty()) {
    std::vector<std::string> names;
    for (const Wall& w : s.walls) names.push_back(w.name);
    probe_h5::write_walls(f, g, nt, names, r.wall_stress, r.wall_position, rs.pressure, true);
  }
  if (nl) {
    std::vector<double> z, th;
    for (std::size_t k = 0; k < nl; ++k) {
      z.push_back(rs.slabs.centre(k));
      th.push_back(rs.slabs.thickness(k));
    }
    probe_h5::write_layers(f, g, nt, z, th, r.layer_stress, r.layer_displacement, r.layer_velocity,
                           &r.layer_angular_velocity);
  }
}

}  // namespace

void write_run(h5::File& f, const System& s, const RunSettings& rs, const RunRecord& r, const RunResult& res,
               double t_c, double restitution, const std::string& group) {
  const std::string p = group.empty() ? "" : group + "/";
  const std::string root = group.empty() ? "/" : group;
  fabric_h5::write_box(f, {{{s.box.lo.x, s.box.lo.y, s.box.lo.z}}, {{s.box.hi.x, s.box.hi.y, s.box.hi.z}},
                           {{s.box.periodic[0], s.box.periodic[1], s.box.periodic[2]}}}, p);
  const std::string material = p + fabric_h5::kMaterial;
  f.set_attr(material, fabric_h5::kDensity, s.density);
  f.set_attr(material, fabric_h5::kMaterialKN, s.params.k_n);
  f.set_attr(material, fabric_h5::kMaterialKT, s.params.k_t);
  f.set_attr(material, fabric_h5::kMaterialGammaN, s.params.gamma_n);
  f.set_attr(material, fabric_h5::kMaterialGammaT, s.params.gamma_t);
  f.set_attr(material, fabric_h5::kMu, s.params.mu);
  f.set_attr(material, fabric_h5::kContactTime, t_c);
  f.set_attr(material, fabric_h5::kRestitution, restitution);
  f.set_attr(material, fabric_h5::kDt, rs.dt);
  const std::size_t n = s.particles.size();
  f.write(p + fabric_h5::kRadius, s.particles.radius, {n}, "m");
  f.write(p + fabric_h5::kMass, s.particles.mass, {n}, "kg");
  f.write(p + fabric_h5::kPosition0, flatten(r.position0), {n, 3}, "m");
  std::vector<Vec3> wrapped;
  for (const Vec3& x : s.particles.position) wrapped.push_back(s.box.wrap(x));
  f.write(p + fabric_h5::kPosition, flatten(wrapped), {n, 3}, "m");
  f.write(p + fabric_h5::kVelocity, flatten(s.particles.velocity), {n, 3}, "m/s");
  f.write(p + fabric_h5::kAngularVelocity,
          flatten(s.particles.has_rotation() ? s.particles.omega : std::vector<Vec3>(n)), {n, 3}, "rad/s");
  write_fabric(f, s, p);
  write_walls(f, s, p);
  f.write(p + "energy/time", r.energy_time, "s");
  f.write(p + "energy/kinetic", r.kinetic, "J");
  f.write(p + "energy/rotational", r.rotational, "J");
  f.write(p + "energy/elastic_normal", r.elastic_normal, "J");
  f.write(p + "energy/elastic_tangential", r.elastic_tangential, "J");
  f.write(p + "energy/wall_work", r.wall_work, "J");
  std::vector<double> dissipated;
  for (std::size_t k = 0; k < r.energy_time.size(); ++k) dissipated.push_back(r.dissipated_dashpot[k] + r.dissipated_sliding[k]);
  f.write(p + "energy/dissipated_dashpot", r.dissipated_dashpot, "J");
  f.write(p + "energy/dissipated_sliding", r.dissipated_sliding, "J");
  f.write(p + "energy/dissipated", dissipated, "J");
  f.set_attr(p + "energy/dissipated", "note", "dissipated_dashpot + dissipated_sliding, measured in the force pass");
  const EnergyBalance bal = energy_balance(r, res.energy_static);
  f.write(p + "energy/balance_residual", bal.residual, "J");
  f.set_attr(p + "energy/balance_residual", "note", "E(t) + D(t) - W_walls(t) - E(0)");
  f.set_attr(p + "energy/balance_residual", "input", bal.input);
  f.set_attr(root, "steps_done", static_cast<double>(res.steps_done));
  f.set_attr(root, "completed", res.completed() ? "true" : "false");
  if (!res.completed()) f.set_attr(root, "stop_reason", res.message);
  if (rs.probe_every > 0) write_probes(f, s, rs, r, p);
  if (rs.snapshot_every > 0) write_snapshots(f, s, r.snapshots, p);
}

}  // namespace gw::dem
