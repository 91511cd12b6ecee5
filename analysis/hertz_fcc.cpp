#include "analysis/hertz_fcc.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "common/errors.h"

namespace gw::analysis {
namespace {

/// Overlap balancing the pressure: Newton on g(δ) = F_Hertz(δ) − P (2a − δ)²/(2√2) (header). g is
/// increasing on (0, 2a) with g(0) < 0, and convex while (3/4)·(4/3) E* √R* δ^{−1/2} > P/√2 (any δ ≪ a), so
/// Newton from the right of the root (δ at d = 2a, an upper bound since the bond shortens) decreases
/// monotonically onto it.
double balanced_overlap(const HertzPair& pair, double radius, double pressure) {
  const double s = 2.0 * std::sqrt(2.0);
  double delta = hertz_overlap(pair, pressure * 4.0 * radius * radius / s);  // f_n at d = 2a
  for (int it = 0; it < 100; ++it) {
    const HertzContact c = hertz_contact(pair, delta);
    const double d = 2.0 * radius - delta;
    const double g = c.force - pressure * d * d / s;  // P = 2√2 f_n / d²
    const double dg = c.k_n + pressure * 2.0 * d / s;
    const double step = g / dg;
    delta -= step;
    if (std::abs(step) <= 1e-14 * delta) return delta;
  }
  throw NumericalError("hertz_fcc: Newton's method for the overlap did not converge at P = " + std::to_string(pressure) +
                       " Pa");
}

/// ρ v² → v for the P and S waves along [001] and [111] of cubic constants c.
void speeds(const CubicConstants& c, double rho, AxisSpeeds& z, AxisSpeeds& d111) {
  z.p = std::sqrt(c.c11 / rho);  // [001]: ρ v_P² = C11, ρ v_S² = C44
  z.s = std::sqrt(c.c44 / rho);
  d111.p = std::sqrt((c.c11 + 2.0 * c.c12 + 4.0 * c.c44) / (3.0 * rho));  // [111]
  d111.s = std::sqrt((c.c11 - c.c12 + c.c44) / (3.0 * rho));
}

}  // namespace

HertzFcc hertz_fcc(const ElasticGrain& g, double density, double radius, double pressure) {
  if (!(pressure > 0) || !std::isfinite(pressure)) throw std::invalid_argument("hertz_fcc: the pressure must be > 0 Pa");
  if (!(density > 0) || !std::isfinite(density)) throw std::invalid_argument("hertz_fcc: the density must be > 0 kg/m³");
  const HertzPair pair = hertz_pair(g, radius, g, radius);  // E* = E/(2(1 − ν²)), G* = G/(2(2 − ν)), R* = a/2
  HertzFcc s;
  s.radius = radius;
  s.pressure = pressure;
  s.overlap = balanced_overlap(pair, radius, pressure);
  s.spacing = 2.0 * radius - s.overlap;
  const HertzContact c = hertz_contact(pair, s.overlap);
  s.force = c.force;
  s.k_n = c.k_n;
  s.k_t = c.k_t;
  const double d = s.spacing, r2 = std::sqrt(2.0);
  s.particle_mass = density * 4.0 / 3.0 * M_PI * radius * radius * radius;
  s.rho_bulk = s.particle_mass * r2 / (d * d * d);  // V_p = d³/√2
  s.plain = {r2 * (s.k_n + s.k_t) / d, (s.k_n - s.k_t) / (r2 * d), (s.k_n + s.k_t) / (r2 * d)};
  const double cf11 = r2 * s.force / (d * d), cf12 = s.force / (r2 * d * d);  // C^f (header)
  s.lagrangian = {s.plain.c11 + cf11, s.plain.c12 + cf12, s.plain.c44 + cf12};
  const double p = 2.0 * r2 * s.force / (d * d);  // σ⁰ = −P I, P = 2√2 f_n/d² (= pressure up to round-off)
  s.wave = {s.lagrangian.c11 - p, s.lagrangian.c12 + p, s.lagrangian.c44 - p};
  speeds(s.plain, s.rho_bulk, s.z_plain, s.d111_plain);
  speeds(s.wave, s.rho_bulk, s.z_prestress, s.d111_prestress);
  return s;
}

Tensor4 packing_frame_tensor(const CubicConstants& c) {
  Tensor4 t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      t(i, i, j, j) = i == j ? c.c11 : c.c12;
      if (i != j) t(i, j, i, j) = t(i, j, j, i) = c.c44;
    }
  // cube e_x → (1, 1, 0)/√2, e_y → (−1, 1, 0)/√2, e_z → e_z (header): a turn by 45° about z
  return rotate(t, Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix());
}

Eigen::Vector3d packing_d111() { return Eigen::Vector3d(0.0, std::sqrt(2.0), 1.0) / std::sqrt(3.0); }

Fabric hertz_fcc_fabric(const HertzFcc& s, int cells) {
  LatticeSpec spec;
  spec.n_x = spec.n_y = cells;
  spec.n_z = 2 * ((cells + 1) / 2);
  spec.radius = 0.5 * s.spacing;  // touching spheres of diameter d set the positions
  Fabric fab = regular_layers_fabric(spec);
  fab.radius.assign(fab.n_particles(), s.radius);
  fab.mass.assign(fab.n_particles(), s.particle_mass);
  rebuild_contacts(fab, s.spacing * (1 + 1e-9), s.k_n, s.k_t);  // overlap 2a − d = δ
  for (Contact& c : fab.contacts) c.f_n = s.force;
  return fab;
}

std::array<double, 4> pressure_exponents(const ElasticGrain& g, double density, double radius, double pressure) {
  const auto logs = [&](double lnp) {
    const HertzFcc s = hertz_fcc(g, density, radius, std::exp(lnp));
    return std::array<double, 4>{std::log(s.z_plain.p), std::log(s.z_plain.s), std::log(s.z_prestress.p),
                                 std::log(s.z_prestress.s)};
  };
  const double x = std::log(pressure);
  const auto slope = [&](double h, std::size_t k) { return (logs(x + h)[k] - logs(x - h)[k]) / (2.0 * h); };
  std::array<double, 4> e{};
  for (std::size_t k = 0; k < 4; ++k) e[k] = (4.0 * slope(0.01, k) - slope(0.02, k)) / 3.0;  // Richardson
  return e;
}

}  // namespace gw::analysis
