// `repose bench`: throughput on dense settled beds; prints and writes JSON.
#include <cstdio>
#include <memory>
#include <string>

#include "bench/bench_runner.hpp"
#include "cli/arg_parsing.hpp"
#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/staged_folder.hpp"

namespace repose::cli {

void register_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto out = std::make_shared<std::string>("bench.json");
  CLI::App* c = app.add_subcommand(
      "bench", "Time the engine on dense settled beds of pellets (particle-steps/s)");
  c->add_option("--sizes", o->sizes, "bed sizes (particles)")->capture_default_str();
  c->add_option("--threads", o->threads, "thread counts to time")->capture_default_str();
  c->add_option("--steps", o->steps, "timed steps per run")
      ->check(CLI::Range(1L, 100000000L))
      ->capture_default_str();
  c->add_option("--repeats", o->repeats,
                "timed runs per size and thread count, thread counts alternated; the median "
                "is reported")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  c->add_option("--settle-time", o->settle_time, "settling before timing (s), more than 0")
      ->check(finite_in(1e-6, 100.0))
      ->capture_default_str();
  c->add_option("--sort-interval", o->sort_interval,
                "spatial re-sort of the particle rows every N list builds (0: never)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  c->add_option("--strays", o->strays,
                "time each bed also with one glued pellet this far above it (m; 0: the bed alone)")
      ->check(finite_in(0.0, 1e4))
      ->capture_default_str();
  c->add_flag("!--lattice-order", o->shuffle_rows,
              "keep the rows in lattice order (default: random, as random insertion leaves them)");
  c->add_option("--beds", o->beds_dir,
                "directory of settled beds: load bed-<count>.csv from it when there, else "
                "settle the bed and save it there (a loaded bed gets 200 untimed steps first)");
  c->add_option("--out", *out, "JSON result file")->capture_default_str();
  c->callback([o, out]() {
    check_output_file(*out, "--out");
    const auto runs = run_bed_benchmark(*o);
    write_file_atomically(*out, bench_to_json(*o, runs).dump(2) + "\n");
    std::printf("wrote %s\n", out->c_str());
  });
}

}  // namespace repose::cli
