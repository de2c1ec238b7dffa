// Runs gnuplot on a kept script for a PNG and an SVG (see gnuplot_plot.hpp).
#include "io/gnuplot_plot.hpp"

#include <cstdlib>
#include <string>

#include "io/atomic_file.hpp"

namespace repose {

namespace {

// Quotes a string for /bin/sh: inside single quotes everything is literal except ' itself.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool run_gnuplot(const std::filesystem::path& dir, const std::string& terminal,
                 const std::string& output, const std::string& script) {
  const std::string setup = "set terminal " + terminal + "; set output '" + output + "'";
  const std::string command = "cd " + shell_quote(dir.string()) + " && gnuplot -e " +
                              shell_quote(setup) + " " + shell_quote(script) + " 2>" +
                              shell_quote(output + ".log");
  if (std::system(command.c_str()) != 0) return false;
  std::error_code ignored;
  std::filesystem::remove(dir / (output + ".log"), ignored);
  return std::filesystem::exists(dir / output);
}

}  // namespace

PlotOutcome render_gnuplot(const std::filesystem::path& dir, const std::string& stem,
                           const std::string& body, int width_px, int height_px) {
  const std::string script = stem + ".gp";
  write_file_atomically((dir / script).string(), body);
  PlotOutcome outcome;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    outcome.message = "gnuplot not found (apt-get install gnuplot-nox); kept " + script;
    return outcome;
  }
  const std::string size = " size " + std::to_string(width_px) + "," + std::to_string(height_px);
  const bool png =
      run_gnuplot(dir, "pngcairo enhanced font 'sans,11'" + size, stem + ".png", script);
  const bool svg = run_gnuplot(dir, "svg enhanced font 'sans,11'" + size, stem + ".svg", script);
  outcome.rendered = png && svg;
  if (!outcome.rendered)
    outcome.message = "gnuplot failed on " + (dir / script).string() + " (see " + stem +
                      (png ? ".svg" : ".png") + ".log)";
  return outcome;
}

}  // namespace repose
