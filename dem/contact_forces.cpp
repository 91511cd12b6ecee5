#include "dem/contact_forces.h"

#include <algorithm>

#include "dem/contact_law.h"

namespace gw::dem {
namespace {

/// Pairs per batch: the per-pair results of one batch (force and two torques) stay in L1.
constexpr std::size_t kBatch = 64;

/// Per-batch inputs and results, structure of arrays: the gather loop fills the inputs from the particle
/// arrays, the compute loop reads and writes only these contiguous arrays (so it vectorises without
/// gather instructions), the scatter loop adds the results back into the particles.
struct Batch {
  alignas(64) double lx[kBatch], ly[kBatch], lz[kBatch];     // branch vector x_i − x_j (+ image shift)
  alignas(64) double vx[kBatch], vy[kBatch], vz[kBatch];     // v_i − v_j (mid-step: advances the springs)
  alignas(64) double ux[kBatch], uy[kBatch], uz[kBatch];     // predicted v_i − v_j (what the dashpots see)
  alignas(64) double ai[kBatch], aj[kBatch];                 // radii
  alignas(64) double wix[kBatch], wiy[kBatch], wiz[kBatch], wjx[kBatch], wjy[kBatch], wjz[kBatch];  // ω
  alignas(64) double qix[kBatch], qiy[kBatch], qiz[kBatch], qjx[kBatch], qjy[kBatch], qjz[kBatch];  // pred. ω
  alignas(64) double sx[kBatch], sy[kBatch], sz[kBatch];     // springs, in and out
  alignas(64) double fx[kBatch], fy[kBatch], fz[kBatch];     // force on i
  alignas(64) double tix[kBatch], tiy[kBatch], tiz[kBatch], tjx[kBatch], tjy[kBatch], tjz[kBatch];  // torques
};

}  // namespace

// Three passes per batch of pairs (in the spirit of LAMMPS' newer INTEL/KOKKOS kernels, written anew):
// (1) gather both particles' state into contiguous arrays, (2) a branch-free loop that evaluates the
// contact law for every pair of the batch — it vectorises — and (3) a scalar scatter of the results into
// both particles (Newton's third law), which cannot vectorise because pairs share particles.
template <bool kFriction, bool kWriteHistory>
void pair_forces(System& s, double dt, StepCounters& c) {
  Particles& P = s.particles;
  const ContactParams p = s.params;  // local copy: stores below must not force parameter reloads
  Vec3 shifts[27];
  for (std::uint8_t k = 0; k < 27; ++k) shifts[k] = s.list.shift(k);
  const std::uint32_t* __restrict pi = s.list.first().data();
  const std::uint32_t* __restrict pj = s.list.partner().data();
  const std::uint8_t* __restrict code = s.list.shift_code().data();
  const Vec3* __restrict x = P.position.data();
  const Vec3* __restrict v = P.velocity.data();
  const double* __restrict a = P.radius.data();
  [[maybe_unused]] const Vec3* __restrict w = kFriction ? P.omega.data() : nullptr;
  // Dashpots see the predicted velocities when the engine provides them (damped scenes), else the same ones.
  const bool pred = P.velocity_pred.size() == P.size();
  const Vec3* __restrict u = pred ? P.velocity_pred.data() : P.velocity.data();
  [[maybe_unused]] const Vec3* __restrict q =
      kFriction ? (P.omega_pred.size() == P.size() ? P.omega_pred.data() : P.omega.data()) : nullptr;
  [[maybe_unused]] Vec3* __restrict spring = kFriction ? s.pair_spring.data() : nullptr;
  Vec3* __restrict f = P.force.data();
  [[maybe_unused]] Vec3* __restrict t = kFriction ? P.torque.data() : nullptr;
  const std::size_t n_pairs = s.list.n_pairs();
  static thread_local Batch b;  // 40 arrays × 64 doubles = 20 kB, within L1; reused, no allocation
  std::size_t n_contacts = 0, n_sliding = 0, n_tension = 0;
  for (std::size_t e0 = 0; e0 < n_pairs; e0 += kBatch) {
    const std::size_t m = std::min(kBatch, n_pairs - e0);
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint32_t i = pi[e0 + k], j = pj[e0 + k];
      const Vec3 l = x[i] - x[j] + shifts[code[e0 + k]];
      const Vec3 dv = v[i] - v[j], du = u[i] - u[j];
      b.lx[k] = l.x, b.ly[k] = l.y, b.lz[k] = l.z;
      b.vx[k] = dv.x, b.vy[k] = dv.y, b.vz[k] = dv.z;
      b.ux[k] = du.x, b.uy[k] = du.y, b.uz[k] = du.z;
      b.ai[k] = a[i], b.aj[k] = a[j];
      if constexpr (kFriction) {
        b.wix[k] = w[i].x, b.wiy[k] = w[i].y, b.wiz[k] = w[i].z;
        b.wjx[k] = w[j].x, b.wjy[k] = w[j].y, b.wjz[k] = w[j].z;
        b.qix[k] = q[i].x, b.qiy[k] = q[i].y, b.qiz[k] = q[i].z;
        b.qjx[k] = q[j].x, b.qjy[k] = q[j].y, b.qjz[k] = q[j].z;
        b.sx[k] = spring[e0 + k].x, b.sy[k] = spring[e0 + k].y, b.sz[k] = spring[e0 + k].z;
      }
    }
    // Auto-vectorised by GCC -O3 (an `omp simd` pragma here turns the small local arrays into per-lane
    // memory and blocks it; measured with objdump).
    for (std::size_t k = 0; k < m; ++k) {
      const double r2 = b.lx[k] * b.lx[k] + b.ly[k] * b.ly[k] + b.lz[k] * b.lz[k];
      const double sum = b.ai[k] + b.aj[k];
      const double on = static_cast<double>(r2 < sum * sum);  // 1 in contact, else 0 (mask, no branch)
      const double r = std::sqrt(r2), inv_r = 1.0 / r;
      const double n[3] = {b.lx[k] * inv_r, b.ly[k] * inv_r, b.lz[k] * inv_r};  // unit normal from j to i
      const double delta = sum - r;                                              // overlap δ
      const double dv[3] = {b.vx[k], b.vy[k], b.vz[k]}, du[3] = {b.ux[k], b.uy[k], b.uz[k]};
      const double vn = du[0] * n[0] + du[1] * n[1] + du[2] * n[2];             // δ̇ = −(v_i − v_j)·n
      const double fn = on * normal_force(p, delta, -vn);
      n_contacts += static_cast<std::size_t>(on);
      n_tension += static_cast<std::size_t>(fn < 0.0);
      double fc[3] = {fn * n[0], fn * n[1], fn * n[2]};
      if constexpr (kFriction) {
        const double arm_i = b.ai[k] - 0.5 * delta, arm_j = b.aj[k] - 0.5 * delta;  // contact mid-overlap
        // Relative velocity of i w.r.t. j at the contact point: v_i − v_j − (arm_i ω_i + arm_j ω_j) × n.
        const double ws[3] = {arm_i * b.wix[k] + arm_j * b.wjx[k], arm_i * b.wiy[k] + arm_j * b.wjy[k],
                              arm_i * b.wiz[k] + arm_j * b.wjz[k]};
        const double vc[3] = {dv[0] - (ws[1] * n[2] - ws[2] * n[1]), dv[1] - (ws[2] * n[0] - ws[0] * n[2]),
                              dv[2] - (ws[0] * n[1] - ws[1] * n[0])};
        const double vcn = vc[0] * n[0] + vc[1] * n[1] + vc[2] * n[2];
        const double vt[3] = {vc[0] - vcn * n[0], vc[1] - vcn * n[1], vc[2] - vcn * n[2]};
        const double wd[3] = {arm_i * b.qix[k] + arm_j * b.qjx[k], arm_i * b.qiy[k] + arm_j * b.qjy[k],
                              arm_i * b.qiz[k] + arm_j * b.qjz[k]};
        const double ud[3] = {du[0] - (wd[1] * n[2] - wd[2] * n[1]), du[1] - (wd[2] * n[0] - wd[0] * n[2]),
                              du[2] - (wd[0] * n[1] - wd[1] * n[0])};
        const double udn = ud[0] * n[0] + ud[1] * n[1] + ud[2] * n[2];
        const double vt_d[3] = {ud[0] - udn * n[0], ud[1] - udn * n[1], ud[2] - udn * n[2]};
        double sp[3] = {b.sx[k], b.sy[k], b.sz[k]}, ft[3];
        const double slide = tangential_law(p, n, vt, vt_d, fn, dt, sp, ft);
        b.sx[k] = on * sp[0];  // an open contact forgets its spring
        b.sy[k] = on * sp[1];
        b.sz[k] = on * sp[2];
        n_sliding += static_cast<std::size_t>(on * slide);
        for (int d = 0; d < 3; ++d) {
          ft[d] *= on;
          fc[d] += ft[d];
        }
        const double nxf[3] = {n[1] * ft[2] - n[2] * ft[1], n[2] * ft[0] - n[0] * ft[2], n[0] * ft[1] - n[1] * ft[0]};
        b.tix[k] = -arm_i * nxf[0];  // (−arm_i n) × f_t
        b.tiy[k] = -arm_i * nxf[1];
        b.tiz[k] = -arm_i * nxf[2];
        b.tjx[k] = -arm_j * nxf[0];  // (arm_j n) × (−f_t)
        b.tjy[k] = -arm_j * nxf[1];
        b.tjz[k] = -arm_j * nxf[2];
      }
      b.fx[k] = fc[0];
      b.fy[k] = fc[1];
      b.fz[k] = fc[2];
    }
    if constexpr (kFriction && kWriteHistory)
      for (std::size_t k = 0; k < m; ++k) spring[e0 + k] = {b.sx[k], b.sy[k], b.sz[k]};
    // Scatter. Pairs come row by row (sorted by i), so the sums for i are kept in registers while i
    // repeats and written once per row; j differs from pair to pair.
    std::uint32_t i_run = pi[e0];
    Vec3 f_run{}, t_run{};
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint32_t i = pi[e0 + k], j = pj[e0 + k];
      if (i != i_run) {
        f[i_run] += f_run;
        f_run = Vec3{};
        if constexpr (kFriction) {
          t[i_run] += t_run;
          t_run = Vec3{};
        }
        i_run = i;
      }
      const Vec3 fc{b.fx[k], b.fy[k], b.fz[k]};
      f_run += fc;
      f[j] -= fc;
      if constexpr (kFriction) {
        t_run += Vec3{b.tix[k], b.tiy[k], b.tiz[k]};
        t[j] += Vec3{b.tjx[k], b.tjy[k], b.tjz[k]};
      }
    }
    f[i_run] += f_run;
    if constexpr (kFriction) t[i_run] += t_run;
  }
  c.n_contacts += n_contacts;
  c.n_sliding += n_sliding;
  c.n_tension += n_tension;
}

template <bool kFriction, bool kWriteHistory>
void wall_forces(System& s, double dt, StepCounters& c) {
  Particles& P = s.particles;
  const ContactParams p = s.params;
  const bool pred = P.velocity_pred.size() == P.size();
  for (std::size_t wi = 0; wi < s.walls.size(); ++wi) {
    Wall& wall = s.walls[wi];
    const int ax = wall.axis;
    Vec3 nrm{};
    nrm[ax] = wall.inward();  // unit normal from the wall into the particle
    double f_wall = 0;
    for (std::uint32_t i : s.wall_candidates[wi]) {
      const double delta = P.radius[i] - (P.position[i][ax] - wall.position) * wall.inward();
      if (delta <= 0) {
        if constexpr (kFriction && kWriteHistory) s.wall_spring[wi][i] = Vec3{};
        continue;
      }
      Vec3 dv = P.velocity[i], du = pred ? P.velocity_pred[i] : P.velocity[i];
      dv[ax] -= wall.velocity;
      du[ax] -= wall.velocity_pred;
      const double fn = normal_force(p, delta, -dot(du, nrm));
      ++c.n_wall_contacts;
      if (fn < 0) ++c.n_tension;
      Vec3 fc = fn * nrm;
      if constexpr (kFriction) {
        const double arm = P.radius[i] - 0.5 * delta;
        const Vec3 vc = dv - cross(arm * P.omega[i], nrm);
        const Vec3 uc = du - cross(arm * (P.omega_pred.size() == P.size() ? P.omega_pred[i] : P.omega[i]), nrm);
        const Vec3 vt = vc - dot(vc, nrm) * nrm, ut = uc - dot(uc, nrm) * nrm;
        const double nn[3] = {nrm.x, nrm.y, nrm.z}, vv[3] = {vt.x, vt.y, vt.z}, uu[3] = {ut.x, ut.y, ut.z};
        double sp[3] = {s.wall_spring[wi][i].x, s.wall_spring[wi][i].y, s.wall_spring[wi][i].z}, ft[3];
        c.n_sliding += tangential_law(p, nn, vv, uu, fn, dt, sp, ft) > 0.5;
        if constexpr (kWriteHistory) s.wall_spring[wi][i] = {sp[0], sp[1], sp[2]};
        const Vec3 f_t{ft[0], ft[1], ft[2]};
        fc += f_t;
        P.torque[i] -= arm * cross(nrm, f_t);
      }
      P.force[i] += fc;
      f_wall -= fc[ax];
    }
    wall.force = f_wall;
  }
}

template void pair_forces<false, false>(System&, double, StepCounters&);
template void pair_forces<false, true>(System&, double, StepCounters&);
template void pair_forces<true, false>(System&, double, StepCounters&);
template void pair_forces<true, true>(System&, double, StepCounters&);
template void wall_forces<false, false>(System&, double, StepCounters&);
template void wall_forces<false, true>(System&, double, StepCounters&);
template void wall_forces<true, false>(System&, double, StepCounters&);
template void wall_forces<true, true>(System&, double, StepCounters&);

}  // namespace gw::dem
