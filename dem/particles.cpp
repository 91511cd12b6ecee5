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
    rotation.push_back({});
  }
}

void Particles::enable_rotation(bool on) {
  const std::size_t n = on ? size() : 0;
  omega.assign(n, {});
  torque.assign(n, {});
  rotation.assign(n, {});
}

}  // namespace gw::dem
