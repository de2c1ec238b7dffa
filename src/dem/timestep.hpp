// Time-step bounds, physics.md section 4: the Rayleigh time (E23), the Hertz contact
// duration (E22), the automatic step, and the check that refuses an unsafe fixed step.
#pragma once

#include <string>
#include <vector>

#include "dem/material.hpp"

namespace repose {

// (E23) T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766)
double rayleigh_time(const Material& m, double radius);
// (E22) T_H = 2.868 (m*^2 / (R* E*^2 v0))^(1/5) for an elastic impact at relative speed v0.
double hertz_contact_time(double E_eff, double R_eff, double m_eff, double v0);
// Peak overlap and force of that impact.
double hertz_max_overlap(double E_eff, double R_eff, double m_eff, double v0);
double hertz_max_force(double E_eff, double R_eff, double m_eff, double v0);

struct TimeStepLimits {
  double rayleigh = 0;     // smallest T_R over the particles present (s)
  double hertz = 0;        // shortest T_H at the design impact speed (s)
  double recommended = 0;  // min(0.2 T_R, T_H / 20)
  double max_allowed = 0;  // a fixed step above this is refused
  std::string critical;    // which material/pair sets the bound
};

struct TimeStepInputs {
  struct Body {
    int material;
    double radius;  // smallest radius of that material; walls: 0 (infinite)
    double mass;    // of that smallest particle
  };
  std::vector<Body> particles;  // one per particle material present
  std::vector<int> wall_materials;
  double impact_speed = 2.0;  // fastest expected impact (m/s)
  double max_rayleigh_fraction = 1.0;
  double rayleigh_fraction = 0.2;  // of the recommended step
};

TimeStepLimits time_step_limits(const MaterialTable& table, const TimeStepInputs& in);

// Returns the warnings for a fixed step dt (EDEM's 40 % of T_R guideline, fewer than 20
// steps per contact) and throws InputError (key 'time_step') if dt exceeds max_allowed.
std::vector<std::string> check_time_step(double dt, const TimeStepLimits& limits);

}  // namespace repose
