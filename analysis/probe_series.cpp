#include "analysis/probe_series.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "common/h5_file.h"

namespace gw::analysis {
namespace {

/// Reads `name` and checks that its shape is `dims`.
std::vector<double> read_shaped(const h5::File& f, const std::string& name, const std::vector<std::size_t>& dims) {
  if (!f.exists(name)) throw InputError(f.path(), name, "missing dataset (required by docs/hdf5_schema.md)");
  std::vector<std::size_t> got;
  std::vector<double> v = f.read_double(name, &got);
  if (got != dims) throw InputError(f.path(), name, "unexpected shape");
  return v;
}

/// True when the values are uniformly spaced to `rel` of the spacing; returns the spacing in `step`.
bool uniform(const std::vector<double>& x, double rel, double* step) {
  if (x.size() < 2) return false;
  *step = (x.back() - x.front()) / static_cast<double>(x.size() - 1);
  for (std::size_t i = 1; i < x.size(); ++i)
    if (std::abs(x[i] - x[i - 1] - *step) > rel * std::abs(*step)) return false;
  return *step > 0;
}

/// Splits the comma-separated `names` attribute.
std::vector<std::string> split_names(const std::string& joined) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= joined.size(); ++k)
    if (k == joined.size() || joined[k] == ',') {
      out.push_back(joined.substr(start, k - start));
      start = k + 1;
    }
  return out;
}

/// Reads `<p>/walls` into `w` (n_t samples).
void read_walls(const h5::File& f, const std::string& p, std::size_t nt, WallSeries* w) {
  std::vector<std::size_t> dims;
  w->sigma_n = f.read_double(p + "/walls/sigma_n", &dims);
  if (dims.size() != 2 || dims[0] != nt) throw InputError(f.path(), p + "/walls/sigma_n", "unexpected shape");
  w->names = split_names(f.get_attr_string(p + "/walls/sigma_n", "names"));
  if (w->names.size() != dims[1]) throw InputError(f.path(), p + "/walls/sigma_n.names", "one name per wall expected");
  w->position = read_shaped(f, p + "/walls/position", {nt, dims[1]});
  if (f.has_attr(p + "/walls/sigma_n", "P0")) w->p0 = f.get_attr_double(p + "/walls/sigma_n", "P0");
}

}  // namespace

std::vector<double> WallSeries::stress_of(std::size_t w) const {
  std::vector<double> out;
  for (std::size_t i = w; i < sigma_n.size(); i += n_w()) out.push_back(sigma_n[i]);
  return out;
}

std::size_t WallSeries::driven() const {
  std::size_t best = 0;
  double best_range = 0;
  for (std::size_t w = 0; w < n_w(); ++w) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = w; i < position.size(); i += n_w()) {
      lo = std::min(lo, position[i]);
      hi = std::max(hi, position[i]);
    }
    if (hi - lo > best_range) {
      best_range = hi - lo;
      best = w;
    }
  }
  return best;
}

std::vector<double> ProbeSeries::layer_series(const std::vector<double>& field, std::size_t width, std::size_t l,
                                              std::size_t component) const {
  std::vector<double> out(n_t());
  for (std::size_t i = 0; i < n_t(); ++i) out[i] = field[(i * n_l() + l) * width + component];
  return out;
}

std::size_t ProbeSeries::nearest_layer(double position) const {
  std::size_t best = 0;
  for (std::size_t l = 1; l < n_l(); ++l)
    if (std::abs(z[l] - position) < std::abs(z[best] - position)) best = l;
  return best;
}

ProbeSeries read_probe_series(const std::string& path, const std::string& group) {
  const h5::File f(path, h5::File::Mode::kRead);
  return read_probe_series(f, group);
}

ProbeSeries read_probe_series(const h5::File& f, const std::string& group) {
  const std::string& path = f.path();
  const std::string p = group.empty() ? "probes" : group + "/probes";
  const bool has_layers = f.exists(p + "/layers/z"), has_walls = f.exists(p + "/walls/sigma_n");
  if (!has_layers && !has_walls) throw InputError(path, p, "the file has no layer or wall probes");
  ProbeSeries s;
  if (!f.has_attr(p, "axis")) throw InputError(path, p + ".axis", "missing attribute (x, y or z)");
  const std::string axis = f.get_attr_string(p, "axis");
  if (axis != "x" && axis != "y" && axis != "z") throw InputError(path, p + ".axis", "axis must be x, y or z");
  s.axis = axis[0] - 'x';
  std::vector<std::size_t> dims;
  if (!f.exists(p + "/time")) throw InputError(path, p + "/time", "missing dataset (required by docs/hdf5_schema.md)");
  s.time = f.read_double(p + "/time", &dims);
  if (dims.size() != 1) throw InputError(path, p + "/time", "unexpected shape (want 1-D)");
  if (f.has_attr(p, "source")) s.source = f.get_attr_double(p, "source");
  if (has_walls) read_walls(f, p, s.n_t(), &s.walls);
  if (!has_layers) return s;
  s.z = f.read_double(p + "/layers/z", &dims);
  const std::size_t nt = s.n_t(), nl = s.n_l();
  s.thickness = read_shaped(f, p + "/layers/thickness", {nl});
  s.stress = read_shaped(f, p + "/layers/stress", {nt, nl, 6});
  s.displacement = read_shaped(f, p + "/layers/displacement", {nt, nl, 3});
  s.velocity = read_shaped(f, p + "/layers/velocity", {nt, nl, 3});
  if (f.exists(p + "/layers/angular_velocity"))
    s.angular_velocity = read_shaped(f, p + "/layers/angular_velocity", {nt, nl, 3});
  return s;
}

LayerSignals layer_signals(const ProbeSeries& pr, ProbeField field, int component) {
  const std::vector<double>* src = nullptr;
  int width = 3;
  switch (field) {
    case ProbeField::kStress: src = &pr.stress; width = 6; break;
    case ProbeField::kDisplacement: src = &pr.displacement; break;
    case ProbeField::kVelocity: src = &pr.velocity; break;
    case ProbeField::kAngularVelocity: src = &pr.angular_velocity; break;
  }
  if (component < 0 || component >= width) throw InputError("", "component", "component out of range");
  const std::size_t nt = pr.n_t(), nl = pr.n_l(), w = static_cast<std::size_t>(width);
  if (src->size() != nt * nl * w) throw InputError("", "probes", "the field is missing or has the wrong size");
  LayerSignals s;
  s.n_t = nt;
  s.n_l = nl;
  if (!uniform(pr.time, 1e-6, &s.dt)) throw InputError("", "probes/time", "the probe times are not uniform");
  if (!uniform(pr.z, 1e-6, &s.dz)) throw InputError("", "probes/layers/z", "the layers are not uniformly spaced");
  s.z0 = pr.z.front();
  s.values.resize(nt * nl);
  for (std::size_t i = 0; i < nt; ++i)
    for (std::size_t l = 0; l < nl; ++l) s.values[i * nl + l] = (*src)[(i * nl + l) * w + static_cast<std::size_t>(component)];
  return s;
}

BranchFits fit_branches(const ProbeSeries& pr, const std::vector<int>& modes, int n_coupled,
                        const SinusoidFitOptions& options) {
  BranchFits out;
  out.transverse = pr.axis == 0 ? 1 : 0;
  SinusoidFitOptions one = options;
  one.n_components = 1;
  SinusoidFitOptions coupled = options;
  coupled.n_components = n_coupled;
  out.p = fit_modes(layer_signals(pr, ProbeField::kDisplacement, pr.axis), modes, one);
  out.s = fit_modes(layer_signals(pr, ProbeField::kDisplacement, out.transverse), modes, coupled);
  if (!pr.angular_velocity.empty())
    out.rotational = fit_modes(layer_signals(pr, ProbeField::kAngularVelocity, out.transverse), modes, coupled);
  return out;
}

}  // namespace gw::analysis
