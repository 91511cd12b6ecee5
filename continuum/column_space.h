#pragma once
/// \file column_space.h
/// Internal to continuum/: the mesh and finite-element space of a column, behind a dimension-independent
/// interface so that the time stepping (elastic_wave_solver.cpp, solver_fields.cpp) sees only vectors.
/// Two spaces (ColumnProblem::lateral):
/// - Lateral::kResolved: the 3-D box, FE_Q(p)^3 on n_cells elements, periodic x and y faces, distributed
///   over MPI_COMM_WORLD (parallel::distributed::Triangulation);
/// - Lateral::kUniform: the plane-wave column, FE_Q(p)^3 on a 1-D mesh along z carrying the three
///   displacement components u(z). Integrals over the box are the 1-D integrals times the column's
///   cross-section A, so masses, forces, energies and norms are those of the 3-D column. Too small to
///   distribute (3 (p n_z + 1) DoFs): every rank holds all of it and reduces over MPI_COMM_SELF.
#include <mpi.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "continuum/elastic_operator.h"
#include "continuum/elastic_wave_solver.h"
#include "continuum/field_output.h"

namespace gw::continuum::internal {

/// A Dirichlet degree of freedom: local index in the owned range and its vector component.
struct WallDof {
  unsigned local;
  unsigned component;
};

/// Per probe plane and rank: its area, and the integrals over it of the Voigt strain (engineering
/// shears), u and du/dt.
constexpr unsigned kPlaneStride = 13;

/// The discretized column (see the file comment).
class ColumnSpace {
public:
  virtual ~ColumnSpace() = default;
  /// The communicator of the vectors and reductions.
  virtual MPI_Comm comm() const = 0;
  virtual std::uint64_t n_dofs() const = 0;
  /// K and M of rho u_tt = div(C : grad u) on this space.
  virtual std::unique_ptr<ElasticOperator> make_operator(const VoigtStiffness& stiffness, double rho) const = 0;
  /// Sizes `v` as owned + locally relevant DoFs (for ghosted_copy).
  virtual void reinit_ghosted(Vector& v) const = 0;
  /// The global index of the i-th owned DoF.
  virtual std::uint64_t global_index(unsigned i) const = 0;
  /// The unconstrained owned DoFs on the z = lo (`hi` false) or z = hi face, each component, in the local
  /// numbering of `v`'s partitioner.
  virtual std::vector<WallDof> wall_dofs(bool hi, const Vector& v) const = 0;
  /// `ghosted` = v with the constraints (periodicity) applied and ghosts updated.
  virtual void ghosted_copy(Vector& ghosted, const Vector& v) const = 0;
  /// rhs_i = int rho phi_i . f dx over the box (compressed); z integration split at `z_breaks`, where f
  /// may jump. Throws gw::InputError when f varies in x or y on a laterally uniform space.
  virtual void assemble_projection(const VectorField& f, const std::vector<double>& z_breaks, double rho,
                                   Vector& rhs) const = 0;
  /// This rank's kPlaneStride integrals per probe plane of ghosted u and v (u: gradients and values).
  virtual std::vector<double> plane_integrals(const Vector& ghost_u, const Vector& ghost_v) const = 0;
  /// This rank's {int |u - exact|^2 dV, int |exact|^2 dV}, Gauss quadrature of order p + 2.
  virtual std::array<double, 2> l2_squares(const Vector& ghost_u, const VectorField& exact) const = 0;
  /// This rank's int u dV per component (exact for the degree-p field).
  virtual std::array<double, 3> integral(const Vector& ghost_u) const = 0;
  /// Writes `frame` as VTU files on this space's mesh (field_output.h, write_field_frame).
  virtual void write_fields(const FieldFrame& frame, const std::string& path_stem) const = 0;
};

/// The space of `problem` (mesh, DoFs, periodicity constraints, probe planes).
std::unique_ptr<ColumnSpace> make_column_space(const ColumnProblem& problem);

}  // namespace gw::continuum::internal
