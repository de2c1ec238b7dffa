// Random sequential insertion with a spatial hash.
#include "pile/sample_generation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "dem/errors.hpp"

namespace repose {

namespace {

// Draws of the truncated normal before giving up on one diameter: the scenario checks keep
// the acceptance above 4 %, so this is reached only by a spec that skipped them.
constexpr int kMaxRejections = 1000000;

[[noreturn]] void hopeless_normal(const SampleSpec& s) {
  std::ostringstream m;
  m << "key 'sample.diameter_std' = " << s.diameter_std << " m: no diameter in [" << s.diameter_min
    << ", " << s.diameter_max << "] m after " << kMaxRejections
    << " draws of the normal distribution; allowed (0, 10 x (diameter_max - diameter_min)] m";
  throw InputError(m.str());
}

[[noreturn]] void too_many_for_mass(const SampleSpec& s) {
  std::ostringstream m;
  m << "key 'sample.mass' = " << s.mass << " kg needs more than " << kMaxParticles
    << " particles; allowed at most " << kMaxParticles << " (as for sample.count)";
  throw InputError(m.str());
}

}  // namespace

std::vector<double> draw_sample_diameters(const SampleSpec& s, double density,
                                          std::mt19937_64& rng) {
  auto draw = [&]() -> double {
    if (s.distribution == "uniform")
      return std::uniform_real_distribution<double>(s.diameter_min, s.diameter_max)(rng);
    if (s.distribution == "normal") {
      std::normal_distribution<double> g(s.diameter_mean, s.diameter_std);
      for (int k = 0; k < kMaxRejections; ++k) {  // truncated to [min, max] by rejection
        const double d = g(rng);
        if (d >= s.diameter_min && d <= s.diameter_max) return d;
      }
      hopeless_normal(s);
    }
    return s.diameter;
  };
  std::vector<double> d;
  if (s.count > 0) {
    for (int i = 0; i < s.count; ++i) d.push_back(draw());
  } else {
    double mass = 0;
    while (mass < s.mass) {
      if (d.size() >= static_cast<std::size_t>(kMaxParticles)) too_many_for_mass(s);
      d.push_back(draw());
      mass += density * M_PI / 6.0 * d.back() * d.back() * d.back();
    }
  }
  return d;
}

double insertion_column_height(double volume, const InsertionReach& reach, double rmax,
                               double fraction) {
  // Integrate the usable cross-section upwards; reach(z, 0) is the region's own radius at z.
  const double dz = 0.25 * rmax, needed = volume / fraction;
  double height = 0, held = 0, area = 0;
  for (int k = 0; held < needed; ++k) {
    const double a = std::max(0.0, reach(height + 0.5 * dz, 0.0));
    area = M_PI * a * a;
    held += area * dz;
    height += dz;
    if (k > 10000000) throw InputError("insertion region holds no particle");
  }
  height -= (held - needed) / area;  // the last slice only in part
  return height + 2 * rmax;
}

std::vector<Vec3> insert_without_overlap(const std::vector<double>& radii, double radius,
                                         double z_bottom, double fraction, std::mt19937_64& rng) {
  if (!radii.empty() && radius <= *std::max_element(radii.begin(), radii.end())) {
    std::ostringstream m;
    m << "insertion region (radius " << radius << " m) narrower than a particle (radius "
      << *std::max_element(radii.begin(), radii.end()) << " m)";
    throw InputError(m.str());
  }
  return insert_without_overlap(
      radii, [radius](double, double r) { return radius - r; }, radius, z_bottom, fraction, rng);
}

std::vector<Vec3> insert_without_overlap(const std::vector<double>& radii,
                                         const InsertionReach& reach, double max_radius,
                                         double z_bottom, double fraction, std::mt19937_64& rng) {
  if (radii.empty()) return {};
  const double rmax = *std::max_element(radii.begin(), radii.end());
  double volume = 0;
  for (double r : radii) volume += 4.0 / 3.0 * M_PI * r * r * r;
  double height = insertion_column_height(volume, reach, rmax, fraction);

  // Cells of 2 rmax: any overlapping pair lies in neighbouring cells.
  OverlapGrid grid(2.0 * rmax);
  std::vector<Vec3> centres;
  centres.reserve(radii.size());
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t n = 0; n < radii.size(); ++n) {
    const double r = radii[n];
    const double bound = max_radius - r;
    bool placed = false;
    for (int attempt = 0; !placed; ++attempt) {
      if (attempt > 0 && attempt % 2000 == 0) height *= 1.1;  // crowded: grow the column
      // Uniform over the bounding disc (sqrt for area), uniform in height, then rejection:
      // uniform over the region.
      const double rho = bound * std::sqrt(u(rng)), phi = 2 * M_PI * u(rng);
      const Vec3 x{rho * std::cos(phi), rho * std::sin(phi),
                   z_bottom + r + (height - 2 * r) * u(rng)};
      if (rho > reach(x.z - z_bottom, r) || !grid.clear(x, r)) continue;
      grid.add(x, r);
      centres.push_back(x);
      placed = true;
    }
  }
  return centres;
}

bool OverlapGrid::clear(const Vec3& x, double r) const {
  const long ci = cell(x.x), cj = cell(x.y), ck = cell(x.z);
  for (long i = ci - 1; i <= ci + 1; ++i)
    for (long j = cj - 1; j <= cj + 1; ++j)
      for (long k = ck - 1; k <= ck + 1; ++k) {
        const auto it = cells_.find(key(i, j, k));
        if (it == cells_.end()) continue;
        for (int n : it->second)
          if (norm2(centre_[n] - x) < (radius_[n] + r) * (radius_[n] + r)) return false;
      }
  return true;
}

void OverlapGrid::add(const Vec3& x, double r) {
  cells_[key(cell(x.x), cell(x.y), cell(x.z))].push_back(static_cast<int>(centre_.size()));
  centre_.push_back(x);
  radius_.push_back(r);
}

}  // namespace repose
