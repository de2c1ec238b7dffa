// Mindlin no-slip tangential spring with history, capped by Coulomb friction,
// physics.md (E10)-(E15): rotate the history into the tangent plane, increment, test the
// spring force against mu_s |Fn|, and scale the spring back to the limit when sliding.
#pragma once

#include <cmath>

#include "dem/contact/contact_state.hpp"
#include "dem/contact/effective_properties.hpp"

namespace repose {

struct TangentialOptions {
  bool damping = true;  // (E11) viscous tangential damping while sticking
  bool rescale_history =
      true;  // (E12) keep |delta_t| when projecting (LAMMPS); false: project only
  bool coulomb_uses_elastic_fn = false;  // (E15) limit mu_s*Fn_el instead of mu_s*|Fn|
};

struct MindlinTangential {
  // Returns the tangential force on i; updates h.tangential. Written without data-dependent
  // branches (lane_select), so that it also evaluates several contacts at once.
  template <class T>
  static Vec3T<T> apply(const ContactFrameT<T>& c, const PairParamsT<T>& p,
                        const NormalForceT<T>& fn, const TangentialOptions& o, double dt,
                        ContactHistoryT<T>& h) {
    Vec3T<T>& delta = h.tangential;
    // (E12) the normal has turned since the last step: bring the spring into the new plane
    // (a zero spring stays zero).
    const T old2 = norm2(delta);
    const T dn = dot(delta, c.n);
    delta -= dn * c.n;
    if (o.rescale_history) {
      // Keep the length: scale by sqrt(old2 / new2), new2 = old2 - dn^2. The normal turns
      // by a tiny angle per step, so the series 1 + q/2 + 3q^2/8 (q = dn^2/old2, error
      // below 1e-16 for q < 1e-6) stands in for the square root and the division. A zero
      // spring gives q = NaN, which selects no scaling, as does q >= 1.
      const T q = dn * dn / old2;
      T scale = lane_select(q < 1e-6, 1.0 + q * (0.5 + 0.375 * q), lane_splat<T>(1.0));
      const auto turned = (q >= 1e-6) & (q < 1.0);  // rare: a sharp turn
      if (lane_any(turned)) scale = lane_select(turned, lane_sqrt(1.0 / (1.0 - q)), scale);
      delta *= scale;
    }
    const Vec3T<T> vt = tangential_part(c.v_rel, c.n);
    delta += vt * dt;  // (E13)

    const T St = 8.0 * p.G_eff * fn.sqrt_Rd;  // (E10)
    const Vec3T<T> spring = -St * delta;      // (E14)
    const T limit = p.mu_s * (o.coulomb_uses_elastic_fn ? fn.elastic : lane_abs(fn.total));
    const T spring2 = norm2(spring);
    Vec3T<T> force = spring;
    if (o.damping) {
      // (E11) eta_t = 2 sqrt(5/6) (-beta) sqrt(St m*) = damp_coef * sqrt(St/Sn)
      const T eta_t = fn.damp_coef * p.sqrt_st_over_sn;
      force = spring - eta_t * vt;
    }
    // (E15) gross sliding: force at the Coulomb limit, spring stretched exactly to it.
    const auto sliding = spring2 > limit * limit;
    if (lane_any(sliding)) {
      const Vec3T<T> at_limit = spring * (limit / lane_sqrt(spring2));
      delta = lane_select(sliding, at_limit * (-1.0 / St), delta);
      force = lane_select(sliding, at_limit, force);
    }
    return force;
  }
};

}  // namespace repose
