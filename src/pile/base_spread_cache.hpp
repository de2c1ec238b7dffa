// Spread bases kept for the runs that follow. A glued particle base first spreads without
// friction (particle_base.hpp), so runs whose scenarios differ only in friction coefficients
// (a sweep's cases, a calibration's design, the same seed) spread the same base to the same
// bits. The cache keeps the world and the random state at the spread's end: one run spreads,
// the others start from there and end as they would have, bit for bit.
#pragma once

#include <cstddef>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

namespace repose {

struct SpreadBase {
  std::string world;   // World::save_state at the spread's end
  std::string random;  // the run's random engine then, as text
  int base_particles = 0;
  double simulated_seconds = 0;  // of the spreading phase
  long steps = 0;
  int particles = 0;
  double max_overlap_ratio = 0;  // of the run until then
};

// Keyed by the scenario as the spreading sees it: all of it but the pairs' friction
// coefficients (the caller's to write, e.g. as JSON with them zeroed). Thread-safe; keeps the
// most recent `capacity` bases (a study's sweeps use a few per
// group, one per seed).
class BaseSpreadCache {
 public:
  explicit BaseSpreadCache(std::size_t capacity = 32) : capacity_(capacity) {}
  std::optional<SpreadBase> find(const std::string& key) const;
  void keep(const std::string& key, SpreadBase base);
  std::size_t size() const;

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::list<std::pair<std::string, SpreadBase>> entries_;  // newest first
};

// The one cache that the runs of a process share (sweeps, calibrations, studies).
BaseSpreadCache& shared_base_spreads();

}  // namespace repose
