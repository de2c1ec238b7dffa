// Viscous normal damping of Hertz-Mindlin (no slip), physics.md (E8)-(E9), from the pair's
// restitution through beta (E5). Optional clipping of the total at zero (limit_normal_force).
#pragma once

#include <cmath>

#include "dem/contact/contact_state.hpp"
#include "dem/contact/effective_properties.hpp"

namespace repose {

struct ViscousDamping {
  static constexpr double kTwoSqrtFiveSixths = 1.8257418583505538;  // 2 sqrt(5/6)

  template <class T>
  static void apply(const ContactFrameT<T>& c, const PairParamsT<T>& p, bool enabled,
                    bool limit_normal_force, NormalForceT<T>& f) {
    const T vn = dot(c.v_rel, c.n);  // > 0 while approaching
    f.damp_coef = enabled ? -kTwoSqrtFiveSixths * p.beta * lane_sqrt(f.Sn * c.m_eff) : T{};
    f.damping = f.damp_coef * vn;  // (E8)
    f.total = f.elastic + f.damping;
    if (limit_normal_force) f.total = lane_select(f.total < 0.0, T{}, f.total);
  }
};

}  // namespace repose
