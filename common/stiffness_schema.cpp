/// \file stiffness_schema.cpp
/// See stiffness_schema.h.
#include "common/stiffness_schema.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/dataset_reads.h"
#include "common/errors.h"
#include "common/h5_file.h"

namespace gw::stiffness_h5 {
namespace {

/// A numeric attribute `group.name` that must be finite and positive.
double read_positive_attr(const h5::File& f, const char* group, const char* name, const char* units) {
  if (!f.exists(group)) throw InputError(f.path(), std::string("/") + group, "group missing: not a stiffness.h5?");
  const double v = f.get_attr_double(group, name);
  if (std::isfinite(v) && v > 0.0) return v;
  char msg[160];
  std::snprintf(msg, sizeof msg, "%.4g %s (allowed: 0 < %s < inf)", v, units, name);
  throw InputError(f.path(), std::string(group) + "." + name, msg);
}

}  // namespace

std::string tensor_group(const std::string& tensor) { return std::string(kStiffness) + "/" + tensor; }
std::string viscosity_group(const std::string& tensor) { return std::string(kViscosity) + "/" + tensor; }
std::string voigt_name(const std::string& tensor) { return tensor_group(tensor) + "/" + kC + kVoigtSuffix; }
std::string viscosity_voigt_name(const std::string& tensor) {
  return viscosity_group(tensor) + "/" + kEta + kVoigtSuffix;
}
std::string speeds_group(const std::string& tensor, bool scene_direction) {
  return std::string("christoffel/") + (scene_direction ? "scene_" : "") + tensor;
}

std::vector<double> read_finite(const h5::File& f, const std::string& name, const std::vector<std::size_t>& shape) {
  return h5::read_finite(f, name, shape);
}

std::array<double, 36> read_voigt(const h5::File& f, const std::string& name) {
  const std::vector<double> v = h5::read_finite(f, name, {6, 6});
  std::array<double, 36> out{};
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

double read_rho_bulk(const h5::File& f) { return read_positive_attr(f, kStiffness, kRhoBulk, "kg/m^3"); }
double read_volume(const h5::File& f) { return read_positive_attr(f, kStiffness, kVolume, "m^3"); }

std::optional<Box> read_column(const h5::File& f) {
  const char* group = f.exists(kColumn) ? kColumn : f.exists(kBox) ? kBox : nullptr;
  if (!group) return std::nullopt;
  Box b{h5::read_point(f, group, kLo), h5::read_point(f, group, kHi), group};
  for (int a = 0; a < 3; ++a)
    if (!(b.hi[a] > b.lo[a]))
      throw InputError(f.path(), std::string(group) + "." + kHi, "must exceed " + std::string(kLo) + " on every axis (axis " +
                                                                     std::to_string(a) + ")");
  return b;
}

std::array<double, 3> read_scene_direction(const h5::File& f) {
  if (!f.exists(kSceneDirection)) return {{0.0, 0.0, 1.0}};
  const std::vector<double> d = h5::read_finite(f, kSceneDirection, {3});
  const double n = std::hypot(d[0], d[1], d[2]);
  if (std::abs(n - 1.0) > 1e-6)
    throw InputError(f.path(), kSceneDirection, "expected a unit vector, found one of length " + std::to_string(n));
  return {{d[0], d[1], d[2]}};
}

std::optional<std::array<double, 9>> read_initial_stress(const h5::File& f) {
  if (!f.has_attr(kStiffness, kPrestress)) return std::nullopt;
  const double flag = f.get_attr_double(kStiffness, kPrestress);
  if (flag == 0.0) return std::nullopt;
  if (flag != 1.0)
    throw InputError(f.path(), std::string(kStiffness) + "." + kPrestress, "expected 0 or 1, found " + std::to_string(flag));
  const std::vector<double> v = h5::read_finite(f, kInitialStress, {3, 3});
  double largest = 0;
  for (double x : v) largest = std::max(largest, std::abs(x));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j)
      if (std::abs(v[static_cast<std::size_t>(3 * i + j)] - v[static_cast<std::size_t>(3 * j + i)]) > 1e-12 * largest)
        throw InputError(f.path(), kInitialStress, "not symmetric: entry (" + std::to_string(i) + ", " + std::to_string(j) +
                                                       ") differs from (" + std::to_string(j) + ", " + std::to_string(i) + ")");
  std::array<double, 9> out{};
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

}  // namespace gw::stiffness_h5
