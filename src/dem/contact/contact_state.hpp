// Plain data passed between the contact sub-models: the geometry and kinematics of one
// contact (ContactFrame), its stored history, and the result on body i.
#pragma once

#include "dem/vec3.hpp"

namespace repose {

// One contact between body i (always a particle) and body j (a particle or a wall).
struct ContactFrame {
  Vec3 n;              // unit normal from i towards j (towards the wall for wall contacts)
  double overlap = 0;  // delta_n > 0
  double R_eff = 0;    // R* (E3); R_i for walls
  double m_eff = 0;    // m* (E4); m_i for walls (and for a frozen partner)
  double I_roll = 0;   // rolling inertia I_r (E21d)
  Vec3 v_rel;          // velocity of i relative to j at the contact point (E0)
  Vec3 omega_rel;      // omega_i - omega_j (omega_i for walls)
};

// Per-contact memory, zeroed when the contact forms and dropped when it opens.
struct ContactHistory {
  Vec3 tangential;  // delta_t (m), (E12)-(E15)
  Vec3 rolling;     // M_k (N m), (E21b)
};

// Normal force split into its elastic and damping parts, with the stiffnesses the other
// sub-models reuse (so each square root is taken once).
struct NormalForce {
  double elastic = 0;    // Fn_el (E6)
  double damping = 0;    // Fn_d (E8)
  double total = 0;      // Fn (E9), > 0 is repulsive
  double Sn = 0;         // (E7)
  double sqrt_Rd = 0;    // sqrt(R* delta)
  double damp_coef = 0;  // 2 sqrt(5/6) (-beta) sqrt(Sn m*), so Fn_d = damp_coef * vn
};

}  // namespace repose
