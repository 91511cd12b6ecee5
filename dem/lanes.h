#pragma once
/// \file lanes.h
/// The value types the contact law is written for (design.md §8, "one law, many value types"): `double`
/// for one contact, and `DoubleLanes` = std::experimental::native_simd<double> for one contact per lane
/// (GCC's <experimental/simd>, the Parallelism TS 2: 2 lanes with SSE2, 4 with AVX2, 8 with AVX-512, as
/// the translation unit's -march allows). The same few operations exist for both, so a function
/// template over V compiles to scalar code or to vector code with masks in place of branches:
///   Mask<V>           the type of a comparison (bool, or a simd_mask),
///   select(m, a, b)   m ? a : b lane by lane (where() on vectors),
///   max_of(a, b)      a > b ? a : b (the semantics of maxsd/maxpd), any_of(m), count(m),
///   Vec3Of<V>         three V: one 3-vector, or the x, y and z of one 3-vector per lane.
#include <cmath>
#include <cstddef>
// GCC 12's _mm*_undefined_pd() (a self-initialised variable inside several AVX-512 intrinsics that
// <experimental/simd> uses) trips -W(maybe-)uninitialized once inlined (GCC bug 105593); nothing reads
// an undefined value.
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <experimental/simd>
#pragma GCC diagnostic pop
#include <type_traits>

#include "common/contact_geometry.h"
#include "common/vec3.h"

namespace gw::dem {

namespace stdx = std::experimental;

/// One double per lane, as many lanes as the build's instruction set has in its widest vector.
using DoubleLanes = stdx::native_simd<double>;

/// Number of lanes of V (1 for double).
template <class V>
constexpr std::size_t lane_count() {
  if constexpr (std::is_same_v<V, double>) {
    return 1;
  } else {
    return V::size();
  }
}

/// The type of a comparison of two V.
template <class V>
using Mask = decltype(V() < V());

/// m ? a : b (scalar).
GW_LANE_INLINE double select(bool m, double a, double b) { return m ? a : b; }
/// m ? a : b lane by lane.
template <class A>
GW_LANE_INLINE stdx::simd<double, A> select(const stdx::simd_mask<double, A>& m, const stdx::simd<double, A>& a,
                             stdx::simd<double, A> b) {
  stdx::where(m, b) = a;
  return b;
}

/// a > b ? a : b: one maxsd/maxpd, no libm call (std::fmax is one, which blocks vectorisation).
template <class V>
GW_LANE_INLINE V max_of(const V& a, const V& b) {
  return select(a > b, a, b);
}

/// Whether any lane of m is set.
GW_LANE_INLINE bool any_of(bool m) { return m; }
template <class A>
GW_LANE_INLINE bool any_of(const stdx::simd_mask<double, A>& m) {
  return stdx::any_of(m);
}

/// Number of lanes of m that are set.
GW_LANE_INLINE std::size_t count(bool m) { return m ? 1 : 0; }
template <class A>
GW_LANE_INLINE std::size_t count(const stdx::simd_mask<double, A>& m) {
  return static_cast<std::size_t>(stdx::popcount(m));
}

/// Sum of the lanes.
GW_LANE_INLINE double sum_of(double x) { return x; }
template <class A>
GW_LANE_INLINE double sum_of(const stdx::simd<double, A>& x) {
  return stdx::reduce(x);
}

/// Square root of each lane.
GW_LANE_INLINE double sqrt_of(double x) { return std::sqrt(x); }
template <class A>
GW_LANE_INLINE stdx::simd<double, A> sqrt_of(const stdx::simd<double, A>& x) {
  return stdx::sqrt(x);
}

/// V loaded from / stored to p, aligned to the vector's size (the default) or, with
/// stdx::element_aligned, to a double.
template <class V, class Align = stdx::vector_aligned_tag>
GW_LANE_INLINE V load(const double* p, Align = {}) {
  if constexpr (std::is_same_v<V, double>) {
    return *p;
  } else {
    return V(p, Align{});
  }
}
template <class Align = stdx::vector_aligned_tag>
GW_LANE_INLINE void store(double x, double* p, Align = {}) {
  *p = x;
}
template <class A, class Align = stdx::vector_aligned_tag>
GW_LANE_INLINE void store(const stdx::simd<double, A>& x, double* p, Align = {}) {
  x.copy_to(p, Align{});
}

/// Three V: a 3-vector, or one 3-vector per lane.
template <class V>
struct Vec3Of {
  V x, y, z;
};

template <class V>
GW_LANE_INLINE Vec3Of<V> operator+(const Vec3Of<V>& a, const Vec3Of<V>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
GW_LANE_INLINE Vec3Of<V> operator-(const Vec3Of<V>& a, const Vec3Of<V>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
GW_LANE_INLINE Vec3Of<V> operator*(const V& s, const Vec3Of<V>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class V>
GW_LANE_INLINE V dot(const Vec3Of<V>& a, const Vec3Of<V>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class V>
GW_LANE_INLINE Vec3Of<V> cross(const Vec3Of<V>& a, const Vec3Of<V>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// m ? a : b lane by lane, per component.
template <class V>
GW_LANE_INLINE Vec3Of<V> select(const Mask<V>& m, const Vec3Of<V>& a, const Vec3Of<V>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
/// Three V loaded from / stored to the component arrays px, py, pz at lane offset k.
template <class V>
GW_LANE_INLINE Vec3Of<V> load3(const double* px, const double* py, const double* pz, std::size_t k) {
  return {load<V>(px + k), load<V>(py + k), load<V>(pz + k)};
}
template <class V>
GW_LANE_INLINE void store3(const Vec3Of<V>& a, double* px, double* py, double* pz, std::size_t k) {
  store(a.x, px + k), store(a.y, py + k), store(a.z, pz + k);
}

/// Vec3 ↔ Vec3Of<double>.
GW_LANE_INLINE Vec3Of<double> of(const Vec3& a) { return {a.x, a.y, a.z}; }
GW_LANE_INLINE Vec3 to_vec3(const Vec3Of<double>& a) { return {a.x, a.y, a.z}; }

}  // namespace gw::dem
