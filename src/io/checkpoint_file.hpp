// A run's checkpoint file (checkpoint.bin in its staging folder): what `repose run --resume`
// needs to continue the run, namely the build that wrote it, the scenario as given (its
// TOML text and the overrides, so that a scenario file changed since does not matter), the
// checkpoint interval, the VTK series written so far, and the simulation's state. Written
// atomically: a run killed while writing keeps the previous checkpoint.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "io/vtk_writer.hpp"

namespace repose {

struct CheckpointFile {
  std::string build;  // build_id() of the program that wrote it
  std::string scenario_text, scenario_source;
  std::vector<std::string> overrides;
  std::string scenario_json;    // the scenario as read (scenario_to_json), to compare with
  double interval_seconds = 0;  // wall seconds between checkpoints
  std::vector<PvdSeries::Entry> particle_frames, wall_frames;
  std::string state;  // RunOptions::write_checkpoint's bytes
};

// Identifies this program's build: a hash of its executable, so that a rebuild with any change
// is another build (whose numbers may differ in the last bit). Computed once.
const std::string& build_id();

void write_checkpoint_file(const std::string& path, const CheckpointFile& c);
// Throws InputError naming the path for a file that is not a checkpoint of this format.
CheckpointFile read_checkpoint_file(const std::string& path);

// A run's checkpoints into one file: due every file().interval_seconds of wall time since the
// last one (or since it was made); each write is the file with the run's latest state.
class CheckpointSchedule {
 public:
  CheckpointSchedule(CheckpointFile file, std::string path)
      : file_(std::move(file)), path_(std::move(path)), last_(Clock::now()) {}
  bool due() const {
    return std::chrono::duration<double>(Clock::now() - last_).count() >= file_.interval_seconds;
  }
  // The parts besides the state, for the caller to bring up to date before a write.
  CheckpointFile& file() { return file_; }
  void write(const std::string& state) {
    file_.state = state;
    write_checkpoint_file(path_, file_);
    last_ = Clock::now();
  }

 private:
  using Clock = std::chrono::steady_clock;
  CheckpointFile file_;
  std::string path_;
  Clock::time_point last_;
};

}  // namespace repose
