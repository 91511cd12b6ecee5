#include "dem/regular_packing.h"

#include <algorithm>
#include <cmath>

namespace gw::dem {

double regular_packing_overlap(double radius, double k_n, double pressure) {
  if (pressure <= 0) return 0.0;
  const double c = 2.0 * std::sqrt(2.0) * k_n / pressure;
  const double b = 4.0 * radius + c;
  // δ² − (4a + c) δ + 4a² = 0; the small root, written to avoid cancellation.
  return 8.0 * radius * radius / (b + std::sqrt(b * b - 16.0 * radius * radius));
}

double regular_packing_overlap_hertz(double radius, double e_star, double pressure) {
  if (pressure <= 0) return 0.0;
  const double a = radius, c = (4.0 / 3.0) * e_star * std::sqrt(0.5 * a) * 2.0 * std::sqrt(2.0) / pressure;
  // g(δ) = c δ^{3/2} − (2a − δ)², increasing on (0, 2a); start from the root with d = 2a.
  double delta = std::pow(4.0 * a * a / c, 2.0 / 3.0);
  for (int it = 0; it < 100; ++it) {
    const double g = c * delta * std::sqrt(delta) - (2 * a - delta) * (2 * a - delta);
    const double dg = 1.5 * c * std::sqrt(delta) + 2 * (2 * a - delta);
    const double next = std::clamp(delta - g / dg, 0.5 * delta, 0.5 * (delta + 2 * a));
    if (std::abs(next - delta) <= 1e-15 * delta) return next;
    delta = next;
  }
  return delta;
}

RegularOverlaps regular_packing_overlaps(const RegularPackingSpec& spec, const ContactParams& p) {
  RegularOverlaps o;
  const double a = spec.radius;
  if (!p.hertz_mindlin()) {
    o.pair = regular_packing_overlap(a, p.k_n, spec.pressure);
    o.wall = 2.0 * std::sqrt(2.0) * o.pair;  // the same k: δ_w k = 2√2 k δ
    return o;
  }
  o.pair = regular_packing_overlap_hertz(a, p.hm.e_star, spec.pressure);
  // Wall contact, R* = a: (4/3) E* √a δ_w^{3/2} = 2√2 f with f = (4/3) E* √(a/2) δ^{3/2}.
  o.wall = o.pair * std::pow(2.0 * std::sqrt(2.0) * std::sqrt(0.5), 2.0 / 3.0);
  return o;
}

void build_regular_packing(const RegularPackingSpec& spec, double k_n, System& s) {
  ContactParams p;
  p.k_n = k_n;
  build_regular_packing(spec, p, s);
}

void build_regular_packing(const RegularPackingSpec& spec, const ContactParams& p, System& s) {
  const double a = spec.radius;
  const RegularOverlaps overlaps = regular_packing_overlaps(spec, p);
  const double delta = overlaps.pair;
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
    // A bottom-layer particle is pushed down by its 4 upper contacts with 4 f/√2 = 2√2 f; the wall
    // overlap carries the same force (regular_packing_overlaps). The wall sits at a − δ_w from the layer.
    const double delta_w = overlaps.wall;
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
