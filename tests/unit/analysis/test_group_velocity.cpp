// Unit test of the speed bound (analysis/group_velocity.h) and of what probe_wave_speeds does with it
// (analysis/probe_speeds.h): no speed without an identified arrival before the first unwanted one, and
// no speed above the bound.
//
// 1. A simple cubic lattice with normal springs only is, along z, a monatomic chain of each column:
//    ω = 2 √(k/m) |sin(k d/2)| (Kittel ch. 4), group velocity d √(k/m) cos(k d/2), largest at k → 0,
//    v_max = d √(k/m), seen by u_z. The central differences on 513 points of one period 2π/d reach
//    k = dk = 2π/(512 d) at the first interior point: v = v_max cos(dk d/2) sin(dk d/2)/(dk d/2)
//    (both ≈ 1 − (dk d)²/8, 1 − (dk d)²/24), a relative 2.5e-5 below v_max; asserted to 1e-4.
// 2. Synthetic probe pairs in a periodic column (the pulse running the other way arrives after the
//    extra path): a receiver whose pulse lies beyond t_u = (d + extra)/v_max gives no speed and says why;
//    the same pulse inside the window gives the speed; a bound below the true speed labels every estimate
//    a precursor. The pulses are Gaussians of sd 5 samples, far from both criteria's edges (5 % and the
//    window's last 2 samples).
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/fabric.h"
#include "analysis/group_velocity.h"
#include "analysis/probe_speeds.h"

using namespace gw::analysis;

TEST_CASE("largest group velocity of a simple cubic chain is d sqrt(k/m)", "[unit][analysis][speeds]") {
  LatticeSpec spec;
  spec.k_n = 1e5;
  const Fabric f = simple_cubic_fabric(spec);
  const double m = f.mass[0], d = 2 * spec.radius, v_max = d * std::sqrt(spec.k_n / m);
  const GroupVelocityBound b = max_group_velocity(primitive_cell(f, 0), Eigen::Vector3d::UnitZ(), 2);
  CHECK(b.v_max == Approx(v_max).epsilon(1e-4));
  CHECK(b.k_at < 0.02 / d);  // at long waves
  CHECK(lattice_speed_bound(f, 2, 2) == Approx(v_max).epsilon(1e-4));
  // u_x sees no branch with a slope along z here but the transverse ones, which have no springs: 0.
  CHECK(lattice_speed_bound(f, 2, 0) == Approx(0.0).margin(1e-6 * v_max));
}

namespace {

/// Sender pulse at t = 20 dt, receiver pulse at t = 20 dt + d / v, both Gaussians of sd 5 samples.
ProbePair pulse_pair(double v, double v_max, double extra) {
  ProbePair p;
  p.sampling = {0.0, 1e-6};
  p.position0 = 0.0, p.position1 = 0.03;
  p.extra_path = extra;
  p.v_max = v_max;
  p.signal = "v_z";
  const double t1 = 20e-6 + 0.03 / v;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 1e-6;
    p.s0.push_back(std::exp(-0.5 * std::pow((t - 20e-6) / 5e-6, 2)));
    p.s1.push_back(0.5 * std::exp(-0.5 * std::pow((t - t1) / 5e-6, 2)));
  }
  return p;
}

}  // namespace

TEST_CASE("no speed without an arrival before the other-way pulse can arrive", "[unit][analysis][speeds]") {
  // Receiver pulse at 0.03/20 = 1.5e-3 s; the long way (0.03 + 0.02 m) at v_max = 100 m/s: 5e-4 s.
  for (const SpeedResult& r : probe_wave_speeds(pulse_pair(20.0, 100.0, 0.02))) {
    CHECK_FALSE(r.ok);
    CHECK(r.no_arrival);
    CHECK(r.reason.find("no arrival") != std::string::npos);
  }
  // The same pulse at 200 m/s (arrives at 1.7e-4 s) with v_max = 250 m/s (window 2.0e-4 s): a speed.
  for (const SpeedResult& r : probe_wave_speeds(pulse_pair(200.0, 250.0, 0.02))) {
    REQUIRE(r.ok);
    CHECK_FALSE(r.precursor);
    if (r.tof.method != TofMethod::kThreshold) CHECK(r.tof.speed == Approx(200.0).epsilon(1e-3));
  }
}

TEST_CASE("an estimate above the lattice's largest group velocity is a precursor", "[unit][analysis][speeds]") {
  // v = 200 m/s against a bound of 150 m/s: the window (0.05 m / 150 m/s = 3.3e-4 s) holds the pulse.
  for (const SpeedResult& r : probe_wave_speeds(pulse_pair(200.0, 150.0, 0.02))) {
    REQUIRE(r.ok);
    CHECK(r.precursor);
    CHECK(r.reason.find("precursor") != std::string::npos);
  }
}
