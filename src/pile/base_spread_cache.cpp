// Spread bases kept for the runs that follow (see base_spread_cache.hpp).
#include "pile/base_spread_cache.hpp"

namespace repose {

std::optional<SpreadBase> BaseSpreadCache::find(const std::string& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [k, base] : entries_)
    if (k == key) return base;
  return std::nullopt;
}

void BaseSpreadCache::keep(const std::string& key, SpreadBase base) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = entries_.begin(); it != entries_.end(); ++it)
    if (it->first == key) {
      entries_.erase(it);
      break;
    }
  entries_.emplace_front(key, std::move(base));
  while (entries_.size() > capacity_) entries_.pop_back();
}

std::size_t BaseSpreadCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

BaseSpreadCache& shared_base_spreads() {
  static BaseSpreadCache cache;
  return cache;
}

}  // namespace repose
