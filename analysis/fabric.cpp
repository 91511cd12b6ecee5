#include "analysis/fabric.h"

#include <cmath>
#include <random>
#include <utility>

#include "common/contact_geometry.h"
#include "common/errors.h"
#include "common/fabric_schema.h"
#include "common/h5_file.h"

namespace gw::analysis {
namespace {

Eigen::Vector3d row3(const std::vector<double>& v, std::size_t r) { return {v[3 * r], v[3 * r + 1], v[3 * r + 2]}; }

void read_box(const h5::File& f, Fabric& fab) {
  const fabric_h5::Box box = fabric_h5::read_box(f);
  for (int a = 0; a < 3; ++a) {
    fab.lo[a] = box.lo[a];
    fab.hi[a] = box.hi[a];
    fab.periodic[a] = box.periodic[a];
  }
}

void read_particles(const h5::File& f, Fabric& fab) {
  fabric_h5::Particles in = fabric_h5::read_particles(f);
  fab.radius = std::move(in.radius);
  fab.mass = std::move(in.mass);
  fab.position.resize(fab.radius.size());
  for (std::size_t p = 0; p < fab.position.size(); ++p) fab.position[p] = row3(in.position, p);
}

void read_contacts(const h5::File& f, Fabric& fab) {
  const fabric_h5::Contacts in = fabric_h5::read_contacts(f, fab.n_particles());
  const fabric_h5::PairLaw law = in.has_gamma ? fabric_h5::PairLaw{} : fabric_h5::read_material_law(f);
  fab.contacts.resize(in.size());
  for (std::size_t c = 0; c < in.size(); ++c) {
    Contact& k = fab.contacts[c];
    k.i = in.i[c];
    k.j = in.j[c];
    k.branch = row3(in.branch, c);
    k.normal = row3(in.normal, c);
    k.overlap = in.overlap[c];
    k.f_n = in.f_n[c];
    k.f_t = row3(in.f_t, c);
    k.k_n = in.k_n[c];
    k.k_t = in.k_t[c];
    k.gamma_n = in.has_gamma ? in.gamma_n[c] : law.gamma_n;
    k.gamma_t = in.has_gamma ? in.gamma_t[c] : law.gamma_t;
    k.sliding = in.sliding[c] != 0;
  }
}

/// /fabric/walls (optional): wall contacts; stiffnesses per contact when written, else from /material.
void read_wall_contacts(const h5::File& f, Fabric& fab) {
  // Walls are the run's /walls entries; a file without them may still name up to a box's six faces.
  const std::size_t n_walls = fab.walls.empty() ? 6 : fab.walls.size();
  const fabric_h5::WallContacts in = fabric_h5::read_wall_contacts(f, fab.n_particles(), n_walls);
  if (!in.has_k && in.size() > 0 && !f.exists(fabric_h5::kMaterial))
    throw InputError(f.path(), fabric_h5::kMaterial, "wall contacts without /fabric/walls/k_n need /material k_n, k_t, mu");
  const fabric_h5::PairLaw law = in.has_k && in.has_gamma ? fabric_h5::PairLaw{} : fabric_h5::read_material_law(f);
  fab.wall_contacts.resize(in.size());
  for (std::size_t c = 0; c < in.size(); ++c) {
    WallContact& w = fab.wall_contacts[c];
    w.particle = in.particle[c];
    w.wall = in.wall[c];
    w.normal = row3(in.normal, c);
    w.overlap = in.overlap[c];
    w.f_n = in.f_n[c];
    w.k_n = in.has_k ? in.k_n[c] : law.k_n;
    w.k_t = in.has_k ? in.k_t[c] : law.k_t;
    w.gamma_n = in.has_gamma ? in.gamma_n[c] : law.gamma_n;
    w.gamma_t = in.has_gamma ? in.gamma_t[c] : law.gamma_t;
    w.sliding = in.has_k && in.sliding[c] != 0;
    w.arm = wall_lever_arm(fab.radius[static_cast<std::size_t>(w.particle)], w.overlap);  // > 0: validate_fabric
  }
}

/// /walls (optional, docs/hdf5_schema.md): inward normals along a box axis, positions at t = 0 and at
/// the snapshot, names.
void read_walls(const h5::File& f, Fabric& fab) {
  const fabric_h5::WallPlanes in = fabric_h5::read_wall_planes(f);
  fab.walls.resize(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    WallPlane& w = fab.walls[k];
    const Eigen::Vector3d normal = row3(in.normal, k);
    Eigen::Index a = 0;
    normal.cwiseAbs().maxCoeff(&a);
    w.axis = static_cast<int>(a);
    w.side = normal[a] > 0 ? -1 : 1;  // the inward normal of a lower wall points along +axis
    w.position0 = in.position0[k];
    w.position = in.position[k];
    w.name = k < in.names.size() ? in.names[k] : "wall" + std::to_string(k);
  }
}

void append(std::vector<double>& out, const Eigen::Vector3d& x) { out.insert(out.end(), {x[0], x[1], x[2]}); }

/// Writes /walls (see read_walls).
void write_walls(h5::File& f, const Fabric& fab) {
  fabric_h5::WallPlanes out;
  for (const WallPlane& w : fab.walls) {
    out.position0.push_back(w.position0);
    out.position.push_back(w.position);
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[w.axis] = -static_cast<double>(w.side);
    append(out.normal, n);
    out.names.push_back(w.name);
  }
  fabric_h5::write_wall_planes(f, out);
}

std::vector<double> flatten(const std::vector<Eigen::Vector3d>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& x : v) out.insert(out.end(), {x[0], x[1], x[2]});
  return out;
}

/// Minimum-image difference x_i − x_j on the periodic axes.
Eigen::Vector3d min_image(const Fabric& fab, const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) {
  Eigen::Vector3d d = xi - xj;
  for (int a = 0; a < 3; ++a) {
    const double len = fab.hi[a] - fab.lo[a];
    if (fab.periodic[a]) d[a] -= len * std::round(d[a] / len);
  }
  return d;
}

void fill_spheres(Fabric& fab, const LatticeSpec& spec) {
  const std::size_t n = fab.position.size();
  // m = ρ_p (4/3) π a³ (seed §2.2)
  fab.radius.assign(n, spec.radius);
  fab.mass.assign(n, spec.density * 4.0 / 3.0 * M_PI * std::pow(spec.radius, 3));
  fab.periodic = {{true, true, spec.periodic_z}};
}

/// A periodic axis with fewer than 3 cells would make two neighbours the same minimum image.
void check_cells(const LatticeSpec& spec) {
  if (spec.n_x < 3 || spec.n_y < 3 || spec.n_z < (spec.periodic_z ? 3 : 1))
    throw InputError("", "lattice", "need at least 3 cells along every periodic axis");
}

}  // namespace

double Fabric::box_volume() const { return (hi - lo).prod(); }

void validate_fabric(const Fabric& fab, const std::string& source) {
  const auto n = static_cast<std::int64_t>(fab.n_particles());
  if (fab.position.size() != fab.radius.size() || fab.mass.size() != fab.radius.size())
    throw InputError(source, "particles", "position, radius and mass sizes differ");
  if (!(fab.box_volume() > 0)) throw InputError(source, "box", "box has zero or negative volume");
  if (fab.contacts.empty()) throw InputError(source, fabric_h5::kFabric, "the packing has no contacts");
  for (std::size_t c = 0; c < fab.contacts.size(); ++c) {
    const Contact& k = fab.contacts[c];
    const std::string where = "contact " + std::to_string(c) + ": ";
    if (k.i < 0 || k.j < 0 || k.i >= n || k.j >= n || k.i == k.j)
      throw InputError(source, fabric_h5::kFabric, where + "particle ids out of range or equal");
    const double len = k.branch.norm();
    if (!k.branch.allFinite() || !(len > 0)) throw InputError(source, fabric_h5::kBranch, where + "zero or non-finite");
    if (std::abs(k.normal.norm() - 1.0) > 1e-6 || (k.branch / len - k.normal).norm() > 1e-6)
      throw InputError(source, fabric_h5::kNormal, where + "not a unit vector along the branch l = x_i − x_j");
    if (!(k.k_n >= 0) || !(k.k_t >= 0) || !std::isfinite(k.k_n) || !std::isfinite(k.k_t))
      throw InputError(source, fabric_h5::kKN, where + "stiffness negative or not finite");
    if (!(k.gamma_n >= 0) || !(k.gamma_t >= 0) || !std::isfinite(k.gamma_n) || !std::isfinite(k.gamma_t))
      throw InputError(source, fabric_h5::kGammaN, where + "dashpot negative or not finite (allowed: >= 0 kg/s)");
  }
  for (std::size_t c = 0; c < fab.wall_contacts.size(); ++c) {
    const WallContact& w = fab.wall_contacts[c];
    const std::string where = "wall contact " + std::to_string(c) + ": ";
    if (w.particle < 0 || w.particle >= n) throw InputError(source, fabric_h5::kWallParticle, where + "particle id out of range");
    const auto n_walls = static_cast<std::int64_t>(fab.walls.empty() ? 6 : fab.walls.size());
    if (w.wall < 0 || w.wall >= n_walls)
      throw InputError(source, fabric_h5::kWallWall, where + "wall index not in 0.." + std::to_string(n_walls - 1));
    const Eigen::Vector3d a = w.normal.cwiseAbs();
    if (std::abs(w.normal.norm() - 1.0) > 1e-6 || a.maxCoeff() < 1.0 - 1e-9)
      throw InputError(source, fabric_h5::kWallNormal, where + "not a unit vector along a box axis");
    if (!(w.arm > 0)) throw InputError(source, fabric_h5::kWallOverlap, where + "overlap exceeds the radius");
    if (!(w.k_n >= 0) || !(w.k_t >= 0) || !std::isfinite(w.k_n) || !std::isfinite(w.k_t))
      throw InputError(source, fabric_h5::kWallKN, where + "stiffness negative or not finite");
    if (!(w.gamma_n >= 0) || !(w.gamma_t >= 0) || !std::isfinite(w.gamma_n) || !std::isfinite(w.gamma_t))
      throw InputError(source, fabric_h5::kWallGammaN, where + "dashpot negative or not finite (allowed: >= 0 kg/s)");
  }
}

Fabric read_fabric(const std::string& run_h5) {
  const h5::File f(run_h5, h5::File::Mode::kRead);
  return read_fabric(f);
}

Fabric read_fabric(const h5::File& f) {
  const std::string& run_h5 = f.path();
  if (!f.exists(fabric_h5::kFabric))
    throw InputError(run_h5, fabric_h5::kFabric, "no /fabric group: this run file has no contact-fabric snapshot");
  Fabric fab;
  read_box(f, fab);
  read_particles(f, fab);
  read_contacts(f, fab);
  read_walls(f, fab);  // before the wall contacts, whose wall indices it bounds
  read_wall_contacts(f, fab);
  validate_fabric(fab, run_h5);
  return fab;
}

void write_fabric(h5::File& f, const Fabric& fab) {
  fabric_h5::Box box;
  for (int a = 0; a < 3; ++a) box.lo[a] = fab.lo[a], box.hi[a] = fab.hi[a], box.periodic[a] = fab.periodic[a];
  fabric_h5::write_box(f, box);
  const std::size_t n = fab.n_particles();
  f.write(fabric_h5::kPosition, flatten(fab.position), {n, 3}, "m");
  f.write(fabric_h5::kPosition0, flatten(fab.position), {n, 3}, "m");
  f.write(fabric_h5::kRadius, fab.radius, "m");
  f.write(fabric_h5::kMass, fab.mass, "kg");
  fabric_h5::Contacts c;
  for (const Contact& k : fab.contacts) {
    c.i.push_back(k.i), c.j.push_back(k.j), c.sliding.push_back(k.sliding ? 1 : 0);
    append(c.branch, k.branch), append(c.normal, k.normal), append(c.f_t, k.f_t);
    c.overlap.push_back(k.overlap), c.f_n.push_back(k.f_n), c.k_n.push_back(k.k_n), c.k_t.push_back(k.k_t);
    c.gamma_n.push_back(k.gamma_n), c.gamma_t.push_back(k.gamma_t);
  }
  fabric_h5::write_contacts(f, c);
  write_walls(f, fab);
  if (fab.wall_contacts.empty()) return;
  fabric_h5::WallContacts w;
  for (const WallContact& k : fab.wall_contacts) {
    w.particle.push_back(k.particle), w.wall.push_back(k.wall), w.sliding.push_back(k.sliding ? 1 : 0);
    append(w.normal, k.normal);
    w.overlap.push_back(k.overlap), w.f_n.push_back(k.f_n), w.k_n.push_back(k.k_n), w.k_t.push_back(k.k_t);
    w.gamma_n.push_back(k.gamma_n), w.gamma_t.push_back(k.gamma_t);
  }
  fabric_h5::write_wall_contacts(f, w);
}

Fabric simple_cubic_fabric(const LatticeSpec& spec) {
  check_cells(spec);
  const double d = 2.0 * spec.radius;
  Fabric fab;
  fab.hi = Eigen::Vector3d(spec.n_x * d, spec.n_y * d, spec.n_z * d);
  for (int iz = 0; iz < spec.n_z; ++iz)
    for (int iy = 0; iy < spec.n_y; ++iy)
      for (int ix = 0; ix < spec.n_x; ++ix) fab.position.emplace_back((ix + 0.5) * d, (iy + 0.5) * d, (iz + 0.5) * d);
  fill_spheres(fab, spec);
  rebuild_contacts(fab, d * (1 + 1e-9), spec.k_n, spec.k_t, spec.gamma_n, spec.gamma_t);
  return fab;
}

Fabric regular_layers_fabric(const LatticeSpec& spec) {
  check_cells(spec);
  if (spec.periodic_z && spec.n_z % 2 != 0) throw InputError("", "n_z", "the regular packing needs an even number of layers");
  const double d = 2.0 * spec.radius;
  const double h = d / std::sqrt(2.0);  // layer height d/√2 (FCC seen along [001], seed Fig. 1)
  Fabric fab;
  fab.hi = Eigen::Vector3d(spec.n_x * d, spec.n_y * d, spec.n_z * h);
  for (int iz = 0; iz < spec.n_z; ++iz) {
    const double shift = (iz % 2) * 0.5 * d;  // odd layers sit in the holes of the layer below
    for (int iy = 0; iy < spec.n_y; ++iy)
      for (int ix = 0; ix < spec.n_x; ++ix)
        fab.position.emplace_back((ix + 0.25) * d + shift, (iy + 0.25) * d + shift, (iz + 0.5) * h);
  }
  fill_spheres(fab, spec);
  rebuild_contacts(fab, d * (1 + 1e-9), spec.k_n, spec.k_t, spec.gamma_n, spec.gamma_t);
  return fab;
}

void rebuild_contacts(Fabric& fab, double cutoff, double k_n, double k_t, double gamma_n, double gamma_t) {
  fab.contacts.clear();
  const std::size_t n = fab.n_particles();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector3d l = min_image(fab, fab.position[i], fab.position[j]);
      const double len = l.norm();
      if (len >= cutoff) continue;
      Contact c;
      c.i = static_cast<std::int64_t>(i);
      c.j = static_cast<std::int64_t>(j);
      c.branch = l;
      c.normal = l / len;
      c.overlap = fab.radius[i] + fab.radius[j] - len;
      c.f_n = k_n * std::max(c.overlap, 0.0);  // linear spring f_n = k δ (seed §2.1)
      c.f_t = Eigen::Vector3d::Zero();
      c.k_n = k_n;
      c.k_t = k_t;
      c.gamma_n = gamma_n;
      c.gamma_t = gamma_t;
      fab.contacts.push_back(c);
    }
  }
}

Fabric jittered_fabric(const Fabric& base, double amplitude, double cutoff, std::uint64_t seed) {
  Fabric fab = base;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (auto& x : fab.position) {
    for (int a = 0; a < 3; ++a) {
      x[a] += u(rng);
      const double len = fab.hi[a] - fab.lo[a];
      if (fab.periodic[a]) x[a] = fab.lo[a] + std::fmod(std::fmod(x[a] - fab.lo[a], len) + len, len);
    }
  }
  const double k_n = base.contacts.empty() ? 0.0 : base.contacts.front().k_n;
  const double k_t = base.contacts.empty() ? 0.0 : base.contacts.front().k_t;
  const double g_n = base.contacts.empty() ? 0.0 : base.contacts.front().gamma_n;
  const double g_t = base.contacts.empty() ? 0.0 : base.contacts.front().gamma_t;
  rebuild_contacts(fab, cutoff, k_n, k_t, g_n, g_t);
  return fab;
}

Fabric random_fabric(const LatticeSpec& spec, int n_particles, double edge, std::uint64_t seed) {
  Fabric fab;
  fab.hi = Eigen::Vector3d::Constant(edge);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, edge);
  for (int p = 0; p < n_particles; ++p) fab.position.emplace_back(u(rng), u(rng), u(rng));
  fill_spheres(fab, spec);
  rebuild_contacts(fab, 2.0 * spec.radius, spec.k_n, spec.k_t, spec.gamma_n, spec.gamma_t);
  return fab;
}

Fabric rotated_fabric(const Fabric& fabric, const Eigen::Matrix3d& q) {
  Fabric fab = fabric;
  for (auto& x : fab.position) x = q * x;
  for (Contact& c : fab.contacts) {
    c.branch = q * c.branch;
    c.normal = q * c.normal;
    c.f_t = q * c.f_t;
  }
  return fab;
}

}  // namespace gw::analysis
