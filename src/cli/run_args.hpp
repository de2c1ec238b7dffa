// The options of `repose run`, shared by the single run and its replicates.
#pragma once

#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace repose::cli {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  std::optional<std::string> out;  // unset: the default; --out "" is refused, not the default
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool threads_given = false;
  int replicates = 1;
  std::optional<int> jobs;  // replicates at a time (unset: one per core)
  bool quiet = false;
  std::optional<double> checkpoint_every;  // wall seconds between checkpoints
  std::optional<std::string> resume;       // the --out of the run to continue
};

// `repose run … --replicates N` with N > 1 (cli/run_replicates.cpp).
void run_replicates_command(const RunArgs& a);

}  // namespace repose::cli
