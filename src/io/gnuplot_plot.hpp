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

// `text` as a gnuplot single-quoted string literal, quotes included. Every user string that
// goes into a script must pass through here: inside single quotes gnuplot expands neither
// backquotes nor @macros, and a quote is written twice; newlines and other control characters
// (which would end the command) become spaces. Pair a title or label with `noenhanced` so
// that `_` and `^` in names print literally.
std::string gnuplot_quote(const std::string& text);

// Writes dir/stem.gp holding `body` (plot commands that refer to data files by their name in
// dir; no terminal or output lines), then runs gnuplot in dir twice, for stem.png (pngcairo)
// and stem.svg. Each picture is written under a temporary name and renamed only when gnuplot
// succeeded, so a failure leaves no empty or partial picture. Messages name the files as
// `shown_dir`/... (default `dir`): pass the folder they will be in when the command ends,
// e.g. the final folder of a StagedFolder. Throws std::runtime_error only if the script
// cannot be written.
PlotOutcome render_gnuplot(const std::filesystem::path& dir, const std::string& stem,
                           const std::string& body, const std::filesystem::path& shown_dir = {},
                           int width_px = 900, int height_px = 600);

}  // namespace repose
