// Whether the sample fits in its container and the set-up in the simulation domain, checked
// with the scenario: a sample that does not fit, or one inserted above the domain's top,
// would otherwise stop the run at its first steps as a blow-up.
#pragma once

#include "pile/scenario.hpp"

namespace repose {

// The simulation domain's top (m above the plate): a particle above it stops the run.
constexpr double kDomainTop = kMaxLabLength;

// The densest random packing of equal spheres: no poured sample is denser in its container.
constexpr double kDensestRandomPacking = 0.64;

// The container's inner volume (m^3): the cylinder, or the funnel's neck and cone.
double container_inner_volume(const ContainerSpec& c);

// Throws InputError, naming the keys, when the container reaches above the domain's top, when
// the sample's solid volume is more than kDensestRandomPacking of the container's, or when the
// loose column the sample is inserted as would reach above the domain's top. dmax is the
// largest sample diameter, density the sample material's (kg/m^3).
void validate_container_fit(const Scenario& s, double dmax, double density);

}  // namespace repose
