#include "dem/perturbation.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dem/packing_preparation.h"

namespace gw::dem {
namespace {

int slab_of(const System& s, const Slabs& slabs, std::size_t i) {
  return slabs.find(s.box.wrap(s.particles.position[i])[slabs.axis]);
}

}  // namespace

double LayerPerturbation::weight(int slab, int n_slabs) const {
  if (slab < 0) return 0.0;
  int j = std::abs(slab - layer);
  j = std::min(j, n_slabs - j);  // periodic column: the nearer image
  if (j > half_width) return 0.0;
  const double c = std::cos(M_PI * j / (2.0 * half_width + 2.0));  // Hann profile; W = 0 gives 1 at j = 0
  return c * c;
}

double opening_ratio(const System& s, const Slabs& slabs, const LayerPerturbation& p) {
  if (p.kind == LayerPerturbation::Kind::kNone || p.kind == LayerPerturbation::Kind::kSpin) return 0.0;
  const Particles& P = s.particles;
  const int n_s = static_cast<int>(slabs.size());
  double worst = 0;
  const auto& start = s.list.row_start();
  for (std::uint32_t i = 0; i < P.size(); ++i)
    for (std::uint32_t e = start[i]; e < start[i + 1]; ++e) {
      const std::uint32_t j = s.list.partner()[e];
      const double dw = std::abs(p.weight(slab_of(s, slabs, i), n_s) - p.weight(slab_of(s, slabs, j), n_s));
      if (dw == 0.0) continue;  // both moved together, or neither: no relative motion
      const Vec3 l = P.position[i] - P.position[j] + s.list.shift(s.list.shift_code()[e]);
      const double r = norm(l), delta = P.radius[i] + P.radius[j] - r;
      if (delta <= 0) continue;
      const double en = std::abs(l[p.direction] / r);
      double change = p.amplitude * dw * en;  // shift: relative displacement A Δw along e, projected on n
      if (p.kind == LayerPerturbation::Kind::kKick) {
        const double m_ij = P.mass[i] * P.mass[j] / (P.mass[i] + P.mass[j]);
        change *= std::sqrt(m_ij / s.params.k_n);  // v / ω_c
      }
      worst = std::max(worst, std::abs(change) / delta);
    }
  return worst;
}

std::size_t apply_perturbation(System& s, const Slabs& slabs, const LayerPerturbation& p) {
  if (p.kind == LayerPerturbation::Kind::kNone) return 0;
  std::size_t n = 0;
  Particles& P = s.particles;
  const int n_s = static_cast<int>(slabs.size());
  // Free particles are the rattlers of the one-contact rule (walls count): with a threshold of 1 no
  // removal cascades, so these are exactly the particles without any contact.
  const std::vector<bool> free = find_rattlers(s, 1);
  double momentum = 0, mass = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    mass += free[i] ? 0.0 : P.mass[i];
    const double a = p.amplitude * p.weight(slab_of(s, slabs, i), n_s);
    if (a == 0.0 || free[i]) continue;
    ++n;
    if (p.kind == LayerPerturbation::Kind::kShift) P.position[i][p.direction] += a;
    if (p.kind == LayerPerturbation::Kind::kKick) P.velocity[i][p.direction] += a, momentum += P.mass[i] * a;
    if (p.kind == LayerPerturbation::Kind::kSpin) P.omega[i][p.direction] += a;
  }
  // Without walls nothing holds the column: a kick's net momentum would translate all of it for ever
  // (a k = 0 drift that dominates layer displacements and their k–ω map). The uniform counter-velocity
  // leaves the wave unchanged — a rigid translation strains no contact.
  if (p.kind == LayerPerturbation::Kind::kKick && s.walls.empty() && mass > 0)
    for (std::size_t i = 0; i < P.size(); ++i)
      if (!free[i]) P.velocity[i][p.direction] -= momentum / mass;
  return n;
}

}  // namespace gw::dem
