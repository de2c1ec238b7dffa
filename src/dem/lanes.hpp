// Numbers for code written once and run on one value (double) or on four lanes (f64x4, a
// GCC/Clang vector of four doubles). Each lane of an f64x4 operation is the IEEE operation
// on that lane, so four contacts evaluated together give exactly the numbers of four
// evaluated one by one. Data-dependent branches become lane_select.
#pragma once

#include <cmath>
#include <cstdint>

namespace repose {

using f64x4 = double __attribute__((vector_size(32)));
using i64x4 = std::int64_t __attribute__((vector_size(32)));  // comparison result of f64x4

inline double lane_sqrt(double x) {
  return std::sqrt(x);
}
[[gnu::always_inline]] inline f64x4 lane_sqrt(f64x4 x) {
  return f64x4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
}

inline double lane_abs(double x) {
  return std::fabs(x);
}
[[gnu::always_inline]] inline f64x4 lane_abs(f64x4 x) {  // clears the sign bit, as fabs does
  return reinterpret_cast<f64x4>(reinterpret_cast<i64x4>(x) & INT64_MAX);
}

// Per lane: a where m is set (true, or all bits of a comparison result), else b.
inline double lane_select(bool m, double a, double b) {
  return m ? a : b;
}
[[gnu::always_inline]] inline f64x4 lane_select(i64x4 m, f64x4 a, f64x4 b) {
  return m ? a : b;
}

// True when m is set in any lane: lets a batch skip work that no lane needs (the Coulomb
// limit of contacts that all stick, say), as the scalar code skips it by branching.
inline bool lane_any(bool m) {
  return m;
}
[[gnu::always_inline]] inline bool lane_any(i64x4 m) {
  return (m[0] | m[1] | m[2] | m[3]) != 0;
}

// The value of a lane type with every lane equal to s.
template <class T>
inline T lane_splat(double s) {
  return T{} + s;
}

}  // namespace repose
