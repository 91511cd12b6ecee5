/// \file elastic_wave_solver.cpp
/// The mesh-independent part of the column solver: vectors, lumped mass and wall rows on the ColumnSpace
/// (column_space.h: the 3-D box or the 1-D plane-wave column), power-iteration time step, the two
/// explicit schemes with optional Kelvin–Voigt damping, and the wall reaction. Probes, initial field,
/// energy and L2 errors live in solver_fields.cpp, the cell kernels in elastic_operator.cpp.
#include "continuum/elastic_wave_solver.h"

#include <deal.II/base/mpi.h>

#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "continuum/elastic_operator.h"
#include "continuum/solver_impl.h"

namespace gw::continuum {

using internal::Vector;
using internal::WallDof;

struct MpiSession::Impl {
  Impl(int& argc, char**& argv) : session(argc, argv, 1) {}
  dealii::Utilities::MPI::MPI_InitFinalize session;
};
MpiSession::MpiSession(int& argc, char**& argv) : impl_(std::make_unique<Impl>(argc, argv)) {}
MpiSession::~MpiSession() = default;
unsigned MpiSession::rank() { return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD); }
unsigned MpiSession::size() { return dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD); }

namespace {

/// Initializes MPI once for programs (tests) that did not create an MpiSession; finalized at exit.
void ensure_mpi() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) return;
  static int argc = 1;
  static char name[] = "grainwave";
  static char* args[] = {name, nullptr};
  static char** argv = args;
  static MpiSession session(argc, argv);
}

/// A reproducible pseudo-random number in [-1, 1] from a global index (SplitMix64 finalizer), so the
/// power iteration starts from the same vector for any number of ranks.
double hash_unit(std::uint64_t i) {
  std::uint64_t z = i + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return 2.0 * (static_cast<double>(z >> 11) * 0x1.0p-53) - 1.0;
}

void validate(const ColumnProblem& p) {
  const std::string key = "continuum";
  if (p.degree != 1 && p.degree != 2 && p.degree != 4)
    throw InputError("", key + ".degree", "degree " + std::to_string(p.degree) + " is not built (1, 2 or 4)");
  for (int a = 0; a < 3; ++a) {
    if (!(p.hi[a] > p.lo[a])) throw InputError("", key + ".box", "box must have hi > lo on every axis");
    if (p.n_cells[a] == 0 && (a == 2 || p.lateral == Lateral::kResolved))
      throw InputError("", key + ".n_cells", "at least one element per axis");
  }
  if (!(p.rho > 0.0)) throw InputError("", "rho", "density must be positive");
  if (!p.stiffness.is_positive_definite())
    throw InputError("", "C_voigt", "stiffness tensor is not positive definite");
  if (!(p.cfl_safety > 0.0 && p.cfl_safety <= 1.0))
    throw InputError("", key + ".cfl_safety", "must lie in (0, 1]");
  if (p.viscosity && !p.viscosity->is_positive_semidefinite())
    throw InputError("", "continuum.viscosity", "viscosity tensor is not positive semidefinite (it would create energy)");
  if (!p.drive && !p.periodic_z) throw InputError("", "perturbation.pulse", "no wall drive given");
  const double n = std::hypot(p.drive_direction[0], p.drive_direction[1], p.drive_direction[2]);
  if (std::abs(n - 1.0) > 1e-12) throw InputError("", "drive_direction", "must be a unit vector");
  for (double z : p.probe_z) {
    if (z < p.lo[2] || z > p.hi[2]) {
      std::ostringstream msg;
      msg << "probe plane z = " << z << " m lies outside the column [" << p.lo[2] << ", " << p.hi[2] << "] m";
      throw InputError("", "probes.positions", msg.str());
    }
  }
}

}  // namespace

ElasticWaveSolver::Impl::Impl(const ColumnProblem& p)
    : problem(p), space(internal::make_column_space(p)), comm(space->comm()) {
  area = (problem.hi[0] - problem.lo[0]) * (problem.hi[1] - problem.lo[1]);
  setup_vectors();
  lambda = power_iteration(*op);
  if (visc) lambda_d = power_iteration(*visc);
  choose_dt();
  apply_initial_field();
}

void ElasticWaveSolver::Impl::setup_vectors() {
  op = space->make_operator(problem.stiffness, problem.rho);
  if (problem.viscosity) visc = space->make_operator(*problem.viscosity, problem.rho);
  for (Vector* v : {&u_prev, &u, &u_next, &r, &w, &s, &mass, &minv, &vel, &tmp_a, &tmp_b}) op->initialize_dof_vector(*v);
  space->reinit_ghosted(ghost_a);
  space->reinit_ghosted(ghost_b);
  op->lumped_mass(mass);
  for (unsigned i = 0; i < mass.locally_owned_size(); ++i)
    minv.local_element(i) = mass.local_element(i) > 0.0 ? 1.0 / mass.local_element(i) : 0.0;
  if (!problem.periodic_z) drive_dofs = space->wall_dofs(false, u);
  if (!problem.periodic_z && problem.far_end == FarEnd::kFixed) fixed_dofs = space->wall_dofs(true, u);
  for (const auto* list : {&drive_dofs, &fixed_dofs})
    for (const WallDof& d : *list) minv.local_element(d.local) = 0.0;
}

double ElasticWaveSolver::Impl::power_iteration(const internal::ElasticOperator& a) {
  // Power iteration on M^-1 A restricted to the free rows; the Rayleigh quotient x.Ax / x.Mx is a
  // lower bound of the largest eigenvalue converging like (lambda_2/lambda_1)^(2k) (Golub & Van Loan
  // §8.2.1).
  constexpr int kIterations = 100;
  Vector& x = tmp_a;
  Vector& y = tmp_b;
  for (unsigned i = 0; i < x.locally_owned_size(); ++i)
    x.local_element(i) = minv.local_element(i) * mass.local_element(i) * hash_unit(space->global_index(i));
  double quotient = 0.0;
  for (int it = 0; it < kIterations; ++it) {
    a.apply_stiffness(y, x);
    y.scale(minv);
    quotient = interior_dot(x, y, mass) / interior_dot(x, x, mass);
    x.equ(1.0 / std::sqrt(interior_dot(y, y, mass)), y);
  }
  return quotient;
}

void ElasticWaveSolver::Impl::choose_dt() {
  // Stability of u+ + u- = (2 - z + z^2/12 [fourth order]) u for z = dt^2 lambda: |.| <= 2 gives
  // z <= 4 (leapfrog) and z <= 12 (fourth order) (Cohen 2002, §3.3). 5 % margin on the lower bound lambda.
  const double z_max = problem.scheme == TimeScheme::kLeapfrog ? 4.0 : 12.0;
  dt_crit = dt_crit_elastic = std::sqrt(z_max / (1.05 * lambda));
  // Damping (add_damping_force): for a purely damped mode v' = -d v the predictor step multiplies v by
  // 1 - x + x^2/2, x = dt d, stable for x <= 2; we keep x <= 1 (d <= lambda_d, 5 % margin as above).
  if (visc) dt_crit = std::min(dt_crit, 1.0 / (1.05 * lambda_d));
  if (problem.dt > 0.0) {
    if (problem.dt > dt_crit && !problem.allow_unstable_dt) {
      std::ostringstream msg;
      msg << "dt = " << problem.dt << " s exceeds the stability limit " << dt_crit
          << " s (lambda_max(M^-1 K) ~ " << lambda << " 1/s^2, lambda_max(M^-1 D) ~ " << lambda_d << " 1/s)";
      msg << "; set continuum.allow_unstable_dt = true or pass --allow-unstable-dt to insist";
      throw InputError("", "continuum.dt", msg.str());
    }
    dt = problem.dt;
  } else {
    dt = problem.cfl_safety * dt_crit;
  }
  set_wall_values(u_prev, -dt);
  set_wall_values(u, 0.0);
}

double ElasticWaveSolver::Impl::interior_dot(const Vector& a, const Vector& b, const Vector& weight) const {
  double sum = 0.0;
  for (unsigned i = 0; i < a.locally_owned_size(); ++i)
    if (minv.local_element(i) > 0.0) sum += a.local_element(i) * weight.local_element(i) * b.local_element(i);
  return dealii::Utilities::MPI::sum(sum, comm);
}

void ElasticWaveSolver::Impl::set_wall_values(Vector& v, double time) const {
  const double g = problem.drive ? problem.drive(time) : 0.0;
  for (const WallDof& d : drive_dofs) v.local_element(d.local) = g * problem.drive_direction[d.component];
  for (const WallDof& d : fixed_dofs) v.local_element(d.local) = 0.0;
}

void ElasticWaveSolver::Impl::add_damping_force() {
  // Kelvin–Voigt force D v^n needs v^n = (u^{n+1} - u^{n-1}) / (2 dt), which is implicit. Predictor:
  // v^n ~ v^{n-1/2} + (dt/2) a*, v^{n-1/2} = (u^n - u^{n-1}) / dt, a* = -M^-1 (K u^n + D v^{n-1/2}),
  // second order in dt (the error of v^{n-1/2} + (dt/2) u_tt is O(dt^2)). Dirichlet rows use the
  // prescribed motion, (g^{n+1} - g^{n-1}) / (2 dt).
  const unsigned n = u.locally_owned_size();
  vel.equ(1.0 / dt, u);
  vel.add(-1.0 / dt, u_prev);
  visc->apply_stiffness(s, vel);
  for (unsigned i = 0; i < n; ++i)
    vel.local_element(i) -= 0.5 * dt * minv.local_element(i) * (r.local_element(i) + s.local_element(i));
  for (const auto* list : {&drive_dofs, &fixed_dofs})
    for (const WallDof& d : *list)
      vel.local_element(d.local) = (u_next.local_element(d.local) - u_prev.local_element(d.local)) / (2.0 * dt);
  visc->apply_stiffness(s, vel);
  r.add(1.0, s);
}

ElasticWaveSolver::ElasticWaveSolver(const ColumnProblem& problem) {
  validate(problem);
  ensure_mpi();
  impl_ = std::make_unique<Impl>(problem);
}
ElasticWaveSolver::~ElasticWaveSolver() = default;

double ElasticWaveSolver::dt() const { return impl_->dt; }
double ElasticWaveSolver::dt_critical() const { return impl_->dt_crit; }
double ElasticWaveSolver::dt_critical_elastic() const { return impl_->dt_crit_elastic; }
double ElasticWaveSolver::lambda_max() const { return impl_->lambda; }
double ElasticWaveSolver::damping_max() const { return impl_->lambda_d; }
double ElasticWaveSolver::time() const { return impl_->t; }
std::uint64_t ElasticWaveSolver::n_dofs() const { return impl_->space->n_dofs(); }
double ElasticWaveSolver::wall_work() const { return impl_->work; }

double ElasticWaveSolver::total_mass() const {
  double sum = 0.0;
  for (unsigned i = 0; i < impl_->mass.locally_owned_size(); ++i) sum += impl_->mass.local_element(i);
  return dealii::Utilities::MPI::sum(sum, impl_->comm) / 3;  // the mass of one component
}

std::vector<std::string> ElasticWaveSolver::wall_names() const {
  if (impl_->problem.periodic_z) return {};
  if (impl_->problem.far_end == FarEnd::kFixed) return {"z_lo", "z_hi"};
  return {"z_lo"};
}


void ElasticWaveSolver::step(ProbeSample* sample) {
  Impl& m = *impl_;
  const double dt2 = m.dt * m.dt;
  const unsigned n = m.u.locally_owned_size();
  m.set_wall_values(m.u_next, m.t + m.dt);
  m.op->apply_stiffness(m.r, m.u);
  if (m.visc) m.add_damping_force();  // r = K u^n + D v^n
  if (m.problem.scheme == TimeScheme::kFourthOrder) {
    // Modified equation (Shubin & Bell 1987; Cohen 2002 §4.1): u+ - 2u + u- = dt^2 u_tt + dt^4/12 u_tttt
    // with u_tt = w (w = -M^-1 K u on free rows, the wall's acceleration on Dirichlet rows) and
    // u_tttt = -M^-1 K w on free rows. With damping, r includes D v^n and the damping's share of
    // u_tttt (-M^-1 D w_t) is dropped: a relative change of the attenuation of O((omega dt)^2 / 12).
    for (unsigned i = 0; i < n; ++i) m.w.local_element(i) = -m.minv.local_element(i) * m.r.local_element(i);
    for (const auto* list : {&m.drive_dofs, &m.fixed_dofs})
      for (const WallDof& d : *list)
        m.w.local_element(d.local) =
            (m.u_next.local_element(d.local) - 2.0 * m.u.local_element(d.local) + m.u_prev.local_element(d.local)) / dt2;
    m.op->apply_stiffness(m.s, m.w);
    for (unsigned i = 0; i < n; ++i)
      m.u_next.local_element(i) = 2.0 * m.u.local_element(i) - m.u_prev.local_element(i) -
                                  dt2 * m.minv.local_element(i) * (m.r.local_element(i) + dt2 / 12.0 * m.s.local_element(i));
  } else {
    // Central differences: M (u+ - 2u + u-) / dt^2 + K u = 0 on free rows (Hughes, The FEM, §9.1).
    for (unsigned i = 0; i < n; ++i)
      m.u_next.local_element(i) = 2.0 * m.u.local_element(i) - m.u_prev.local_element(i) -
                                  dt2 * m.minv.local_element(i) * m.r.local_element(i);
  }
  m.set_wall_values(m.u_next, m.t + m.dt);
  // Nodal reaction of the prescribed rows, f_B = M_B (u+ - 2u + u-)_B / dt^2 + (K u + D v)_B: the force the wall
  // exerts on the column; its work (1/2)(u+ - u-)_B . f_B closes the discrete energy balance.
  std::array<double, 3> local{{0.0, 0.0, 0.0}};  // z force on z_lo, z force on z_hi, work
  for (int k = 0; k < 2; ++k)
    for (const WallDof& d : k == 0 ? m.drive_dofs : m.fixed_dofs) {
      const unsigned i = d.local;
      const double a = (m.u_next.local_element(i) - 2.0 * m.u.local_element(i) + m.u_prev.local_element(i)) / dt2;
      const double f = m.mass.local_element(i) * a + m.r.local_element(i);
      local[2] += 0.5 * (m.u_next.local_element(i) - m.u_prev.local_element(i)) * f;
      if (d.component == 2) local[k] += f;
    }
  std::array<double, 3> global{};
  dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(local.data(), 3), m.comm,
                              dealii::ArrayView<double>(global.data(), 3));
  m.work += global[2];
  if (sample) m.fill_sample(*sample, {{global[0], global[1]}});
  m.u_prev.swap(m.u);
  m.u.swap(m.u_next);
  m.t += m.dt;
}

}  // namespace gw::continuum
