/// \file elastic_wave_solver.cpp
/// The degree-independent part of the column solver: mesh with periodic lateral faces, DoFs and
/// periodicity constraints, lumped mass, power-iteration time step, the two explicit schemes, the wall
/// reaction, plane probes, discrete energy and L2 errors. The cell kernels live in elastic_operator.cpp.
#include "continuum/elastic_wave_solver.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "continuum/elastic_operator.h"

namespace gw::continuum {

using internal::Vector;
constexpr unsigned kDim = 3;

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
    if (p.n_cells[a] == 0) throw InputError("", key + ".n_cells", "at least one element per axis");
  }
  if (!(p.rho > 0.0)) throw InputError("", "rho", "density must be positive");
  if (!p.stiffness.is_positive_definite())
    throw InputError("", "C_voigt", "stiffness tensor is not positive definite");
  if (!(p.cfl_safety > 0.0 && p.cfl_safety <= 1.0))
    throw InputError("", key + ".cfl_safety", "must lie in (0, 1]");
  if (!p.drive) throw InputError("", "perturbation.pulse", "no wall drive given");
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

/// A Dirichlet degree of freedom: local index in the owned range and its vector component.
struct WallDof {
  unsigned local;
  unsigned component;
};

/// One cell's share of a probe plane: FEValues on points (xi, eta, zeta_plane) and area weights.
struct PlanePiece {
  dealii::DoFHandler<kDim>::active_cell_iterator cell;
  std::unique_ptr<dealii::FEValues<kDim>> values;
  std::vector<double> weights;  // Gauss weight times the cell's lateral area [m^2]
};

/// Boundary ids of a colorized hyper-rectangle: 2a on the low and 2a + 1 on the high face of axis a.
constexpr dealii::types::boundary_id kZLo = 4, kZHi = 5;

}  // namespace

struct ElasticWaveSolver::Impl {
  explicit Impl(const ColumnProblem& p);
  void make_mesh();
  void setup_dofs();
  std::vector<WallDof> wall_dofs(dealii::types::boundary_id id) const;
  void setup_planes();
  void estimate_lambda_max();
  void choose_dt();
  void set_wall_values(Vector& v, double t) const;
  void ghosted_copy(Vector& ghosted, const Vector& v) const;
  void fill_sample(ProbeSample& s, const std::array<double, 2>& wall_force) const;
  double interior_dot(const Vector& a, const Vector& b, const Vector& weight) const;
  /// {||ghost_a - exact||, ||exact||} in L2 with QGauss(p + 2).
  std::array<double, 2> l2_norm_of_ghosted(const VectorField& exact) const;

  ColumnProblem problem;
  MPI_Comm comm = MPI_COMM_WORLD;
  dealii::parallel::distributed::Triangulation<kDim> tria;
  dealii::FESystem<kDim> fe;
  dealii::MappingQ<kDim> mapping{1};
  dealii::DoFHandler<kDim> dof_handler;
  dealii::AffineConstraints<double> constraints;
  dealii::IndexSet owned, relevant;
  std::unique_ptr<internal::ElasticOperator> op;
  Vector u_prev, u, u_next, r, w, s, mass, minv;  // minv: 1/m on free rows, 0 on Dirichlet/constrained
  mutable Vector ghost_a, ghost_b, tmp_a, tmp_b;
  std::vector<WallDof> drive_dofs, fixed_dofs;
  std::vector<std::vector<PlanePiece>> planes;
  double area = 0.0, lambda = 0.0, dt_crit = 0.0, dt = 0.0, t = 0.0, work = 0.0;
};

ElasticWaveSolver::Impl::Impl(const ColumnProblem& p)
    : problem(p), tria(MPI_COMM_WORLD), fe(dealii::FE_Q<kDim>(dealii::QGaussLobatto<1>(p.degree + 1)), kDim) {
  make_mesh();
  setup_dofs();
  setup_planes();
  estimate_lambda_max();
  choose_dt();
}

void ElasticWaveSolver::Impl::make_mesh() {
  const dealii::Point<kDim> lo(problem.lo[0], problem.lo[1], problem.lo[2]);
  const dealii::Point<kDim> hi(problem.hi[0], problem.hi[1], problem.hi[2]);
  const std::vector<unsigned> reps(problem.n_cells.begin(), problem.n_cells.end());
  dealii::GridGenerator::subdivided_hyper_rectangle(tria, reps, lo, hi, true);
  // Periodic x and y faces: boundary ids (0, 1) and (2, 3) of the colorized box.
  std::vector<dealii::GridTools::PeriodicFacePair<dealii::parallel::distributed::Triangulation<kDim>::cell_iterator>>
      pairs;
  dealii::GridTools::collect_periodic_faces(tria, 0, 1, 0, pairs);
  dealii::GridTools::collect_periodic_faces(tria, 2, 3, 1, pairs);
  tria.add_periodicity(pairs);
  area = (problem.hi[0] - problem.lo[0]) * (problem.hi[1] - problem.lo[1]);
}

void ElasticWaveSolver::Impl::setup_dofs() {
  dof_handler.reinit(tria);
  dof_handler.distribute_dofs(fe);
  owned = dof_handler.locally_owned_dofs();
  dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
  constraints.reinit(relevant);
  dealii::DoFTools::make_periodicity_constraints(dof_handler, 0, 1, 0, constraints);
  dealii::DoFTools::make_periodicity_constraints(dof_handler, 2, 3, 1, constraints);
  constraints.close();
  op = internal::make_elastic_operator(problem.degree, dof_handler, constraints, problem.stiffness, problem.rho);
  for (Vector* v : {&u_prev, &u, &u_next, &r, &w, &s, &mass, &minv, &tmp_a, &tmp_b}) op->initialize_dof_vector(*v);
  ghost_a.reinit(owned, relevant, comm);
  ghost_b.reinit(owned, relevant, comm);
  op->lumped_mass(mass);
  for (unsigned i = 0; i < mass.locally_owned_size(); ++i)
    minv.local_element(i) = mass.local_element(i) > 0.0 ? 1.0 / mass.local_element(i) : 0.0;
  drive_dofs = wall_dofs(kZLo);
  if (problem.far_end == FarEnd::kFixed) fixed_dofs = wall_dofs(kZHi);
  for (const auto* list : {&drive_dofs, &fixed_dofs})
    for (const WallDof& d : *list) minv.local_element(d.local) = 0.0;
}

std::vector<WallDof> ElasticWaveSolver::Impl::wall_dofs(dealii::types::boundary_id id) const {
  std::vector<WallDof> out;
  for (unsigned c = 0; c < kDim; ++c) {
    const dealii::IndexSet on_wall =
        dealii::DoFTools::extract_boundary_dofs(dof_handler, fe.component_mask(dealii::FEValuesExtractors::Scalar(c)), {id});
    for (const auto i : on_wall)
      if (owned.is_element(i) && !constraints.is_constrained(i))
        out.push_back({static_cast<unsigned>(u.get_partitioner()->global_to_local(i)), c});
  }
  return out;
}

void ElasticWaveSolver::Impl::setup_planes() {
  const dealii::QGauss<1> gauss(problem.degree + 1);  // exact for the degree-p lateral polynomials
  const double tol = 1e-10 * (problem.hi[2] - problem.lo[2]);
  planes.resize(problem.probe_z.size());
  for (std::size_t k = 0; k < problem.probe_z.size(); ++k) {
    const double z0 = problem.probe_z[k];
    for (const auto& cell : dof_handler.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      const dealii::Point<kDim> a = cell->vertex(0), b = cell->vertex(7);
      if (z0 < a[2] - tol || z0 > b[2] + tol) continue;
      const double zeta = std::min(1.0, std::max(0.0, (z0 - a[2]) / (b[2] - a[2])));
      std::vector<dealii::Point<kDim>> points;
      PlanePiece piece;
      for (unsigned j = 0; j < gauss.size(); ++j)
        for (unsigned i = 0; i < gauss.size(); ++i) {
          points.emplace_back(gauss.point(i)[0], gauss.point(j)[0], zeta);
          piece.weights.push_back(gauss.weight(i) * gauss.weight(j) * (b[0] - a[0]) * (b[1] - a[1]));
        }
      piece.cell = cell;
      piece.values = std::make_unique<dealii::FEValues<kDim>>(mapping, fe, dealii::Quadrature<kDim>(points),
                                                              dealii::update_values | dealii::update_gradients);
      planes[k].push_back(std::move(piece));
    }
  }
}

void ElasticWaveSolver::Impl::estimate_lambda_max() {
  // Power iteration on A = M^-1 K restricted to the free rows; the Rayleigh quotient x.Kx / x.Mx is a
  // lower bound of lambda_max converging like (lambda_2/lambda_1)^(2k) (Golub & Van Loan §8.2.1).
  constexpr int kIterations = 100;
  Vector& x = tmp_a;
  Vector& y = tmp_b;
  for (unsigned i = 0; i < x.locally_owned_size(); ++i)
    x.local_element(i) = minv.local_element(i) * mass.local_element(i) * hash_unit(owned.nth_index_in_set(i));
  for (int it = 0; it < kIterations; ++it) {
    op->apply_stiffness(y, x);
    y.scale(minv);
    const double xmx = interior_dot(x, x, mass), xmy = interior_dot(x, y, mass);
    lambda = xmy / xmx;
    x.equ(1.0 / std::sqrt(interior_dot(y, y, mass)), y);
  }
}

void ElasticWaveSolver::Impl::choose_dt() {
  // Stability of u+ + u- = (2 - z + z^2/12 [fourth order]) u for z = dt^2 lambda: |.| <= 2 gives
  // z <= 4 (leapfrog) and z <= 12 (fourth order) (Cohen 2002, §3.3). 5 % margin on the lower bound lambda.
  const double z_max = problem.scheme == TimeScheme::kLeapfrog ? 4.0 : 12.0;
  dt_crit = std::sqrt(z_max / (1.05 * lambda));
  if (problem.dt > 0.0) {
    if (problem.dt > dt_crit) {
      std::ostringstream msg;
      msg << "dt = " << problem.dt << " s exceeds the stability limit " << dt_crit
          << " s (lambda_max(M^-1 K) ~ " << lambda << " 1/s^2)";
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
  const double g = problem.drive(time);
  for (const WallDof& d : drive_dofs) v.local_element(d.local) = g * problem.drive_direction[d.component];
  for (const WallDof& d : fixed_dofs) v.local_element(d.local) = 0.0;
}

void ElasticWaveSolver::Impl::ghosted_copy(Vector& ghosted, const Vector& v) const {
  ghosted.zero_out_ghost_values();
  ghosted.copy_locally_owned_data_from(v);
  constraints.distribute(ghosted);
  ghosted.update_ghost_values();
}

ElasticWaveSolver::ElasticWaveSolver(const ColumnProblem& problem) {
  validate(problem);
  ensure_mpi();
  impl_ = std::make_unique<Impl>(problem);
}
ElasticWaveSolver::~ElasticWaveSolver() = default;

double ElasticWaveSolver::dt() const { return impl_->dt; }
double ElasticWaveSolver::dt_critical() const { return impl_->dt_crit; }
double ElasticWaveSolver::lambda_max() const { return impl_->lambda; }
double ElasticWaveSolver::time() const { return impl_->t; }
std::uint64_t ElasticWaveSolver::n_dofs() const { return impl_->dof_handler.n_dofs(); }
double ElasticWaveSolver::wall_work() const { return impl_->work; }

double ElasticWaveSolver::total_mass() const {
  double sum = 0.0;
  for (unsigned i = 0; i < impl_->mass.locally_owned_size(); ++i) sum += impl_->mass.local_element(i);
  return dealii::Utilities::MPI::sum(sum, impl_->comm) / kDim;
}

std::vector<std::string> ElasticWaveSolver::wall_names() const {
  if (impl_->problem.far_end == FarEnd::kFixed) return {"z_lo", "z_hi"};
  return {"z_lo"};
}


void ElasticWaveSolver::step(ProbeSample* sample) {
  Impl& m = *impl_;
  const double dt2 = m.dt * m.dt;
  const unsigned n = m.u.locally_owned_size();
  m.op->apply_stiffness(m.r, m.u);
  m.set_wall_values(m.u_next, m.t + m.dt);
  if (m.problem.scheme == TimeScheme::kFourthOrder) {
    // Modified equation (Shubin & Bell 1987; Cohen 2002 §4.1): u+ - 2u + u- = dt^2 u_tt + dt^4/12 u_tttt
    // with u_tt = w (w = -M^-1 K u on free rows, the wall's acceleration on Dirichlet rows) and
    // u_tttt = -M^-1 K w on free rows.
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
  // Nodal reaction of the prescribed rows, f_B = M_B (u+ - 2u + u-)_B / dt^2 + (K u)_B: the force the wall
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

void ElasticWaveSolver::Impl::fill_sample(ProbeSample& smp, const std::array<double, 2>& wall_force) const {
  smp.time = t;
  // Compression positive (docs/hdf5_schema.md): the z_lo wall pushes along +z, the z_hi wall along -z.
  smp.wall_sigma_n = {wall_force[0] / area};
  smp.wall_position = {problem.lo[2] + problem.drive(t) * problem.drive_direction[2]};
  if (problem.far_end == FarEnd::kFixed) {
    smp.wall_sigma_n.push_back(-wall_force[1] / area);
    smp.wall_position.push_back(problem.hi[2]);
  }
  ghosted_copy(ghost_a, u);
  tmp_a.equ(0.5 / dt, u_next);  // centred velocity (u^{n+1} - u^{n-1}) / (2 dt)
  tmp_a.add(-0.5 / dt, u_prev);
  ghosted_copy(ghost_b, tmp_a);
  constexpr unsigned kStride = 13;  // area, strain (6), displacement (3), velocity (3)
  const std::size_t n_planes = planes.size();
  std::vector<double> local(n_planes * kStride, 0.0), global(n_planes * kStride, 0.0);
  const dealii::FEValuesExtractors::Vector disp(0);
  for (std::size_t k = 0; k < n_planes; ++k) {
    double* acc = &local[k * kStride];
    for (const PlanePiece& piece : planes[k]) {
      dealii::FEValues<kDim>& fv = *piece.values;
      fv.reinit(piece.cell);
      const unsigned nq = fv.n_quadrature_points;
      std::vector<dealii::Tensor<1, kDim>> uq(nq), vq(nq);
      std::vector<dealii::SymmetricTensor<2, kDim>> eq(nq);
      fv[disp].get_function_values(ghost_a, uq);
      fv[disp].get_function_symmetric_gradients(ghost_a, eq);
      fv[disp].get_function_values(ghost_b, vq);
      for (unsigned q = 0; q < nq; ++q) {
        const double wq = piece.weights[q];
        acc[0] += wq;
        const double e[6] = {eq[q][0][0], eq[q][1][1], eq[q][2][2], 2 * eq[q][1][2], 2 * eq[q][0][2], 2 * eq[q][0][1]};
        for (int j = 0; j < 6; ++j) acc[1 + j] += wq * e[j];
        for (unsigned c = 0; c < kDim; ++c) {
          acc[7 + c] += wq * uq[q][c];
          acc[10 + c] += wq * vq[q][c];
        }
      }
    }
  }
  dealii::Utilities::MPI::sum(local, comm, global);
  smp.stress.assign(n_planes, {});
  smp.displacement.assign(n_planes, {});
  smp.velocity.assign(n_planes, {});
  for (std::size_t k = 0; k < n_planes; ++k) {
    const double* acc = &global[k * kStride];
    for (int i = 0; i < 6; ++i) {
      double sigma = 0.0;  // sigma_I = C_IJ e_J of the plane-averaged strain (C is homogeneous)
      for (int j = 0; j < 6; ++j) sigma += problem.stiffness.c[i][j] * acc[1 + j] / acc[0];
      smp.stress[k][i] = -sigma;
    }
    for (unsigned c = 0; c < kDim; ++c) {
      smp.displacement[k][c] = acc[7 + c] / acc[0];
      smp.velocity[k][c] = acc[10 + c] / acc[0];
    }
  }
}

double ElasticWaveSolver::energy() const {
  const Impl& m = *impl_;
  m.tmp_a.equ(1.0 / m.dt, m.u);
  m.tmp_a.add(-1.0 / m.dt, m.u_prev);
  double kinetic = 0.0;
  for (unsigned i = 0; i < m.tmp_a.locally_owned_size(); ++i)
    kinetic += 0.5 * m.mass.local_element(i) * m.tmp_a.local_element(i) * m.tmp_a.local_element(i);
  kinetic = dealii::Utilities::MPI::sum(kinetic, m.comm);
  m.op->apply_stiffness(m.tmp_b, m.u_prev);
  double potential = 0.5 * (m.u * m.tmp_b);
  if (m.problem.scheme == TimeScheme::kFourthOrder) {
    // K_eff = K - dt^2/12 K M^-1 K on the free rows: the leapfrog energy of the modified operator.
    m.op->apply_stiffness(m.tmp_a, m.u);
    potential -= m.dt * m.dt / 24.0 * m.interior_dot(m.tmp_a, m.tmp_b, m.minv);
  }
  return kinetic + potential;
}

double ElasticWaveSolver::l2_difference(const ElasticWaveSolver& other) const {
  const Impl& m = *impl_;
  const Impl& o = *other.impl_;
  if (m.problem.degree != o.problem.degree || m.problem.n_cells != o.problem.n_cells || n_dofs() != other.n_dofs())
    throw InputError("", "", "l2_difference needs two solvers on the same mesh and degree");
  m.tmp_a.equ(1.0, m.u);
  m.tmp_a.add(-1.0, o.u);
  m.ghosted_copy(m.ghost_a, m.tmp_a);
  return m.l2_norm_of_ghosted([](const std::array<double, 3>&) { return std::array<double, 3>{}; })[0];
}

std::array<double, 2> ElasticWaveSolver::l2_error(const VectorField& exact) const {
  const Impl& m = *impl_;
  m.ghosted_copy(m.ghost_a, m.u);
  return m.l2_norm_of_ghosted(exact);
}

std::array<double, 2> ElasticWaveSolver::Impl::l2_norm_of_ghosted(const VectorField& exact) const {
  const Impl& m = *this;
  const dealii::QGauss<kDim> quadrature(m.problem.degree + 2);
  dealii::FEValues<kDim> fv(m.mapping, m.fe, quadrature,
                            dealii::update_values | dealii::update_quadrature_points | dealii::update_JxW_values);
  std::vector<dealii::Tensor<1, kDim>> uq(quadrature.size());
  const dealii::FEValuesExtractors::Vector disp(0);
  double sums[2] = {0.0, 0.0};  // |u_h - u|^2, |u|^2 integrated
  for (const auto& cell : m.dof_handler.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fv.reinit(cell);
    fv[disp].get_function_values(m.ghost_a, uq);
    for (unsigned q = 0; q < quadrature.size(); ++q) {
      const dealii::Point<kDim>& x = fv.quadrature_point(q);
      const std::array<double, 3> ex = exact({{x[0], x[1], x[2]}});
      for (unsigned c = 0; c < kDim; ++c) {
        sums[0] += (uq[q][c] - ex[c]) * (uq[q][c] - ex[c]) * fv.JxW(q);
        sums[1] += ex[c] * ex[c] * fv.JxW(q);
      }
    }
  }
  return {{std::sqrt(dealii::Utilities::MPI::sum(sums[0], m.comm)),
           std::sqrt(dealii::Utilities::MPI::sum(sums[1], m.comm))}};
}

}  // namespace gw::continuum
