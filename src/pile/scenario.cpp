// Range checks of a scenario; every message names the key and the allowed range.
#include "pile/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "dem/contact/contact_law.hpp"
#include "dem/errors.hpp"

namespace repose {
namespace {

void require(bool ok, const std::string& key, double value, const std::string& allowed) {
  if (ok) return;
  std::ostringstream m;
  m << "key '" << key << "' = " << value << " is out of range; allowed " << allowed;
  throw InputError(m.str());
}
void positive(double v, const std::string& key, const char* unit) {
  require(std::isfinite(v) && v > 0, key, v, std::string("(0, inf) ") + unit);
}
void non_negative(double v, const std::string& key, const char* unit) {
  require(std::isfinite(v) && v >= 0, key, v, std::string("[0, inf) ") + unit);
}
void one_of(const std::string& v, const std::string& key, std::initializer_list<const char*> ok) {
  std::string list;
  for (const char* o : ok) {
    if (v == o) return;
    list += list.empty() ? o : std::string(", ") + o;
  }
  throw InputError("key '" + key + "' = \"" + v + "\" is not allowed; allowed: " + list);
}

// The name becomes the output folder runs/<name>-<timestamp>: it must stay one plain folder
// name (no path separators, no leading dot so never "." or "..") of a length any file
// system takes.
void validate_name(const std::string& name) {
  const bool chars_ok = std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.' ||
           ch == '+';
  });
  if (chars_ok && !name.empty() && name.size() <= 100 && name[0] != '.') return;
  throw InputError("key 'name' = \"" + name.substr(0, 40) + (name.size() > 40 ? "..." : "") +
                   "\" is not allowed; allowed: 1 to 100 characters, letters, digits, '-', '_', "
                   "'.' and '+', not starting with '.' (it names the folder runs/<name>-<time>)");
}

// Each band edge on its own first, so a bad value is blamed on its key; then their order,
// naming both.
void validate_measure(const MeasureSpec& m) {
  positive(m.slab_half_width, "measure.slab_half_width", "diameters");
  positive(m.bin_width, "measure.bin_width", "diameters");
  require(std::isfinite(m.band_low) && m.band_low >= 0 && m.band_low < 1, "measure.band_low",
          m.band_low, "[0, 1) and below measure.band_high");
  require(std::isfinite(m.band_high) && m.band_high > 0 && m.band_high <= 1, "measure.band_high",
          m.band_high, "(0, 1] and above measure.band_low");
  if (m.band_low < m.band_high) return;
  std::ostringstream msg;
  msg << "keys 'measure.band_low' = " << m.band_low << " and 'measure.band_high' = " << m.band_high
      << " are out of order; allowed 0 <= band_low < band_high <= 1";
  throw InputError(msg.str());
}

}  // namespace

const Material* Scenario::find_material(const std::string& n) const {
  for (const auto& m : materials)
    if (m.name == n) return &m;
  return nullptr;
}

const PairSpec* Scenario::find_pair(const std::string& x, const std::string& y) const {
  for (const auto& p : pairs)
    if ((p.a == x && p.b == y) || (p.a == y && p.b == x)) return &p;
  return nullptr;
}

void validate_scenario(const Scenario& s) {
  validate_name(s.name);
  for (const auto& m : s.materials) {
    if (m.name.find('-') != std::string::npos || m.name.find('.') != std::string::npos)
      throw InputError("material name '" + m.name +
                       "' must not contain '-' or '.' (pairs are named a-b)");
    validate_material(m);
  }
  for (const auto& p : s.pairs) {
    if (!s.find_material(p.a) || !s.find_material(p.b))
      throw InputError("key 'pairs." + p.a + "-" + p.b + "' names an undefined material");
    validate_pair(p.a, p.b, p.coefficients);
  }
  require(s.time_step >= 0 && std::isfinite(s.time_step), "time_step", s.time_step,
          "(0, Rayleigh bound] s or \"auto\"");
  require(s.time_step_fraction > 0 && s.time_step_fraction <= 1, "time_step_fraction",
          s.time_step_fraction, "(0, 1]");

  parse_normal_model(s.contact.normal);
  parse_damping_model(s.contact.damping);
  parse_tangential_model(s.contact.tangential);
  parse_rolling_model(s.contact.rolling);
  require(s.contact.rolling_viscosity >= 0 && s.contact.rolling_viscosity <= 10,
          "contact.rolling_viscosity", s.contact.rolling_viscosity, "[0, 10]");

  const SampleSpec& a = s.sample;
  if (!s.find_material(a.material))
    throw InputError("key 'sample.material' = \"" + a.material + "\" is not a defined material");
  require(a.count >= 0 && a.count <= 2000000, "sample.count", a.count,
          "[0, 2000000] (0: from mass)");
  if (a.count == 0) positive(a.mass, "sample.mass", "kg (needed when sample.count = 0)");
  one_of(a.distribution, "sample.distribution", {"fixed", "uniform", "normal"});
  if (a.distribution == "fixed") {
    positive(a.diameter, "sample.diameter", "m");
  } else {
    positive(a.diameter_min, "sample.diameter_min", "m");
    require(a.diameter_max >= a.diameter_min && std::isfinite(a.diameter_max),
            "sample.diameter_max", a.diameter_max, "[sample.diameter_min, inf) m");
    if (a.distribution == "normal") {
      require(a.diameter_mean >= a.diameter_min && a.diameter_mean <= a.diameter_max,
              "sample.diameter_mean", a.diameter_mean, "[diameter_min, diameter_max] m");
      positive(a.diameter_std, "sample.diameter_std", "m");
    }
  }

  const ContainerSpec& c = s.container;
  one_of(c.kind, "container.kind", {"cylinder", "funnel"});
  positive(c.wall_thickness, "container.wall_thickness", "m");
  if (!s.find_material(c.material))
    throw InputError("key 'container.material' = \"" + c.material + "\" is not a defined material");
  const double dmax = a.distribution == "fixed" ? a.diameter : a.diameter_max;
  if (c.is_funnel()) {
    // A funnel's outlet narrower than about 4 to 6 particles arches and jams.
    require(std::isfinite(c.outlet_diameter) && c.outlet_diameter >= 3.0 * dmax,
            "container.outlet_diameter", c.outlet_diameter,
            "[3 x the largest sample diameter, inf) m");
    require(std::isfinite(c.top_diameter) && c.top_diameter > c.outlet_diameter,
            "container.top_diameter", c.top_diameter, "(container.outlet_diameter, inf) m");
    positive(c.cone_height, "container.cone_height", "m");
    non_negative(c.neck_height, "container.neck_height", "m");
    non_negative(c.outlet_gap, "container.outlet_gap", "m");
  } else {
    positive(c.inner_diameter, "container.inner_diameter", "m");
    positive(c.height, "container.height", "m");
    require(c.inner_diameter >= 2.0 * dmax, "container.inner_diameter", c.inner_diameter,
            "[2 x the largest sample diameter, inf) m");
  }

  const BaseSpec& b = s.base;
  one_of(b.kind, "base.kind", {"steel", "particles"});
  if (!s.find_material(b.material))
    throw InputError("key 'base.material' = \"" + b.material + "\" is not a defined material");
  if (b.kind == "particles") {
    positive(b.diameter, "base.diameter", "m");
    non_negative(b.layer_thickness, "base.layer_thickness", "m (0: one diameter)");
    non_negative(b.radius, "base.radius", "m (0: automatic)");
  }

  const ProtocolSpec& p = s.protocol;
  positive(p.rest_speed, "protocol.rest_speed", "m/s");
  positive(p.rest_energy_ratio, "protocol.rest_energy_ratio", "");
  non_negative(p.rest_hold, "protocol.rest_hold", "s");
  non_negative(p.base_settle_time, "protocol.base_settle_time", "s");
  positive(p.settle_time, "protocol.settle_time", "s");
  require(p.lift_speed > 0 && p.lift_speed <= 10, "protocol.lift_speed", p.lift_speed,
          "(0, 10] m/s");
  non_negative(p.lift_distance, "protocol.lift_distance", "m (0: auto)");
  non_negative(p.lift_margin, "protocol.lift_margin", "diameters");
  positive(p.lift_max_time, "protocol.lift_max_time", "s");
  positive(p.final_time, "protocol.final_time", "s");
  if (!p.rest_detection && p.lift_distance == 0)
    throw InputError(
        "key 'protocol.lift_distance' must be set (m) when protocol.rest_detection = false");
  validate_measure(s.measure);
  non_negative(s.output.vtk_interval, "output.vtk_interval", "s (0: final frame only)");
}

}  // namespace repose
