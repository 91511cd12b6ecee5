/// \file column_space.cpp
/// The two column spaces of column_space.h as one template over the dimension (dim = 3: the box with
/// periodic x, y faces; dim = 1: the plane-wave column along z): mesh and periodic faces, DoFs and
/// constraints, wall rows, the right-hand side of the lumped projection, plane probes and L2 integrals.
#include "continuum/column_space.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/errors.h"

namespace gw::continuum::internal {
namespace {

/// Gauss points and weights of one cell in reference coordinates (z the last one), with the z interval
/// [0, 1] split at the reference positions `cuts` (sorted, inside (0, 1)): exact for a polynomial times
/// a field that is smooth between the cuts.
template <int dim>
dealii::Quadrature<dim> split_quadrature(unsigned n, const std::vector<double>& cuts) {
  const dealii::QGauss<1> g(n);
  std::vector<double> edges{0.0};
  edges.insert(edges.end(), cuts.begin(), cuts.end());
  edges.push_back(1.0);
  const unsigned n_lateral = dim == 3 ? n : 1;  // points per lateral axis
  std::vector<dealii::Point<dim>> points;
  std::vector<double> weights;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    const double a = edges[k], len = edges[k + 1] - edges[k];
    for (unsigned l = 0; l < n; ++l)
      for (unsigned j = 0; j < n_lateral; ++j)
        for (unsigned i = 0; i < n_lateral; ++i) {
          dealii::Point<dim> x;
          x[dim - 1] = a + len * g.point(l)[0];
          double w = g.weight(l) * len;
          if constexpr (dim == 3) {
            x[0] = g.point(i)[0];
            x[1] = g.point(j)[0];
            w = g.weight(i) * g.weight(j) * w;
          }
          points.push_back(x);
          weights.push_back(w);
        }
  }
  return dealii::Quadrature<dim>(points, weights);
}

/// One cell's share of a probe plane: FEValues on its points (xi, eta, zeta_plane) and area weights.
template <int dim>
struct PlanePiece {
  typename dealii::DoFHandler<dim>::active_cell_iterator cell;
  std::unique_ptr<dealii::FEValues<dim>> values;
  std::vector<double> weights;  // Gauss weight times the cell's lateral area [m^2]
};

/// The triangulation of a column: distributed in 3-D; in 1-D a serial one, held whole by every rank
/// (p4est has no 1-D forests).
template <int dim>
std::unique_ptr<dealii::Triangulation<dim>> make_triangulation() {
  if constexpr (dim == 1) {
    return std::make_unique<dealii::Triangulation<1>>();
  } else {
    return std::make_unique<dealii::parallel::distributed::Triangulation<dim>>(MPI_COMM_WORLD);
  }
}

template <int dim>
class ColumnSpaceImpl final : public ColumnSpace {
public:
  explicit ColumnSpaceImpl(const ColumnProblem& p);

  MPI_Comm comm() const override { return comm_; }
  std::uint64_t n_dofs() const override { return dof_handler_.n_dofs(); }
  std::unique_ptr<ElasticOperator> make_operator(const VoigtStiffness& stiffness, double rho) const override;
  void reinit_ghosted(Vector& v) const override { v.reinit(owned_, relevant_, comm_); }
  std::uint64_t global_index(unsigned i) const override { return owned_.nth_index_in_set(i); }
  std::vector<WallDof> wall_dofs(bool hi, const Vector& v) const override;
  void ghosted_copy(Vector& ghosted, const Vector& v) const override;
  void assemble_projection(const VectorField& f, const std::vector<double>& z_breaks, double rho,
                           Vector& rhs) const override;
  std::vector<double> plane_integrals(const Vector& ghost_u, const Vector& ghost_v) const override;
  std::array<double, 2> l2_squares(const Vector& ghost_u, const VectorField& exact) const override;
  std::array<double, 3> integral(const Vector& ghost_u) const override;
  void write_fields(const FieldFrame& frame, const std::string& path_stem) const override {
    write_field_frame(dof_handler_, frame, path_stem, comm_);
  }

private:
  /// Boundary ids of a colorized hyper-rectangle: 2a on the low and 2a + 1 on the high face of axis a.
  static constexpr dealii::types::boundary_id kZLo = 2 * (dim - 1), kZHi = kZLo + 1;
  static constexpr unsigned kLast = dealii::GeometryInfo<dim>::vertices_per_cell - 1;  // the cell's hi corner

  void make_mesh();
  void setup_dofs();
  void setup_planes();
  /// A mesh point as a point of the box: itself in 3-D; in 1-D the point on the cross-section's centre
  /// line at its z (where a laterally uniform field is evaluated).
  std::array<double, 3> box_point(const dealii::Point<dim>& x) const;
  /// Throws when `f` at the mesh point x (in 1-D) differs at the cross-section's corners from its value
  /// `at_centre`: the plane-wave column cannot represent it.
  void check_uniform(const VectorField& f, const dealii::Point<dim>& x, const std::array<double, 3>& at_centre) const;

  std::array<double, 3> lo_, hi_;
  std::array<unsigned, 3> n_cells_;
  unsigned degree_;
  bool periodic_z_;
  std::vector<double> probe_z_;
  MPI_Comm comm_ = dim == 1 ? MPI_COMM_SELF : MPI_COMM_WORLD;
  double lateral_ = 1.0;  // the factor from a dim-D integral to the box's: A_xy [m^2] in 1-D, 1 in 3-D
  std::unique_ptr<dealii::Triangulation<dim>> tria_;
  dealii::FESystem<dim> fe_;
  dealii::MappingQ<dim> mapping_{1};
  dealii::DoFHandler<dim> dof_handler_;
  dealii::AffineConstraints<double> constraints_;
  dealii::IndexSet owned_, relevant_;
  std::vector<std::vector<PlanePiece<dim>>> planes_;
};

template <int dim>
ColumnSpaceImpl<dim>::ColumnSpaceImpl(const ColumnProblem& p)
    : lo_(p.lo),
      hi_(p.hi),
      n_cells_(p.n_cells),
      degree_(p.degree),
      periodic_z_(p.periodic_z),
      probe_z_(p.probe_z),
      tria_(make_triangulation<dim>()),
      fe_(dealii::FE_Q<dim>(dealii::QGaussLobatto<1>(p.degree + 1)), 3) {
  if constexpr (dim == 1) lateral_ = (hi_[0] - lo_[0]) * (hi_[1] - lo_[1]);
  make_mesh();
  setup_dofs();
  setup_planes();
}

template <int dim>
void ColumnSpaceImpl<dim>::make_mesh() {
  dealii::Point<dim> lo, hi;
  std::vector<unsigned> reps;
  for (unsigned a = 3 - dim; a < 3; ++a) {  // the mesh's axes: x, y, z in 3-D; z in 1-D
    lo[a + dim - 3] = lo_[a];
    hi[a + dim - 3] = hi_[a];
    reps.push_back(n_cells_[a]);
  }
  dealii::GridGenerator::subdivided_hyper_rectangle(*tria_, reps, lo, hi, true);
  std::vector<dealii::GridTools::PeriodicFacePair<typename dealii::Triangulation<dim>::cell_iterator>> pairs;
  if constexpr (dim == 3) {  // periodic x and y faces: boundary ids (0, 1) and (2, 3)
    dealii::GridTools::collect_periodic_faces(*tria_, 0, 1, 0, pairs);
    dealii::GridTools::collect_periodic_faces(*tria_, 2, 3, 1, pairs);
  }
  if (periodic_z_) dealii::GridTools::collect_periodic_faces(*tria_, kZLo, kZHi, dim - 1, pairs);
  tria_->add_periodicity(pairs);
}

template <int dim>
void ColumnSpaceImpl<dim>::setup_dofs() {
  dof_handler_.reinit(*tria_);
  dof_handler_.distribute_dofs(fe_);
  owned_ = dof_handler_.locally_owned_dofs();
  dealii::DoFTools::extract_locally_relevant_dofs(dof_handler_, relevant_);
  constraints_.reinit(relevant_);
  if constexpr (dim == 3) {
    dealii::DoFTools::make_periodicity_constraints(dof_handler_, 0, 1, 0, constraints_);
    dealii::DoFTools::make_periodicity_constraints(dof_handler_, 2, 3, 1, constraints_);
  }
  if (periodic_z_) dealii::DoFTools::make_periodicity_constraints(dof_handler_, kZLo, kZHi, dim - 1, constraints_);
  constraints_.close();
}

template <int dim>
std::unique_ptr<ElasticOperator> ColumnSpaceImpl<dim>::make_operator(const VoigtStiffness& stiffness, double rho) const {
  // The dim-D integrals times the lateral factor: K and M of the box (1 in 3-D: unchanged).
  VoigtStiffness scaled = stiffness;
  for (auto& row : scaled.c)
    for (double& x : row) x *= lateral_;
  return make_elastic_operator<dim>(degree_, dof_handler_, constraints_, scaled, rho * lateral_);
}

template <int dim>
std::vector<WallDof> ColumnSpaceImpl<dim>::wall_dofs(bool hi, const Vector& v) const {
  std::vector<WallDof> out;
  for (unsigned c = 0; c < 3; ++c) {
    const dealii::IndexSet on_wall = dealii::DoFTools::extract_boundary_dofs(
        dof_handler_, fe_.component_mask(dealii::FEValuesExtractors::Scalar(c)), {hi ? kZHi : kZLo});
    for (const auto i : on_wall)
      if (owned_.is_element(i) && !constraints_.is_constrained(i))
        out.push_back({static_cast<unsigned>(v.get_partitioner()->global_to_local(i)), c});
  }
  return out;
}

template <int dim>
void ColumnSpaceImpl<dim>::ghosted_copy(Vector& ghosted, const Vector& v) const {
  ghosted.zero_out_ghost_values();
  ghosted.copy_locally_owned_data_from(v);
  constraints_.distribute(ghosted);
  ghosted.update_ghost_values();
}

template <int dim>
std::array<double, 3> ColumnSpaceImpl<dim>::box_point(const dealii::Point<dim>& x) const {
  if constexpr (dim == 3) {
    return {{x[0], x[1], x[2]}};
  } else {
    return {{0.5 * (lo_[0] + hi_[0]), 0.5 * (lo_[1] + hi_[1]), x[0]}};
  }
}

template <int dim>
void ColumnSpaceImpl<dim>::check_uniform(const VectorField& f, const dealii::Point<dim>& x,
                                         const std::array<double, 3>& at_centre) const {
  if constexpr (dim == 1) {
    for (const double px : {lo_[0], hi_[0]})
      for (const double py : {lo_[1], hi_[1]}) {
        const std::array<double, 3> v = f({{px, py, x[0]}});
        for (unsigned c = 0; c < 3; ++c) {
          if (std::abs(v[c] - at_centre[c]) <= 1e-12 * std::max(std::abs(v[c]), std::abs(at_centre[c]))) continue;
          std::ostringstream msg;
          msg << "the initial field varies across the column (component " << c << " at z = " << x[0]
              << " m: " << at_centre[c] << " at the centre, " << v[c] << " at (" << px << ", " << py
              << ")): the laterally uniform column cannot carry it (continuum.lateral = \"resolved\")";
          throw InputError("", "continuum.lateral", msg.str());
        }
      }
  }
}

template <int dim>
void ColumnSpaceImpl<dim>::assemble_projection(const VectorField& f, const std::vector<double>& z_breaks, double rho,
                                               Vector& rhs) const {
  rhs = 0.0;
  const unsigned n_q = degree_ + 2;
  std::vector<dealii::types::global_dof_index> indices(fe_.n_dofs_per_cell());
  dealii::Vector<double> local(fe_.n_dofs_per_cell());
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    const double za = cell->vertex(0)[dim - 1], zb = cell->vertex(kLast)[dim - 1];
    std::vector<double> cuts;
    for (double z : z_breaks)
      if (z > za + 1e-12 * (zb - za) && z < zb - 1e-12 * (zb - za)) cuts.push_back((z - za) / (zb - za));
    std::sort(cuts.begin(), cuts.end());
    dealii::FEValues<dim> fv(mapping_, fe_, split_quadrature<dim>(n_q, cuts),
                             dealii::update_values | dealii::update_quadrature_points | dealii::update_JxW_values);
    fv.reinit(cell);
    local = 0.0;
    for (unsigned q = 0; q < fv.n_quadrature_points; ++q) {
      const std::array<double, 3> v = f(box_point(fv.quadrature_point(q)));
      check_uniform(f, fv.quadrature_point(q), v);
      for (unsigned i = 0; i < fe_.n_dofs_per_cell(); ++i) {
        const unsigned c = fe_.system_to_component_index(i).first;
        local[i] += rho * (fv.shape_value(i, q) * v[c]) * fv.JxW(q) * lateral_;
      }
    }
    cell->get_dof_indices(indices);
    constraints_.distribute_local_to_global(local, indices, rhs);
  }
  rhs.compress(dealii::VectorOperation::add);
}

template <int dim>
void ColumnSpaceImpl<dim>::setup_planes() {
  const dealii::QGauss<1> gauss(degree_ + 1);  // exact for the degree-p lateral polynomials
  const unsigned n_lateral = dim == 3 ? gauss.size() : 1;
  const double tol = 1e-10 * (hi_[2] - lo_[2]);
  planes_.resize(probe_z_.size());
  for (std::size_t k = 0; k < probe_z_.size(); ++k) {
    const double z0 = probe_z_[k];
    for (const auto& cell : dof_handler_.active_cell_iterators()) {
      if (!cell->is_locally_owned()) continue;
      const dealii::Point<dim> a = cell->vertex(0), b = cell->vertex(kLast);
      if (z0 < a[dim - 1] - tol || z0 > b[dim - 1] + tol) continue;
      const double zeta = std::min(1.0, std::max(0.0, (z0 - a[dim - 1]) / (b[dim - 1] - a[dim - 1])));
      std::vector<dealii::Point<dim>> points;
      PlanePiece<dim> piece;
      for (unsigned j = 0; j < n_lateral; ++j)
        for (unsigned i = 0; i < n_lateral; ++i) {
          dealii::Point<dim> x;
          x[dim - 1] = zeta;
          double w = lateral_;
          if constexpr (dim == 3) {
            x[0] = gauss.point(i)[0];
            x[1] = gauss.point(j)[0];
            w = gauss.weight(i) * gauss.weight(j) * (b[0] - a[0]) * (b[1] - a[1]);
          }
          points.push_back(x);
          piece.weights.push_back(w);
        }
      piece.cell = cell;
      piece.values = std::make_unique<dealii::FEValues<dim>>(mapping_, fe_, dealii::Quadrature<dim>(points),
                                                             dealii::update_values | dealii::update_gradients);
      planes_[k].push_back(std::move(piece));
    }
  }
}

template <int dim>
std::vector<double> ColumnSpaceImpl<dim>::plane_integrals(const Vector& ghost_u, const Vector& ghost_v) const {
  std::vector<double> out(planes_.size() * kPlaneStride, 0.0);
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    double* acc = &out[k * kPlaneStride];  // area, strain (6), displacement (3), velocity (3)
    for (const PlanePiece<dim>& piece : planes_[k]) {
      dealii::FEValues<dim>& fv = *piece.values;
      fv.reinit(piece.cell);
      const unsigned nq = fv.n_quadrature_points;
      std::vector<dealii::Vector<double>> uq(nq, dealii::Vector<double>(3)), vq(nq, dealii::Vector<double>(3));
      std::vector<std::vector<dealii::Tensor<1, dim>>> gq(nq, std::vector<dealii::Tensor<1, dim>>(3));
      fv.get_function_values(ghost_u, uq);
      fv.get_function_gradients(ghost_u, gq);
      fv.get_function_values(ghost_v, vq);
      for (unsigned q = 0; q < nq; ++q) {
        double g[3][3] = {};  // g[c][a] = du_c/dx_a; in 1-D only a = z
        for (unsigned c = 0; c < 3; ++c)
          for (unsigned d = 0; d < dim; ++d) g[c][d + 3 - dim] = gq[q][c][d];
        const double wq = piece.weights[q];
        const std::array<double, 6> e = voigt_strain(g);
        acc[0] += wq;
        for (int j = 0; j < 6; ++j) acc[1 + j] += wq * e[j];
        for (unsigned c = 0; c < 3; ++c) {
          acc[7 + c] += wq * uq[q][c];
          acc[10 + c] += wq * vq[q][c];
        }
      }
    }
  }
  return out;
}

template <int dim>
std::array<double, 2> ColumnSpaceImpl<dim>::l2_squares(const Vector& ghost_u, const VectorField& exact) const {
  const dealii::QGauss<dim> quadrature(degree_ + 2);
  dealii::FEValues<dim> fv(mapping_, fe_, quadrature,
                           dealii::update_values | dealii::update_quadrature_points | dealii::update_JxW_values);
  std::vector<dealii::Vector<double>> uq(quadrature.size(), dealii::Vector<double>(3));
  std::array<double, 2> sums{};  // |u_h - u|^2, |u|^2 integrated
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fv.reinit(cell);
    fv.get_function_values(ghost_u, uq);
    for (unsigned q = 0; q < quadrature.size(); ++q) {
      const std::array<double, 3> ex = exact(box_point(fv.quadrature_point(q)));
      const double w = fv.JxW(q) * lateral_;
      for (unsigned c = 0; c < 3; ++c) {
        sums[0] += (uq[q][c] - ex[c]) * (uq[q][c] - ex[c]) * w;
        sums[1] += ex[c] * ex[c] * w;
      }
    }
  }
  return sums;
}

template <int dim>
std::array<double, 3> ColumnSpaceImpl<dim>::integral(const Vector& ghost_u) const {
  const dealii::QGauss<dim> quadrature(degree_ + 1);  // exact for the degree-p field
  dealii::FEValues<dim> fv(mapping_, fe_, quadrature, dealii::update_values | dealii::update_JxW_values);
  std::vector<dealii::Vector<double>> uq(quadrature.size(), dealii::Vector<double>(3));
  std::array<double, 3> sum{};
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fv.reinit(cell);
    fv.get_function_values(ghost_u, uq);
    for (unsigned q = 0; q < quadrature.size(); ++q)
      for (unsigned c = 0; c < 3; ++c) sum[c] += uq[q][c] * fv.JxW(q) * lateral_;
  }
  return sum;
}

}  // namespace

std::unique_ptr<ColumnSpace> make_column_space(const ColumnProblem& problem) {
  if (problem.lateral == Lateral::kUniform) return std::make_unique<ColumnSpaceImpl<1>>(problem);
  return std::make_unique<ColumnSpaceImpl<3>>(problem);
}

}  // namespace gw::continuum::internal
