// SIMD numbers for code written once and run on one value (double) or on several lanes
// (f64x4 or f64x8, GCC/Clang vectors of four or eight doubles), and the one setting of how
// wide the engine's vector code runs. Each lane of a vector operation is
// the IEEE operation on that lane, so contacts evaluated together give exactly the numbers
// of contacts evaluated one by one. Data-dependent branches become lane_select.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace repose {

// How many values at a time the engine's vector code takes: the most this machine runs
// (eight doubles with AVX-512, else four), four (so that a test on an AVX-512 machine checks
// both widths), or one (the finish's one-row loop; the contact batch then takes four, its
// narrowest). No width changes a bit of the results.
enum class SimdWidth { widest, four, one };

using f64x4 = double __attribute__((vector_size(32)));
using i64x4 = std::int64_t __attribute__((vector_size(32)));  // comparison result of f64x4
using f64x8 = double __attribute__((vector_size(64)));
using i64x8 = std::int64_t __attribute__((vector_size(64)));  // comparison result of f64x8

template <class V>
concept DoubleLanes = std::is_same_v<V, f64x4> || std::is_same_v<V, f64x8>;
template <class M>
concept MaskLanes = std::is_same_v<M, i64x4> || std::is_same_v<M, i64x8>;

// Lanes in a number type: 1 for double.
template <class T>
constexpr int lane_count = sizeof(T) / sizeof(double);

inline double lane_sqrt(double x) {
  return std::sqrt(x);
}
template <DoubleLanes V>
[[gnu::always_inline]] inline V lane_sqrt(V x) {
  V r;
  for (int k = 0; k < lane_count<V>; ++k) r[k] = std::sqrt(x[k]);
  return r;
}

inline double lane_abs(double x) {
  return std::fabs(x);
}
template <DoubleLanes V>
[[gnu::always_inline]] inline V lane_abs(V x) {  // clears the sign bit, as fabs does
  using M = decltype(x < x);
  return reinterpret_cast<V>(reinterpret_cast<M>(x) & INT64_MAX);
}

// Per lane: a where m is set (true, or all bits of a comparison result), else b.
inline double lane_select(bool m, double a, double b) {
  return m ? a : b;
}
template <MaskLanes M, DoubleLanes V>
[[gnu::always_inline]] inline V lane_select(M m, V a, V b) {
  return m ? a : b;
}

// True when m is set in any lane: lets a batch skip work that no lane needs (the Coulomb
// limit of contacts that all stick, say), as the scalar code skips it by branching.
inline bool lane_any(bool m) {
  return m;
}
template <MaskLanes M>
[[gnu::always_inline]] inline bool lane_any(M m) {
  std::int64_t any = 0;
  for (int k = 0; k < lane_count<M>; ++k) any |= m[k];
  return any != 0;
}

// The lane type L (integer lanes) whose lane e is f(e), for e from 0 to n - 1: a table of
// shuffle indices or shifts, computed at compile time.
template <class L, class F, std::size_t... e>
constexpr L lane_table(F f, std::index_sequence<e...>) {
  return L{static_cast<std::int64_t>(f(static_cast<int>(e)))...};
}
template <class L, int n, class F>
constexpr L lane_table(F f) {
  return lane_table<L>(f, std::make_index_sequence<n>{});
}

// The value of a lane type with every lane equal to s.
template <class T>
inline T lane_splat(double s) {
  return T{} + s;
}

}  // namespace repose
