/// \file probe_schema.cpp
/// See probe_schema.h.
#include "common/probe_schema.h"

#include <cmath>
#include <cstdio>

#include "common/dataset_reads.h"
#include "common/errors.h"
#include "common/h5_file.h"

namespace gw::probe_h5 {
namespace {

constexpr std::size_t kAny = h5::kAnyExtent;

/// The axis attribute of `group` as 0..2.
int read_axis(const h5::File& f, const std::string& group) {
  const std::string key = group + "." + kAxis;
  if (!f.has_attr(group, kAxis)) throw InputError(f.path(), key, "missing attribute (allowed: x, y or z)");
  const std::string axis = f.get_attr_string(group, kAxis);
  if (axis != "x" && axis != "y" && axis != "z") throw InputError(f.path(), key, "'" + axis + "' (allowed: x, y or z)");
  return axis[0] - 'x';
}

/// A numeric attribute `object.name` that must be finite and >= 0.
double read_non_negative_attr(const h5::File& f, const std::string& object, const char* name, const char* units) {
  const double v = f.get_attr_double(object, name);
  if (std::isfinite(v) && v >= 0.0) return v;
  char msg[160];
  std::snprintf(msg, sizeof msg, "%.4g %s (allowed: 0 <= %s < inf)", v, units, name);
  throw InputError(f.path(), object + "." + name, msg);
}

std::vector<double> read_time(const h5::File& f, const std::string& group) {
  const std::string name = path(group, kTime);
  std::vector<double> t = h5::read_finite(f, name, {kAny});
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw InputError(f.path(), name, "entry " + std::to_string(i) + " is not after entry " + std::to_string(i - 1) +
                                           " (allowed: increasing times)");
  return t;
}

Walls read_walls(const h5::File& f, const std::string& group, std::size_t n_t) {
  Walls w;
  const std::string sigma = path(group, kSigmaN);
  std::vector<std::size_t> dims;
  w.sigma_n = h5::read_finite(f, sigma, {n_t, kAny}, &dims);
  w.names = h5::read_names(f, sigma, kNames, dims[1], "wall");
  w.position = h5::read_finite(f, path(group, kWallPosition), {n_t, dims[1]});
  if (f.has_attr(sigma, kP0)) w.p0 = read_non_negative_attr(f, sigma, kP0, "Pa");
  return w;
}

void read_geometry(const h5::File& f, const std::string& group, Layers* l) {
  l->z = h5::read_finite(f, path(group, kZ), {kAny});
  const std::string name = path(group, kThickness);
  l->thickness = h5::read_finite(f, name, {l->z.size()});
  for (std::size_t k = 0; k < l->thickness.size(); ++k)
    if (!(l->thickness[k] >= 0.0)) {
      char msg[160];
      std::snprintf(msg, sizeof msg, "entry %zu is %.6g m (allowed: > 0 for a slab, 0 for a plane)", k, l->thickness[k]);
      throw InputError(f.path(), name, msg);
    }
}

}  // namespace

std::string group_path(const std::string& parent) { return parent.empty() ? kProbes : parent + "/" + kProbes; }
std::string path(const std::string& group, const char* name) { return group + "/" + name; }

void write_time(h5::File& f, const std::string& group, const std::vector<double>& time, int axis, double source) {
  f.write(path(group, kTime), time, "s");
  f.set_attr(group, kAxis, std::string("xyz").substr(static_cast<std::size_t>(axis), 1));
  if (std::isfinite(source)) f.set_attr(group, kSource, source);
}

void write_walls(h5::File& f, const std::string& group, std::size_t n_t, const std::vector<std::string>& names,
                 const std::vector<double>& sigma_n, const std::vector<double>& position, double p0, bool scaled) {
  const std::size_t n_w = names.size();
  const std::string sigma = path(group, kSigmaN);
  f.write(sigma, sigma_n, {n_t, n_w}, "Pa");
  f.write(path(group, kWallPosition), position, {n_t, n_w}, "m");
  f.set_attr(sigma, kNames, h5::join_names(names));
  f.set_attr(sigma, kP0, p0);
  if (scaled && p0 > 0) {  // the seed's Fig. 2 and 3 plot σ_n / P0
    std::vector<double> v(sigma_n);
    for (double& x : v) x /= p0;
    f.write(path(group, kSigmaNOverP0), v, {n_t, n_w}, "1");
  }
}

void write_layers(h5::File& f, const std::string& group, std::size_t n_t, const std::vector<double>& z,
                  const std::vector<double>& thickness, const std::vector<double>& stress,
                  const std::vector<double>& displacement, const std::vector<double>& velocity,
                  const std::vector<double>* angular_velocity) {
  const std::size_t n_l = z.size();
  f.write(path(group, kZ), z, {n_l}, "m");
  f.write(path(group, kThickness), thickness, {n_l}, "m");
  f.write(path(group, kStress), stress, {n_t, n_l, 6}, "Pa");
  f.write(path(group, kDisplacement), displacement, {n_t, n_l, 3}, "m");
  f.write(path(group, kVelocity), velocity, {n_t, n_l, 3}, "m/s");
  if (angular_velocity) f.write(path(group, kAngularVelocity), *angular_velocity, {n_t, n_l, 3}, "rad/s");
}

Series read(const h5::File& f, const std::string& parent) {
  const std::string g = group_path(parent);
  Series s;
  s.has_layers = f.exists(path(g, kZ));
  s.has_walls = f.exists(path(g, kSigmaN));
  if (!s.has_layers && !s.has_walls) throw InputError(f.path(), g, "the file has no layer or wall probes");
  s.axis = read_axis(f, g);
  s.time = read_time(f, g);
  const std::size_t n_t = s.time.size();
  if (f.has_attr(g, kSource)) {
    s.source = f.get_attr_double(g, kSource);
    if (!std::isfinite(s.source)) throw InputError(f.path(), g + "." + kSource, "not finite (allowed: a position in m)");
  }
  if (s.has_walls) s.walls = read_walls(f, g, n_t);
  if (!s.has_layers) return s;
  Layers& l = s.layers;
  read_geometry(f, g, &l);
  const std::size_t n_l = l.z.size();
  l.stress = h5::read_finite(f, path(g, kStress), {n_t, n_l, 6});
  l.displacement = h5::read_finite(f, path(g, kDisplacement), {n_t, n_l, 3});
  l.velocity = h5::read_finite(f, path(g, kVelocity), {n_t, n_l, 3});
  if (f.exists(path(g, kAngularVelocity))) l.angular_velocity = h5::read_finite(f, path(g, kAngularVelocity), {n_t, n_l, 3});
  return s;
}

Layers read_layer_geometry(const h5::File& f, const std::string& parent) {
  const std::string g = group_path(parent);
  if (!f.exists(path(g, kZ)) || !f.exists(path(g, kThickness)))
    throw InputError(f.path(), path(g, kLayers), "no layer probes (" + path(g, kZ) + " and thickness)");
  Layers l;
  read_geometry(f, g, &l);
  return l;
}

int read_axis_or(const h5::File& f, int fallback, const std::string& parent) {
  const std::string g = group_path(parent);
  return f.exists(g) && f.has_attr(g, kAxis) ? read_axis(f, g) : fallback;
}

}  // namespace gw::probe_h5
