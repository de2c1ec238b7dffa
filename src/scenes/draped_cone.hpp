// A pile surface whose slope is known by construction and whose grains lie as DEM leaves
// them: a rigid rough cone of a given angle (one layer of glued sample grains on a cone
// standing on the scenario's plate) with the scenario's sample material poured over it, so
// that it drapes the cone a few grains deep and runs out at the foot. The flank's true
// slope is the cone's; the measurement's estimators are checked against it
// (docs/precision.md, bench/draped-cones.sh).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "measure/image/run_silhouettes.hpp"
#include "measure/profile_angle.hpp"
#include "pile/protocol.hpp"
#include "pile/scenario.hpp"

namespace repose {

struct DrapedConeOptions {
  double angle_deg = 30.0;   // the cone's slope, (0, 60) degrees
  double cone_height = 6.0;  // the apex grain's top above the plate, in sample diameters d
  double drape_depth = 1.0;  // the poured layer's mean thickness, in d
  double max_time = 4.0;     // s: the pour ends on the scenario's rest criterion or here
  std::uint64_t seed = 1;    // the cone's ring phases and the poured grains
  int threads = 1;
};

// Every estimator of docs/precision.md for one pile, degrees (NaN where invalid).
struct EstimatorAngles {
  double profile = 0;      // the profile over its directions: the headline
  double four = 0;         // +x, -x, +y, -y
  double surface = 0;      // the surface (cone) fit
  double silhouettes = 0;  // the four silhouettes' line
  double bell = 0;         // the Gaussian bell's inflection slope
};

// The five estimators of a measured pile: its profiles and its silhouettes (none: NaN).
EstimatorAngles estimators_of(const PileMeasurement& m, const std::vector<SilhouetteView>& views);
// The same, measured here with `options` (profiles and silhouettes alike).
EstimatorAngles measure_estimators(const PileSample& pile, const ProfileOptions& options);

// The poured layer as it came to rest, in the cone's frame (draped_cone.cpp, fit_drape).
struct DrapeFit {
  double angle_deg = NAN;  // the slope of the layer's top over the face: the cone's if even
  double depth_top = NAN, depth_foot = NAN;  // m, the layer's top above the cone of glued
                                             // centres, at either end of the fitted range
};

struct DrapedConeResult {
  // The run as a pile test reports it: the phase, warnings, the final state (the cone's
  // grains frozen), the measurement of cone and drape together about the axis (0, 0) from
  // the plate (z = 0), and its silhouettes.
  PileResult pile;
  EstimatorAngles angles;
  double true_angle_deg = 0;
  int cone_particles = 0, drape_particles = 0;
  double foot_radius = 0;  // m, where the cone of glued centres is half a diameter high
  DrapeFit drape;
};

// The plate, the cone's glued grains (rings one diameter apart along the slant, at most one
// diameter apart around, so that no grain falls through) and the poured grains at random
// in a shell over the cone; run to rest and measured. The scenario gives the materials, the
// pairs, the contact model, the time step, the sample's material and size distribution, the
// plate's material and the rest criterion; its container, protocol phases and counts are
// not used. Throws InputError for options out of range.
DrapedConeResult simulate_draped_cone(const Scenario& scenario, const DrapedConeOptions& options);

// The options' problem, or an empty string.
std::string draped_cone_problem(const DrapedConeOptions& options);

// The pile sample of a final state: every particle (cone and drape).
PileSample draped_cone_sample(const Particles& particles);

}  // namespace repose
