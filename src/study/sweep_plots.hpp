// The pictures of a sweep, drawn by gnuplot from files kept beside them: one varied key, the
// angle against it with its 95 % intervals; two keys (the study's friction grid), the angle
// against the second with one curve per value of the first (the study's figure 6) and a
// map of the angle over both (its figure 7).
#pragma once

#include <string>
#include <vector>

#include "io/gnuplot_plot.hpp"
#include "study/replicates.hpp"
#include "study/sweep_definition.hpp"

namespace repose {

// Writes sweep-curves.dat (and sweep-map.dat for two keys), the .gp scripts and the PNG/SVG
// pictures into dir; `shown_dir` names the folder in messages. The outcome of each picture.
std::vector<PlotOutcome> write_sweep_plots(const std::string& dir, const std::string& title,
                                           const std::vector<SweepAxis>& axes,
                                           const std::vector<SweepCase>& cases,
                                           const std::vector<AngleStatistic>& statistics,
                                           const std::string& shown_dir = "");

}  // namespace repose
