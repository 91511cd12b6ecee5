#pragma once
/// \file field_output.h
/// Internal to continuum/: the field files of a column (continuum.snapshot_every) written with deal.II's
/// DataOut in field_output.cpp, the only translation unit that includes DataOut's headers. The
/// displacement gradient's Voigt strain is shared with the plane probes (column_space.cpp).
#include <mpi.h>

#include <array>
#include <string>

#include "continuum/elastic_operator.h"
#include "continuum/voigt_stiffness.h"

namespace gw::continuum::internal {

/// The Voigt strain (xx, yy, zz, 2yz, 2xz, 2xy: engineering shears) of the displacement gradient
/// g[c][a] = du_c/dx_a: e = sym(grad u) (voigt_stiffness.h's order).
inline std::array<double, 6> voigt_strain(const double g[3][3]) {
  return {{g[0][0], g[1][1], g[2][2], g[1][2] + g[2][1], g[0][2] + g[2][0], g[0][1] + g[1][0]}};
}

/// One field frame: the ghosted displacement and velocity at `time`, the stiffness of the stress output.
struct FieldFrame {
  const Vector& u;             ///< u^n, ghosted, constraints applied [m]
  const Vector& v;             ///< du/dt at t_n, ghosted [m/s]
  const VoigtStiffness& c;     ///< C [Pa]
  unsigned degree;             ///< p: the patches' subdivisions and, for p > 1 in 3-D, Lagrange cells of degree p
  double time;                 ///< t_n [s]
};

/// Writes `frame` on `dof_handler` (FE_Q(p)^3 of a dim-D column mesh; in 1-D the mesh's axis is z) as
/// `<path_stem>.<rank>.vtu` of this rank's cells and, on rank 0 of `comm`, `<path_stem>.pvtu` naming every
/// rank's piece; each file written atomically (common/temp_output.h). A 1-D column is held whole by every
/// rank: rank 0 of MPI_COMM_WORLD writes it as the only piece. Collective over `comm`.
template <class DofHandler>
void write_field_frame(const DofHandler& dof_handler, const FieldFrame& frame, const std::string& path_stem,
                       MPI_Comm comm);

}  // namespace gw::continuum::internal
