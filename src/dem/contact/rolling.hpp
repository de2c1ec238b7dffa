// Rolling resistance models, physics.md section 3. Each adds a torque pair and no force.
//   RollingNone  - no resistance
//   RollingCdt   - constant directional torque (E20), LIGGGHTS cdt
//   RollingEpsd  - elastic-plastic spring-dashpot (E21), Ai et al. Type C; the default
//   RollingEpsd2 - epsd with k_r = St R*^2 and no dashpot (LIGGGHTS epsd2)
// All cap the torque at mu_r R* Fn. Each returns the rolling torque on i; on j it is the
// negative (the models conserve angular momentum).
#pragma once

#include <cmath>

#include "dem/contact/contact_state.hpp"
#include "dem/contact/effective_properties.hpp"

namespace repose {

struct RollingOptions {
  bool use_total_fn = false;         // torque cap from |Fn| instead of Fn_el (section 3)
  double epsd_viscosity = 0.3;       // eta_r of (E21d)
  bool epsd_project_history = true;  // keep M_k in the tangent plane (LAMMPS does; LIGGGHTS not)
};

template <class T>
inline T rolling_fn(const NormalForceT<T>& fn, const RollingOptions& o) {
  return o.use_total_fn ? lane_abs(fn.total) : fn.elastic;
}

// Each model: apply() returns the rolling torque on i. Written without data-dependent
// branches (lane_select), so that it also evaluates several contacts at once.
struct RollingNone {
  static constexpr const char* name = "none";
  template <class T>
  static Vec3T<T> apply(const ContactFrameT<T>&, const PairParamsT<T>&, const NormalForceT<T>&,
                        const RollingOptions&, double, ContactHistoryT<T>&) {
    return {};
  }
};

struct RollingCdt {
  static constexpr const char* name = "cdt";
  static constexpr double kEpsilon = 1e-12;  // rad/s, guards the unit vector
  template <class T>
  static Vec3T<T> apply(const ContactFrameT<T>& c, const PairParamsT<T>& p,
                        const NormalForceT<T>& fn, const RollingOptions& o, double,
                        ContactHistoryT<T>&) {
    const Vec3T<T> w = tangential_part(c.omega_rel, c.n);  // (E20) torsion removed
    const T wn = norm(w);
    const Vec3T<T> torque = w * (-p.mu_r * rolling_fn(fn, o) * c.R_eff / wn);
    return lane_select(wn < kEpsilon, Vec3T<T>{}, torque);
  }
};

// Shared spring-dashpot core of epsd and epsd2; only the stiffness and the dashpot differ.
template <bool kEpsd2>
struct RollingSpringDashpot {
  static constexpr const char* name = kEpsd2 ? "epsd2" : "epsd";
  template <class T>
  static Vec3T<T> apply(const ContactFrameT<T>& c, const PairParamsT<T>& p,
                        const NormalForceT<T>& fn, const RollingOptions& o, double dt,
                        ContactHistoryT<T>& h) {
    const Vec3T<T> w = tangential_part(c.omega_rel, c.n);  // (E21)
    const T R2 = c.R_eff * c.R_eff;
    T kr;
    if constexpr (kEpsd2) {
      kr = 8.0 * p.G_eff * fn.sqrt_Rd * R2;  // St R*^2
    } else {
      const T kn = fn.elastic / c.overlap;  // secant stiffness (E21a)
      kr = 2.25 * kn * p.mu_r * p.mu_r * R2;
    }
    Vec3T<T>& M = h.rolling;
    if (o.epsd_project_history) M = tangential_part(M, c.n);
    M += w * (kr * dt);                                   // (E21b)
    const T Mmax = p.mu_r * c.R_eff * rolling_fn(fn, o);  // (E21c)
    const T M2 = norm2(M);
    const auto at_limit = M2 > Mmax * Mmax;
    if (lane_any(at_limit)) M = lane_select(at_limit, M * (Mmax / lane_sqrt(M2)), M);
    if constexpr (kEpsd2) {
      return -M;
    } else {
      const T Cr = 2.0 * o.epsd_viscosity * lane_sqrt(c.I_roll * kr);  // (E21d)
      return lane_select(at_limit, -M, -(M + w * Cr));                 // (E21e)
    }
  }
};
using RollingEpsd = RollingSpringDashpot<false>;
using RollingEpsd2 = RollingSpringDashpot<true>;

}  // namespace repose
