// Small parsers for option values of the subcommands, with messages that name the flag
// and what it expects.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "dem/errors.hpp"

namespace repose::cli {

inline double parse_flag_number(const std::string& flag, const std::string& text,
                                const char* expected) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || stop != end || !std::isfinite(v))
    throw InputError(flag + ": expected " + expected + ", got '" + text + "'");
  return v;
}

// "A,B" as two numbers.
inline std::pair<double, double> parse_flag_pair(const std::string& flag, const std::string& text,
                                                 const char* expected) {
  const auto comma = text.find(',');
  if (comma == std::string::npos)
    throw InputError(flag + ": expected " + expected + ", got '" + text + "'");
  return {parse_flag_number(flag, text.substr(0, comma), expected),
          parse_flag_number(flag, text.substr(comma + 1), expected)};
}

// A CLI11 check: a finite number in [lo, hi]. CLI::Range alone lets "nan" through (every
// comparison with NaN is false), and a NaN or negative time silently became a default.
inline CLI::Validator finite_in(double lo, double hi) {
  char range[64];
  std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
  const std::string allowed = range;
  return CLI::Validator(
      [lo, hi, allowed](std::string& text) -> std::string {
        double v = 0;
        const char* begin = text.data() + (text.starts_with('+') ? 1 : 0);
        const char* end = text.data() + text.size();
        const auto [stop, ec] = std::from_chars(begin, end, v);
        if (begin == end || ec != std::errc() || stop != end || !std::isfinite(v) || v < lo ||
            v > hi)
          return "'" + text + "' is not a finite number in " + allowed;
        return {};
      },
      "FINITE in " + allowed);
}

// --jobs of the commands that run many one-thread runs at once (0: one per core).
inline void check_jobs(int jobs) {
  constexpr int kMaxJobs = 1024;
  if (jobs < 0 || jobs > kMaxJobs)
    throw InputError("--jobs = " + std::to_string(jobs) + " is out of range; allowed [0, " +
                     std::to_string(kMaxJobs) + "]");
}

}  // namespace repose::cli
