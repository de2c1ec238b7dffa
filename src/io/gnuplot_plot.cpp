// Runs gnuplot on a kept script for a PNG and an SVG (see gnuplot_plot.hpp).
#include "io/gnuplot_plot.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>

#include "io/atomic_file.hpp"

namespace repose {

std::string gnuplot_quote(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'')
      q += "''";
    else if (u < 0x20 || u == 0x7f)
      q += ' ';
    else
      q += c;
  }
  return q + "'";
}

namespace {

// Quotes a string for /bin/sh: inside single quotes everything is literal except ' itself.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// gnuplot opens its output before plotting, so it would leave an empty or partial picture
// when the script fails: it writes to a temporary name, renamed only on success.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& terminal,
                 const std::string& output, const std::string& script) {
  namespace fs = std::filesystem;
  const std::string tmp = "." + output + ".tmp." + std::to_string(::getpid());
  const std::string setup = "set terminal " + terminal + "; set output " + gnuplot_quote(tmp);
  const std::string command = "cd " + shell_quote(dir.string()) + " && gnuplot -e " +
                              shell_quote(setup) + " " + shell_quote(script) + " 2>" +
                              shell_quote(output + ".log");
  const bool ran = std::system(command.c_str()) == 0;
  std::error_code ec;
  const bool made = ran && fs::exists(dir / tmp) && fs::file_size(dir / tmp, ec) > 0 && !ec;
  if (made) fs::rename(dir / tmp, dir / output, ec);
  std::error_code ignored;
  fs::remove(dir / tmp, ignored);
  if (!made || ec) return false;
  fs::remove(dir / (output + ".log"), ignored);
  return true;
}

}  // namespace

PlotOutcome render_gnuplot(const std::filesystem::path& dir, const std::string& stem,
                           const std::string& body, const std::filesystem::path& shown_dir,
                           int width_px, int height_px) {
  const std::string script = stem + ".gp";
  const std::filesystem::path shown = shown_dir.empty() ? dir : shown_dir;
  write_file_atomically((dir / script).string(), body);
  PlotOutcome outcome;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    outcome.message =
        "gnuplot not found (apt-get install gnuplot-nox); kept " + (shown / script).string();
    return outcome;
  }
  const std::string size = " size " + std::to_string(width_px) + "," + std::to_string(height_px);
  const bool png =
      run_gnuplot(dir, "pngcairo enhanced font 'sans,11'" + size, stem + ".png", script);
  const bool svg = run_gnuplot(dir, "svg enhanced font 'sans,11'" + size, stem + ".svg", script);
  outcome.rendered = png && svg;
  if (!outcome.rendered)
    outcome.message = "gnuplot failed on " + (shown / script).string() + " (see " +
                      (shown / (stem + (png ? ".svg" : ".png") + ".log")).string() + ")";
  return outcome;
}

}  // namespace repose
