// Small parsers for option values of the subcommands, with messages that name the flag
// and what it expects.
#pragma once

#include <charconv>
#include <cmath>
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

}  // namespace repose::cli
