// Rayleigh and Hertz time scales and the time-step policy.
#include "dem/timestep.hpp"

#include <cmath>
#include <sstream>

#include "dem/contact/effective_properties.hpp"
#include "dem/errors.hpp"

namespace repose {

double rayleigh_time(const Material& m, double radius) {
  return M_PI * radius * std::sqrt(m.density / m.shear_modulus()) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

double hertz_contact_time(double E_eff, double R_eff, double m_eff, double v0) {
  return 2.868 * std::pow(m_eff * m_eff / (R_eff * E_eff * E_eff * v0), 0.2);
}

double hertz_max_overlap(double E_eff, double R_eff, double m_eff, double v0) {
  return std::pow(15.0 * m_eff * v0 * v0 / (16.0 * E_eff * std::sqrt(R_eff)), 0.4);
}

double hertz_max_force(double E_eff, double R_eff, double m_eff, double v0) {
  const double d = hertz_max_overlap(E_eff, R_eff, m_eff, v0);
  return (4.0 / 3.0) * E_eff * std::sqrt(R_eff) * d * std::sqrt(d);
}

TimeStepLimits time_step_limits(const MaterialTable& table, const TimeStepInputs& in) {
  TimeStepLimits L;
  L.rayleigh = INFINITY;
  L.hertz = INFINITY;
  for (const auto& b : in.particles) {
    const Material& m = table.material(b.material);
    const double tr = rayleigh_time(m, b.radius);
    if (tr < L.rayleigh) {
      L.rayleigh = tr;
      L.critical = "Rayleigh time of " + m.name;
    }
    auto consider = [&](const Material& other, double r_eff, double m_eff) {
      L.hertz = std::min(
          L.hertz, hertz_contact_time(effective_youngs(m, other), r_eff, m_eff, in.impact_speed));
    };
    for (const auto& o : in.particles) {
      const double r_eff = b.radius * o.radius / (b.radius + o.radius);
      const double m_eff = b.mass * o.mass / (b.mass + o.mass);
      consider(table.material(o.material), r_eff, m_eff);
    }
    for (int w : in.wall_materials) consider(table.material(w), b.radius, b.mass);
  }
  L.recommended = std::min(in.rayleigh_fraction * L.rayleigh, L.hertz / 20.0);
  L.max_allowed = in.max_rayleigh_fraction * L.rayleigh;
  return L;
}

std::vector<std::string> check_time_step(double dt, const TimeStepLimits& L) {
  std::vector<std::string> warnings;
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    std::ostringstream m;
    m << "key 'time_step' = " << dt << " is out of range; allowed (0, " << L.max_allowed << "] s";
    throw InputError(m.str());
  }
  if (dt > L.max_allowed) {
    std::ostringstream m;
    m << "key 'time_step' = " << dt << " s exceeds the safe bound " << L.max_allowed << " s ("
      << (L.max_allowed / L.rayleigh) * 100 << " % of the " << L.critical << ", " << L.rayleigh
      << " s); use a step of at most that, e.g. the recommended " << L.recommended << " s";
    throw InputError(m.str());
  }
  if (dt > 0.4 * L.rayleigh) {
    std::ostringstream m;
    m << "time step " << dt << " s is " << dt / L.rayleigh * 100 << " % of the Rayleigh time "
      << L.rayleigh << " s (EDEM's guideline is 10-40 %)";
    warnings.push_back(m.str());
  }
  if (dt > L.hertz / 20.0) {
    std::ostringstream m;
    m << "time step " << dt << " s resolves the shortest Hertz contact (" << L.hertz
      << " s at the design impact speed) with only " << L.hertz / dt << " steps (want >= 20)";
    warnings.push_back(m.str());
  }
  return warnings;
}

}  // namespace repose
