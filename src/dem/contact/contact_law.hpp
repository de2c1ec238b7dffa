// The contact law: Hertz normal + viscous damping + Mindlin tangential + a rolling model,
// composed at compile time so the force loop is one fused kernel per rolling model.
// A new model is one new piece (a struct with a static apply) plus one line in dispatch.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "dem/contact/contact_state.hpp"
#include "dem/contact/damping_viscous.hpp"
#include "dem/contact/effective_properties.hpp"
#include "dem/contact/normal_hertz.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/contact/tangential_mindlin.hpp"

namespace repose {

// Sub-model names as a scenario gives them (contact.normal, contact.damping,
// contact.tangential, contact.rolling). Normal: "hertz". Damping: "viscous" (Hertz-Mindlin
// from e) or "none". Tangential: "mindlin" (no-slip spring, Coulomb cap) or "none"
// (frictionless). Rolling: "epsd", "epsd2", "cdt", "edem_rvd", "edem_standard", "none".
enum class NormalModel { hertz };
enum class DampingModel { viscous, none };
enum class TangentialModel { mindlin, none };
enum class RollingModel { none, cdt, epsd, epsd2, edem_rvd, edem_standard };
// The moment limiter of the constant-torque models (contact.rolling_limiter,
// rolling_limiter.hpp): none, or stop (the rolling torques may stop a spin, never reverse it).
enum class RollingLimiter { none, stop };

// The models whose torque has a constant size while the spin turns (cdt, edem_rvd,
// edem_standard): the ones the moment limiter is for.
constexpr bool is_constant_torque(RollingModel m) {
  return m == RollingModel::cdt || m == RollingModel::edem_rvd || m == RollingModel::edem_standard;
}

// The names of each family, in the order messages list them.
std::vector<std::string> normal_model_names();
std::vector<std::string> damping_model_names();
std::vector<std::string> tangential_model_names();
std::vector<std::string> rolling_model_names();
std::vector<std::string> rolling_limiter_names();
// Each parser throws InputError naming the key and the allowed names.
NormalModel parse_normal_model(const std::string& name);
DampingModel parse_damping_model(const std::string& name);
TangentialModel parse_tangential_model(const std::string& name);
RollingModel parse_rolling_model(const std::string& name);
RollingLimiter parse_rolling_limiter(const std::string& name);
const char* rolling_model_name(RollingModel m);

struct ContactOptions {
  NormalModel normal = NormalModel::hertz;
  DampingModel damping = DampingModel::viscous;
  TangentialModel tangential_model = TangentialModel::mindlin;
  RollingModel rolling = RollingModel::epsd;
  RollingLimiter rolling_limiter = RollingLimiter::none;
  bool limit_normal_force = false;  // clip Fn at 0 (LIGGGHTS limitForce); off as in physics.md
  TangentialOptions tangential;
  RollingOptions rolling_options;
};

template <class T>
struct ContactResultT {
  Vec3T<T> force_i;   // on i; j gets -force_i
  Vec3T<T> torque_i;  // tangential + rolling torque on i
  Vec3T<T> torque_j;  // on j (ignored for walls)
  T fn{};             // total normal force (E9)
  // The rolling parts of torque_i and torque_j and their caps, which the moment limiter
  // sums per particle.
  Vec3T<T> rolling_i, rolling_j;
  T rolling_cap_i{}, rolling_cap_j{};
};
using ContactResult = ContactResultT<double>;

template <class Rolling>
struct ContactLaw {
  // arm_i, arm_j: distances from the centres to the contact point along n and -n.
  // T = double evaluates one contact, T = f64x4 or f64x8 four or eight (lane by lane the
  // same numbers).
  template <class T>
  static ContactResultT<T> evaluate(const ContactFrameT<T>& c, std::type_identity_t<T> arm_i,
                                    std::type_identity_t<T> arm_j, const PairParamsT<T>& p,
                                    const ContactOptions& o, double dt, ContactHistoryT<T>& h) {
    NormalForceT<T> fn;
    HertzNormal::apply(c, p, fn);
    // The "none" variants are cheap, perfectly predicted branches; the rolling model is the
    // only axis compiled per variant, because it is the one that differs in cost.
    ViscousDamping::apply(c, p, o.damping == DampingModel::viscous, o.limit_normal_force, fn);
    const Vec3T<T> ft = o.tangential_model == TangentialModel::mindlin
                            ? MindlinTangential::apply(c, p, fn, o.tangential, dt, h)
                            : Vec3T<T>{};
    const RollingTorqueT<T> tr = Rolling::apply(c, p, fn, o.rolling_options, dt, h);
    // tau_i = r_i x F_t with r_i = arm_i n; tau_j = r_j x (-F_t) with r_j = -arm_j n.
    const Vec3T<T> nxf = cross(c.n, ft);
    ContactResultT<T> r;
    r.force_i = ft - fn.total * c.n;
    r.torque_i = nxf * arm_i + tr.i;
    r.torque_j = nxf * arm_j + tr.j;  // + (-t) is the same IEEE operation as - t
    r.fn = fn.total;
    r.rolling_i = tr.i;
    r.rolling_j = tr.j;
    r.rolling_cap_i = tr.cap_i;
    r.rolling_cap_j = tr.cap_j;
    return r;
  }
};

// Calls f.template operator()<Rolling>() with the Rolling type chosen at run time, so the
// caller's loop is instantiated once per model and the choice costs nothing per contact.
template <class F>
decltype(auto) dispatch_rolling(RollingModel m, F&& f) {
  switch (m) {
    case RollingModel::none:
      return f.template operator()<RollingNone>();
    case RollingModel::cdt:
      return f.template operator()<RollingCdt>();
    case RollingModel::epsd2:
      return f.template operator()<RollingEpsd2>();
    case RollingModel::edem_rvd:
      return f.template operator()<RollingEdemRvd>();
    case RollingModel::edem_standard:
      return f.template operator()<RollingEdemStandard>();
    case RollingModel::epsd:
    default:
      return f.template operator()<RollingEpsd>();
  }
}

}  // namespace repose
