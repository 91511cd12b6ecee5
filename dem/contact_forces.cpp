#include "dem/contact_forces.h"

#include <algorithm>

#include "dem/contact_law.h"
#include "dem/contact_point.h"
#include "dem/hertz_mindlin_law.h"
#include "dem/lanes.h"
#include "dem/pair_kernel_avx512.h"

namespace gw::dem {
namespace {

/// Pairs per batch: the batch arrays (54 × 64 doubles = 28 kB) stay in L1. A multiple of every lane
/// count (2, 4, 8), so that the law loop runs on whole vectors.
constexpr std::size_t kBatch = 64;
static_assert(kBatch % DoubleLanes::size() == 0, "the batch holds whole vectors");
static_assert(kBatch == PairSprings::kBatchWidth, "one block of batch-order springs per batch");

/// Per-batch inputs and results, structure of arrays. The gather loop fills the inputs from the
/// particle arrays with scalar loads, the law loop reads and writes only contiguous arrays, one vector
/// of pairs at a time (aligned loads; gathers are slow on the reference machines: a hand-timed loop of
/// 9 gathered doubles per pair took 6.7 ns per pair with vgatherdpd, 3.5 ns with scalar loads), the
/// scatter loop adds the results into the particles. The springs stay in batch order between steps
/// (pair_springs.h): the law loop loads and stores them as vectors.
struct Batch {
  alignas(64) double lx[kBatch], ly[kBatch], lz[kBatch];     // branch vector x_i − x_j (+ image shift)
  alignas(64) double ul[kBatch];                             // (u_i − u_j)·l (the normal dashpot's input)
  alignas(64) double ux[kBatch], uy[kBatch], uz[kBatch];     // u_i − u_j (tangential dashpot only)
  alignas(64) double ai[kBatch], aj[kBatch];                 // radii
  alignas(64) double vx[kBatch], vy[kBatch], vz[kBatch];     // v_i − v_j (mid-step: advances the springs)
  alignas(64) double wix[kBatch], wiy[kBatch], wiz[kBatch], wjx[kBatch], wjy[kBatch], wjz[kBatch];  // ω
  alignas(64) double qix[kBatch], qiy[kBatch], qiz[kBatch], qjx[kBatch], qjy[kBatch], qjz[kBatch];  // pred. ω
  alignas(64) double px[kBatch], py[kBatch], pz[kBatch];     // the stored springs (sampled, read-only passes)
  alignas(64) double fx[kBatch], fy[kBatch], fz[kBatch];     // force on i
  alignas(64) double cx[kBatch], cy[kBatch], cz[kBatch];     // n × f_t (the torques are −arm n × f_t)
  alignas(64) double arm_i[kBatch], arm_j[kBatch];           // lever arms (common/contact_geometry.h)
  alignas(64) double ox[kBatch], oy[kBatch], oz[kBatch];     // the new springs
  // Sampled passes only, for batch_sample.
  alignas(64) double nx[kBatch], ny[kBatch], nz[kBatch];     // normal (stress)
  alignas(64) double delta[kBatch];                          // overlap, 0 out of contact
  alignas(64) double on[kBatch], ddot[kBatch], fn[kBatch];   // 1 in contact, δ̇ the normal dashpot saw, f_n
  alignas(64) double sx[kBatch], sy[kBatch], sz[kBatch];     // trial spring ξ'
  alignas(64) double tx[kBatch], ty[kBatch], tz[kBatch];     // tangential velocity that advanced it
  alignas(64) double dx[kBatch], dy[kBatch], dz[kBatch];     // tangential velocity the dashpot saw
};

/// Loads and stores of the spring blocks (batch order, pair_springs.h), aligned to a double only.
constexpr stdx::element_aligned_tag kAny{};

/// Running counts of the law loop.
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

/// Scalar gather of the pairs e0 … e0+m−1 into the batch, and lanes m … m_pad−1 filled with pairs out
/// of contact (l = (1 m, 0, 0), zero radii and velocities; their springs are zero, pair_springs.h),
/// which give zero forces, springs and sums. Pairs come row by row (sorted by i), so the state of i is loaded once per row.
template <bool kFriction, bool kDashpotT>
void batch_gather(const PairInputs& in, std::size_t e0, std::size_t m, std::size_t m_pad, Batch& b) {
  std::uint32_t i_row = in.pi[e0];
  RowState r = row_state<kFriction, kDashpotT>(in, i_row);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t e = e0 + k;
    const std::uint32_t i = in.pi[e], j = in.pj[e];
    if (i != i_row) r = row_state<kFriction, kDashpotT>(in, i_row = i);
    const Vec3 l = pair_branch(r.x, in.x[j], in.shift[in.code[e]]), du = r.u - in.u[j];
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
  for (std::size_t k = m; k < m_pad; ++k) {
    // An open contact of unit length between radii 1/4: every law's quantities stay finite there.
    b.lx[k] = 1.0, b.ly[k] = b.lz[k] = b.ul[k] = 0.0;
    b.ai[k] = b.aj[k] = 0.25;
    double* zero[] = {b.ux, b.uy, b.uz, b.vx, b.vy, b.vz, b.wix, b.wiy, b.wiz, b.wjx, b.wjy, b.wjz,
                      b.qix, b.qiy, b.qiz, b.qjx, b.qjy, b.qjz};
    for (double* z : zero) z[k] = 0.0;
  }
}

/// The law for the W pairs of lanes k … k+W−1 (W = V's lane count): normal force, and with friction the
/// tangential law (Law, contact_law.h) with the geometry of contact_point.h. Reads and writes the batch
/// and the batch's block of springs `sb` (batch order, pair_springs.h; written with kWriteHistory).
/// Sampled passes store what batch_sample needs: stores only, so that the force's arithmetic
/// (and how the compiler fuses its multiply–adds) is the same, bit for bit, as in an unsampled pass.
template <class Law, class V, bool kFriction, bool kDashpotT, bool kWriteHistory, int kSample>
GW_LANE_INLINE void lanes_law(const ContactParams& p, const V& dt, std::size_t k, double* sb, Batch& b,
                              Counts& cnt) {
  const Vec3Of<V> l = load3<V>(b.lx, b.ly, b.lz, k);
  const V ai = load<V>(b.ai + k), aj = load<V>(b.aj + k);
  const V r2 = dot(l, l), sum = ai + aj;
  const Mask<V> on = r2 < sum * sum;
  const V r = sqrt_of(r2);
  V inv_r, sn(0.0), rescale(0.0);
  Vec3Of<V> sp{V(0.0), V(0.0), V(0.0)};
  if constexpr (kFriction) {
    // One division serves 1/r and the spring's rescale factor (spring_rescale): with q = |ξ|² r² and
    // D = q − (ξ·l)² = r² (|ξ|² − (ξ·n)²), 1/(r D) gives 1/r = D/(r D) and |ξ|²/|proj|² = q r/(r D).
    sp = {load<V>(sb + k, kAny), load<V>(sb + kBatch + k, kAny), load<V>(sb + 2 * kBatch + k, kAny)};
    if constexpr (kSample >= kSampleEnergy && !kWriteHistory) store3(sp, b.px, b.py, b.pz, k);
    const V q = max_of(dot(sp, sp), V(kSpringFloor2)) * r2, sl = dot(sp, l);
    const V D = max_of(q - sl * sl, V(kProjectionFloor) * q), inv = V(1.0) / (r * D);
    inv_r = D * inv;
    rescale = sqrt_of(q * (r * inv));
    sn = sl * inv_r;
  } else {
    inv_r = V(1.0) / r;
  }
  const Vec3Of<V> n = inv_r * l;                       // unit normal from j to i
  const V delta = sum - r;                             // overlap δ
  const V ddot = -load<V>(b.ul + k) * inv_r;           // δ̇ = −(u_i − u_j)·n
  const auto law = Law::at(p, ai, aj, delta);          // what the law needs of this contact
  const V fn = select(on, Law::normal(p, law, delta, ddot), V(0.0));
  cnt.contacts += count(on);
  cnt.tension += count(fn < V(0.0));
  Vec3Of<V> fc = fn * n;
  if constexpr (kFriction) {
    const V arm_i = pair_lever_arm(ai, delta), arm_j = pair_lever_arm(aj, delta);
    const Vec3Of<V> vt = tangential_velocity(
        load3<V>(b.vx, b.vy, b.vz, k),
        pair_spin(arm_i, load3<V>(b.wix, b.wiy, b.wiz, k), arm_j, load3<V>(b.wjx, b.wjy, b.wjz, k)), n);
    Vec3Of<V> vt_d{V(0.0), V(0.0), V(0.0)};
    if constexpr (kDashpotT)
      vt_d = tangential_velocity(
          load3<V>(b.ux, b.uy, b.uz, k),
          pair_spin(arm_i, load3<V>(b.qix, b.qiy, b.qiz, k), arm_j, load3<V>(b.qjx, b.qjy, b.qjz, k)), n);
    const SpringTrial<V> t = Law::tangential_trial(p, law, n, vt, vt_d, dt, sn, rescale, sp);
    const Mask<V> slide = on && is_sliding(p, fn, t.ft);
    const Vec3Of<V> zero{V(0.0), V(0.0), V(0.0)};
    Vec3Of<V> ft = select(on, t.ft, zero), s = select(on, t.xi, zero);  // an open contact forgets its spring
    if (any_of(slide)) Law::coulomb(p, law, fn, vt_d, t, slide, ft, s);  // the cap's 1/sqrt only where needed
    cnt.sliding += count(slide);
    fc = fc + ft;
    store3(cross(n, ft), b.cx, b.cy, b.cz, k);
    if constexpr (kSample >= kSampleDissipation) store3(s, b.ox, b.oy, b.oz, k);
    if constexpr (kWriteHistory)
      store(s.x, sb + k, kAny), store(s.y, sb + kBatch + k, kAny), store(s.z, sb + 2 * kBatch + k, kAny);
    store(arm_i, b.arm_i + k), store(arm_j, b.arm_j + k);
    if constexpr (kSample >= kSampleDissipation) {
      store3(t.xi, b.sx, b.sy, b.sz, k), store3(vt, b.tx, b.ty, b.tz, k);
      if constexpr (kDashpotT) store3(vt_d, b.dx, b.dy, b.dz, k);
    }
  }
  store3(fc, b.fx, b.fy, b.fz, k);
  if constexpr (kSample >= kSampleDissipation) {
    store(select(on, V(1.0), V(0.0)), b.on + k), store(ddot, b.ddot + k), store(fn, b.fn + k);
    store(select(on, delta, V(0.0)), b.delta + k);
  }
  if constexpr (kSample >= kSampleStress) store3(n, b.nx, b.ny, b.nz, k);
}

/// The sums of a sampled pass over the batch's lanes (contact_sample.h): the dashpots' power
/// (normal_dashpot_power, + γ_t |v_t|² with a tangential dashpot), the sliding loss of every lane
/// (sliding_loss: zero where the spring sticks, the cut where it slides, the forgotten spring where the
/// contact opens), and at kSampleEnergy the elastic energies of the springs as the pass leaves them.
template <class Law, class V, bool kFriction, bool kDashpotT, bool kWriteHistory, int kSample>
void batch_sample(const ContactParams& p, double dt, std::size_t m_pad, const Batch& b, ContactSample* smp) {
  constexpr std::size_t W = lane_count<V>();
  V power(0.0), loss(0.0), e_n(0.0), e_t(0.0);
  for (std::size_t k = 0; k < m_pad; k += W) {
    const V on = load<V>(b.on + k), delta = load<V>(b.delta + k), ddot = load<V>(b.ddot + k);
    const V ai = load<V>(b.ai + k), aj = load<V>(b.aj + k);
    const auto law = Law::at(p, ai, aj, delta);
    // The normal dashpot's power: the force beyond the spring, times δ̇ (normal_dashpot_power).
    V q = on * ((load<V>(b.fn + k) - Law::elastic_normal(p, law, delta)) * ddot);
    if constexpr (kDashpotT) {
      const Vec3Of<V> vd = load3<V>(b.dx, b.dy, b.dz, k);
      q = q + on * Law::tangential_damping(p, law) * dot(vd, vd);
    }
    power = power + q;
    if constexpr (kFriction) {
      const Vec3Of<V> xt = load3<V>(b.sx, b.sy, b.sz, k), now = load3<V>(b.ox, b.oy, b.oz, k);
      const Vec3Of<V> xr = xt - Law::spring_step(law, V(dt)) * load3<V>(b.tx, b.ty, b.tz, k);  // ξ_r = ξ' − v_t dt
      // The spring's energy factor at the overlap it had: this step's, or for a contact that just
      // opened (δ stored as 0) the last step's, δ − δ̇ dt.
      const V h = Law::spring_energy(p, ai, aj, max_of(delta, V(-dt) * ddot));
      loss = loss + sliding_loss_h(h, xt, xr, now);
      if constexpr (Law::kVaryingSpring) {
        // The energy factor's own change over the step (overlap δ − δ̇ dt before it) acting on the
        // rotated old spring: energy that appears without work (hertz_mindlin_law.h).
        const V h_prev = Law::spring_energy(p, ai, aj, delta - V(dt) * ddot);
        loss = loss - on * (h - h_prev) * dot(xr, xr);
      }
    }
    if constexpr (kSample >= kSampleEnergy) {
      e_n = e_n + Law::normal_energy(p, law, delta);
      if constexpr (kFriction) {
        const Vec3Of<V> sp = kWriteHistory ? load3<V>(b.ox, b.oy, b.oz, k) : load3<V>(b.px, b.py, b.pz, k);
        e_t = e_t + Law::spring_energy(p, ai, aj, delta) * dot(sp, sp);
      }
    }
  }
  smp->dashpot_power += sum_of(power);
  if constexpr (kFriction) smp->sliding_loss += sum_of(loss);
  if constexpr (kSample >= kSampleEnergy) {
    smp->elastic_normal += sum_of(e_n);
    if constexpr (kFriction) smp->elastic_tangential += sum_of(e_t);
  }
}

/// Adds the batch's forces and torques into both particles of each pair (Newton's third law). Pairs come row by row (sorted by i), so the sums for i stay in registers while
/// i repeats and are written once per row; j differs from pair to pair.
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
      add_sym_outer(smp->stress, i, fv, nv, pair_lever_arm(b.ai[k], b.delta[k]));
      add_sym_outer(smp->stress, j, fv, nv, pair_lever_arm(b.aj[k], b.delta[k]));
    }
  }
  f[i_run] += f_run;
  if constexpr (kFriction) t[i_run] += t_run;
}

}  // namespace

// Three passes per batch of pairs: a scalar gather of both particles' state into contiguous arrays, the
// law on whole vectors of pairs (V = DoubleLanes, the build's widest vector; contact_law.h written once
// for it and for double), and a scalar scatter of the results into both particles (Newton's third law),
// which cannot vectorise because pairs share particles. kDashpotT: the scene has a tangential dashpot
// (γ_t > 0) and with it the predicted angular velocities; without it both are skipped (γ_t v_t = 0, so
// the result is the same).
template <class Law, class V, bool kFriction, bool kDashpotT, bool kWriteHistory, int kSample>
void pair_kernel(System& s, double dt, StepCounters& c, ContactSample* smp) {
  constexpr std::size_t W = lane_count<V>();
  Particles& P = s.particles;
  const ContactParams p = s.params;
  Vec3 shift[27];  // image shifts by code
  for (std::uint8_t k = 0; k < 27; ++k) shift[k] = s.list.shift(k);
  // Dashpots see the predicted velocities when the engine provides them (damped scenes), else the same ones.
  const auto& u = P.velocity_pred.size() == P.size() ? P.velocity_pred : P.velocity;
  const auto& q = P.omega_pred.size() == P.size() ? P.omega_pred : P.omega;
  // Springs in batch order; a list without springs (none allocated yet) reads zeros and keeps none.
  double* spring = kFriction && s.has_list_springs() ? s.pair_spring.batch_order(kWriteHistory) : nullptr;
  alignas(64) static thread_local double no_springs[3 * kBatch] = {};
  const PairInputs in{s.list.first().data(), s.list.partner().data(), s.list.shift_code().data(), shift,
                      P.position.data(), u.data(), P.velocity.data(), P.omega.data(), q.data(), P.radius.data()};
  const std::size_t n_pairs = s.list.n_pairs();
  static thread_local Batch b;  // reused, no allocation
  Counts cnt;
  const V dt_v(dt);
  for (std::size_t e0 = 0; e0 < n_pairs; e0 += kBatch) {
    const std::size_t m = std::min(kBatch, n_pairs - e0), m_pad = (m + W - 1) / W * W;
    batch_gather<kFriction, kDashpotT>(in, e0, m, m_pad, b);
    double* sb = spring ? spring + 3 * e0 : no_springs;  // the batch's block (e0 is a multiple of kBatch)
    if (spring || !kWriteHistory)
      for (std::size_t k = 0; k < m_pad; k += W)
        lanes_law<Law, V, kFriction, kDashpotT, kWriteHistory, kSample>(p, dt_v, k, sb, b, cnt);
    else
      for (std::size_t k = 0; k < m_pad; k += W)
        lanes_law<Law, V, kFriction, kDashpotT, false, kSample>(p, dt_v, k, sb, b, cnt);
    if constexpr (kSample >= kSampleDissipation)
      batch_sample<Law, V, kFriction, kDashpotT, kWriteHistory, kSample>(p, dt, m_pad, b, smp);
    batch_scatter<kFriction, kSample>(b, in.pi + e0, in.pj + e0, m, P.force.data(),
                                      kFriction ? P.torque.data() : nullptr, smp);
  }
  c.n_contacts += cnt.contacts;
  c.n_sliding += cnt.sliding;
  c.n_tension += cnt.tension;
}

/// The batched kernel with the law `Law`, its compile-time choices made from the scene's.
template <class Law, bool kFriction, bool kWriteHistory, int kSample>
void pair_kernel_for(System& s, double dt, StepCounters& c, ContactSample* smp) {
  using V = DoubleLanes;
  if constexpr (kFriction) {
    if (s.params.gamma_t != 0.0) pair_kernel<Law, V, true, true, kWriteHistory, kSample>(s, dt, c, smp);
    else pair_kernel<Law, V, true, false, kWriteHistory, kSample>(s, dt, c, smp);
  } else {
    pair_kernel<Law, V, false, false, kWriteHistory, kSample>(s, dt, c, smp);
  }
}

template <bool kFriction, bool kWriteHistory, int kSample>
bool pair_forces(System& s, double dt, StepCounters& c, double half_kick, ContactSample* smp) {
  if constexpr (kHaveAvx512PairKernel) {  // the linear law: sets forces (and torques) itself, and kicks, if it pays
    const bool fits = !s.params.hertz_mindlin() &&
                      (!kFriction || (s.params.gamma_t == 0.0 && s.pair_spring.size() == s.list.n_pairs()));
    if (fits && pair_forces_avx512<kFriction, kWriteHistory, kSample>(s, dt, c, half_kick, smp)) return half_kick > 0;
  }
  // The batched kernel adds into the particles.
  for (auto& f : s.particles.force) f = Vec3{};
  if constexpr (kFriction)
    for (auto& t : s.particles.torque) t = Vec3{};
  // The one place that picks the law (and the value type) of the pair kernel.
  if (s.params.hertz_mindlin()) pair_kernel_for<HertzMindlinLaw, kFriction, kWriteHistory, kSample>(s, dt, c, smp);
  else pair_kernel_for<LinearLaw, kFriction, kWriteHistory, kSample>(s, dt, c, smp);
  return false;  // the batched kernel leaves the kick to the caller
}

namespace {

/// A wall contact's dissipation in a sampled pass: the dashpots' power (the normal force beyond its
/// elastic part times δ̇, + γ_t |u_t|²) and, with friction, the loss of the spring that went from `old`
/// (before the pass) to `now` (after it) through the trial spring, recomputed here (sliding_loss_h).
/// Out of line so that the force's own arithmetic is compiled as in an unsampled pass (a product
/// shared with this code would change how its multiply–adds are fused).
template <class Law>
[[gnu::noinline]] void wall_dissipation(const ContactParams& p, double a, double delta, double delta_dot, double f_n,
                                        const Vec3& n, const Vec3& vt, const Vec3& ut, double dt, const Vec3& old,
                                        const Vec3& now, bool friction, ContactSample* smp) {
  const auto law = Law::at_wall(p, a, delta);
  smp->dashpot_power += (f_n - Law::elastic_normal(p, law, delta)) * delta_dot;
  if (!friction) return;
  smp->dashpot_power += Law::tangential_damping(p, law) * norm2(ut);
  const double sn = dot(old, n);
  const SpringTrial<double> t =
      Law::tangential_trial(p, law, of(n), of(vt), of(ut), dt, sn, spring_rescale(norm2(old), sn * sn), of(old));
  const Vec3Of<double> xr = t.xi - Law::spring_step(law, dt) * of(vt);  // ξ_r = ξ' − v_t dt
  const double h = Law::spring_energy_wall(p, a, delta);
  smp->sliding_loss += sliding_loss_h(h, t.xi, xr, of(now));
  if constexpr (Law::kVaryingSpring)  // the factor's change alone (the pair kernel's batch_sample)
    smp->sliding_loss -= (h - Law::spring_energy_wall(p, a, delta - delta_dot * dt)) * dot(xr, xr);
}

/// wall_forces() with the law `Law`.
template <class Law, bool kFriction, bool kWriteHistory, int kSample>
void wall_forces_for(System& s, double dt, StepCounters& c, ContactSample* smp) {
  Particles& P = s.particles;
  const ContactParams p = s.params;
  const bool pred = P.velocity_pred.size() == P.size(), pred_w = P.omega_pred.size() == P.size();
  for (std::size_t wi = 0; wi < s.walls.size(); ++wi) {
    Wall& wall = s.walls[wi];
    const int ax = wall.axis;
    const Vec3 nrm = wall_normal(wall);
    double f_wall = 0;
    for (std::uint32_t i : s.wall_candidates[wi]) {
      const double a = P.radius[i], delta = wall_overlap(wall, P.position[i], a);
      if (delta <= 0) {
        if constexpr (kFriction && kSample >= kSampleDissipation) {  // the spring an opening contact forgets
          const double last = delta + (dot(P.velocity[i], nrm) - wall.velocity * nrm[ax]) * dt;  // δ − δ̇ dt
          smp->sliding_loss += Law::spring_energy_wall(p, a, last) * norm2(s.wall_spring[wi][i]);
        }
        if constexpr (kFriction && kWriteHistory) s.wall_spring[wi][i] = Vec3{};
        continue;
      }
      Vec3 dv = P.velocity[i], du = pred ? P.velocity_pred[i] : P.velocity[i];
      dv[ax] -= wall.velocity;
      du[ax] -= wall.velocity_pred;
      const auto law = Law::at_wall(p, a, delta);
      const double fn = Law::normal(p, law, delta, -dot(du, nrm));
      if constexpr (kSample >= kSampleEnergy) smp->elastic_normal += Law::normal_energy(p, law, delta);
      ++c.n_wall_contacts;
      if (fn < 0) ++c.n_tension;
      Vec3 fc = fn * nrm;
      const double arm = wall_lever_arm(a, delta);  // the contact point on the plane
      if constexpr (kFriction) {
        const Vec3 vt = to_vec3(tangential_velocity(of(dv), of(arm * P.omega[i]), of(nrm)));
        const Vec3 ut = to_vec3(tangential_velocity(of(du), of(arm * (pred_w ? P.omega_pred[i] : P.omega[i])), of(nrm)));
        const Vec3 old = s.wall_spring[wi][i];
        Vec3Of<double> sp = of(old), ft{};
        c.n_sliding += count(law_tangential<Law>(p, law, of(nrm), of(vt), of(ut), fn, dt, sp, ft));
        if constexpr (kSample >= kSampleDissipation)
          wall_dissipation<Law>(p, a, delta, -dot(du, nrm), fn, nrm, vt, ut, dt, old, to_vec3(sp), true, smp);
        if constexpr (kWriteHistory) s.wall_spring[wi][i] = to_vec3(sp);
        if constexpr (kSample >= kSampleEnergy)
          smp->elastic_tangential += Law::spring_energy_wall(p, a, delta) * norm2(s.wall_spring[wi][i]);
        const Vec3 f_t = to_vec3(ft);
        fc += f_t;
        P.torque[i] -= arm * cross(nrm, f_t);
      }
      if constexpr (!kFriction && kSample >= kSampleDissipation)
        wall_dissipation<Law>(p, a, delta, -dot(du, nrm), fn, nrm, {}, {}, dt, {}, {}, false, smp);
      P.force[i] += fc;
      f_wall -= fc[ax];
      if constexpr (kSample >= kSampleStress) {  // x_i − x^c = arm n
        const double fv[3] = {fc.x, fc.y, fc.z}, nv[3] = {nrm.x, nrm.y, nrm.z};
        add_sym_outer(smp->stress, i, fv, nv, arm);
      }
    }
    wall.force = f_wall;
  }
}

}  // namespace

template <bool kFriction, bool kWriteHistory, int kSample>
void wall_forces(System& s, double dt, StepCounters& c, ContactSample* smp) {
  if (s.params.hertz_mindlin()) wall_forces_for<HertzMindlinLaw, kFriction, kWriteHistory, kSample>(s, dt, c, smp);
  else wall_forces_for<LinearLaw, kFriction, kWriteHistory, kSample>(s, dt, c, smp);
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
