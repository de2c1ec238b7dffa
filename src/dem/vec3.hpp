// Small 3-vector used throughout the engine (positions, velocities, forces). Vec3 holds
// doubles; Vec3T<f64x4> holds four lanes per component (f64x8 eight), so that the contact
// law written once for Vec3T<T> evaluates one contact or several at a time (dem/simd.hpp).
#pragma once

#include <cmath>
#include <type_traits>

#include "dem/simd.hpp"

namespace repose {

template <class T>
struct Vec3T {
  T x{}, y{}, z{};

  constexpr Vec3T() = default;
  constexpr Vec3T(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}

  constexpr Vec3T& operator+=(const Vec3T& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  constexpr Vec3T& operator-=(const Vec3T& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  // s: a number of the lane type, or a plain double applied to every lane.
  template <class S>
  requires std::is_same_v<S, T> || std::is_same_v<S, double>
  constexpr Vec3T& operator*=(S s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

using Vec3 = Vec3T<double>;

template <class T>
constexpr Vec3T<T> operator+(Vec3T<T> a, const Vec3T<T>& b) {
  return a += b;
}
template <class T>
constexpr Vec3T<T> operator-(Vec3T<T> a, const Vec3T<T>& b) {
  return a -= b;
}
template <class T>
constexpr Vec3T<T> operator-(const Vec3T<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T, class S>
requires std::is_same_v<S, T> || std::is_same_v<S, double>
constexpr Vec3T<T> operator*(Vec3T<T> a, S s) {
  return a *= s;
}
template <class T, class S>
requires std::is_same_v<S, T> || std::is_same_v<S, double>
constexpr Vec3T<T> operator*(S s, Vec3T<T> a) {
  return a *= s;
}
template <class T>
constexpr T dot(const Vec3T<T>& a, const Vec3T<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
constexpr Vec3T<T> cross(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
constexpr T norm2(const Vec3T<T>& a) {
  return dot(a, a);
}
template <class T>
inline T norm(const Vec3T<T>& a) {
  return lane_sqrt(norm2(a));
}
inline bool is_finite(const Vec3& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}
// Component of a perpendicular to the unit vector n.
template <class T>
constexpr Vec3T<T> tangential_part(const Vec3T<T>& a, const Vec3T<T>& n) {
  return a - dot(a, n) * n;
}
// Per lane: a where m is set, else b.
template <class M, class T>
inline Vec3T<T> lane_select(const M& m, const Vec3T<T>& a, const Vec3T<T>& b) {
  return {lane_select(m, a.x, b.x), lane_select(m, a.y, b.y), lane_select(m, a.z, b.z)};
}

}  // namespace repose
