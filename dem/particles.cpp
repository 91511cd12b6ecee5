#include "dem/particles.h"

#include <cmath>

namespace gw::dem {

void Particles::add(const Vec3& x, double a, double rho) {
  const double m = rho * (4.0 / 3.0) * M_PI * a * a * a;  // m = ρ (4/3) π a³ (seed §2.2)
  position.push_back(x);
  velocity.push_back({});
  force.push_back({});
  radius.push_back(a);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * a * a));  // I = (2/5) m a² for a solid sphere
  if (!omega.empty()) {
    omega.push_back({});
    torque.push_back({});
  }
}

namespace {

template <class T>
void apply(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  if (v.size() != order.size()) return;  // an unallocated optional array
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

}  // namespace

void Particles::reorder(const std::vector<std::uint32_t>& order) {
  for (auto* v : {&position, &velocity, &force, &omega, &torque, &velocity_pred, &omega_pred})
    apply(*v, order);
  for (auto* v : {&radius, &mass, &inv_mass, &inv_inertia}) apply(*v, order);
}

void Particles::enable_rotation(bool on) {
  const std::size_t n = on ? size() : 0;
  omega.assign(n, {});
  torque.assign(n, {});
}

}  // namespace gw::dem
