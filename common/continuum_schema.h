#pragma once
/// \file continuum_schema.h
/// The one owner of continuum.h5's model layout `/continuum` and its `/box` (docs/hdf5_schema.md,
/// `continuum.h5`; the probe series is common/probe_schema.h): the names of its attributes and datasets,
/// its writer (apps/continuum_wave.cpp) and its validating read (the report's). A value of the wrong
/// shape or out of its range is a one-line gw::InputError naming the file and the dataset (an attribute
/// as `group.name`). No Eigen or deal.II types, so every room may include it.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/fabric_schema.h"

namespace gw::continuum_h5 {

inline constexpr char kGroup[] = "continuum";                ///< group; the attrs below
inline constexpr char kDegree[] = "degree";                  ///< finite-element degree p, 1..kMaxDegree
inline constexpr char kScheme[] = "scheme";                  ///< "leapfrog" | "fourth_order"
inline constexpr char kNCells[] = "n_cells";                 ///< 3 cells per axis, integers >= 1
inline constexpr char kDt[] = "dt";                          ///< time step [s], > 0
inline constexpr char kRho[] = "rho";                        ///< density [kg/m^3], > 0
inline constexpr char kMaterial[] = "material";              ///< where C came from (text)
inline constexpr char kViscosity[] = "viscosity";            ///< where eta came from (text)
inline constexpr char kColumn[] = "column";                  ///< where the column's extent came from (text)
inline constexpr char kC[] = "continuum/C_voigt";            ///< 6 x 6 stiffness, Voigt, row-major [Pa]
inline constexpr char kEta[] = "continuum/eta_voigt";        ///< 6 x 6 viscosity [Pa s] (absent: undamped)
inline constexpr int kMaxDegree = 4;                         ///< the solver's largest degree (column_setup.cpp)

/// The continuum a continuum.h5 ran: its mesh, material and time step.
struct Model {
  fabric_h5::Box box;
  int degree = 1;
  std::string scheme, material, viscosity, column;
  std::array<double, 3> n_cells{};
  double dt = 0, rho = 0;
  std::vector<double> c;    ///< 36, Voigt row-major [Pa]
  std::vector<double> eta;  ///< 36 [Pa s]; empty: undamped
};

/// Writes /box and /continuum.
void write_model(h5::File& f, const Model& m);

/// Reads and validates /box and /continuum (n_cells integers in 1..1e9, degree 1..kMaxDegree, dt and
/// rho finite and > 0, C and eta 6 x 6 finite); nullopt for a file without /continuum/C_voigt (an older
/// continuum.h5, or a run.h5).
std::optional<Model> read_model(const h5::File& f);

}  // namespace gw::continuum_h5
