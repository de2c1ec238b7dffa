// CLI11 checks of option values, with messages that name what the option expects (the text of
// the jobs' options is read by io/option_text.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "io/option_text.hpp"

namespace repose::cli {

// A CLI11 check: a finite number in [lo, hi]. CLI::Range alone lets "nan" through (every
// comparison with NaN is false), and a NaN or negative time silently became a default.
inline CLI::Validator finite_in(double lo, double hi) {
  char range[64];
  std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
  const std::string allowed = range;
  return CLI::Validator(
      [lo, hi, allowed](std::string& text) -> std::string {
        const std::optional<double> read = read_number(text);
        const double v = read.value_or(NAN);
        if (!read || v < lo || v > hi) return "'" + text + "' is not a finite number in " + allowed;
        return {};
      },
      "FINITE in " + allowed);
}

}  // namespace repose::cli
