/// \file field_output.cpp
/// The column's field files with deal.II's DataOut (field_output.h): displacement, velocity and the
/// stress of every cell, as VTU with Lagrange cells of the element's degree, a PVTU per time, and
/// ElasticWaveSolver::write_fields, which hands the solver's state at t_n to them.
#include "continuum/field_output.h"

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/numerics/data_component_interpretation.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <fstream>
#include <memory>
#include <vector>

#include "common/errors.h"
#include "common/temp_output.h"
#include "continuum/solver_impl.h"

namespace gw::continuum::internal {
namespace {

/// The stress −C : ε(u) of the displacement field, compression positive (the probes' sign,
/// docs/hdf5_schema.md), Voigt order xx, yy, zz, yz, xz, xy: one scalar per component. The elastic part
/// only (a Kelvin–Voigt viscosity's η : dε/dt is not included), as in the plane probes.
template <int dim>
class StressOutput : public dealii::DataPostprocessor<dim> {
public:
  explicit StressOutput(const VoigtStiffness& c) : c_(c) {}

  void evaluate_vector_field(const dealii::DataPostprocessorInputs::Vector<dim>& in,
                             std::vector<dealii::Vector<double>>& out) const override {
    for (std::size_t q = 0; q < out.size(); ++q) {
      double g[3][3] = {};  // g[c][a] = du_c/dx_a; the 1-D mesh's axis is z
      for (unsigned c = 0; c < 3; ++c)
        for (unsigned d = 0; d < dim; ++d) g[c][d + 3 - dim] = in.solution_gradients[q][c][d];
      const std::array<double, 6> e = voigt_strain(g);
      for (unsigned i = 0; i < 6; ++i) {
        double sigma = 0.0;  // sigma_I = C_IJ e_J (voigt_stiffness.h)
        for (unsigned j = 0; j < 6; ++j) sigma += c_.c[i][j] * e[j];
        out[q](i) = -sigma;
      }
    }
  }
  std::vector<std::string> get_names() const override {
    return {"stress_xx", "stress_yy", "stress_zz", "stress_yz", "stress_xz", "stress_xy"};
  }
  dealii::UpdateFlags get_needed_update_flags() const override { return dealii::update_gradients; }

private:
  const VoigtStiffness& c_;
};

/// The names and interpretation of a 3-component field: a vector in 3-D, three scalars on the 1-D mesh
/// (whose points have one coordinate, z).
template <int dim>
void add_field(dealii::DataOut<dim>& out, const Vector& v, const std::string& name) {
  using DCI = dealii::DataComponentInterpretation::DataComponentInterpretation;
  std::vector<std::string> names(3, name);
  std::vector<DCI> kind(3, dealii::DataComponentInterpretation::component_is_part_of_vector);
  if constexpr (dim != 3) {
    names = {name + "_x", name + "_y", name + "_z"};
    kind.assign(3, dealii::DataComponentInterpretation::component_is_scalar);
  }
  out.add_data_vector(v, names, dealii::DataOut<dim>::type_dof_data, kind);
}

/// `write(stream)` into `path` atomically; gw::IoError naming it on failure.
template <class Write>
void write_atomically(const std::string& path, Write&& write) {
  TempOutput tmp(path);
  {
    std::ofstream f(tmp.path());
    write(f);
    f.close();
    if (!f) throw IoError("cannot write field file " + path);
  }
  tmp.commit();
}

std::string base_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

}  // namespace

template <class DofHandler>
void write_field_frame(const DofHandler& dof_handler, const FieldFrame& frame, const std::string& path_stem,
                       MPI_Comm comm) {
  constexpr int dim = DofHandler::dimension;
  // The 1-D column is whole on every rank (column_space.h): one piece, from rank 0 of the world.
  const unsigned rank = dim == 1 ? dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD)
                                 : dealii::Utilities::MPI::this_mpi_process(comm);
  const unsigned n_pieces = dim == 1 ? 1 : dealii::Utilities::MPI::n_mpi_processes(comm);
  if (dim == 1 && rank != 0) return;
  dealii::DataOut<dim> out;
  out.attach_dof_handler(dof_handler);
  add_field(out, frame.u, "displacement");
  add_field(out, frame.v, "velocity");
  const StressOutput<dim> stress(frame.c);
  out.add_data_vector(frame.u, stress);
  // Subdivisions of degree p: with Lagrange cells of degree p the patch carries the FE field exactly. On
  // the 1-D mesh deal.II 9.4 writes a Lagrange curve's interior points with one vertex's id each (read
  // back with VTK: cell [84, 80, 80, 80, 80] for p = 4), so there the p subdivisions are written as p
  // linear segments through the same points, exact at the points.
  out.build_patches(frame.degree);
  dealii::DataOutBase::VtkFlags flags;
  flags.time = frame.time;
  flags.write_higher_order_cells = frame.degree > 1 && dim > 1;
  flags.compression_level = dealii::DataOutBase::VtkFlags::best_speed;  // the cost is paid on every frame
  out.set_flags(flags);
  write_atomically(path_stem + "." + std::to_string(rank) + ".vtu", [&](std::ostream& f) { out.write_vtu(f); });
  if (dim == 3) MPI_Barrier(comm);  // every piece is in place before the record that names them
  if (rank != 0) return;
  std::vector<std::string> pieces;
  for (unsigned r = 0; r < n_pieces; ++r) pieces.push_back(base_name(path_stem) + "." + std::to_string(r) + ".vtu");
  write_atomically(path_stem + ".pvtu", [&](std::ostream& f) { out.write_pvtu_record(f, pieces); });
}

template void write_field_frame(const dealii::DoFHandler<1>&, const FieldFrame&, const std::string&, MPI_Comm);
template void write_field_frame(const dealii::DoFHandler<3>&, const FieldFrame&, const std::string&, MPI_Comm);

}  // namespace gw::continuum::internal

namespace gw::continuum {

void ElasticWaveSolver::write_fields(const std::string& path_stem) const {
  const Impl& m = *impl_;
  // After step(): u_prev = u^n, u = u^{n+1}, u_next = u^{n-1} (the rotation at the end of step()).
  m.ghosted_copy(m.ghost_a, m.u_prev);
  m.tmp_a.equ(0.5 / m.dt, m.u);  // centred velocity (u^{n+1} - u^{n-1}) / (2 dt), as the probes'
  m.tmp_a.add(-0.5 / m.dt, m.u_next);
  m.ghosted_copy(m.ghost_b, m.tmp_a);
  const internal::FieldFrame frame{m.ghost_a, m.ghost_b, m.problem.stiffness, m.problem.degree, m.t - m.dt};
  m.space->write_fields(frame, path_stem);
}

}  // namespace gw::continuum
