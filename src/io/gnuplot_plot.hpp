// Plots through gnuplot: one script, rendered as PNG and SVG, with the script and its data
// kept beside the pictures so a user can restyle or re-plot them. gnuplot is a tool at run
// time, not a library: when it is missing the data and script are still written and the
// caller is told, so a study never fails for want of a picture.
#pragma once

#include <filesystem>
#include <string>

namespace repose {

struct PlotOutcome {
  bool rendered = false;  // both stem.png and stem.svg were made
  std::string message;    // why not, when not
};

// Writes dir/stem.gp holding `body` (plot commands that refer to data files by their name in
// dir; no terminal or output lines), then runs gnuplot in dir twice, for stem.png (pngcairo)
// and stem.svg. Throws std::runtime_error only if the script cannot be written.
PlotOutcome render_gnuplot(const std::filesystem::path& dir, const std::string& stem,
                           const std::string& body, int width_px = 900, int height_px = 600);

}  // namespace repose
