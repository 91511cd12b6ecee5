#pragma once
/// \file elastic_wave_solver.h
/// Explicit, matrix-free elastodynamics of a box column (design.md §4): rho u_tt = div(C : grad u) on
/// [lo, hi], periodic in x and y, a wall at z = lo driven by u = g(t) e_drive (all components
/// prescribed), the far wall z = hi fixed (u = 0) or traction-free. Vector FE_Q(p) on Gauss–Lobatto
/// points with Gauss–Lobatto quadrature (diagonal mass), p in {1, 2, 4}; central differences or the
/// fourth-order modified-equation scheme; a 3-D mesh, or a 1-D one along z for a laterally uniform
/// column (Lateral). This header holds no deal.II types (pimpl), so apps and tests include it without
/// deal.II's compile cost.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "continuum/voigt_stiffness.h"

namespace gw::continuum {

/// Time integrator.
enum class TimeScheme {
  kLeapfrog,    ///< u+ = 2u - u- - z u, z = dt^2 M^-1 K; stable for dt^2 lambda_max <= 4
  kFourthOrder  ///< u+ = 2u - u- - z u + z^2 u / 12 (modified equation); stable for dt^2 lambda_max <= 12
};

/// Condition at z = hi.
enum class FarEnd { kFixed, kFree };

/// How the column is resolved across x and y.
///
/// A column periodic in x and y whose initial field and wall motion do not depend on x and y carries
/// u(x, t) = u(z, t) exactly, for any homogeneous C (anisotropic too): with grad u = u' e_z^T the
/// equations become rho u_i,tt = (C_i3j3 u_j')' (a function of z only), the periodic lateral faces are
/// satisfied trivially, the walls' conditions (u prescribed, or the traction sigma e_z = 0) depend on z
/// alone, and the solution is unique. The discrete column inherits this: with periodic lateral faces the
/// laterally constant functions of FE_Q(p)^3 span an invariant subspace of M^-1 K (the x, y derivatives
/// of the test functions integrate to zero over a period, and the Gauss–Lobatto lateral weights factor
/// out of K and M alike), on which M^-1 K is the 1-D operator of the same degree and z mesh. So the 1-D
/// column gives the 3-D one's laterally uniform solution for the same dt, to roundoff; its lambda_max
/// (and so its CFL step) leaves out the lateral modes, which a uniform field never excites.
enum class Lateral {
  kResolved,  ///< 3-D: n_cells[0] x n_cells[1] elements across, periodic x and y faces (any initial field)
  kUniform    ///< 1-D along z, n_cells[2] elements, u = u(z) (n_cells[0], n_cells[1] unused); the initial
              ///< field must not depend on x, y (checked: gw::InputError)
};

/// A vector field of position: u(x) [m], du/dt(x) [m/s], an exact solution for error norms.
using VectorField = std::function<std::array<double, 3>(const std::array<double, 3>& x)>;

/// The state at t = 0, projected onto the mesh with the lumped (Gauss–Lobatto) mass:
/// u_i = (1/m_i) int rho phi_i u0 dx, so sum_i m_i u_i = int rho u0 dx (momentum and first moment of a
/// layer perturbation are kept exactly; see column_setup.h for the DEM mapping).
struct InitialField {
  VectorField displacement;      ///< u(x, 0) [m]; empty: zero
  VectorField velocity;          ///< du/dt(x, 0) [m/s]; empty: zero
  std::vector<double> z_breaks;  ///< planes where the fields jump [m]: integrated piecewise (exactly)
};

/// Everything that defines one column run (SI units).
struct ColumnProblem {
  std::array<double, 3> lo{{0.0, 0.0, 0.0}};  ///< box corner [m]
  std::array<double, 3> hi{{1.0, 1.0, 1.0}};  ///< box corner [m]
  std::array<unsigned, 3> n_cells{{1, 1, 16}};  ///< elements per axis
  Lateral lateral = Lateral::kResolved;        ///< 3-D mesh or the plane-wave column (Lateral)
  unsigned degree = 2;                       ///< polynomial degree p (1, 2 or 4)
  VoigtStiffness stiffness;                  ///< C [Pa]
  double rho = 1.0;                          ///< density [kg/m^3]
  TimeScheme scheme = TimeScheme::kLeapfrog;
  FarEnd far_end = FarEnd::kFixed;
  double cfl_safety = 0.5;  ///< dt = cfl_safety * dt_critical when dt == 0
  double dt = 0.0;          ///< prescribed step [s]; 0 selects it from the CFL estimate
  bool allow_unstable_dt = false;  ///< run a prescribed dt above the stability limit (it then blows up)
  std::function<double(double)> drive;       ///< wall displacement g(t) [m]
  std::array<double, 3> drive_direction{{0.0, 0.0, 1.0}};  ///< e_drive (unit vector)
  std::vector<double> probe_z;               ///< probe plane positions [m]
  bool periodic_z = false;  ///< periodic along z too (a periodic DEM column): no walls, no drive
  InitialField initial;     ///< state at t = 0 (default at rest)
  /// Kelvin–Voigt viscosity eta [Pa s] (Voigt 6x6, sigma = C : eps + eta : d eps/dt); empty: undamped.
  /// A plane wave along z of angular frequency omega then decays in space at
  ///   alpha = Im k,  k^2 = rho omega^2 / (C33 - i omega eta33)  =>  alpha ~ eta33 omega^2 / (2 rho c^3)
  /// for omega eta33 << C33 (c = sqrt(C33/rho)): from rho u_tt = C33 u_zz + eta33 u_zzt with
  /// u = exp(i(kz - omega t)), -rho omega^2 = -k^2 (C33 - i omega eta33); expanding the square root,
  /// k = (omega/c)(1 + i omega eta33 / (2 C33) + O(eta^2)). The same for S waves with C55, eta55.
  std::optional<VoigtStiffness> viscosity;
};

/// The probe values at one time, on every rank (compression positive, schema grainwave-1).
struct ProbeSample {
  double time = 0.0;                             ///< [s]
  std::vector<double> wall_sigma_n;              ///< normal stress per wall [Pa]
  std::vector<double> wall_position;             ///< wall position along z [m]
  std::vector<std::array<double, 6>> stress;     ///< plane-averaged -sigma, Voigt order [Pa]
  std::vector<std::array<double, 3>> displacement;  ///< plane-averaged u [m]
  std::vector<std::array<double, 3>> velocity;      ///< plane-averaged du/dt [m/s]
};

/// Initializes MPI (and deal.II's MPI-dependent libraries) for the lifetime of the object; apps create
/// one at the start of main. Solvers created without one initialize MPI on first use (tests).
class MpiSession {
public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  /// This process's rank in MPI_COMM_WORLD.
  static unsigned rank();
  /// The number of processes in MPI_COMM_WORLD.
  static unsigned size();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The column solver. Time levels: after construction u^0 = 0 at t = 0 (at rest); each step() advances
/// t_n -> t_{n+1}. Every public member is collective over MPI_COMM_WORLD.
class ElasticWaveSolver {
public:
  /// Builds mesh, DoFs, constraints, lumped mass and the time step; throws gw::InputError for a bad
  /// problem (unknown degree, non-positive-definite C, probe outside the box, dt above the limit).
  explicit ElasticWaveSolver(const ColumnProblem& problem);
  ~ElasticWaveSolver();
  ElasticWaveSolver(const ElasticWaveSolver&) = delete;
  ElasticWaveSolver& operator=(const ElasticWaveSolver&) = delete;

  double dt() const;            ///< time step [s]
  double dt_critical() const;   ///< stability limit of the scheme from lambda_max (and damping_max) [s]
  double dt_critical_elastic() const;  ///< the undamped part of that limit, from lambda_max alone [s]
  double lambda_max() const;    ///< power-iteration estimate of the largest eigenvalue of M^-1 K [1/s^2]
  double damping_max() const;   ///< the same for M^-1 D (Kelvin–Voigt), 0 when undamped [1/s]
  double time() const;          ///< t_n [s]
  std::uint64_t n_dofs() const; ///< number of degrees of freedom (before constraints)
  double total_mass() const;    ///< sum of the lumped mass over one component [kg] (= rho V)
  /// Wall names, in the column order of ProbeSample::wall_sigma_n ("z_lo", and "z_hi" when fixed;
  /// none for a periodic column).
  std::vector<std::string> wall_names() const;

  /// Advances one step; when `sample` is non-null fills it with the probes at the step's start time t_n
  /// (velocity and wall reaction need u^{n+1}, so they are known only during the step).
  void step(ProbeSample* sample = nullptr);

  /// Writes u^n, the centred velocity and the stress -C : eps (compression positive) at t_n, the start
  /// time of the last step() (as the probe sample), with deal.II's DataOut: `<path_stem>.<rank>.vtu` of
  /// each rank's cells and `<path_stem>.pvtu` naming them, Lagrange cells of degree p for p > 1 on the 3-D
  /// mesh, p linear segments per element on the 1-D one (continuum/field_output.cpp). Call after a step();
  /// gw::IoError when a file cannot be written.
  void write_fields(const std::string& path_stem) const;

  /// Discrete energy E^{n-1/2} of the scheme (exactly conserved without drive): kinetic
  /// (1/2) |(u^n - u^{n-1})/dt|_M^2 plus (1/2) u^n . K_eff u^{n-1} [J].
  double energy() const;
  /// Cumulative discrete work of the walls sum_n (1/2)(u^{n+1} - u^{n-1})_B . f_B^n [J].
  double wall_work() const;
  /// L2 norm over the box of u^n - exact and of exact [m * m^(3/2)], Gauss quadrature of order p + 2.
  std::array<double, 2> l2_error(const VectorField& exact) const;
  /// int rho u^n dV per component [kg m] (= sum_i m_i u_i: the Gauss–Lobatto mass integrates each
  /// degree-p shape function exactly): the first moment of a shift, t times the momentum of a kick.
  std::array<double, 3> mass_moment() const;
  /// L2 norm of u^n - other.u^n over the box for a solver on the same mesh, degree and lateral model (e.g.
  /// the same problem with another dt); throws gw::InputError when the discretizations differ.
  double l2_difference(const ElasticWaveSolver& other) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gw::continuum
