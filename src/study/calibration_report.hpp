// The report of a calibration, made from its calibration.json alone: report.md with its
// tables, and the surface plot (the angle's mean over the box, the iso-angle curve at the
// target and at target -+ tolerance, the candidate region, the runs and the choice) as PNG
// and SVG with its data and gnuplot script. For several groups (calibrate --all), the study's
// Table 5: group, lab angle, chosen mu_s and mu_r, simulated mean and interval, difference,
// rules passed.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/gnuplot_plot.hpp"

namespace repose {

// One group's report into dir (report.md, surface.*). Throws InputError naming `file` when
// a field the report needs is missing.
std::vector<PlotOutcome> write_calibration_report(const std::string& dir,
                                                  const nlohmann::json& calibration,
                                                  const std::string& file,
                                                  const std::string& shown_dir = {});

// The table of several groups (calibration.json of --all: {"groups": [...], ...}) into
// dir/report.md; each group's own report is in dir/<group>/.
void write_calibration_table(const std::string& dir, const nlohmann::json& all,
                             const std::string& file);

// One row of the table (markdown) for a group's calibration.json.
std::string calibration_table_row(const nlohmann::json& group);

}  // namespace repose
