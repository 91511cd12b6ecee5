#include "analysis/stiffness_file.h"

#include "analysis/christoffel.h"
#include "common/h5_file.h"

namespace gw::analysis {
namespace {

std::vector<double> flat(const Matrix6& m) {
  std::vector<double> v;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) v.push_back(m(a, b));
  return v;
}

/// One tensor as C (3×3×3×3), C_voigt, C_mandel (6×6) and the Mandel eigenvalues under `group`.
void write_tensor(h5::File& f, const std::string& group, const Tensor4& c) {
  f.write(group + "/C", std::vector<double>(c.c.begin(), c.c.end()), {3, 3, 3, 3}, "Pa");
  f.write(group + "/C_voigt", flat(to_voigt(c)), {6, 6}, "Pa");
  f.write(group + "/C_mandel", flat(to_mandel(c)), {6, 6}, "Pa");
  const Vector6 ev = mandel_eigenvalues(c);
  f.write(group + "/eigenvalues", std::vector<double>(ev.data(), ev.data() + 6), {6}, "Pa");
  const SymmetryReport s = symmetry_report(c);
  f.set_attr(group, "rel_dist_isotropic", s.rel_dist_isotropic);
  f.set_attr(group, "rel_dist_transverse_z", s.rel_dist_transverse_z);
  f.set_attr(group, "rel_dist_cubic", s.rel_dist_cubic);
}

/// Speeds (fastest first) and longitudinality |p·n| of the three waves for each direction.
void write_speeds(h5::File& f, const std::string& name, const Tensor4& c, double rho,
                  const std::vector<Eigen::Vector3d>& dirs) {
  std::vector<double> v, lon, pol;
  for (const ChristoffelWaves& w : christoffel_table(c, rho, dirs)) {
    for (const Wave& wave : w.waves) {
      v.push_back(wave.speed);
      lon.push_back(wave.longitudinality);
      pol.insert(pol.end(), {wave.polarization[0], wave.polarization[1], wave.polarization[2]});
    }
  }
  f.write(name + "/speed", v, {dirs.size(), 3}, "m/s");
  f.write(name + "/longitudinality", lon, {dirs.size(), 3}, "1");
  f.write(name + "/polarization", pol, {dirs.size(), 3, 3}, "1");
}

}  // namespace

StiffnessResult compute_stiffness(const Fabric& fabric, const AveragingVolume& volume, bool normal_only) {
  StiffnessResult r;
  r.volume = volume;
  r.normal_only = normal_only;
  r.n_particles = fabric.n_particles();
  r.affine = affine_stiffness(fabric, volume, normal_only);
  RelaxOptions opt;
  opt.normal_only = normal_only;
  r.relaxed = relaxed_stiffness(fabric, volume, opt);
  r.directions = quarter_sphere_directions(7, 4);
  r.box_lo = fabric.lo;
  r.box_hi = fabric.hi;
  r.periodic = fabric.periodic;
  return r;
}

void write_stiffness(h5::File& f, const StiffnessResult& r) {
  f.set_attr("box", "lo", std::vector<double>{r.box_lo[0], r.box_lo[1], r.box_lo[2]});
  f.set_attr("box", "hi", std::vector<double>{r.box_hi[0], r.box_hi[1], r.box_hi[2]});
  f.set_attr("box", "periodic", std::vector<double>{r.periodic[0] ? 1.0 : 0.0, r.periodic[1] ? 1.0 : 0.0,
                                                    r.periodic[2] ? 1.0 : 0.0});
  write_tensor(f, "stiffness/affine", r.affine.total);
  write_tensor(f, "stiffness/affine_normal", r.affine.normal);
  write_tensor(f, "stiffness/affine_tangential", r.affine.tangential);
  write_tensor(f, "stiffness/relaxed", r.relaxed.relaxed);
  f.write("stiffness/correction_mandel", flat(r.relaxed.correction), {6, 6}, "Pa");
  f.set_attr("stiffness", "volume", r.affine.volume);
  f.set_attr("stiffness", "rho_bulk", r.affine.rho_bulk);
  f.set_attr("stiffness", "volume_kind", r.volume.slab ? "slab" : r.volume.walls ? "walls" : "box");
  f.set_attr("stiffness", "z_range", std::vector<double>{r.volume.z_lo, r.volume.z_hi});
  f.set_attr("stiffness", "normal_only", r.normal_only ? 1.0 : 0.0);
  f.set_attr("stiffness", "n_particles", static_cast<double>(r.n_particles));
  f.set_attr("stiffness", "n_contacts", static_cast<double>(r.affine.n_contacts));
  f.set_attr("stiffness", "n_dof", static_cast<double>(r.relaxed.n_dof));
  f.set_attr("stiffness", "n_rattlers", static_cast<double>(r.relaxed.n_rattlers));
  f.set_attr("stiffness", "solver_residual", r.relaxed.residual);
  std::vector<double> dirs;
  for (const auto& d : r.directions) dirs.insert(dirs.end(), {d[0], d[1], d[2]});
  f.write("christoffel/directions", dirs, {r.directions.size(), 3}, "1");
  write_speeds(f, "christoffel/affine", r.affine.total, r.affine.rho_bulk, r.directions);
  write_speeds(f, "christoffel/relaxed", r.relaxed.relaxed, r.affine.rho_bulk, r.directions);
  const Eigen::Vector3d& s = r.scene_direction;
  f.write("christoffel/scene_direction", std::vector<double>{s[0], s[1], s[2]}, {3}, "1");
  write_speeds(f, "christoffel/scene_affine", r.affine.total, r.affine.rho_bulk, {s});
  write_speeds(f, "christoffel/scene_relaxed", r.relaxed.relaxed, r.affine.rho_bulk, {s});
}

}  // namespace gw::analysis
