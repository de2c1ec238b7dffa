// The sample in its container and the set-up in the domain (see container_fit.hpp).
#include "pile/container_fit.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "dem/errors.hpp"
#include "pile/container.hpp"
#include "pile/sample_generation.hpp"

namespace repose {
namespace {

// The top of a particle base as built: one diameter, or the layer's thickness.
double base_top_estimate(const BaseSpec& b) {
  if (b.kind != "particles") return 0.0;
  return b.layer_thickness > 0 ? b.layer_thickness : b.diameter;
}

// "'container.inner_diameter' = 0.02 m and 'container.height' = 0.3 m", or the funnel's keys.
std::string container_keys(const ContainerSpec& c) {
  std::ostringstream m;
  if (c.is_funnel())
    m << "'container.top_diameter' = " << c.top_diameter
      << " m, 'container.outlet_diameter' = " << c.outlet_diameter
      << " m, 'container.cone_height' = " << c.cone_height
      << " m and 'container.neck_height' = " << c.neck_height << " m";
  else
    m << "'container.inner_diameter' = " << c.inner_diameter
      << " m and 'container.height' = " << c.height << " m";
  return m.str();
}

// "'sample.count' = 2000 particles of 'sample.diameter' = 0.01 m", or by mass.
std::string sample_keys(const SampleSpec& a) {
  std::ostringstream m;
  if (a.count > 0)
    m << "'sample.count' = " << a.count << " particles";
  else
    m << "'sample.mass' = " << a.mass << " kg";
  if (a.distribution == "fixed")
    m << " of 'sample.diameter' = " << a.diameter << " m";
  else
    m << " of 'sample.diameter_min' .. 'sample.diameter_max' = " << a.diameter_min << " .. "
      << a.diameter_max << " m";
  return m.str();
}

void check_container_top(const Scenario& s) {
  const ContainerSpec& c = s.container;
  const double base = base_top_estimate(s.base);
  const double top = base + c.lower_gap() + c.total_height();
  if (top <= kDomainTop) return;
  std::ostringstream m;
  if (c.is_funnel())
    m << "keys 'container.outlet_gap' = " << c.outlet_gap
      << " m, 'container.neck_height' = " << c.neck_height
      << " m and 'container.cone_height' = " << c.cone_height << " m put the funnel's top at "
      << top << " m";
  else
    m << "key 'container.height' = " << c.height << " m puts the cylinder's top at " << top << " m";
  if (base > 0) m << " (on a particle base about " << base << " m thick)";
  m << ", above the simulation domain's top (" << kDomainTop << " m); allowed "
    << (c.is_funnel() ? "outlet_gap + neck_height + cone_height" : "height")
    << " <= " << kDomainTop - base << " m";
  throw InputError(m.str());
}

void check_sample_fits(const Scenario& s, double density) {
  const double solid = sample_solid_volume(s.sample, density);
  const double room = container_inner_volume(s.container);
  if (solid <= kDensestRandomPacking * room) return;
  std::ostringstream m;
  m << "the sample (" << sample_keys(s.sample) << ": " << solid
    << " m^3 of solid) cannot fit in the container (" << container_keys(s.container) << ": " << room
    << " m^3 inside): it needs " << solid / kDensestRandomPacking
    << " m^3 even at the densest random packing (" << kDensestRandomPacking
    << "); allowed a sample of at most " << kDensestRandomPacking * room
    << " m^3 of solid here (about "
    << std::floor(kDensestRandomPacking * room / mean_particle_volume(s.sample))
    << " particles): fewer particles or a larger container";
  throw InputError(m.str());
}

// The sample goes in loose (kInsertionFraction) and its column may rise above the rim (the
// particles fall in as they settle): its top must stay inside the domain.
void check_insertion_column(const Scenario& s, double dmax, double density) {
  const ContainerSpec& c = s.container;
  const double solid = sample_solid_volume(s.sample, density);
  const double column = insertion_column_height(solid, container_insertion_reach(c, 0.01 * dmax),
                                                0.5 * dmax, kInsertionFraction);
  const double bottom = base_top_estimate(s.base) + c.lower_gap();
  if (bottom + column <= kDomainTop) return;
  std::ostringstream m;
  m << "the sample (" << sample_keys(s.sample) << "), inserted loose (solid fraction "
    << kInsertionFraction << ") into the container (" << container_keys(c);
  if (c.is_funnel()) m << ", 'container.outlet_gap' = " << c.outlet_gap << " m";
  m << "), would reach z = " << bottom + column << " m, above the simulation domain's top ("
    << kDomainTop << " m); allowed a column top <= " << kDomainTop
    << " m: fewer particles, a wider container" << (c.is_funnel() ? " or a lower outlet_gap" : "");
  throw InputError(m.str());
}

}  // namespace

double container_inner_volume(const ContainerSpec& c) {
  if (!c.is_funnel()) return M_PI * 0.25 * c.inner_diameter * c.inner_diameter * c.height;
  const double r = 0.5 * c.outlet_diameter, R = 0.5 * c.top_diameter;
  return M_PI * r * r * c.neck_height + M_PI * c.cone_height * (R * R + R * r + r * r) / 3;
}

void validate_container_fit(const Scenario& s, double dmax, double density) {
  check_container_top(s);
  check_sample_fits(s, density);
  check_insertion_column(s, dmax, density);
}

}  // namespace repose
