// The report of a whole study folder (`repose study`): the calibration's table of the groups,
// then per group its sweep's figures (angle against mu_r per mu_s, the map over both) and its
// surface with the band of consistent pairs, and the lifting-speed study's plot.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace repose {

struct StudyReportInput {
  std::string dir;                  // the study folder
  std::vector<std::string> groups;  // each with sweeps/<group>/ and calibration/<group>/
  nlohmann::json calibration;       // calibration/calibration.json
  bool speed_study = false;         // speed-study/ holds the lifting-speed study
  std::string command;              // the command line that reproduces the study
};

// Writes DIR/report.md atomically.
void write_study_report(const StudyReportInput& in);

}  // namespace repose
