/// \file damped_waves.cpp
/// Complex wave numbers of the damped layer chain and the Kelvin–Voigt continuum (damped_waves.h).
#include "analysis/damped_waves.h"

#include <cmath>
#include <complex>
#include <cstdint>
#include <functional>
#include <string>

#include "analysis/fabric.h"
#include "common/errors.h"

namespace gw::analysis {
namespace {

using cplx = std::complex<double>;

/// Re k, Im k → DampedWave, with the group velocity from `k_of` by a central difference in ω
/// (relative step 1e-5: truncation O(1e-10), rounding O(1e-16 / 1e-5) of the slope).
DampedWave make_wave(double omega, const std::function<cplx(double)>& k_of) {
  const cplx k = k_of(omega);
  const double dw = 1e-5 * omega;
  const double slope = (k_of(omega + dw).real() - k_of(omega - dw).real()) / (2.0 * dw);
  DampedWave w;
  w.omega = omega;
  w.wavenumber = k.real();
  w.alpha = k.imag();
  w.phase_velocity = k.real() > 0 ? omega / k.real() : 0.0;
  w.group_velocity = slope > 0 ? 1.0 / slope : 0.0;
  return w;
}

}  // namespace

double LayerChain::omega_max() const { return 2.0 * std::sqrt(stiffness / mass); }

double LayerChain::long_wave_speed() const { return spacing * std::sqrt(stiffness / mass); }

LayerChain layer_chain(const Fabric& fabric, std::size_t particle, int axis) {
  if (particle >= fabric.n_particles()) throw InputError("", "", "layer_chain: particle index out of range");
  if (axis < 0 || axis > 2) throw InputError("", "", "layer_chain: axis must be 0, 1 or 2");
  const int t1 = (axis + 1) % 3, t2 = (axis + 2) % 3;
  LayerChain c;
  c.mass = fabric.mass[particle];
  double couple1 = 0, couple2 = 0, scale = 0;
  int n_bonds = 0;
  for (const Contact& k : fabric.contacts) {
    if (k.i != static_cast<std::int64_t>(particle) && k.j != static_cast<std::int64_t>(particle)) continue;
    const double len = k.branch.norm();
    const Eigen::Vector3d n = k.branch / len;
    if (std::abs(n[axis]) <= 1e-3) continue;  // in the particle's own layer
    const double h = std::abs(k.branch[axis]);
    if (n_bonds > 0 && std::abs(h - c.spacing) > 1e-6 * c.spacing)
      throw InputError("", "", "layer_chain: the layer bonds of particle " + std::to_string(particle) +
                       " have different heights (not a layered lattice along this axis)");
    c.spacing = h;
    ++n_bonds;
    const double nn = n[axis] * n[axis];
    // K_c,ee = k_n n_e^2 + k_t' (1 - n_e^2), G_c,ee likewise; the 1/2: each bond is in two particles'
    // sums. k_t' = k_t - f_n / |l| adds the geometric stiffness of the loaded contact (a repulsive force
    // turning with the branch, lattice_dynamics.h; O(delta / |l|) = 4e-4 of k_n in the seed's packing),
    // so that K is the DEM's exact linearization; a sliding contact carries no k_t (nor gamma_t).
    const double k_t = (k.sliding ? 0.0 : k.k_t) - k.f_n / len, g_t = k.sliding ? 0.0 : k.gamma_t;
    c.stiffness += 0.5 * (k.k_n * nn + k_t * (1.0 - nn));
    c.damping += 0.5 * (k.gamma_n * nn + g_t * (1.0 - nn));
    // K_c,et = (k_n - k_t') n_e n_t: must cancel over the bonds for u_e to decouple from u_t.
    couple1 += (k.k_n - k_t) * n[axis] * n[t1];
    couple2 += (k.k_n - k_t) * n[axis] * n[t2];
    scale += k.k_n;
  }
  if (n_bonds == 0) throw InputError("", "", "layer_chain: particle " + std::to_string(particle) + " has no bond to another layer");
  if (std::abs(couple1) > 1e-9 * scale || std::abs(couple2) > 1e-9 * scale)
    throw InputError("", "", "layer_chain: the layer bonds of particle " + std::to_string(particle) +
                     " couple the axial motion to a transverse one (not a symmetric layered lattice)");
  return c;
}

DampedWave chain_wave(const LayerChain& chain, double omega) {
  const auto k_of = [&chain](double w) {
    // sin(kh/2) = (w/2) sqrt(m / (K - i w G)); principal sqrt and asin give Re in [0, pi/2], Im >= 0
    // (Im (K - iwG)^(-1/2) >= 0 for G >= 0).
    const cplx s = 0.5 * w * std::sqrt(chain.mass / cplx(chain.stiffness, -w * chain.damping));
    cplx k = 2.0 / chain.spacing * std::asin(s);
    if (k.imag() < 0) k = std::conj(k);  // above the zone edge without dashpots asin's sign is a branch choice
    return k;
  };
  return make_wave(omega, k_of);
}

DampedWave kelvin_voigt_wave(double modulus, double eta, double rho, double omega) {
  const auto k_of = [=](double w) { return w * std::sqrt(rho / cplx(modulus, -w * eta)); };
  return make_wave(omega, k_of);
}

}  // namespace gw::analysis
