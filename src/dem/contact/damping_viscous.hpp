// Viscous normal damping of Hertz-Mindlin (no slip), physics.md (E8)-(E9), from the pair's
// restitution through beta (E5). Optional clipping of the total at zero (limit_normal_force).
#pragma once

#include <cmath>

#include "dem/contact/contact_state.hpp"
#include "dem/contact/effective_properties.hpp"

namespace repose {

struct ViscousDamping {
  static constexpr double kTwoSqrtFiveSixths = 1.8257418583505538;  // 2 sqrt(5/6)

  static void apply(const ContactFrame& c, const PairParams& p, bool enabled,
                    bool limit_normal_force, NormalForce& f) {
    const double vn = dot(c.v_rel, c.n);  // > 0 while approaching
    f.damp_coef = enabled ? -kTwoSqrtFiveSixths * p.beta * std::sqrt(f.Sn * c.m_eff) : 0.0;
    f.damping = f.damp_coef * vn;  // (E8)
    f.total = f.elastic + f.damping;
    if (limit_normal_force && f.total < 0.0) f.total = 0.0;
  }
};

}  // namespace repose
