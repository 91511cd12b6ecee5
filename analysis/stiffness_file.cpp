#include "analysis/stiffness_file.h"

#include "analysis/christoffel.h"
#include "common/errors.h"
#include "common/h5_file.h"

namespace gw::analysis {
namespace {

std::vector<double> flat(const Matrix6& m) {
  std::vector<double> v;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) v.push_back(m(a, b));
  return v;
}

/// One tensor as <sym> (3×3×3×3), <sym>_voigt, <sym>_mandel (6×6) and the Mandel eigenvalues under
/// `group`, in `units` (C in Pa for a stiffness, eta in Pa s for a viscosity).
void write_tensor(h5::File& f, const std::string& group, const Tensor4& c, const std::string& sym = "C",
                  const std::string& units = "Pa") {
  f.write(group + "/" + sym, std::vector<double>(c.c.begin(), c.c.end()), {3, 3, 3, 3}, units);
  f.write(group + "/" + sym + "_voigt", flat(to_voigt(c)), {6, 6}, units);
  f.write(group + "/" + sym + "_mandel", flat(to_mandel(c)), {6, 6}, units);
  const Vector6 ev = mandel_eigenvalues(c);
  f.write(group + "/eigenvalues", std::vector<double>(ev.data(), ev.data() + 6), {6}, units);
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

std::vector<double> vec3(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace

void column_of(const Fabric& fab, Eigen::Vector3d& lo, Eigen::Vector3d& hi, std::string& source) {
  lo = fab.lo;
  hi = fab.hi;
  source = fab.walls.empty() ? "box" : "walls";
  for (const WallPlane& w : fab.walls) (w.side < 0 ? lo : hi)[w.axis] = w.position0;
  if (!((hi - lo).array() > 0).all())
    throw InputError("", "walls", "the walls' positions at t = 0 enclose no column (lower wall above the upper one?)");
}

StiffnessResult compute_stiffness(const Fabric& fabric, const AveragingVolume& volume, bool normal_only) {
  StiffnessResult r;
  r.volume = volume;
  r.normal_only = normal_only;
  r.n_particles = fabric.n_particles();
  r.affine = affine_stiffness(fabric, volume, normal_only);
  r.viscosity = affine_viscosity(fabric, volume, normal_only);
  RelaxOptions opt;
  opt.normal_only = normal_only;
  r.relaxed = relaxed_stiffness(fabric, volume, opt);
  r.directions = quarter_sphere_directions(7, 4);
  r.box_lo = fabric.lo;
  r.box_hi = fabric.hi;
  r.periodic = fabric.periodic;
  column_of(fabric, r.column_lo, r.column_hi, r.column_source);
  return r;
}

void write_stiffness(h5::File& f, const StiffnessResult& r) {
  const std::vector<double> periodic{r.periodic[0] ? 1.0 : 0.0, r.periodic[1] ? 1.0 : 0.0, r.periodic[2] ? 1.0 : 0.0};
  f.set_attr("box", "lo", vec3(r.box_lo));
  f.set_attr("box", "hi", vec3(r.box_hi));
  f.set_attr("box", "periodic", periodic);
  f.set_attr("column", "lo", vec3(r.column_lo));
  f.set_attr("column", "hi", vec3(r.column_hi));
  f.set_attr("column", "periodic", periodic);
  f.set_attr("column", "source", r.column_source);
  write_tensor(f, "stiffness/affine", r.affine.total);
  write_tensor(f, "stiffness/affine_normal", r.affine.normal);
  write_tensor(f, "stiffness/affine_tangential", r.affine.tangential);
  write_tensor(f, "stiffness/relaxed", r.relaxed.relaxed);
  write_tensor(f, "viscosity/affine", r.viscosity.total, "eta", "Pa s");
  write_tensor(f, "viscosity/affine_normal", r.viscosity.normal, "eta", "Pa s");
  write_tensor(f, "viscosity/affine_tangential", r.viscosity.tangential, "eta", "Pa s");
  f.set_attr("viscosity", "estimate", "affine: the dashpots gamma_n, gamma_t in place of k_n, k_t, same volume "
                                      "(analysis/stiffness_tensor.h, affine_viscosity)");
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
