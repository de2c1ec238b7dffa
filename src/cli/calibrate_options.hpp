// The options of `repose calibrate` and what they become: the groups to calibrate, each with
// its scenario, target, box, runs' source and folder, and the folder's definition. Every
// refusal of bad input happens here, before any run and before any folder is made.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/photo_options.hpp"
#include "study/group_calibration.hpp"

namespace repose::cli {

struct CalibrateArgs {
  std::string scenario;  // a group (preset) or a scenario .toml
  bool all = false;
  std::vector<std::string> groups;  // with --all: only these of the seven (default: all)
  std::string target, target_sd, target_repeats, tolerance = "1.0";
  std::string from, budget, batch;
  std::string mu_s = "0.1:0.6", mu_r = "0.05:0.55";  // the adaptive design's box
  std::vector<std::string> lab;                      // photo.json, or photos
  std::vector<std::string> photos;                   // --photo: photos only
  PhotoArgs photo;
  std::string replicates = "10";  // of the verification
  int jobs = 0;
  std::vector<std::string> overrides;
  std::string out, report;
  bool quiet = false;
};

void add_calibrate_options(CLI::App* c, CalibrateArgs& a);

constexpr int kDefaultBudget = 60;

struct CalibrationPlan {
  std::string out;
  nlohmann::json definition;  // calibrate.json
  std::vector<GroupCalibrationRequest> requests;
};

CalibrationPlan plan_calibration(const CalibrateArgs& a);

// "A:B" with 0 <= A < B, for --mu-s and --mu-r.
std::pair<double, double> parse_box_range(const std::string& flag, const std::string& text);

}  // namespace repose::cli
