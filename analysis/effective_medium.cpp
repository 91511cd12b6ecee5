#include "analysis/effective_medium.h"

#include <cmath>
#include <stdexcept>

namespace gw::analysis {
namespace {

void require_grain(const ElasticGrain& g, double radius) {
  if (!(g.youngs_modulus > 0) || !std::isfinite(g.youngs_modulus))
    throw std::invalid_argument("Young's modulus must be finite and > 0 Pa");
  if (!(g.poisson_ratio > -1.0 && g.poisson_ratio < 0.5))
    throw std::invalid_argument("Poisson's ratio must lie in (-1, 0.5)");
  if (!(radius > 0) || !std::isfinite(radius)) throw std::invalid_argument("the radius must be finite and > 0 m");
}

}  // namespace

HertzPair hertz_pair(const ElasticGrain& a, double r_a, const ElasticGrain& b, double r_b) {
  require_grain(a, r_a);
  require_grain(b, r_b);
  HertzPair p;
  const double na = a.poisson_ratio, nb = b.poisson_ratio;
  p.e_star = 1.0 / ((1.0 - na * na) / a.youngs_modulus + (1.0 - nb * nb) / b.youngs_modulus);  // Johnson (4.22)
  p.g_star = 1.0 / ((2.0 - na) / a.shear_modulus() + (2.0 - nb) / b.shear_modulus());          // Mindlin 1949
  p.r_star = r_a * r_b / (r_a + r_b);
  return p;
}

HertzContact hertz_contact(const HertzPair& p, double delta) {
  HertzContact c;
  if (!(delta > 0)) return c;
  c.contact_radius = std::sqrt(p.r_star * delta);
  c.force = (4.0 / 3.0) * p.e_star * std::sqrt(p.r_star) * delta * std::sqrt(delta);  // Johnson (4.23)
  c.k_n = 2.0 * p.e_star * c.contact_radius;  // d/dδ of the force above
  c.k_t = 8.0 * p.g_star * c.contact_radius;
  return c;
}

double hertz_overlap(const HertzPair& p, double force) {
  if (!(force > 0)) return 0.0;
  return std::pow(3.0 * force / (4.0 * p.e_star * std::sqrt(p.r_star)), 2.0 / 3.0);
}

double mean_contact_force(double pressure, double radius, double coordination, double volume_fraction) {
  // tr σ = 3P = (N_c/V) f |l|, N_c/V = Z N / (2V) = 3 Z φ / (8 π R³), |l| = 2R.
  return 4.0 * M_PI * radius * radius * pressure / (coordination * volume_fraction);
}

IsotropicModuli affine_isotropic_moduli(double k_n, double k_t, double radius, double coordination,
                                        double volume_fraction) {
  // (N_c/V) |l|² = 3 Z φ / (2 π R); K = (N_c/V) |l|² k_n / 9, G = (N_c/V) |l|² (2 k_n + 3 k_t) / 30.
  const double zphi = coordination * volume_fraction;
  return {zphi * k_n / (6.0 * M_PI * radius), zphi * (2.0 * k_n + 3.0 * k_t) / (20.0 * M_PI * radius)};
}

IsotropicModuli walton_moduli(const ElasticGrain& g, double radius, double coordination, double volume_fraction,
                              double pressure) {
  const HertzPair p = hertz_pair(g, radius, g, radius);
  const double f = mean_contact_force(pressure, radius, coordination, volume_fraction);
  const HertzContact c = hertz_contact(p, hertz_overlap(p, f));
  return affine_isotropic_moduli(c.k_n, c.k_t, radius, coordination, volume_fraction);
}

}  // namespace gw::analysis
