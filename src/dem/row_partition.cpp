// Row split between threads, ghost pairs and speed balancing (see row_partition.hpp).
#include "dem/row_partition.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace repose {

void RowPartition::assign(std::vector<long> work, int threads, const NeighbourList& list) {
  prefix_.assign(work.size() + 1, 0);
  std::partial_sum(work.begin(), work.end(), prefix_.begin() + 1);
  if (static_cast<int>(share_.size()) != threads) share_.assign(threads, 1.0 / threads);
  split(list);
}

void RowPartition::rebalance(const std::vector<double>& busy_seconds, const NeighbourList& list) {
  const int nt = threads();
  if (nt < 2) return;
  std::vector<double> speed(nt);
  for (int t = 0; t < nt; ++t) {
    const long work = prefix_[end(t)] - prefix_[begin(t)];
    if (work <= 0 || !(busy_seconds[t] > 0.0)) return;  // nothing to judge a speed by
    speed[t] = static_cast<double>(work) / busy_seconds[t];
  }
  const double total = std::accumulate(speed.begin(), speed.end(), 0.0);
  // Half way to the measured balance each time: one window's timing noise moves the split
  // by half as much, and a lasting difference is followed within a few windows.
  double sum = 0.0;
  for (int t = 0; t < nt; ++t) {
    share_[t] = std::max(0.5 * share_[t] + 0.5 * speed[t] / total, 0.05 / nt);
    sum += share_[t];
  }
  for (double& s : share_) s /= sum;
  split(list);
}

void RowPartition::split(const NeighbourList& list) {
  const int n = static_cast<int>(prefix_.size()) - 1;
  const int nt = static_cast<int>(share_.size());
  begin_.assign(nt + 1, n);
  begin_[0] = 0;
  double cumulative = 0.0;
  int i = 0;
  for (int t = 1; t < nt; ++t) {
    cumulative += share_[t - 1];
    const double target = cumulative * static_cast<double>(prefix_[n]);
    while (i < n && static_cast<double>(prefix_[i]) < target) ++i;
    const int aligned = (i + kAlign / 2) / kAlign * kAlign;
    begin_[t] = std::clamp(aligned, begin_[t - 1], n);
  }

  // The farthest any row reaches ahead: only rows that near a boundary can list across it.
  const int* offset = list.offsets();
  const int* partner = list.partners();
  int reach = 0;
  for (int r = 0; r < n; ++r)
    if (offset[r + 1] > offset[r]) reach = std::max(reach, partner[offset[r + 1] - 1] - r);

  ghosts_.assign(nt, {});
  std::vector<std::uint8_t> shared(n, 0);
  for (int t = 1; t < nt; ++t) {
    const int lo = begin(t), hi = end(t);
    if (lo == hi) continue;
    for (int r = std::max(0, lo - reach); r < lo; ++r)
      for (int k = offset[r]; k < offset[r + 1] && partner[k] < hi; ++k)
        if (partner[k] >= lo) {
          ghosts_[t].push_back({r, k});
          shared[r] = shared[partner[k]] = 1;
        }
  }
  // Runs of a few rows cost more than their rows: where a shared run meets a free one,
  // cache lines of the arrays hold rows of both, so lines the other thread reads are written
  // before the barrier; and the finish takes the last rows of a run with masked loads and
  // stores. Gaps are closed and runs widened (kSharedGap, kSharedBlock): the fixed-phase pile
  // test on two threads took about 7 % less time (docs/performance.md). A shared row
  // that no other thread reads is only moved after the barrier: no value changes.
  for (int t = 0; t < nt; ++t) {
    int last = -1;
    for (int r = begin(t); r < end(t); ++r) {
      if (!shared[r]) continue;
      if (last >= 0 && r - last <= kSharedGap)
        std::fill(shared.begin() + last + 1, shared.begin() + r, 1);
      last = r;
    }
    for (int b = begin(t); b < end(t); b += kSharedBlock) {
      const int b_end = std::min(b + kSharedBlock, end(t));
      const auto first = shared.begin() + b, last_row = shared.begin() + b_end;
      if (std::any_of(first, last_row, [](std::uint8_t s) { return s != 0; }))
        std::fill(first, last_row, 1);
    }
  }
  shared_runs_.assign(nt, {});
  free_runs_.assign(nt, {});
  for (int t = 0; t < nt; ++t)
    for (int r = begin(t); r < end(t); ++r) {
      auto& runs = shared[r] ? shared_runs_[t] : free_runs_[t];
      if (!runs.empty() && runs.back().second == r)
        ++runs.back().second;
      else
        runs.push_back({r, r + 1});
    }
}

}  // namespace repose
