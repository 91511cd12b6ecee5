#include "dem/contact_forces.h"

#include <algorithm>

#include "dem/contact_law.h"
#include "dem/pair_kernel_avx512.h"

namespace gw::dem {
namespace {

/// Pairs per batch: the batch arrays (51 × 64 doubles = 26 kB) stay in L1.
constexpr std::size_t kBatch = 64;

/// Per-batch inputs and results, structure of arrays. The gather loop fills the inputs from the
/// particle arrays with scalar loads, the law loop reads and writes only contiguous arrays (so it
/// vectorises without gather instructions, which are slow on the reference machine: a hand-timed loop
/// of 9 gathered doubles per pair took 6.7 ns per pair with vgatherdpd, 3.5 ns with scalar loads), the
/// scatter loop adds the results into the particles.
struct Batch {
  alignas(64) double lx[kBatch], ly[kBatch], lz[kBatch];     // branch vector x_i − x_j (+ image shift)
  alignas(64) double ul[kBatch];                             // (u_i − u_j)·l (the normal dashpot's input)
  alignas(64) double ux[kBatch], uy[kBatch], uz[kBatch];     // u_i − u_j (tangential dashpot only)
  alignas(64) double ai[kBatch], aj[kBatch];                 // radii
  alignas(64) double vx[kBatch], vy[kBatch], vz[kBatch];     // v_i − v_j (mid-step: advances the springs)
  alignas(64) double wix[kBatch], wiy[kBatch], wiz[kBatch], wjx[kBatch], wjy[kBatch], wjz[kBatch];  // ω
  alignas(64) double qix[kBatch], qiy[kBatch], qiz[kBatch], qjx[kBatch], qjy[kBatch], qjz[kBatch];  // pred. ω
  alignas(64) double fx[kBatch], fy[kBatch], fz[kBatch];     // force on i
  alignas(64) double cx[kBatch], cy[kBatch], cz[kBatch];     // n × f_t (the torques are −arm n × f_t)
  alignas(64) double arm_i[kBatch], arm_j[kBatch];           // lever arms a − δ/2
  // Kept for the Coulomb limit of the sliding lanes (batch_coulomb).
  alignas(64) double nx[kBatch], ny[kBatch], nz[kBatch], fn[kBatch], slide[kBatch];  // normal, f_n, 1 if sliding
  alignas(64) double sx[kBatch], sy[kBatch], sz[kBatch];     // trial spring
  alignas(64) double tx[kBatch], ty[kBatch], tz[kBatch];     // trial tangential force
  alignas(64) double dx[kBatch], dy[kBatch], dz[kBatch];     // tangential velocity the dashpot sees
  alignas(64) double delta[kBatch];                          // overlap, 0 out of contact (sampled passes)
  // Sampled passes (≥ kSampleDissipation), for batch_dissipation: 1 in contact, δ̇ the normal dashpot saw.
  alignas(64) double on[kBatch], ddot[kBatch];
};

/// ξ_r = ξ' − v_t dt of lane k, the old spring rotated into the tangent plane (sliding_loss), with v_t
/// recomputed from the batch's inputs (contact_point_tangential) rather than kept by the law loop.
void rotated_spring(const Batch& b, std::size_t k, double dt, double xr[3]) {
  const double n[3] = {b.nx[k], b.ny[k], b.nz[k]}, dv[3] = {b.vx[k], b.vy[k], b.vz[k]};
  const double ai = b.arm_i[k], aj = b.arm_j[k];
  const double ws[3] = {ai * b.wix[k] + aj * b.wjx[k], ai * b.wiy[k] + aj * b.wjy[k], ai * b.wiz[k] + aj * b.wjz[k]};
  double vt[3];
  contact_point_tangential(dv, ws, n, vt);
  xr[0] = b.sx[k] - dt * vt[0], xr[1] = b.sy[k] - dt * vt[1], xr[2] = b.sz[k] - dt * vt[2];
}

/// Running counts of the law loop (integers: a floating-point sum would be an ordered reduction, which
/// blocks vectorisation).
struct Counts {
  std::size_t contacts = 0, sliding = 0, tension = 0;
};

/// The particle arrays the pair loop reads. u and q are what the dashpots see (the predicted
/// velocities, engine.h), v and w advance the springs (mid-step).
struct PairInputs {
  const std::uint32_t* pi;
  const std::uint32_t* pj;
  const std::uint8_t* code;
  const Vec3* shift;
  const Vec3 *x, *u, *v, *w, *q;
  const double* a;
};

/// State of particle i of a row, kept in registers while the row lasts.
struct RowState {
  Vec3 x, u, v, w, q;
  double a;
};

/// Loads the state of particle i that the kernel needs (velocities and spins only where they are used).
template <bool kFriction, bool kDashpotT>
RowState row_state(const PairInputs& in, std::uint32_t i) {
  RowState r{in.x[i], in.u[i], {}, {}, {}, in.a[i]};
  if constexpr (kFriction) r.v = in.v[i], r.w = in.w[i];
  if constexpr (kDashpotT) r.q = in.q[i];
  return r;
}

/// Scalar gather of the pairs e0 … e0+m−1 into the batch. Pairs come row by row (sorted by i), so the
/// state of i is loaded once per row and only j's is loaded per pair.
template <bool kFriction, bool kDashpotT>
void batch_gather(const PairInputs& in, std::size_t e0, std::size_t m, Batch& b) {
  std::uint32_t i_row = in.pi[e0];
  RowState r = row_state<kFriction, kDashpotT>(in, i_row);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t e = e0 + k;
    const std::uint32_t i = in.pi[e], j = in.pj[e];
    if (i != i_row) r = row_state<kFriction, kDashpotT>(in, i_row = i);
    const Vec3 l = r.x - in.x[j] + in.shift[in.code[e]], du = r.u - in.u[j];
    b.lx[k] = l.x, b.ly[k] = l.y, b.lz[k] = l.z;
    b.ul[k] = dot(du, l);  // one store instead of three where only the normal dashpot needs u
    if constexpr (kDashpotT) b.ux[k] = du.x, b.uy[k] = du.y, b.uz[k] = du.z;
    b.ai[k] = r.a, b.aj[k] = in.a[j];
    if constexpr (kFriction) {
      const Vec3 dv = r.v - in.v[j], wj = in.w[j];
      b.vx[k] = dv.x, b.vy[k] = dv.y, b.vz[k] = dv.z;
      b.wix[k] = r.w.x, b.wiy[k] = r.w.y, b.wiz[k] = r.w.z;
      b.wjx[k] = wj.x, b.wjy[k] = wj.y, b.wjz[k] = wj.z;
    }
    if constexpr (kDashpotT) {
      const Vec3 qj = in.q[j];
      b.qix[k] = r.q.x, b.qiy[k] = r.q.y, b.qiz[k] = r.q.z;
      b.qjx[k] = qj.x, b.qjy[k] = qj.y, b.qjz[k] = qj.z;
    }
  }
}

/// The tangential law of lane k without the Coulomb limit (the trial spring and force, contact_law.h),
/// which adds f_t to `fc` and keeps what batch_coulomb needs; returns 1 if the lane slides. Inline
/// part of the vectorised law loop.
template <bool kDashpotT, bool kWriteHistory>
double lane_tangential(const ContactParams& p, double dt, std::size_t k, const double n[3], double fn, double on,
                       double delta, const double sp[3], double sn, double rescale, double* __restrict spring,
                       Batch& __restrict b, double fc[3]) {
  const double arm_i = b.ai[k] - 0.5 * delta, arm_j = b.aj[k] - 0.5 * delta;  // contact mid-overlap
  const double dv[3] = {b.vx[k], b.vy[k], b.vz[k]};
  const double ws[3] = {arm_i * b.wix[k] + arm_j * b.wjx[k], arm_i * b.wiy[k] + arm_j * b.wjy[k],
                        arm_i * b.wiz[k] + arm_j * b.wjz[k]};
  double vt[3], vt_d[3] = {0.0, 0.0, 0.0}, xi[3], ft[3];
  contact_point_tangential(dv, ws, n, vt);
  if constexpr (kDashpotT) {
    const double wd[3] = {arm_i * b.qix[k] + arm_j * b.qjx[k], arm_i * b.qiy[k] + arm_j * b.qjy[k],
                          arm_i * b.qiz[k] + arm_j * b.qjz[k]};
    const double du[3] = {b.ux[k], b.uy[k], b.uz[k]};
    contact_point_tangential(du, wd, n, vt_d);
    b.dx[k] = vt_d[0], b.dy[k] = vt_d[1], b.dz[k] = vt_d[2];
  }
  spring_force(p, n, vt, vt_d, dt, sn, rescale, sp, xi, ft);
  const double slide = on * is_sliding(p, fn, ft);
  if constexpr (kWriteHistory)
    for (int d = 0; d < 3; ++d) spring[3 * k + d] = on * xi[d];  // an open contact forgets its spring
  for (int d = 0; d < 3; ++d) ft[d] *= on;
  b.nx[k] = n[0], b.ny[k] = n[1], b.nz[k] = n[2], b.fn[k] = fn, b.slide[k] = slide;
  b.sx[k] = xi[0], b.sy[k] = xi[1], b.sz[k] = xi[2], b.tx[k] = ft[0], b.ty[k] = ft[1], b.tz[k] = ft[2];
  for (int d = 0; d < 3; ++d) fc[d] += ft[d];
  b.cx[k] = n[1] * ft[2] - n[2] * ft[1];
  b.cy[k] = n[2] * ft[0] - n[0] * ft[2];
  b.cz[k] = n[0] * ft[1] - n[1] * ft[0];
  b.arm_i[k] = arm_i, b.arm_j[k] = arm_j;
  return slide;
}

/// The contact laws for the batch: a branch-free loop over contiguous arrays that vectorises. `spring`
/// holds the springs of the batch's pairs as flat (x, y, z) triples. The __restrict parameters tell the
/// vectoriser that the batch and the springs do not overlap. Returns the number of sliding lanes, whose
/// Coulomb limit batch_coulomb then applies (the loop is bound by divisions and square roots, and the
/// limit's |f_t| is needed only where it slides).
template <bool kFriction, bool kDashpotT, bool kWriteHistory, int kSample>
std::size_t batch_law(const ContactParams& p, double dt, std::size_t m, double* __restrict spring,
                      Batch& __restrict b, Counts& cnt, ContactSample* smp) {
  std::size_t n_contacts = 0, n_sliding = 0, n_tension = 0;
  double e_normal = 0;  // Σ ½ k_n δ² (sampled passes only: the ordered sum does not vectorise)
  for (std::size_t k = 0; k < m; ++k) {
    const double l[3] = {b.lx[k], b.ly[k], b.lz[k]};
    const double r2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
    const double sum = b.ai[k] + b.aj[k];
    const double on = static_cast<double>(r2 < sum * sum);  // 1 in contact, else 0 (mask, no branch)
    const double r = std::sqrt(r2);
    double sp[3] = {0.0, 0.0, 0.0}, sn = 0.0, rescale = 0.0, inv_r;
    if constexpr (kFriction) {
      // One division serves 1/r and the spring's rescale factor (spring_rescale): with q = |ξ|² r² and
      // D = q − (ξ·l)² = r² (|ξ|² − (ξ·n)²), 1/(r D) gives 1/r = D/(r D) and |ξ|²/|proj|² = q r/(r D).
      for (int d = 0; d < 3; ++d) sp[d] = spring[3 * k + d];
      const double q = max_of(sp[0] * sp[0] + sp[1] * sp[1] + sp[2] * sp[2], 1e-200) * r2;
      const double sl = sp[0] * l[0] + sp[1] * l[1] + sp[2] * l[2];
      const double D = max_of(q - sl * sl, 1e-30 * q), inv = 1.0 / (r * D);
      inv_r = D * inv;
      rescale = std::sqrt(q * (r * inv));
      sn = sl * inv_r;
    } else {
      inv_r = 1.0 / r;
    }
    const double n[3] = {l[0] * inv_r, l[1] * inv_r, l[2] * inv_r};  // unit normal from j to i
    const double delta = sum - r;                                    // overlap δ
    const double ddot = -b.ul[k] * inv_r;                             // δ̇ = −(u_i − u_j)·n
    const double fn = on * normal_force(p, delta, ddot);
    n_contacts += static_cast<std::size_t>(on);
    n_tension += static_cast<std::size_t>(fn < 0.0);
    double fc[3] = {fn * n[0], fn * n[1], fn * n[2]};
    if constexpr (kFriction)
      n_sliding += static_cast<std::size_t>(
          lane_tangential<kDashpotT, kWriteHistory>(p, dt, k, n, fn, on, delta, sp, sn, rescale, spring, b, fc));
    b.fx[k] = fc[0], b.fy[k] = fc[1], b.fz[k] = fc[2];
    // Sampled passes keep what batch_dissipation needs. Stores only: a product used a second time here
    // would change how the compiler fuses the force's multiply–adds, and the force of a sampled pass
    // must be the same, bit for bit, as an unsampled one's.
    if constexpr (kSample >= kSampleDissipation) {
      b.on[k] = on, b.ddot[k] = ddot, b.fn[k] = fn;
      b.delta[k] = on * delta;
    }
    if constexpr (kSample >= kSampleEnergy) {
      const double d_on = on * delta;
      e_normal += 0.5 * p.k_n * d_on * d_on;
      if constexpr (!kFriction) b.nx[k] = n[0], b.ny[k] = n[1], b.nz[k] = n[2];
    }
  }
  if constexpr (kSample >= kSampleEnergy) smp->elastic_normal += e_normal;
  cnt.contacts += n_contacts;
  cnt.sliding += n_sliding;
  cnt.tension += n_tension;
  return n_sliding;
}

/// The Coulomb limit (contact_law.h, coulomb_limit) for the sliding lanes of the batch, which the law
/// loop left at their trial force: the force, the torque factor and the spring at the cone (and, in
/// sampled passes, the energy the cut took, contact_law.h sliding_loss).
template <bool kDashpotT, bool kWriteHistory, int kSample>
double batch_coulomb(const ContactParams& p, double dt, std::size_t m, double* spring, Batch& b) {
  double loss = 0;
  for (std::size_t k = 0; k < m; ++k) {
    if (b.slide[k] == 0.0) continue;
    const double n[3] = {b.nx[k], b.ny[k], b.nz[k]}, fn = b.fn[k];
    const double xi[3] = {b.sx[k], b.sy[k], b.sz[k]}, ft[3] = {b.tx[k], b.ty[k], b.tz[k]};
    double vt_d[3] = {0.0, 0.0, 0.0}, f[3], s[3];
    if constexpr (kDashpotT) vt_d[0] = b.dx[k], vt_d[1] = b.dy[k], vt_d[2] = b.dz[k];
    coulomb_limit(p, fn, vt_d, xi, ft, f, s);
    if constexpr (kSample >= kSampleDissipation) {
      double xr[3];
      rotated_spring(b, k, dt, xr);
      loss += sliding_loss(p.k_t, xi, xr, s);
    }
    if constexpr (kWriteHistory)
      for (int d = 0; d < 3; ++d) spring[3 * k + d] = s[d];
    b.fx[k] = fn * n[0] + f[0], b.fy[k] = fn * n[1] + f[1], b.fz[k] = fn * n[2] + f[2];
    b.cx[k] = n[1] * f[2] - n[2] * f[1];
    b.cy[k] = n[2] * f[0] - n[0] * f[2];
    b.cz[k] = n[0] * f[1] - n[1] * f[0];
  }
  return loss;
}

/// The dashpots' power of the batch (contact_law.h normal_dashpot_power, + γ_t |v_t|² with a tangential
/// dashpot) and the loss of the springs that opening contacts forgot (sliding_loss with ξ = 0), added
/// to `smp`; 8 partial sums so that the loop vectorises (an ordered sum would not).
template <bool kFriction, bool kDashpotT>
void batch_dissipation(const ContactParams& p, double dt, std::size_t m, const Batch& b, ContactSample* smp) {
  double pw[8] = {0, 0, 0, 0, 0, 0, 0, 0}, loss[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  auto lane = [&](std::size_t k, int l) {
    double q = b.on[k] * normal_dashpot_power(p, b.delta[k], b.ddot[k], b.fn[k]);
    if constexpr (kDashpotT) q += b.on[k] * p.gamma_t * (b.dx[k] * b.dx[k] + b.dy[k] * b.dy[k] + b.dz[k] * b.dz[k]);
    pw[l] += q;
    if constexpr (kFriction) {
      const double xt[3] = {b.sx[k], b.sy[k], b.sz[k]}, zero[3] = {0, 0, 0};
      double xr[3];
      rotated_spring(b, k, dt, xr);
      loss[l] += (1.0 - b.on[k]) * sliding_loss(p.k_t, xt, xr, zero);
    }
  };
  std::size_t k = 0;
  for (; k + 8 <= m; k += 8)
    for (int l = 0; l < 8; ++l) lane(k + l, l);
  for (; k < m; ++k) lane(k, 0);
  auto sum8 = [](const double a[8]) { return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7])); };
  smp->dashpot_power += sum8(pw);
  if constexpr (kFriction) smp->sliding_loss += sum8(loss);
}

/// Adds the batch's forces and torques into both particles of each pair (Newton's third law). Pairs
/// come row by row (sorted by i), so the sums for i stay in registers while i repeats and are written
/// once per row; j differs from pair to pair.
template <bool kFriction, int kSample>
void batch_scatter(const Batch& b, const std::uint32_t* pi, const std::uint32_t* pj, std::size_t m, Vec3* f,
                   Vec3* t, ContactSample* smp) {
  std::uint32_t i_run = pi[0];
  Vec3 f_run{}, t_run{};
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t i = pi[k], j = pj[k];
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
      const Vec3 nxf{b.cx[k], b.cy[k], b.cz[k]};
      t_run += (-b.arm_i[k]) * nxf;  // (−arm_i n) × f_t
      t[j] += (-b.arm_j[k]) * nxf;   // (arm_j n) × (−f_t)
    }
    if constexpr (kSample >= kSampleStress) {
      // f ⊗ (x_i − x^c) = arm_i f ⊗ n for i; for j the force −f and the arm −arm_j n give arm_j f ⊗ n.
      const double fv[3] = {b.fx[k], b.fy[k], b.fz[k]}, nv[3] = {b.nx[k], b.ny[k], b.nz[k]};
      const double hd = 0.5 * b.delta[k];
      add_sym_outer(smp->stress, i, fv, nv, b.ai[k] - hd);
      add_sym_outer(smp->stress, j, fv, nv, b.aj[k] - hd);
    }
  }
  f[i_run] += f_run;
  if constexpr (kFriction) t[i_run] += t_run;
}

}  // namespace

// Three passes per batch of pairs: a scalar gather of both particles' state into contiguous arrays, a
// branch-free law loop over them that vectorises, and a scalar scatter of the results into both
// particles (Newton's third law), which cannot vectorise because pairs share particles. kDashpotT: the
// scene has a tangential dashpot (γ_t > 0) and with it the predicted angular velocities; without it
// both are skipped (γ_t v_t = 0, so the result is the same).
template <bool kFriction, bool kDashpotT, bool kWriteHistory, int kSample>
void pair_kernel(System& s, double dt, StepCounters& c, ContactSample* smp) {
  Particles& P = s.particles;
  const ContactParams p = s.params;
  Vec3 shift[27];  // image shifts by code
  for (std::uint8_t k = 0; k < 27; ++k) shift[k] = s.list.shift(k);
  // Dashpots see the predicted velocities when the engine provides them (damped scenes), else the same ones.
  const auto& u = P.velocity_pred.size() == P.size() ? P.velocity_pred : P.velocity;
  const auto& q = P.omega_pred.size() == P.size() ? P.omega_pred : P.omega;
  const PairInputs in{s.list.first().data(), s.list.partner().data(), s.list.shift_code().data(), shift,
                      P.position.data(), u.data(), P.velocity.data(), P.omega.data(), q.data(), P.radius.data()};
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "springs are read as flat (x, y, z) triples");
  double* spring = kFriction && !s.pair_spring.empty() ? &s.pair_spring.edit()[0].x : nullptr;
  const std::size_t n_pairs = s.list.n_pairs();
  static thread_local Batch b;  // reused, no allocation
  Counts cnt;
  for (std::size_t e0 = 0; e0 < n_pairs; e0 += kBatch) {
    const std::size_t m = std::min(kBatch, n_pairs - e0);
    batch_gather<kFriction, kDashpotT>(in, e0, m, b);
    double* batch_spring = spring ? spring + 3 * e0 : nullptr;
    if (batch_law<kFriction, kDashpotT, kWriteHistory, kSample>(p, dt, m, batch_spring, b, cnt, smp) > 0)
      if constexpr (kFriction) {
        const double loss = batch_coulomb<kDashpotT, kWriteHistory, kSample>(p, dt, m, batch_spring, b);
        if constexpr (kSample >= kSampleDissipation) smp->sliding_loss += loss;
      }
    if constexpr (kSample >= kSampleDissipation) batch_dissipation<kFriction, kDashpotT>(p, dt, m, b, smp);
    if constexpr (kFriction && kSample >= kSampleEnergy)  // the springs as the pass leaves them
      if (batch_spring)
        for (std::size_t k = 0; k < 3 * m; ++k) smp->elastic_tangential += 0.5 * p.k_t * batch_spring[k] * batch_spring[k];
    batch_scatter<kFriction, kSample>(b, in.pi + e0, in.pj + e0, m, P.force.data(),
                                      kFriction ? P.torque.data() : nullptr, smp);
  }
  c.n_contacts += cnt.contacts;
  c.n_sliding += cnt.sliding;
  c.n_tension += cnt.tension;
}

template <bool kFriction, bool kWriteHistory, int kSample>
bool pair_forces(System& s, double dt, StepCounters& c, double half_kick, ContactSample* smp) {
  if constexpr (kHaveAvx512PairKernel) {  // sets forces (and torques) itself, and kicks, if it pays
    const bool fits = !kFriction || (s.params.gamma_t == 0.0 && s.pair_spring.size() == s.list.n_pairs());
    if (fits && pair_forces_avx512<kFriction, kWriteHistory, kSample>(s, dt, c, half_kick, smp)) return half_kick > 0;
  }
  // The batched kernel adds into the particles.
  for (auto& f : s.particles.force) f = Vec3{};
  if constexpr (kFriction)
    for (auto& t : s.particles.torque) t = Vec3{};
  if constexpr (kFriction) {
    if (s.params.gamma_t != 0.0) pair_kernel<true, true, kWriteHistory, kSample>(s, dt, c, smp);
    else pair_kernel<true, false, kWriteHistory, kSample>(s, dt, c, smp);
  } else {
    pair_kernel<false, false, kWriteHistory, kSample>(s, dt, c, smp);
  }
  return false;  // the batched kernel leaves the kick to the caller
}

namespace {

/// A wall contact's dissipation in a sampled pass: the dashpots' power (contact_law.h
/// normal_dashpot_power, + γ_t |u_t|²) and, with friction, the loss of the spring that went from `old`
/// (before the pass) to `now` (after it) through the trial spring, recomputed here (sliding_loss).
/// Out of line so that the force's own arithmetic is compiled as in an unsampled pass (a product
/// shared with this code would change how its multiply–adds are fused).
[[gnu::noinline]] void wall_dissipation(const ContactParams& p, double delta, double delta_dot, double f_n,
                                        const double n[3], const double vt[3], const double ut[3], double dt,
                                        const double old[3], const double now[3], bool friction, ContactSample* smp) {
  smp->dashpot_power += normal_dashpot_power(p, delta, delta_dot, f_n);
  if (!friction) return;
  smp->dashpot_power += p.gamma_t * (ut[0] * ut[0] + ut[1] * ut[1] + ut[2] * ut[2]);
  const double s2 = old[0] * old[0] + old[1] * old[1] + old[2] * old[2];
  const double sn = old[0] * n[0] + old[1] * n[1] + old[2] * n[2];
  double xi[3], trial_force[3], xr[3];
  spring_force(p, n, vt, ut, dt, sn, spring_rescale(s2, sn * sn), old, xi, trial_force);
  for (int d = 0; d < 3; ++d) xr[d] = xi[d] - dt * vt[d];  // ξ_r = ξ' − v_t dt
  smp->sliding_loss += sliding_loss(p.k_t, xi, xr, now);
}

}  // namespace

template <bool kFriction, bool kWriteHistory, int kSample>
void wall_forces(System& s, double dt, StepCounters& c, ContactSample* smp) {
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
        if constexpr (kFriction && kSample >= kSampleDissipation)  // the spring an opening contact forgets
          smp->sliding_loss += 0.5 * p.k_t * norm2(s.wall_spring[wi][i]);
        if constexpr (kFriction && kWriteHistory) s.wall_spring[wi][i] = Vec3{};
        continue;
      }
      Vec3 dv = P.velocity[i], du = pred ? P.velocity_pred[i] : P.velocity[i];
      dv[ax] -= wall.velocity;
      du[ax] -= wall.velocity_pred;
      const double fn = normal_force(p, delta, -dot(du, nrm));
      if constexpr (kSample >= kSampleEnergy) smp->elastic_normal += 0.5 * p.k_n * delta * delta;
      ++c.n_wall_contacts;
      if (fn < 0) ++c.n_tension;
      Vec3 fc = fn * nrm;
      if constexpr (kFriction) {
        const double arm = P.radius[i] - 0.5 * delta;
        const Vec3 vc = dv - cross(arm * P.omega[i], nrm);
        const Vec3 uc = du - cross(arm * (P.omega_pred.size() == P.size() ? P.omega_pred[i] : P.omega[i]), nrm);
        const Vec3 vt = vc - dot(vc, nrm) * nrm, ut = uc - dot(uc, nrm) * nrm;
        const double nn[3] = {nrm.x, nrm.y, nrm.z}, vv[3] = {vt.x, vt.y, vt.z}, uu[3] = {ut.x, ut.y, ut.z};
        const double old[3] = {s.wall_spring[wi][i].x, s.wall_spring[wi][i].y, s.wall_spring[wi][i].z};
        double sp[3] = {old[0], old[1], old[2]}, ft[3];
        c.n_sliding += tangential_law(p, nn, vv, uu, fn, dt, sp, ft) > 0.5;
        if constexpr (kSample >= kSampleDissipation)
          wall_dissipation(p, delta, -dot(du, nrm), fn, nn, vv, uu, dt, old, sp, true, smp);
        if constexpr (kWriteHistory) s.wall_spring[wi][i] = {sp[0], sp[1], sp[2]};
        if constexpr (kSample >= kSampleEnergy) smp->elastic_tangential += 0.5 * p.k_t * norm2(s.wall_spring[wi][i]);
        const Vec3 f_t{ft[0], ft[1], ft[2]};
        fc += f_t;
        P.torque[i] -= arm * cross(nrm, f_t);
      }
      if constexpr (!kFriction && kSample >= kSampleDissipation)
        wall_dissipation(p, delta, -dot(du, nrm), fn, nullptr, nullptr, nullptr, dt, nullptr, nullptr, false, smp);
      P.force[i] += fc;
      f_wall -= fc[ax];
      if constexpr (kSample >= kSampleStress) {  // x_i − x^c = (a_i − δ/2) n, as for a pair
        const double fv[3] = {fc.x, fc.y, fc.z}, nv[3] = {nrm.x, nrm.y, nrm.z};
        add_sym_outer(smp->stress, i, fv, nv, P.radius[i] - 0.5 * delta);
      }
    }
    wall.force = f_wall;
  }
}

#define GW_INSTANTIATE(F, W, S)                                                          \
  template bool pair_forces<F, W, S>(System&, double, StepCounters&, double, ContactSample*); \
  template void wall_forces<F, W, S>(System&, double, StepCounters&, ContactSample*);
#define GW_INSTANTIATE_ALL(S) \
  GW_INSTANTIATE(false, false, S) GW_INSTANTIATE(false, true, S) GW_INSTANTIATE(true, false, S) GW_INSTANTIATE(true, true, S)
GW_INSTANTIATE_ALL(kSampleNone)
GW_INSTANTIATE_ALL(kSampleDissipation)
GW_INSTANTIATE_ALL(kSampleEnergy)
GW_INSTANTIATE_ALL(kSampleStress)
#undef GW_INSTANTIATE_ALL
#undef GW_INSTANTIATE

}  // namespace gw::dem
