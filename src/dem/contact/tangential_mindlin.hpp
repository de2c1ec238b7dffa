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
  // Returns the tangential force on i; updates h.tangential.
  static Vec3 apply(const ContactFrame& c, const PairParams& p, const NormalForce& fn,
                    const TangentialOptions& o, double dt, ContactHistory& h) {
    Vec3& delta = h.tangential;
    // (E12) the normal has turned since the last step: bring the spring into the new plane.
    const double old2 = norm2(delta);
    if (old2 > 0.0) {
      const double dn = dot(delta, c.n);
      delta -= dn * c.n;
      if (o.rescale_history) {
        // Keep the length: scale by sqrt(old2 / new2), new2 = old2 - dn^2. The normal turns
        // by a tiny angle per step, so the series 1 + q/2 + 3q^2/8 (q = dn^2/old2, error
        // below 1e-16 for q < 1e-6) saves a square root and a division in the hot loop.
        const double q = dn * dn / old2;
        if (q < 1e-6)
          delta *= 1.0 + q * (0.5 + 0.375 * q);
        else if (q < 1.0)
          delta *= std::sqrt(1.0 / (1.0 - q));
      }
    }
    const Vec3 vt = tangential_part(c.v_rel, c.n);
    delta += vt * dt;  // (E13)

    const double St = 8.0 * p.G_eff * fn.sqrt_Rd;  // (E10)
    const Vec3 spring = -St * delta;               // (E14)
    const double limit = p.mu_s * (o.coulomb_uses_elastic_fn ? fn.elastic : std::fabs(fn.total));
    const double spring2 = norm2(spring);
    if (spring2 > limit * limit) {
      // (E15) gross sliding: force at the Coulomb limit, spring stretched exactly to it.
      const Vec3 force = spring * (limit / std::sqrt(spring2));
      delta = force * (-1.0 / St);
      return force;
    }
    if (!o.damping) return spring;
    // (E11) eta_t = 2 sqrt(5/6) (-beta) sqrt(St m*) = damp_coef * sqrt(St/Sn)
    const double eta_t = fn.damp_coef * p.sqrt_st_over_sn;
    return spring - eta_t * vt;
  }
};

}  // namespace repose
