// Which particle rows each thread owns in a force pass, and what it needs to know about the
// rows of the others, so that every particle's force is summed in one fixed order whatever
// the split: the results do not depend on the thread count or on where the rows are split.
//
// The half neighbour list lists a pair (i, j), i < j, in row i. The owner of row i evaluates
// it and writes its history; the force on j is added by j's owner. When j belongs to another
// thread, that thread evaluates the pair again (a ghost pair, as MPI codes evaluate pairs
// across a domain boundary), from a copy of the history the owner left in the last pass.
// Each particle thus receives its contributions in ascending row order, then its own row's,
// as on one thread.
//
// Because the split no longer changes any bit, it follows the threads' measured speed: the
// cores of a virtual machine run at unequal and changing speeds.
#pragma once

#include <utility>
#include <vector>

#include "dem/neighbours.hpp"

namespace repose {

struct GhostPair {
  int row;   // the listing row, owned by a lower thread
  int pair;  // its index in the neighbour list
};

class RowPartition {
 public:
  // Boundaries are multiples of this many rows: wall-force partial sums are taken per block
  // of rows (so they too are split-independent), and two threads share at most the one cache
  // line of a Vec3 array that straddles their boundary (16 x 24 bytes = 6 lines).
  static constexpr int kAlign = 16;
  // Shared rows lie in a band around each boundary, interleaved with rows no other thread
  // reads. Rows between two shared rows at most kSharedGap apart are shared too, and shared
  // runs are widened to whole blocks of kSharedBlock rows (the widest finish in lanes):
  // runs of a few rows cost more than their rows (see split).
  static constexpr int kSharedGap = 128, kSharedBlock = 8;
  static_assert(kAlign % kSharedBlock == 0);

  // Splits rows by work: `work[i]` is row i's estimated cost; thread t gets the fraction
  // share(t) of the total. Then finds each thread's ghost pairs in `list`.
  void assign(std::vector<long> work, int threads, const NeighbourList& list);
  // Moves the split towards equal busy time: busy_seconds[t] is thread t's time in the force
  // passes since the last call. Then re-assigns with the same work estimate.
  void rebalance(const std::vector<double>& busy_seconds, const NeighbourList& list);
  // Work shares to start from (normalised); empty: equal shares.
  void set_shares(std::vector<double> shares) { share_ = std::move(shares); }

  int threads() const { return static_cast<int>(begin_.size()) - 1; }
  int begin(int t) const { return begin_[t]; }
  int end(int t) const { return begin_[t + 1]; }
  // Runs [first, second) of thread t's rows that other threads read during a force pass
  // (the rows and partners of ghost pairs), with the gaps and blocks of kSharedGap and
  // kSharedBlock; ascending and disjoint. Those rows are moved after a barrier; all others as
  // soon as their forces are summed.
  const std::vector<std::pair<int, int>>& shared_runs(int t) const { return shared_runs_[t]; }
  // The rest of thread t's rows, as runs in the same form (they and the shared runs
  // together cover [begin(t), end(t)) once).
  const std::vector<std::pair<int, int>>& free_runs(int t) const { return free_runs_[t]; }
  const std::vector<GhostPair>& ghosts(int t) const { return ghosts_[t]; }
  double share(int t) const { return share_[t]; }

 private:
  std::vector<long> prefix_;  // prefix sums of the work estimate
  std::vector<double> share_;
  std::vector<int> begin_{0, 0};
  std::vector<std::vector<GhostPair>> ghosts_{1};
  std::vector<std::vector<std::pair<int, int>>> shared_runs_{1}, free_runs_{1};
  void split(const NeighbourList& list);
};

}  // namespace repose
