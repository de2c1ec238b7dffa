// The machine's memory as the engine meets it on beds beyond the caches, for reading the
// scaling figures of docs/performance.md: the latency of a line from memory, how many lines
// one core keeps in flight, and the rate at which one core reads several sequential streams
// at once (the pair pass reads about a dozen). One thread; `memory-probe` prints a table.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kLine = 64;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// One cache line per element; `next` is the index of the following line of a random cycle,
// so every load depends on the one before and no prefetcher can guess it.
struct alignas(kLine) Line {
  std::size_t next;
  char fill[kLine - sizeof(std::size_t)];
};

// ns per line when `chains` independent random cycles are walked together: with one chain
// the latency, with many the cost of a line when that many misses can overlap.
double chase_ns_per_line(const std::vector<Line>& lines, const std::vector<std::size_t>& order,
                         int chains, std::size_t loads) {
  std::vector<std::size_t> at(chains);
  for (int c = 0; c < chains; ++c) at[c] = order[c * (order.size() / chains)];
  const std::size_t rounds = loads / chains;
  const auto t0 = Clock::now();
  for (std::size_t r = 0; r < rounds; ++r)
    for (int c = 0; c < chains; ++c) at[c] = lines[at[c]].next;
  const double s = seconds_since(t0);
  std::size_t sink = 0;
  for (std::size_t a : at) sink += a;
  if (sink == static_cast<std::size_t>(-1)) std::puts("");  // keeps the walk
  return s * 1e9 / static_cast<double>(rounds * chains);
}

// GB/s when `streams` arrays are read in step, one load per line, best of three passes.
double stream_gb_per_s(std::size_t total_bytes, int streams) {
  const std::size_t n = total_bytes / sizeof(double) / streams;
  std::vector<std::vector<double>> arrays(streams, std::vector<double>(n, 1.0));
  std::vector<const double*> a(streams);
  for (int s = 0; s < streams; ++s) a[s] = arrays[s].data();
  constexpr std::size_t kPerLine = kLine / sizeof(double);
  double best = 1e30, sink = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<double> sum(streams, 0.0);
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < n; i += kPerLine)
      for (int s = 0; s < streams; ++s) sum[s] += a[s][i];
    best = std::min(best, seconds_since(t0));
    for (double v : sum) sink += v;
  }
  if (sink < 0.0) std::puts("");  // keeps the sums
  return static_cast<double>(n * streams * sizeof(double)) / best / 1e9;
}

}  // namespace

int main() {
  constexpr std::size_t kChaseBytes = std::size_t{256} << 20, kStreamBytes = std::size_t{768} << 20;
  constexpr std::size_t kLoads = 20'000'000;
  const std::size_t count = kChaseBytes / kLine;
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64(1));
  std::vector<Line> lines(count);
  for (std::size_t k = 0; k < count; ++k) lines[order[k]].next = order[(k + 1) % count];

  std::printf("random lines of a %zu MiB array (4 KiB pages as the engine gets them)\n",
              kChaseBytes >> 20);
  std::printf("%-8s %-12s %-16s\n", "chains", "ns/line", "lines in flight");
  const double latency = chase_ns_per_line(lines, order, 1, kLoads);
  std::printf("%-8d %-12.1f %-16.1f\n", 1, latency, 1.0);
  for (int chains : {2, 4, 8, 16, 32}) {
    const double ns = chase_ns_per_line(lines, order, chains, kLoads);
    std::printf("%-8d %-12.1f %-16.1f\n", chains, ns, latency / ns);
  }
  lines = {};
  std::printf("\nsequential streams read in step, %zu MiB in all, one load per line\n",
              kStreamBytes >> 20);
  std::printf("%-8s %-12s %-12s\n", "streams", "GB/s", "ns/line");
  for (int streams : {1, 2, 4, 8, 12, 16, 24, 32}) {
    const double gbs = stream_gb_per_s(kStreamBytes, streams);
    std::printf("%-8d %-12.1f %-12.2f\n", streams, gbs, static_cast<double>(kLine) / gbs);
  }
}
