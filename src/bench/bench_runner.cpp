// Settled-bed benchmark: settle once with the most threads, then time each thread count
// from that same state.
#include "bench/bench_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <thread>

#include <sys/resource.h>

#include "bench/bed_file.hpp"
#include "dem/errors.hpp"
#include "scenes/scenes.hpp"

namespace repose {

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
}  // namespace

std::vector<BenchRun> run_bed_benchmark(const BenchOptions& o) {
  using clock = std::chrono::steady_clock;
  if (o.repeats < 1 || o.repeats > 100)
    throw InputError("bench: key 'repeats' = " + std::to_string(o.repeats) +
                     " is out of range; allowed [1, 100]");
  std::vector<BenchRun> runs;
  for (double d : o.strays)
    if (!(d >= 0.0 && d <= 1e4))
      throw InputError("bench: key 'strays' has " + std::to_string(d) + "; allowed [0, 10000] m");
  const int max_threads = *std::max_element(o.threads.begin(), o.threads.end());
  const double max_stray = *std::max_element(o.strays.begin(), o.strays.end());
  for (int n : o.sizes) {
    SettledBedOptions so;
    so.count = n;
    so.time_step = o.time_step;
    so.threads = max_threads;
    so.shuffle_rows = o.shuffle_rows;
    so.sort_interval = o.sort_interval;
    so.stray_room = max_stray;
    World settled = make_settled_bed(so);
    const std::string path = bed_path(o, n);
    const bool load = !path.empty() && std::filesystem::exists(path);
    double settle_s = 0;
    if (load) {
      const BedFileHeader h = read_bed_file(path, settled);
      if (h.settle_time != o.settle_time || h.time_step != o.time_step)
        throw InputError(path + ": keys 'settle_time_s' and 'time_step_s' are " +
                         std::to_string(h.settle_time) + " and " + std::to_string(h.time_step) +
                         " s; this benchmark settles " + std::to_string(o.settle_time) +
                         " s in steps of " + std::to_string(o.time_step) +
                         " s (pass that --settle-time, or remove the file)");
      const bool other_rows =
          (h.sort_interval >= 0 && h.sort_interval != o.sort_interval) ||
          (h.shuffled_rows >= 0 && h.shuffled_rows != static_cast<int>(o.shuffle_rows));
      if (other_rows)
        throw InputError(
            path + ": keys 'sort_interval' and 'shuffled_rows' are " +
            std::to_string(h.sort_interval) + " and " + std::to_string(h.shuffled_rows) +
            "; this benchmark uses " + std::to_string(o.sort_interval) + " and " +
            std::to_string(static_cast<int>(o.shuffle_rows)) +
            " (match them with --sort-interval and --lattice-order, or remove the file)");
      settled.run(BenchOptions::kWarmUpSteps);
      if (o.verbose)
        std::printf("bed of %d pellets loaded from %s (max speed %.3g m/s)\n", n, path.c_str(),
                    settled.max_speed());
    } else {
      const auto s0 = clock::now();
      settled.run(static_cast<long>(o.settle_time / o.time_step));
      settle_s = std::chrono::duration<double>(clock::now() - s0).count();
      if (o.verbose)
        std::printf("bed of %d pellets settled in %.1f s wall (max speed %.3g m/s)\n", n, settle_s,
                    settled.max_speed());
      if (!path.empty()) {
        std::filesystem::create_directories(o.beds_dir);
        write_bed_file(path, settled,
                       {n, o.settle_time, o.time_step, settled_bed_width(n), o.sort_interval,
                        static_cast<int>(o.shuffle_rows)});
        if (o.verbose) std::printf("  saved as %s\n", path.c_str());
      }
    }
    std::fflush(stdout);
    const std::size_t first = runs.size();
    // One case per stray and thread count, strays outermost.
    std::vector<long> contacts;  // pair and wall contacts of each case's run
    for (double d : o.strays)
      for (int t : o.threads) {
        BenchRun r;
        r.particles = n;
        r.threads = t;
        r.stray = d;
        r.steps = o.steps;
        runs.push_back(r);
        contacts.push_back(0);
      }
    const std::size_t cases = runs.size() - first;
    for (int rep = 0; rep < o.repeats; ++rep) {
      for (std::size_t q = 0; q < cases; ++q) {
        // Every other repeat runs the cases in reverse order.
        const std::size_t c = rep % 2 ? cases - 1 - q : q;
        BenchRun& r = runs[first + c];
        World w = settled;
        if (r.stray > 0.0) add_stray_pellet(w, r.stray);
        // Not timed: every case starts from a fresh list, the stray pellet's rows included.
        w.prepare();
        w.set_threads(r.threads);
        const long builds0 = w.neighbours().builds();
        const long contacts0 = w.contact_evaluations();
        const auto t0 = clock::now();
        w.run(o.steps);
        r.wall_seconds_runs.push_back(std::chrono::duration<double>(clock::now() - t0).count());
        // The same state and thread count repeat to the last bit: counts from any run.
        contacts[c] = w.contact_evaluations() - contacts0;
        r.contacts_per_particle = static_cast<double>(contacts[c]) / o.steps / n;
        r.neighbour_builds = w.neighbours().builds() - builds0;
        r.engine_bytes_per_particle = static_cast<double>(w.memory_bytes()) / n;
      }
    }
    for (std::size_t c = 0; c < cases; ++c) {
      BenchRun& r = runs[first + c];
      const double wall = median(r.wall_seconds_runs);
      r.wall_seconds = wall;
      r.particle_steps_per_second = static_cast<double>(n) * o.steps / wall;
      r.ns_per_particle_step = 1e9 / r.particle_steps_per_second;
      r.ns_per_contact = contacts[c] > 0 ? wall * 1e9 / contacts[c] : 0.0;
      r.settle_wall_seconds = settle_s;
      r.bed_loaded = load;
      if (o.verbose) {
        char stray[48] = "";
        if (r.stray > 0.0) std::snprintf(stray, sizeof stray, ", stray pellet %g m above", r.stray);
        std::printf(
            "  %6d particles, %d thread(s)%s: %.3e particle-steps/s, %.1f ns/particle-step, "
            "%.1f ns/contact, %.2f contacts/particle, %ld rebuilds, %.0f B/particle",
            n, r.threads, stray, r.particle_steps_per_second, r.ns_per_particle_step,
            r.ns_per_contact, r.contacts_per_particle, r.neighbour_builds,
            r.engine_bytes_per_particle);
        if (o.repeats > 1) {
          const auto [lo, hi] =
              std::minmax_element(r.wall_seconds_runs.begin(), r.wall_seconds_runs.end());
          std::printf(" (median of %d runs; %.1f to %.1f ns/particle-step)", o.repeats,
                      *lo * 1e9 / n / o.steps, *hi * 1e9 / n / o.steps);
        }
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
  return runs;
}

std::string bed_path(const BenchOptions& o, int count) {
  if (o.beds_dir.empty()) return "";
  return (std::filesystem::path(o.beds_dir) / ("bed-" + std::to_string(count) + ".csv")).string();
}

namespace {
// Peak resident memory of this process so far (kB on Linux).
long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}
}  // namespace

nlohmann::json bench_to_json(const BenchOptions& o, const std::vector<BenchRun>& runs) {
  nlohmann::json j;
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  j["date"] = date;
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["workload"] = "settled bed of pellets (d 10 mm, 2284 kg/m3, E 2.5e7, nu 0.25), steel box";
  j["time_step"] = o.time_step;
  j["steps"] = o.steps;
  j["rows"] = o.shuffle_rows ? "random" : "lattice";
  j["sort_interval"] = o.sort_interval;
  j["repeats"] = o.repeats;
  j["strays_m"] = o.strays;
  j["beds_dir"] = o.beds_dir;
  // Peak memory of the whole benchmark (the largest bed dominates), and per particle of it.
  const int largest = *std::max_element(o.sizes.begin(), o.sizes.end());
  j["peak_rss_kb"] = peak_rss_kb();
  j["peak_rss_bytes_per_particle_of_largest_bed"] = peak_rss_kb() * 1024.0 / largest;
  for (const auto& r : runs) {
    j["runs"].push_back({{"particles", r.particles},
                         {"threads", r.threads},
                         {"stray_m", r.stray},
                         {"steps", r.steps},
                         {"wall_seconds", r.wall_seconds},
                         {"wall_seconds_runs", r.wall_seconds_runs},
                         {"particle_steps_per_second", r.particle_steps_per_second},
                         {"ns_per_particle_step", r.ns_per_particle_step},
                         {"ns_per_contact", r.ns_per_contact},
                         {"contacts_per_particle", r.contacts_per_particle},
                         {"neighbour_builds", r.neighbour_builds},
                         {"settle_wall_seconds", r.settle_wall_seconds},
                         {"bed_loaded", r.bed_loaded},
                         {"engine_bytes_per_particle", r.engine_bytes_per_particle}});
  }
  return j;
}

}  // namespace repose
