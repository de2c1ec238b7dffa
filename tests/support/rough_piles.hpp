// Synthetic piles built like the small heaps of a lifting-cylinder test, for measurement
// tests whose flank angle is known: a straight conical flank of angle alpha under a flat or
// rounded top, a rough surface (tops scattered about the flank, some surface grains
// missing), loose grains lying on the flank, and a sparse monolayer run-out toe reaching a
// third of the foot radius beyond the foot. The truth is alpha, the flank's own slope.
#pragma once

#include <cmath>
#include <random>

#include "measure/pile_sample.hpp"

namespace repose::testing {

enum class PileTop { flat, rounded };

struct RoughPile {
  double alpha_deg = 25;  // the flank's angle: what a ruler on the straight part reads
  double height_d = 6;    // the pile's top (plateau or cap) above the base, in diameters
  PileTop top = PileTop::flat;
  unsigned seed = 1;
  double d = 0.010;  // m, the grains' diameter
};

// The surface height at distance rho from the axis, before roughness.
struct RoughPileSurface {
  double slope, apex, cut, cap_radius, cap_top;
  PileTop top;
  double at(double rho) const {
    const double flank = apex - slope * rho;
    if (top == PileTop::flat) return std::min(flank, cut);
    if (rho >= cap_radius) return flank;
    return cap_top - slope * rho * rho / (2 * cap_radius);  // tangent to the flank at cap_radius
  }
  // Where the straight flank begins: the plateau's edge or the cap's rim.
  double flank_start() const { return top == PileTop::flat ? (apex - cut) / slope : cap_radius; }
};

inline PileSample rough_pile(const RoughPile& p, RoughPileSurface* surface_out = nullptr) {
  std::mt19937_64 rng(p.seed);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<>(lo, hi)(rng);
  };
  const double d = p.d, R = d / 2, slope = std::tan(p.alpha_deg * M_PI / 180);
  RoughPileSurface s{};
  s.slope = slope;
  s.top = p.top;
  s.cut = p.height_d * d;                  // the flat top's height
  s.apex = s.cut + uniform(0.8, 1.6) * d;  // the flank cone's apex 0.8-1.6 d above it
  s.cap_radius = uniform(1.5, 3.0) * d;    // or a rounded cap 3-6 d across
  if (p.top == PileTop::rounded) s.apex = s.cut + slope * s.cap_radius / 2;
  s.cap_top = s.cut;  // the cap's top, continuous with the flank at cap_radius
  const double foot = s.apex / slope, reach = foot * 4.0 / 3.0;

  PileSample pile;
  auto add = [&](double x, double y, double z) {
    pile.centre.push_back({x, y, z});
    pile.radius.push_back(R);
  };
  // Columns on a jittered hexagonal grid, each topped by a grain whose top lies within a
  // quarter diameter of the surface; one in six columns has lost its top grain.
  const int n = static_cast<int>(reach / d) + 2;
  for (int j = -2 * n; j <= 2 * n; ++j)
    for (int i = -n; i <= n; ++i) {
      const double x = (i + (j % 2 != 0 ? 0.5 : 0.0) + uniform(-0.15, 0.15)) * d;
      const double y = (j * std::sqrt(3.0) / 2 + uniform(-0.15, 0.15)) * d;
      double top = s.at(std::hypot(x, y)) + uniform(-0.25, 0.25) * d;
      if (uniform(0, 1) < 1.0 / 6.0) top -= d;
      if (top < d) continue;
      for (double z = top - R; z >= R - 1e-12; z -= d) add(x, y, z);
    }
  // Loose grains resting on the flank: one per 30 surface columns' area.
  const double flank_area = M_PI * foot * foot, column_area = d * d * std::sqrt(3.0) / 2;
  const int loose = static_cast<int>(flank_area / column_area / 30);
  for (int k = 0; k < loose; ++k) {
    const double rho = foot * std::sqrt(uniform(0.04, 0.8)), phi = uniform(0, 2 * M_PI);
    add(rho * std::cos(phi), rho * std::sin(phi), s.at(rho) + R);
  }
  // The run-out toe: grains lying on the base from where the flank is one grain high out to
  // a third of the foot radius beyond the foot, covering a quarter of that ring.
  const double toe_in = (s.apex - d) / slope;
  const int toe =
      static_cast<int>(0.25 * M_PI * (reach * reach - toe_in * toe_in) / (M_PI * R * R));
  for (int k = 0; k < toe; ++k) {
    const double rho = std::sqrt(uniform(toe_in * toe_in, reach * reach)),
                 phi = uniform(0, 2 * M_PI);
    add(rho * std::cos(phi), rho * std::sin(phi), R);
  }
  if (surface_out) *surface_out = s;
  return pile;
}

}  // namespace repose::testing
