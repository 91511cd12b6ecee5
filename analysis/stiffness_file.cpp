#include "analysis/stiffness_file.h"

#include "analysis/christoffel.h"
#include "common/errors.h"
#include "common/h5_file.h"
#include "common/stiffness_schema.h"

namespace gw::analysis {
namespace {

namespace sh = gw::stiffness_h5;

std::vector<double> flat(const Matrix6& m) {
  std::vector<double> v;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) v.push_back(m(a, b));
  return v;
}

/// One tensor as <sym> (3×3×3×3), <sym>_voigt, <sym>_mandel (6×6) and the Mandel eigenvalues under
/// `group`, in `units` (C in Pa for a stiffness, eta in Pa s for a viscosity).
void write_tensor(h5::File& f, const std::string& group, const Tensor4& c, const std::string& sym = sh::kC,
                  const std::string& units = "Pa") {
  f.write(group + "/" + sym, std::vector<double>(c.c.begin(), c.c.end()), {3, 3, 3, 3}, units);
  f.write(group + "/" + sym + sh::kVoigtSuffix, flat(to_voigt(c)), {6, 6}, units);
  f.write(group + "/" + sym + sh::kMandelSuffix, flat(to_mandel(c)), {6, 6}, units);
  const Vector6 ev = mandel_eigenvalues(c);
  f.write(group + "/" + sh::kEigenvalues, std::vector<double>(ev.data(), ev.data() + 6), {6}, units);
  const SymmetryReport s = symmetry_report(c);
  f.set_attr(group, sh::kRelDistIsotropic, s.rel_dist_isotropic);
  f.set_attr(group, sh::kRelDistTransverseZ, s.rel_dist_transverse_z);
  f.set_attr(group, sh::kRelDistCubic, s.rel_dist_cubic);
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
  f.write(name + "/" + sh::kSpeed, v, {dirs.size(), 3}, "m/s");
  f.write(name + "/" + sh::kLongitudinality, lon, {dirs.size(), 3}, "1");
  f.write(name + "/" + sh::kPolarization, pol, {dirs.size(), 3, 3}, "1");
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

StiffnessResult compute_stiffness(const Fabric& fabric, const AveragingVolume& volume, bool normal_only,
                                  bool prestress) {
  StiffnessResult r;
  r.volume = volume;
  r.normal_only = normal_only;
  r.prestress = prestress;
  r.n_particles = fabric.n_particles();
  r.affine = affine_stiffness(fabric, volume, normal_only, prestress);
  r.viscosity = affine_viscosity(fabric, volume, normal_only);
  RelaxOptions opt;
  opt.normal_only = normal_only;
  opt.prestress = prestress;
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
  f.set_attr(sh::kBox, sh::kLo, vec3(r.box_lo));
  f.set_attr(sh::kBox, sh::kHi, vec3(r.box_hi));
  f.set_attr(sh::kBox, sh::kPeriodic, periodic);
  f.set_attr(sh::kColumn, sh::kLo, vec3(r.column_lo));
  f.set_attr(sh::kColumn, sh::kHi, vec3(r.column_hi));
  f.set_attr(sh::kColumn, sh::kPeriodic, periodic);
  f.set_attr(sh::kColumn, sh::kSource, r.column_source);
  const Tensor4* tensors[] = {&r.affine.total, &r.affine.normal, &r.affine.tangential, &r.relaxed.relaxed};
  for (std::size_t k = 0; k < 4; ++k) write_tensor(f, sh::tensor_group(sh::kTensors[k]), *tensors[k]);
  const Tensor4* etas[] = {&r.viscosity.total, &r.viscosity.normal, &r.viscosity.tangential};
  for (std::size_t k = 0; k < 3; ++k) write_tensor(f, sh::viscosity_group(sh::kViscosityTensors[k]), *etas[k], sh::kEta, "Pa s");
  f.set_attr(sh::kViscosity, sh::kEstimate, "affine: the dashpots gamma_n, gamma_t in place of k_n, k_t, same volume "
                                            "(analysis/stiffness_tensor.h, affine_viscosity)");
  f.write(sh::kCorrectionMandel, flat(r.relaxed.correction), {6, 6}, "Pa");
  f.set_attr(sh::kStiffness, sh::kVolume, r.affine.volume);
  f.set_attr(sh::kStiffness, sh::kRhoBulk, r.affine.rho_bulk);
  f.set_attr(sh::kStiffness, sh::kVolumeKind, r.volume.slab ? "slab" : r.volume.walls ? "walls" : "box");
  f.set_attr(sh::kStiffness, sh::kZRange, std::vector<double>{r.volume.z_lo, r.volume.z_hi});
  f.set_attr(sh::kStiffness, sh::kNormalOnly, r.normal_only ? 1.0 : 0.0);
  f.set_attr(sh::kStiffness, sh::kNParticles, static_cast<double>(r.n_particles));
  f.set_attr(sh::kStiffness, sh::kNContacts, static_cast<double>(r.affine.n_contacts));
  f.set_attr(sh::kStiffness, sh::kNDof, static_cast<double>(r.relaxed.n_dof));
  f.set_attr(sh::kStiffness, sh::kNRattlers, static_cast<double>(r.relaxed.n_rattlers));
  f.set_attr(sh::kStiffness, sh::kSolverResidual, r.relaxed.residual);
  std::vector<double> dirs;
  for (const auto& d : r.directions) dirs.insert(dirs.end(), {d[0], d[1], d[2]});
  f.write(sh::kDirections, dirs, {r.directions.size(), 3}, "1");
  const Eigen::Vector3d& s = r.scene_direction;
  f.write(sh::kSceneDirection, std::vector<double>{s[0], s[1], s[2]}, {3}, "1");
  f.set_attr(sh::kStiffness, sh::kPrestress, r.prestress ? 1.0 : 0.0);
  const Eigen::Matrix3d& sigma0 = r.affine.initial_stress;  // zero without the prestress
  std::vector<double> s0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s0.push_back(sigma0(i, j));
  f.write(sh::kInitialStress, s0, {3, 3}, "Pa");
  // the wave tensors C + δ_ik σ⁰_jl (= C without the prestress), in the order of sh::kSpeedTensors
  const Tensor4 speeds[] = {wave_tensor(r.affine.total, sigma0), wave_tensor(r.relaxed.relaxed, r.relaxed.initial_stress)};
  for (std::size_t k = 0; k < 2; ++k) {
    write_speeds(f, sh::speeds_group(sh::kSpeedTensors[k], false), speeds[k], r.affine.rho_bulk, r.directions);
    write_speeds(f, sh::speeds_group(sh::kSpeedTensors[k], true), speeds[k], r.affine.rho_bulk, {s});
  }
}

}  // namespace gw::analysis
