// Hertz elastic normal force, physics.md (E6)-(E7). No pow: delta^1.5 = delta * sqrt(delta).
#pragma once

#include <cmath>

#include "dem/contact/contact_state.hpp"
#include "dem/contact/effective_properties.hpp"

namespace repose {

struct HertzNormal {
  template <class T>
  static void apply(const ContactFrameT<T>& c, const PairParamsT<T>& p, NormalForceT<T>& f) {
    f.sqrt_Rd = lane_sqrt(c.R_eff * c.overlap);
    f.Sn = 2.0 * p.E_eff * f.sqrt_Rd;            // (E7)
    f.elastic = (2.0 / 3.0) * f.Sn * c.overlap;  // (E6) = 4/3 E* sqrt(R*) delta^1.5
  }
};

}  // namespace repose
