// Random particles without overlap: diameters drawn from the sample's distribution, and
// positions by random sequential insertion inside a vertical cylinder (the lifting
// cylinder, or the disc of a base layer) or a region of revolution (a funnel), with a hash grid so
// that 10^4 particles take milliseconds. Deterministic for a given seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <unordered_map>
#include <vector>

#include "dem/vec3.hpp"
#include "pile/scenario.hpp"

namespace repose {

// Diameters of the sample: count from sample.count, or from sample.mass and the density.
std::vector<double> draw_sample_diameters(const SampleSpec& s, double density,
                                          std::mt19937_64& rng);

// Spheres placed so far, kept in cells of `cell` (at least the largest diameter), so that a
// new sphere is tested against its neighbours only: clear() says whether a sphere at x of
// radius r overlaps none of them.
class OverlapGrid {
 public:
  explicit OverlapGrid(double cell) : cell_(cell) {}
  bool clear(const Vec3& x, double r) const;
  void add(const Vec3& x, double r);

 private:
  double cell_;
  std::vector<Vec3> centre_;
  std::vector<double> radius_;
  std::unordered_map<long, std::vector<int>> cells_;
  long cell(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long key(long i, long j, long k) {
    return ((i & 0x1fffff) << 42) | ((j & 0x1fffff) << 21) | (k & 0x1fffff);
  }
};

// Centres for spheres of the given radii inside the cylinder r < radius (about the z axis
// through (0, 0)), z >= z_bottom, each at least one radius from the side and the bottom,
// filling upwards at about `fraction` solid volume fraction (random insertion jams near
// 0.38; 0.3 is quick). The column grows as needed.
std::vector<Vec3> insert_without_overlap(const std::vector<double>& radii, double radius,
                                         double z_bottom, double fraction, std::mt19937_64& rng);

// The same inside a region of revolution about the z axis: reach(z, r) is the largest
// distance from the axis of the centre of a sphere of radius r at height z above z_bottom
// that keeps it clear of the region's side (e.g. a funnel's slanted face); it may be <= 0
// where no sphere fits. max_radius bounds reach from above.
using InsertionReach = std::function<double(double z_above_bottom, double r)>;
std::vector<Vec3> insert_without_overlap(const std::vector<double>& radii,
                                         const InsertionReach& reach, double max_radius,
                                         double z_bottom, double fraction, std::mt19937_64& rng);

// The height above z_bottom of the column that holds this solid volume (m^3) at `fraction`
// within reach, for spheres of radius at most rmax: where insert_without_overlap starts (it
// grows the column by 10 % when crowded). Throws InputError when the region holds nothing.
double insertion_column_height(double volume, const InsertionReach& reach, double rmax,
                               double fraction);

// The solid fraction the protocol inserts its sample at (insert_sample in protocol.cpp).
constexpr double kInsertionFraction = 0.3;

}  // namespace repose
