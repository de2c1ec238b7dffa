// Plain data passed between the contact sub-models: the geometry and kinematics of one
// contact (ContactFrame), its stored history, and the result on body i. Each is a template
// on the number type (double, or f64x4 for four contacts at once; see dem/simd.hpp).
#pragma once

#include "dem/vec3.hpp"

namespace repose {

// One contact between body i (always a particle) and body j (a particle or a wall).
template <class T>
struct ContactFrameT {
  Vec3T<T> n;                 // unit normal from i towards j (towards the wall for wall contacts)
  T overlap{};                // delta_n > 0
  T R_eff{};                  // R* (E3); R_i for walls
  T m_eff{};                  // m* (E4); m_i for walls (and for a frozen partner)
  T I_roll{};                 // rolling inertia I_r (E21d)
  Vec3T<T> v_rel;             // velocity of i relative to j at the contact point (E0)
  Vec3T<T> omega_i, omega_j;  // each body's own spin (omega_j = 0 for walls)
  T arm_i{}, arm_j{};         // centre to contact point along n and -n (arm_j = 0 for walls)
};
using ContactFrame = ContactFrameT<double>;

// Per-contact memory, zeroed when the contact forms and dropped when it opens.
template <class T>
struct ContactHistoryT {
  Vec3T<T> tangential;  // delta_t (m), (E12)-(E15)
  Vec3T<T> rolling;     // M_k (N m), (E21b)
};
using ContactHistory = ContactHistoryT<double>;

// Normal force split into its elastic and damping parts, with the stiffnesses the other
// sub-models reuse (so each square root is taken once).
template <class T>
struct NormalForceT {
  T elastic{};    // Fn_el (E6)
  T damping{};    // Fn_d (E8)
  T total{};      // Fn (E9), > 0 is repulsive
  T Sn{};         // (E7)
  T sqrt_Rd{};    // sqrt(R* delta)
  T damp_coef{};  // 2 sqrt(5/6) (-beta) sqrt(Sn m*), so Fn_d = damp_coef * vn
};
using NormalForce = NormalForceT<double>;

}  // namespace repose
