#include "dem/regular_packing.h"

#include <cmath>

namespace gw::dem {

double regular_packing_overlap(double radius, double k_n, double pressure) {
  if (pressure <= 0) return 0.0;
  const double c = 2.0 * std::sqrt(2.0) * k_n / pressure;
  const double b = 4.0 * radius + c;
  // δ² − (4a + c) δ + 4a² = 0; the small root, written to avoid cancellation.
  return 8.0 * radius * radius / (b + std::sqrt(b * b - 16.0 * radius * radius));
}

void build_regular_packing(const RegularPackingSpec& spec, double k_n, System& s) {
  const double a = spec.radius;
  const double delta = regular_packing_overlap(a, k_n, spec.pressure);
  const double d = 2.0 * a - delta;           // centre distance of every contact
  const double h = d / std::sqrt(2.0);        // layer height
  s.particles = Particles{};
  s.density = spec.density;
  for (int l = 0; l < spec.n_layers; ++l) {
    const double off = (l % 2) ? 0.5 * d : 0.0;
    for (int iy = 0; iy < spec.n_y; ++iy)
      for (int ix = 0; ix < spec.n_x; ++ix)
        s.particles.add({(ix + 0.25) * d + off, (iy + 0.25) * d + off, (l + 0.5) * h}, a, spec.density);
  }
  s.box.lo = {0, 0, 0};
  s.box.hi = {spec.n_x * d, spec.n_y * d, spec.n_layers * h};
  s.box.periodic = {true, true, spec.periodic_z};
  s.walls.clear();
  if (!spec.periodic_z) {
    // A bottom-layer particle is pushed down by its 4 upper contacts with 4 k δ /√2 = 2√2 k δ; the wall
    // overlap carries the same force: δ_w = 2√2 δ. The wall sits at distance a − δ_w from the layer.
    const double delta_w = 2.0 * std::sqrt(2.0) * delta;
    const double z_bottom = 0.5 * h - (a - delta_w);
    const double z_top = (spec.n_layers - 0.5) * h + (a - delta_w);
    const double area = s.box.length(0) * s.box.length(1);
    Wall bottom;
    bottom.name = "bottom";
    bottom.axis = 2;
    bottom.side = -1;
    bottom.position0 = bottom.position = z_bottom;
    bottom.area = area;
    Wall top = bottom;
    top.name = "top";
    top.side = +1;
    top.position0 = top.position = z_top;
    s.walls = {bottom, top};
    // The box spans the walls (with a margin of one radius) so cells cover every particle.
    s.box.lo.z = z_bottom - a;
    s.box.hi.z = z_top + a;
  }
}

}  // namespace gw::dem
