#include "analysis/probe_series.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/probe_schema.h"

namespace gw::analysis {
namespace {

/// True when the values are uniformly spaced to `rel` of the spacing; returns the spacing in `step`.
bool uniform(const std::vector<double>& x, double rel, double* step) {
  if (x.size() < 2) return false;
  *step = (x.back() - x.front()) / static_cast<double>(x.size() - 1);
  for (std::size_t i = 1; i < x.size(); ++i)
    if (std::abs(x[i] - x[i - 1] - *step) > rel * std::abs(*step)) return false;
  return *step > 0;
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
  probe_h5::Series in = probe_h5::read(f, group);
  ProbeSeries s;
  s.axis = in.axis;
  s.source = in.source;
  s.time = std::move(in.time);
  s.walls.names = std::move(in.walls.names);
  s.walls.sigma_n = std::move(in.walls.sigma_n);
  s.walls.position = std::move(in.walls.position);
  s.walls.p0 = in.walls.p0;
  s.z = std::move(in.layers.z);
  s.thickness = std::move(in.layers.thickness);
  s.stress = std::move(in.layers.stress);
  s.displacement = std::move(in.layers.displacement);
  s.velocity = std::move(in.layers.velocity);
  s.angular_velocity = std::move(in.layers.angular_velocity);
  return s;
}

const std::vector<double>& probe_field(const ProbeSeries& pr, ProbeField field, std::size_t* width) {
  *width = field == ProbeField::kStress ? 6 : 3;
  switch (field) {
    case ProbeField::kStress: return pr.stress;
    case ProbeField::kDisplacement: return pr.displacement;
    case ProbeField::kVelocity: return pr.velocity;
    case ProbeField::kAngularVelocity: return pr.angular_velocity;
  }
  return pr.velocity;  // not reached: every enumerator is handled
}

LayerSignals layer_signals(const ProbeSeries& pr, ProbeField field, int component) {
  std::size_t w = 3;
  const std::vector<double>* src = &probe_field(pr, field, &w);
  if (component < 0 || static_cast<std::size_t>(component) >= w) throw InputError("", "component", "component out of range");
  const std::size_t nt = pr.n_t(), nl = pr.n_l();
  if (src->size() != nt * nl * w) throw InputError("", probe_h5::kProbes, "the field is missing or has the wrong size");
  LayerSignals s;
  s.n_t = nt;
  s.n_l = nl;
  if (!uniform(pr.time, 1e-6, &s.dt)) throw InputError("", probe_h5::path(probe_h5::kProbes, probe_h5::kTime), "the probe times are not uniform");
  if (!uniform(pr.z, 1e-6, &s.dz)) throw InputError("", probe_h5::path(probe_h5::kProbes, probe_h5::kZ), "the layers are not uniformly spaced");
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
