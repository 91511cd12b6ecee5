#include "dem/pair_kernel_avx512.h"

#if defined(__AVX512F__)
// GCC 12's _mm*_undefined_pd() (a self-initialised variable inside several intrinsics) trips
// -W(maybe-)uninitialized once inlined (GCC bug 105593); nothing here reads an undefined value.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>

#include <cstring>
#include <memory>
#include <vector>

#include "dem/contact_law.h"
#include "dem/contact_point.h"
#include "dem/lanes.h"
#include "dem/pair_runs.h"

// Why intrinsics, and why runs. The batched kernel of contact_forces.cpp spends most of its time
// moving data: one scalar store per value and pair into its lane arrays (15 per pair), a scalar
// read–modify–write of both particles per pair, and its law loop waits on vsqrtpd/vdivpd. Here:
//  1. pairs in a translation run (pair_runs.h: up to 8 pairs (i0 + k, j0 + k), one image shift) read
//     8 consecutive particles on each side: each vector quantity is 3 contiguous 512-bit loads put
//     into x, y, z lanes by 6 permutes, the i side once per block of runs with the same i0, and the
//     sums are vector read–modify–writes of per-component arrays (the i side's kept in registers
//     for the block). The springs of the runs are held in run order between steps (pair_springs.h):
//     3 vector loads and stores per run instead of 8 scattered ones and two transposes. A pair of
//     no run that fits a free lane of a run (the row ends' periodic images on a lattice) is a
//     patch: its j state and shift are broadcast into that lane and its j sums added apart. The few
//     pairs left are gathered 8 at a time with vgatherdpd, their springs in list order, and their
//     sums gather–add–scattered (conflict-free groups, pair_runs.h);
//  2. the law runs on 8 lanes with 1/sqrt from vrsqrt14pd and one third-order correction (rsqrt
//     below) instead of sqrt and division, and the Coulomb cap only when a lane slides;
//  3. where fewer than half of the pairs lie in runs (an unsorted random packing) it declines and
//     the batched kernel runs. A prepared random packing, renumbered in strip order
//     (particle_order.h), has 98.7 % of its pairs in runs and patches: there the frictional step
//     takes 1.12 × the lattice's (docs/benchmarks.md).
// Without friction the same runs carry the normal force alone: x, u and a per side, three sums.
// Measured side by side in docs/benchmarks.md (DEM engine).

namespace gw::dem {
namespace {

using V = __m512d;
using Y = __m256d;

/// The force and torque sums of the pairs, one array per component (f_x, f_y, f_z, t_x, t_y, t_z),
/// each padded by 8 so that a vector at i ≤ n − 8 never leaves its array. A sampled pass adds its stress
/// sums straight into the sample's arrays (contact_sample.h, padded alike).
struct Sums {
  std::vector<double> buf;
  std::size_t stride = 0;
  double* operator[](int q) { return buf.data() + static_cast<std::size_t>(q) * stride; }
};

/// The arrays the pairs read: u the predicted velocity (dashpots), v mid-step (springs).
struct State {
  const Vec3 *x, *u, *v, *w;
  const double* a;
};

/// Inputs and outputs of the law per pair (layout of Law).
constexpr int kInputs = 17, kOutputs = 14;

/// 8 Vec3 (24 doubles at p) to their x, y and z lanes, and back: element 3 k + d of the 24 sits in
/// vector (3 k + d) / 8 at (3 k + d) % 8; each output takes two two-source permutes.
inline void deinterleave(const double* p, V& x, V& y, V& z) {
  const V s0 = _mm512_loadu_pd(p), s1 = _mm512_loadu_pd(p + 8), s2 = _mm512_loadu_pd(p + 16);
  x = _mm512_permutex2var_pd(_mm512_permutex2var_pd(s0, _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), s1),
                             _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13), s2);
  y = _mm512_permutex2var_pd(_mm512_permutex2var_pd(s0, _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), s1),
                             _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14), s2);
  z = _mm512_permutex2var_pd(_mm512_permutex2var_pd(s0, _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), s1),
                             _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15), s2);
}

inline void interleave(V out[3], V x, V y, V z) {
  const V t0 = _mm512_permutex2var_pd(x, _mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10), y);
  const V t1 = _mm512_permutex2var_pd(x, _mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5), y);
  const V t2 = _mm512_permutex2var_pd(x, _mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0), y);
  out[0] = _mm512_permutex2var_pd(t0, _mm512_setr_epi64(0, 1, 8, 3, 4, 9, 6, 7), z);
  out[1] = _mm512_permutex2var_pd(t1, _mm512_setr_epi64(10, 1, 2, 11, 4, 5, 12, 7), z);
  out[2] = _mm512_permutex2var_pd(t2, _mm512_setr_epi64(0, 13, 2, 3, 14, 5, 6, 15), z);
}

/// Writes the sums into the particles' force and torque and zeroes them for the next call (the
/// lines are in cache now; a memset at the start would touch them cold). With half_kick > 0 it also
/// kicks, v += half_kick F/m and ω += half_kick T/I, from the values in registers. Without
/// friction only the forces.
template <bool kFriction>
void unpack(Sums& S, Particles& P, double half_kick) {
  const std::size_t n = P.size();
  Vec3* dst[2] = {P.force.data(), P.torque.data()};
  Vec3* vel[2] = {P.velocity.data(), P.omega.data()};
  const double* inv[2] = {P.inv_mass.data(), P.inv_inertia.data()};
  const V zero = _mm512_setzero_pd(), h = _mm512_set1_pd(half_kick);
  // 1/m of 8 particles spread over the 24 components of their 8 Vec3.
  const __m512i spread[3] = {_mm512_setr_epi64(0, 0, 0, 1, 1, 1, 2, 2), _mm512_setr_epi64(2, 3, 3, 3, 4, 4, 4, 5),
                             _mm512_setr_epi64(5, 5, 6, 6, 6, 7, 7, 7)};
  for (int g = 0; g < (kFriction ? 2 : 1); ++g) {
    double *sx = S[3 * g], *sy = S[3 * g + 1], *sz = S[3 * g + 2];
    Vec3 *v = dst[g], *w = vel[g];
    const double* im = inv[g];
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      V f[3];
      interleave(f, _mm512_loadu_pd(sx + i), _mm512_loadu_pd(sy + i), _mm512_loadu_pd(sz + i));
      double* out = &v[i].x;
      for (int q = 0; q < 3; ++q) _mm512_storeu_pd(out + 8 * q, f[q]);
      if (half_kick > 0) {
        const V hm = h * _mm512_loadu_pd(im + i);
        double* u = &w[i].x;
        for (int q = 0; q < 3; ++q)
          _mm512_storeu_pd(u + 8 * q, _mm512_fmadd_pd(_mm512_permutexvar_pd(spread[q], hm), f[q], _mm512_loadu_pd(u + 8 * q)));
      }
      _mm512_storeu_pd(sx + i, zero), _mm512_storeu_pd(sy + i, zero), _mm512_storeu_pd(sz + i, zero);
    }
    for (; i < n; ++i) {
      v[i] = Vec3{sx[i], sy[i], sz[i]}, sx[i] = sy[i] = sz[i] = 0.0;
      if (half_kick > 0) w[i] += (half_kick * im[i]) * v[i];
    }
  }
}

/// The symmetric part of f ⊗ n in Voigt order (xx, yy, zz, yz, xz, xy) of 8 lanes: o[0..2] f, o[8..10] n.
inline void sym_outer(const __m512d o[], __m512d out[6]) {
  const __m512d h = _mm512_set1_pd(0.5);
  out[0] = o[0] * o[8], out[1] = o[1] * o[9], out[2] = o[2] * o[10];
  out[3] = h * _mm512_fmadd_pd(o[1], o[10], o[2] * o[9]);
  out[4] = h * _mm512_fmadd_pd(o[0], o[10], o[2] * o[8]);
  out[5] = h * _mm512_fmadd_pd(o[0], o[9], o[1] * o[8]);
}

/// The state of 8 particles in lanes.
struct PairState {
  V x[3], u[3], v[3], w[3], a;
};

/// The law's inputs of 8 pairs (layout of Law) from their particles' state and image shifts (null:
/// none, the caller adds them); without friction only l, u_i − u_j and the radii.
template <bool kFriction>
inline void law_inputs(const PairState& I, const PairState& J, const V* shift, V in[kInputs]) {
  for (int d = 0; d < 3; ++d) {
    in[d] = _mm512_sub_pd(I.x[d], J.x[d]);
    if (shift) in[d] = _mm512_add_pd(in[d], shift[d]);
    in[3 + d] = _mm512_sub_pd(I.u[d], J.u[d]);
    if constexpr (kFriction) {
      in[6 + d] = _mm512_sub_pd(I.v[d], J.v[d]);
      in[9 + d] = I.w[d], in[12 + d] = J.w[d];
    }
  }
  in[15] = I.a, in[16] = J.a;
}

/// State of the 8 consecutive particles i0 … i0+7 (24 contiguous doubles per vector quantity);
/// without friction x, u and a only.
template <bool kFriction>
inline PairState load_run(const State& st, std::uint32_t i0) {
  PairState p;
  deinterleave(&st.x[i0].x, p.x[0], p.x[1], p.x[2]);
  deinterleave(&st.u[i0].x, p.u[0], p.u[1], p.u[2]);
  if constexpr (kFriction) {
    deinterleave(&st.v[i0].x, p.v[0], p.v[1], p.v[2]);
    deinterleave(&st.w[i0].x, p.w[0], p.w[1], p.w[2]);
  }
  p.a = _mm512_loadu_pd(st.a + i0);
  return p;
}

/// The patched lanes pm of a run (pair_runs.h): their j state and image shift put into the lanes,
/// one broadcast per value. Returns the number of patches used.
template <bool kFriction>
inline std::size_t patch_lanes(const State& st, const NeighbourList& list, __mmask8 pm, const PairRuns::Patch* p,
                               PairState& J, V shift[3]) {
  std::size_t n = 0;
  for (; pm; pm = static_cast<__mmask8>(pm & (pm - 1)), ++n) {
    const PairRuns::Patch& q = p[n];
    const std::uint32_t j = q.j;
    const auto k = static_cast<__mmask8>(1u << q.lane);
    const Vec3& sh = list.shift(q.code);
    for (int d = 0; d < 3; ++d) {
      J.x[d] = _mm512_mask_mov_pd(J.x[d], k, _mm512_set1_pd(st.x[j][d]));
      J.u[d] = _mm512_mask_mov_pd(J.u[d], k, _mm512_set1_pd(st.u[j][d]));
      if constexpr (kFriction) {
        J.v[d] = _mm512_mask_mov_pd(J.v[d], k, _mm512_set1_pd(st.v[j][d]));
        J.w[d] = _mm512_mask_mov_pd(J.w[d], k, _mm512_set1_pd(st.w[j][d]));
      }
      shift[d] = _mm512_mask_mov_pd(shift[d], k, _mm512_set1_pd(sh[d]));
    }
    J.a = _mm512_mask_mov_pd(J.a, k, _mm512_set1_pd(st.a[j]));
  }
  return n;
}

/// The j sums of a run's patched lanes pm, added one by one to their own j; then those lanes of f
/// and t are zeroed for the run's contiguous j update (without friction f only).
/// With kSample ≥ kSampleStress the same for the six stress sums `sj`, which are added (the j side's
/// stress is arm_j f ⊗ n, with the sign of the i side).
template <bool kFriction, int kSample>
inline void patch_sums(Sums& S, double* const stress[6], __mmask8 pm, const PairRuns::Patch* p, V f[3], V t[3],
                       V sj[6]) {
  constexpr int kQ = kFriction ? 6 : 3;
  alignas(64) double buf[6][8], sbuf[6][8];
  for (int d = 0; d < 3; ++d) _mm512_store_pd(buf[d], f[d]);
  if constexpr (kFriction)
    for (int d = 0; d < 3; ++d) _mm512_store_pd(buf[3 + d], t[d]);
  if constexpr (kSample >= kSampleStress)
    for (int q = 0; q < 6; ++q) _mm512_store_pd(sbuf[q], sj[q]);
  std::size_t n = 0;
  for (__mmask8 m = pm; m; m = static_cast<__mmask8>(m & (m - 1)), ++n) {
    for (int q = 0; q < kQ; ++q) S[q][p[n].j] -= buf[q][p[n].lane];
    if constexpr (kSample >= kSampleStress)
      for (int q = 0; q < 6; ++q) stress[q][p[n].j] += sbuf[q][p[n].lane];
  }
  const auto run = static_cast<__mmask8>(~pm);
  for (int d = 0; d < 3; ++d) f[d] = _mm512_maskz_mov_pd(run, f[d]);
  if constexpr (kFriction)
    for (int d = 0; d < 3; ++d) t[d] = _mm512_maskz_mov_pd(run, t[d]);
  if constexpr (kSample >= kSampleStress)
    for (int q = 0; q < 6; ++q) sj[q] = _mm512_maskz_mov_pd(run, sj[q]);
}

/// State of the 8 particles idx (idx3 = 3 idx) gathered lane by lane (without friction x, u, a).
template <bool kFriction>
inline PairState gather_state(const State& st, __m256i idx, __m256i idx3) {
  PairState p;
  for (int d = 0; d < 3; ++d) {
    p.x[d] = _mm512_i32gather_pd(idx3, &st.x[0].x + d, 8), p.u[d] = _mm512_i32gather_pd(idx3, &st.u[0].x + d, 8);
    if constexpr (kFriction)
      p.v[d] = _mm512_i32gather_pd(idx3, &st.v[0].x + d, 8), p.w[d] = _mm512_i32gather_pd(idx3, &st.w[0].x + d, 8);
  }
  p.a = _mm512_i32gather_pd(idx, st.a, 8);
  return p;
}

/// The springs of the 8 pairs at list indices e[k] for the lanes k in `mask` (3 doubles each, not
/// contiguous) to lanes (zero elsewhere) and back: 4 doubles per pair (the 4th masked off)
/// transposed like a 4 × 8 matrix.
inline void springs_in(const double* spring, const std::uint32_t* e, __mmask8 mask, V& sx, V& sy, V& sz) {
  Y r[8];
  for (int k = 0; k < 8; ++k)
    r[k] = (mask >> k) & 1 ? _mm256_maskz_loadu_pd(0x7, spring + 3 * std::size_t{e[k]}) : _mm256_setzero_pd();
  V a[4];
  for (int k = 0; k < 4; ++k) a[k] = _mm512_insertf64x4(_mm512_castpd256_pd512(r[k]), r[k + 4], 1);
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const V u0 = _mm512_unpacklo_pd(a[0], a[1]), u1 = _mm512_unpackhi_pd(a[0], a[1]);
  const V u2 = _mm512_unpacklo_pd(a[2], a[3]), u3 = _mm512_unpackhi_pd(a[2], a[3]);
  sx = _mm512_permutex2var_pd(u0, lo, u2), sy = _mm512_permutex2var_pd(u1, lo, u3);
  sz = _mm512_permutex2var_pd(u0, hi, u2);
}

/// Lane vectors (a, b, c, 0) to one (a_k, b_k, c_k, 0) per pair k.
inline void transpose_out(V a, V b, V c, Y out[8]) {
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), hi = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
  const V z = _mm512_setzero_pd();
  const V u0 = _mm512_unpacklo_pd(a, b), u1 = _mm512_unpackhi_pd(a, b);  // pairs 0 2 4 6 / 1 3 5 7: (a, b)
  const V u2 = _mm512_unpacklo_pd(c, z), u3 = _mm512_unpackhi_pd(c, z);  // the same: (c, 0)
  const V p02 = _mm512_permutex2var_pd(u0, lo, u2), p46 = _mm512_permutex2var_pd(u0, hi, u2);
  const V p13 = _mm512_permutex2var_pd(u1, lo, u3), p57 = _mm512_permutex2var_pd(u1, hi, u3);
  out[0] = _mm512_castpd512_pd256(p02), out[2] = _mm512_extractf64x4_pd(p02, 1);
  out[4] = _mm512_castpd512_pd256(p46), out[6] = _mm512_extractf64x4_pd(p46, 1);
  out[1] = _mm512_castpd512_pd256(p13), out[3] = _mm512_extractf64x4_pd(p13, 1);
  out[5] = _mm512_castpd512_pd256(p57), out[7] = _mm512_extractf64x4_pd(p57, 1);
}

inline void springs_out(double* spring, const std::uint32_t* e, __mmask8 mask, V sx, V sy, V sz) {
  Y r[8];
  transpose_out(sx, sy, sz, r);
  for (int k = 0; k < 8; ++k)
    if ((mask >> k) & 1) _mm256_mask_storeu_pd(spring + 3 * std::size_t{e[k]}, 0x7, r[k]);
}

/// 1/sqrt(x): y0 from vrsqrt14pd (relative error |ε| < 2^-14), then one step of third order: with
/// e = 1 − x y0² (|e| < 2^-13), 1/sqrt(x) = y0 (1 − e)^(-1/2) = y0 (1 + e/2 + 3e²/8 + 5e³/16 + …),
/// truncated after e³ (the next term, 35e⁴/128 < 2^-53.9, is below round-off). 6 operations after
/// the estimate, against 7 for two Newton steps.
inline V rsqrt(V x) {
  const V y0 = _mm512_rsqrt14_pd(x);
  const V e = _mm512_fnmadd_pd(x, _mm512_mul_pd(y0, y0), _mm512_set1_pd(1.0));
  V p = _mm512_fmadd_pd(e, _mm512_set1_pd(5.0 / 16.0), _mm512_set1_pd(3.0 / 8.0));
  p = _mm512_fmadd_pd(p, e, _mm512_set1_pd(0.5));
  return _mm512_fmadd_pd(_mm512_mul_pd(y0, e), p, y0);
}

/// Lane-wise operations on 8 doubles (GCC's vector extensions give +, − and * on __m512d).
inline V fma(V a, V b, V c) { return _mm512_fmadd_pd(a, b, c); }    // a b + c
inline V fnma(V a, V b, V c) { return _mm512_fnmadd_pd(a, b, c); }  // c − a b
inline V vmax(V a, V b) { return _mm512_max_pd(a, b); }
inline V splat(double x) { return _mm512_set1_pd(x); }
inline V dot(V ax, V ay, V az, V bx, V by, V bz) { return fma(ax, bx, fma(ay, by, az * bz)); }
inline V cross_x(V ay, V az, V by, V bz) { return _mm512_fmsub_pd(ay, bz, az * by); }  // (a × b)_x
inline V keep(__mmask8 k, V a) { return _mm512_maskz_mov_pd(k, a); }                    // k ? a : 0
inline V select(__mmask8 k, V a, V b) { return _mm512_mask_mov_pd(a, k, b); }           // k ? b : a

/// Running counts (integers).
struct Counts {
  std::size_t on = 0, slide = 0, tension = 0;
};

/// The contact law of contact_law.h on lanes: this kernel's inputs and outputs are __m512d, the law's
/// value type is L = native_simd<double> (8 lanes here), and the two convert without cost. Inputs per
/// pair: in[0..2] l = x_i − x_j + shift, in[3..5] u_i − u_j (predicted velocities: the normal dashpot),
/// in[6..8] v_i − v_j (mid-step: the spring), in[9..11] ω_i, in[12..14] ω_j, in[15] a_i, in[16] a_j.
/// Outputs: f on i (3), n × f_t (3), the lever arms (torques −arm n × f_t), n (3) and δ (0 out of
/// contact), the sliding loss (contact_law.h sliding_loss) and the normal dashpot's power
/// (normal_dashpot_power), the last six for sampled passes only (dead code otherwise). Lanes out of
/// contact give zero force and a zero spring. What is this kernel's own is how it gets 1/r and the
/// spring's rescale factor: 1/sqrt from vrsqrt14pd and one correction (rsqrt) instead of sqrt and division.
struct Law {
  using L = DoubleLanes;
  static_assert(L::size() == 8, "one law lane per __m512d lane");
  ContactParams p;
  double dt;

  static L lanes(V a) { return L(a); }
  static V raw(const L& a) { return static_cast<V>(a); }
  static Vec3Of<L> lanes3(V x, V y, V z) { return {L(x), L(y), L(z)}; }
  /// The lanes of k as a mask of L, and back.
  static Mask<L> mask_of(__mmask8 k) { return L(_mm512_maskz_mov_pd(k, _mm512_set1_pd(1.0))) != L(0.0); }
  static __mmask8 bits_of(const Mask<L>& m) {
    return _mm512_cmp_pd_mask(raw(dem::select(m, L(1.0), L(0.0))), _mm512_setzero_pd(), _CMP_NEQ_OQ);
  }

  /// The normal part: contact mask (within `mask`), r², 1/r, n, δ and f_n (0 out of contact).
  struct Normal {
    __mmask8 on, tension;
    V r2, inv_r, nx, ny, nz, delta, fn, power;
  };
  [[gnu::always_inline]] inline Normal normal(const V x[kInputs], __mmask8 mask) const {
    Normal N;
    const V lx = x[0], ly = x[1], lz = x[2], asum = x[15] + x[16];
    N.r2 = dot(lx, ly, lz, lx, ly, lz);
    N.on = _mm512_mask_cmp_pd_mask(mask, N.r2, asum * asum, _CMP_LT_OQ);
    N.inv_r = rsqrt(N.r2);
    N.nx = lx * N.inv_r, N.ny = ly * N.inv_r, N.nz = lz * N.inv_r;
    N.delta = asum - N.r2 * N.inv_r;
    // δ̇ = −(u_i − u_j)·n; f_n and the dashpot's power from the law (contact_law.h).
    const L ddot = -(lanes(dot(x[3], x[4], x[5], lx, ly, lz)) * lanes(N.inv_r)), delta = lanes(N.delta);
    const L fn = normal_force(p, delta, ddot);
    N.fn = keep(N.on, raw(fn));
    N.tension = _mm512_mask_cmp_pd_mask(N.on, N.fn, _mm512_setzero_pd(), _CMP_LT_OQ);
    N.power = keep(N.on, raw(normal_dashpot_power(p, delta, ddot, fn)));
    return N;
  }

  /// Without friction: out[0..2] the force on i, out[6..7] the lever arms, out[8..11] n and δ.
  [[gnu::always_inline]] inline void frictionless(const V x[kInputs], __mmask8 mask, V out[kOutputs],
                                                  Counts& cnt) const {
    const Normal N = normal(x, mask);
    out[0] = N.fn * N.nx, out[1] = N.fn * N.ny, out[2] = N.fn * N.nz;
    out[6] = raw(pair_lever_arm(lanes(x[15]), lanes(N.delta))), out[7] = raw(pair_lever_arm(lanes(x[16]), lanes(N.delta)));
    out[8] = N.nx, out[9] = N.ny, out[10] = N.nz, out[11] = keep(N.on, N.delta);
    out[12] = _mm512_setzero_pd(), out[13] = N.power;
    cnt.on += static_cast<std::size_t>(__builtin_popcount(N.on));
    cnt.tension += static_cast<std::size_t>(__builtin_popcount(N.tension));
  }

  /// The 8 pairs of the lanes in `mask` (other lanes count as out of contact): inputs x, outputs out
  /// (layout above); the springs (sx, sy, sz) in, the new ones out. γ_t = 0 (pair_forces picks this
  /// kernel only then), so the dashpot's tangential velocity is zero.
  [[gnu::always_inline]] inline void operator()(const V x[kInputs], __mmask8 mask, V& sx, V& sy, V& sz,
                                                V out[kOutputs], Counts& cnt) const {
    const Normal N = normal(x, mask);
    const V lx = x[0], ly = x[1], lz = x[2];
    // The spring's rescale factor (contact_law.h spring_rescale) in terms of l, independent of 1/r so
    // that the two 1/sqrt run side by side: with q = |ξ|² r² and D = q − (ξ·l)² = r² |proj|² it is
    // sqrt(q/D) = q / sqrt(q D); the floors of contact_law.h.
    const V s2 = dot(sx, sy, sz, sx, sy, sz), sl = dot(sx, sy, sz, lx, ly, lz);
    const V q = vmax(s2, splat(kSpringFloor2)) * N.r2;
    const V dd = vmax(fnma(sl, sl, q), splat(kProjectionFloor) * q);
    const L rescale = lanes(q * rsqrt(q * dd)), sn = lanes(sl * N.inv_r);
    const Vec3Of<L> n = lanes3(N.nx, N.ny, N.nz), sp = lanes3(sx, sy, sz), zero{L(0.0), L(0.0), L(0.0)};
    const L delta = lanes(N.delta), fn = lanes(N.fn);
    const L arm_i = pair_lever_arm(lanes(x[15]), delta), arm_j = pair_lever_arm(lanes(x[16]), delta);
    const Vec3Of<L> vt = tangential_velocity(
        lanes3(x[6], x[7], x[8]), pair_spin(arm_i, lanes3(x[9], x[10], x[11]), arm_j, lanes3(x[12], x[13], x[14])), n);
    const SpringTrial<L> t = spring_force(p, n, vt, zero, L(dt), sn, rescale, sp);
    const Mask<L> on = mask_of(N.on), slide = on && is_sliding(p, fn, t.ft);
    Vec3Of<L> ft = dem::select(on, t.ft, zero), s = dem::select(on, t.xi, zero);  // an open contact forgets its spring
    if (any_of(slide)) coulomb_limit(p, fn, zero, t, slide, ft, s);  // the cap only where some lane slides
    const V ftx = raw(ft.x), fty = raw(ft.y), ftz = raw(ft.z);
    sx = raw(s.x), sy = raw(s.y), sz = raw(s.z);
    out[0] = fma(N.fn, N.nx, ftx), out[1] = fma(N.fn, N.ny, fty), out[2] = fma(N.fn, N.nz, ftz);
    const Vec3Of<L> c = cross(n, ft);
    out[3] = raw(c.x), out[4] = raw(c.y), out[5] = raw(c.z);
    out[6] = raw(arm_i), out[7] = raw(arm_j);
    out[8] = N.nx, out[9] = N.ny, out[10] = N.nz, out[11] = keep(N.on, N.delta);
    // ξ_r = ξ' − v_t dt, the old spring rotated into the tangent plane (sampled passes only).
    out[12] = keep(mask, raw(sliding_loss(p.k_t, t.xi, t.xi - L(dt) * vt, s))), out[13] = N.power;
    cnt.on += static_cast<std::size_t>(__builtin_popcount(N.on));
    cnt.slide += count(slide);
    cnt.tension += static_cast<std::size_t>(__builtin_popcount(N.tension));
  }
};

/// Reused between steps (no allocation once the sizes are reached); the runs are found again only
/// when the list was rebuilt.
struct Workspace {
  Sums sums;
  std::shared_ptr<const PairRuns> runs;  // without friction (with it, PairSprings keeps them)
  std::uint64_t runs_serial = 0;
  std::uint64_t decided_serial = 0;  // the list build worth_it was decided for
  bool worth_it = false;             // at least half of the pairs in runs
};

}  // namespace

template <bool kFriction, bool kWriteHistory, int kSample>
bool pair_forces_avx512(System& s, double dt, StepCounters& c, double half_kick, ContactSample* smp) {
  Particles& P = s.particles;
  const std::size_t n = P.size();
  static thread_local Workspace ws;
  // The runs of this list build: with friction kept with the springs (which the kernel holds in run
  // order), without it here.
  PairSprings& springs = s.pair_spring;
  const std::uint64_t serial = s.list.build_serial();
  const bool fresh = serial == 0 || (kFriction ? springs.runs_serial() : ws.runs_serial) != serial;
  if (fresh) {
    auto runs = std::make_shared<const PairRuns>(find_translation_runs(s.list));
    if constexpr (kFriction) springs.set_runs(std::move(runs), serial);
    else ws.runs = std::move(runs), ws.runs_serial = serial;
  }
  const PairRuns& R = kFriction ? springs.runs() : *ws.runs;
  if (fresh || ws.decided_serial != serial)
    ws.worth_it = 2 * R.n_run_pairs() >= s.list.n_pairs(), ws.decided_serial = serial;
  if (!ws.worth_it) return false;
  Sums& S = ws.sums;
  if (S.stride != n + 8) S.stride = n + 8, S.buf.assign(6 * S.stride, 0.0);  // zero between calls (unpack)
  double* stress[6] = {};  // the sample's per-particle stress sums, zeroed and padded by its reset()
  if constexpr (kSample >= kSampleStress)
    for (int q = 0; q < 6; ++q) stress[q] = smp->stress[static_cast<std::size_t>(q)].data();
  const State st{P.position.data(), P.velocity_pred.size() == n ? P.velocity_pred.data() : P.velocity.data(),
                 P.velocity.data(), kFriction ? P.omega.data() : nullptr, P.radius.data()};
  const ContactParams& p = s.params;
  const Law law{p, dt};
  double* const run_xi = kFriction ? springs.run_order(kWriteHistory) : nullptr;
  double* spring = kFriction && !springs.empty() ? &springs.outside_runs()->x : nullptr;  // the groups'
  Counts cnt;
  // Sampled passes: Σ δ² and Σ |ξ|² per lane (the springs as the pass leaves them in s.pair_spring),
  // the dashpot power and the sliding loss.
  V e_delta2 = _mm512_setzero_pd(), e_spring2 = _mm512_setzero_pd();
  V d_power = _mm512_setzero_pd(), d_loss = _mm512_setzero_pd();
  auto add_energies = [&](const V o[kOutputs], V sx, V sy, V sz) {
    if constexpr (kSample >= kSampleDissipation) {
      d_power = _mm512_add_pd(d_power, o[13]);
      if constexpr (kFriction) d_loss = _mm512_add_pd(d_loss, o[12]);
    }
    if constexpr (kSample >= kSampleEnergy) {
      e_delta2 = fma(o[11], o[11], e_delta2);
      if constexpr (kFriction) e_spring2 = fma(sx, sx, fma(sy, sy, fma(sz, sz, e_spring2)));
    }
  };

  // Runs: inputs from contiguous loads, the i side loaded once while i0 repeats (runs come in blocks
  // with the same i0, one per lattice direction, pair_runs.h) and its sums kept in registers; the j
  // sums as vector read–modify–writes in sequence (overlapping ranges add correctly).
  const std::uint32_t kNone = ~std::uint32_t{0};
  std::uint32_t i_blk = kNone;
  PairState I{};
  V fi[3], ti[3], si[6];
  auto flush = [&] {
    if (i_blk == kNone) return;
    for (int d = 0; d < 3; ++d) {
      double* F = S[d] + i_blk;
      _mm512_storeu_pd(F, _mm512_add_pd(_mm512_loadu_pd(F), fi[d]));
      if constexpr (kFriction) {
        double* T = S[3 + d] + i_blk;
        _mm512_storeu_pd(T, _mm512_add_pd(_mm512_loadu_pd(T), ti[d]));
      }
    }
    if constexpr (kSample >= kSampleStress)
      for (int q = 0; q < 6; ++q) {
        double* Q = stress[q] + i_blk;
        _mm512_storeu_pd(Q, _mm512_add_pd(_mm512_loadu_pd(Q), si[q]));
      }
  };
  std::size_t next_patch = 0;
  for (std::size_t r = 0; r < R.n_runs(); ++r) {
    const std::uint32_t i0 = R.i0[r], j0 = R.j0[r];
    const __mmask8 mask = R.mask[r];
    if (i0 != i_blk) {
      flush();
      I = load_run<kFriction>(st, i0), i_blk = i0;
      for (int d = 0; d < 3; ++d) fi[d] = ti[d] = _mm512_setzero_pd();
      if constexpr (kSample >= kSampleStress)
        for (int q = 0; q < 6; ++q) si[q] = _mm512_setzero_pd();
    }
    const Vec3& sh = s.list.shift(R.code[r]);
    V shift[3] = {_mm512_set1_pd(sh.x), _mm512_set1_pd(sh.y), _mm512_set1_pd(sh.z)};
    PairState J = load_run<kFriction>(st, j0);
    const __mmask8 pm = R.patch_mask[r];
    const PairRuns::Patch* patch = R.patches.data() + next_patch;
    if (pm) next_patch += patch_lanes<kFriction>(st, s.list, pm, patch, J, shift);
    V in[kInputs], o[kOutputs];
    law_inputs<kFriction>(I, J, shift, in);
    V fj[3], tj[3], sj[6];  // what the j side receives
    if constexpr (kFriction) {
      double* xi = run_xi + 24 * r;  // the run's springs, lane order (pair_springs.h)
      V sx = _mm512_loadu_pd(xi), sy = _mm512_loadu_pd(xi + 8), sz = _mm512_loadu_pd(xi + 16);
      const V old_x = sx, old_y = sy, old_z = sz;
      law(in, mask, sx, sy, sz, o, cnt);
      if constexpr (kWriteHistory) _mm512_storeu_pd(xi, sx), _mm512_storeu_pd(xi + 8, sy), _mm512_storeu_pd(xi + 16, sz);
      if constexpr (kWriteHistory) add_energies(o, sx, sy, sz);
      else add_energies(o, old_x, old_y, old_z);
      const V arm_i = o[6], arm_j = o[7];
      for (int d = 0; d < 3; ++d) {
        fi[d] = _mm512_add_pd(fi[d], o[d]);
        ti[d] = _mm512_fnmadd_pd(arm_i, o[3 + d], ti[d]);
        fj[d] = o[d], tj[d] = arm_j * o[3 + d];
      }
    } else {
      law.frictionless(in, mask, o, cnt);
      for (int d = 0; d < 3; ++d) fi[d] = _mm512_add_pd(fi[d], o[d]), fj[d] = o[d];
      add_energies(o, o[0], o[0], o[0]);
    }
    if constexpr (kSample >= kSampleStress) {  // i: arm_i f ⊗ n; j: force −f, arm −arm_j n (contact_sample.h)
      V sym[6];
      sym_outer(o, sym);
      for (int q = 0; q < 6; ++q) si[q] = fma(o[6], sym[q], si[q]), sj[q] = o[7] * sym[q];
    }
    if (pm) patch_sums<kFriction, kSample>(S, stress, pm, patch, fj, tj, sj);  // patched lanes' j sums, those lanes then zeroed
    for (int d = 0; d < 3; ++d) {
      double* F = S[d] + j0;
      _mm512_storeu_pd(F, _mm512_sub_pd(_mm512_loadu_pd(F), fj[d]));
      if constexpr (kFriction) {
        double* T = S[3 + d] + j0;
        _mm512_storeu_pd(T, _mm512_sub_pd(_mm512_loadu_pd(T), tj[d]));
      }
    }
    if constexpr (kSample >= kSampleStress)
      for (int q = 0; q < 6; ++q) {
        double* Q = stress[q] + j0;
        _mm512_storeu_pd(Q, _mm512_add_pd(_mm512_loadu_pd(Q), sj[q]));
      }
  }
  flush();

  // Leftover groups (pair_runs.h: no particle twice on one side): state gathered lane by lane, the
  // sums gathered, added to and scattered back, the i side before the j side so that a particle on
  // both sides of a group gets both contributions.
  const double* shifts = &s.list.shift(0).x;  // the 27 image shifts, contiguous
  for (std::size_t g = 0; g < R.n_groups(); ++g) {
    const __mmask8 mask = R.gmask[g];
    const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(R.gi.data() + 8 * g));
    const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(R.gj.data() + 8 * g));
    const __m256i vc = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(R.gcode.data() + 8 * g));
    const __m256i vi3 = _mm256_add_epi32(vi, _mm256_add_epi32(vi, vi)), vj3 = _mm256_add_epi32(vj, _mm256_add_epi32(vj, vj));
    const __m256i vc3 = _mm256_add_epi32(vc, _mm256_add_epi32(vc, vc));
    const PairState Gi = gather_state<kFriction>(st, vi, vi3), Gj = gather_state<kFriction>(st, vj, vj3);
    V in[kInputs], o[kOutputs];
    law_inputs<kFriction>(Gi, Gj, nullptr, in);
    for (int d = 0; d < 3; ++d) in[d] = _mm512_add_pd(in[d], _mm512_i32gather_pd(vc3, shifts + d, 8));
    // Missing lanes: l = (1 m, 0, 0), out of contact and finite.
    in[0] = _mm512_mask_mov_pd(_mm512_set1_pd(1.0), mask, in[0]);
    in[1] = _mm512_maskz_mov_pd(mask, in[1]), in[2] = _mm512_maskz_mov_pd(mask, in[2]);
    if constexpr (kFriction) {
      const std::uint32_t* e = R.gpairs.data() + 8 * g;
      V sx, sy, sz;
      springs_in(spring, e, mask, sx, sy, sz);
      const V old_x = sx, old_y = sy, old_z = sz;
      law(in, mask, sx, sy, sz, o, cnt);
      if constexpr (kWriteHistory) springs_out(spring, e, mask, sx, sy, sz);
      if constexpr (kWriteHistory) add_energies(o, sx, sy, sz);
      else add_energies(o, old_x, old_y, old_z);
    } else {
      law.frictionless(in, mask, o, cnt);
      add_energies(o, o[0], o[0], o[0]);
    }
    V sym[6];
    if constexpr (kSample >= kSampleStress) sym_outer(o, sym);
    // Side idx receives sign f and −arm (n × f_t); sign ±1 is exact, so sign f + sum is sum ± f.
    // Both sides receive arm sym(f ⊗ n) in the stress sums of a sampled pass.
    auto scatter_add = [&](__m256i idx, double sign, V arm) {
      for (int d = 0; d < 3; ++d) {
        double* F = S[d];
        _mm512_mask_i32scatter_pd(F, mask, idx, _mm512_fmadd_pd(splat(sign), o[d], _mm512_i32gather_pd(idx, F, 8)), 8);
        if constexpr (kFriction) {
          double* T = S[3 + d];
          _mm512_mask_i32scatter_pd(T, mask, idx, _mm512_fnmadd_pd(arm, o[3 + d], _mm512_i32gather_pd(idx, T, 8)), 8);
        }
      }
      if constexpr (kSample >= kSampleStress)
        for (int q = 0; q < 6; ++q) {
          double* Q = stress[q];
          _mm512_mask_i32scatter_pd(Q, mask, idx, fma(arm, sym[q], _mm512_i32gather_pd(idx, Q, 8)), 8);
        }
    };
    scatter_add(vi, 1.0, o[6]);
    scatter_add(vj, -1.0, o[7]);
  }
  unpack<kFriction>(S, P, half_kick);
  if constexpr (kSample >= kSampleDissipation) {
    smp->dashpot_power += _mm512_reduce_add_pd(d_power);
    if constexpr (kFriction) smp->sliding_loss += _mm512_reduce_add_pd(d_loss);
  }
  if constexpr (kSample >= kSampleEnergy) {
    smp->elastic_normal += 0.5 * p.k_n * _mm512_reduce_add_pd(e_delta2);
    if constexpr (kFriction) smp->elastic_tangential += 0.5 * p.k_t * _mm512_reduce_add_pd(e_spring2);
  }
  c.n_contacts += cnt.on;
  c.n_sliding += cnt.slide;
  c.n_tension += cnt.tension;
  return true;
}

#define GW_INSTANTIATE(S)                                                                               \
  template bool pair_forces_avx512<false, false, S>(System&, double, StepCounters&, double, ContactSample*); \
  template bool pair_forces_avx512<false, true, S>(System&, double, StepCounters&, double, ContactSample*);  \
  template bool pair_forces_avx512<true, false, S>(System&, double, StepCounters&, double, ContactSample*);  \
  template bool pair_forces_avx512<true, true, S>(System&, double, StepCounters&, double, ContactSample*);
GW_INSTANTIATE(kSampleNone)
GW_INSTANTIATE(kSampleDissipation)
GW_INSTANTIATE(kSampleEnergy)
GW_INSTANTIATE(kSampleStress)
#undef GW_INSTANTIATE

}  // namespace gw::dem

#endif  // __AVX512F__
