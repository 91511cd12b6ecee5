#include "common/continuum_schema.h"

#include <cmath>

#include "common/dataset_reads.h"
#include "common/errors.h"
#include "common/h5_file.h"

namespace gw::continuum_h5 {
namespace {

std::string attr_key(const char* name) { return std::string(kGroup) + "." + name; }

/// Attribute kGroup.name, finite and > 0 (`unit` for the message).
double positive_attr(const h5::File& f, const char* name, const char* unit) {
  if (!f.has_attr(kGroup, name)) throw InputError(f.path(), attr_key(name), "attribute missing");
  const double v = f.get_attr_double(kGroup, name);
  if (!(std::isfinite(v) && v > 0))
    throw InputError(f.path(), attr_key(name), std::string("must be finite and > 0 ") + unit);
  return v;
}

}  // namespace

void write_model(h5::File& f, const Model& m) {
  fabric_h5::write_box(f, m.box);
  f.set_attr(kGroup, kDegree, static_cast<double>(m.degree));
  f.set_attr(kGroup, kScheme, m.scheme);
  f.set_attr(kGroup, kNCells, std::vector<double>(m.n_cells.begin(), m.n_cells.end()));
  f.set_attr(kGroup, kDt, m.dt);
  f.set_attr(kGroup, kRho, m.rho);
  f.set_attr(kGroup, kMaterial, m.material);
  f.set_attr(kGroup, kViscosity, m.viscosity);
  f.set_attr(kGroup, kColumn, m.column);
  f.write(kC, m.c, {6, 6}, "Pa");
  if (!m.eta.empty()) f.write(kEta, m.eta, {6, 6}, "Pa s");
}

std::optional<Model> read_model(const h5::File& f) {
  if (!f.exists(kC)) return std::nullopt;
  Model m;
  m.box = fabric_h5::read_box(f);
  m.c = h5::read_finite(f, kC, {6, 6});
  if (f.exists(kEta)) m.eta = h5::read_finite(f, kEta, {6, 6});
  m.rho = positive_attr(f, kRho, "kg/m^3");
  m.dt = positive_attr(f, kDt, "s");
  const double degree = positive_attr(f, kDegree, "");
  if (degree != std::floor(degree) || degree > kMaxDegree)
    throw InputError(f.path(), attr_key(kDegree), "must be an integer in 1.." + std::to_string(kMaxDegree));
  m.degree = static_cast<int>(degree);
  const std::vector<double> n = f.has_attr(kGroup, kNCells) ? f.get_attr_doubles(kGroup, kNCells) : std::vector<double>{};
  bool cells_ok = n.size() == 3;
  for (std::size_t a = 0; a < n.size() && cells_ok; ++a) {
    cells_ok = n[a] >= 1 && n[a] <= 1e9 && n[a] == std::floor(n[a]);
    m.n_cells[a] = n[a];
  }
  if (!cells_ok) throw InputError(f.path(), attr_key(kNCells), "expected 3 integers in 1..1e9 (cells per axis)");
  m.scheme = f.get_attr_string_or(kGroup, kScheme, "");
  m.material = f.get_attr_string_or(kGroup, kMaterial, "");
  m.viscosity = f.get_attr_string_or(kGroup, kViscosity, "");
  m.column = f.get_attr_string_or(kGroup, kColumn, "");
  return m;
}

}  // namespace gw::continuum_h5
