#include "dem/perturbation.h"

#include <algorithm>
#include <cmath>

namespace gw::dem {
namespace {

bool in_layer(const System& s, const Slabs& slabs, std::size_t i, int layer) {
  return slabs.find(s.box.wrap(s.particles.position[i])[slabs.axis]) == layer;
}

}  // namespace

double opening_ratio(const System& s, const Slabs& slabs, const LayerPerturbation& p) {
  if (p.kind == LayerPerturbation::Kind::kNone || p.kind == LayerPerturbation::Kind::kSpin) return 0.0;
  const Particles& P = s.particles;
  double worst = 0;
  const auto& start = s.list.row_start();
  for (std::uint32_t i = 0; i < P.size(); ++i)
    for (std::uint32_t e = start[i]; e < start[i + 1]; ++e) {
      const std::uint32_t j = s.list.partner()[e];
      const bool li = in_layer(s, slabs, i, p.layer), lj = in_layer(s, slabs, j, p.layer);
      if (li == lj) continue;  // both moved together, or neither: no relative motion
      const Vec3 l = P.position[i] - P.position[j] + s.list.shift(s.list.shift_code()[e]);
      const double r = norm(l), delta = P.radius[i] + P.radius[j] - r;
      if (delta <= 0) continue;
      const double en = std::abs(l[p.direction] / r);
      double change = p.amplitude * en;  // shift: relative displacement A along e, projected on n
      if (p.kind == LayerPerturbation::Kind::kKick) {
        const double m_ij = P.mass[i] * P.mass[j] / (P.mass[i] + P.mass[j]);
        change = p.amplitude * en * std::sqrt(m_ij / s.params.k_n);  // v / ω_c
      }
      worst = std::max(worst, change / delta);
    }
  return worst;
}

std::size_t apply_perturbation(System& s, const Slabs& slabs, const LayerPerturbation& p) {
  if (p.kind == LayerPerturbation::Kind::kNone) return 0;
  std::size_t n = 0;
  Particles& P = s.particles;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!in_layer(s, slabs, i, p.layer)) continue;
    ++n;
    if (p.kind == LayerPerturbation::Kind::kShift) P.position[i][p.direction] += p.amplitude;
    if (p.kind == LayerPerturbation::Kind::kKick) P.velocity[i][p.direction] += p.amplitude;
    if (p.kind == LayerPerturbation::Kind::kSpin) P.omega[i][p.direction] += p.amplitude;
  }
  return n;
}

}  // namespace gw::dem
