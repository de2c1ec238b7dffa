// The reader of option text (see option_text.hpp).
#include "io/option_text.hpp"

#include <charconv>
#include <cmath>

#include "dem/errors.hpp"
#include "dem/value_range.hpp"

namespace repose {

std::optional<double> read_number(std::string_view text) {
  double v = 0;
  const char* begin = text.data() + (text.starts_with('+') ? 1 : 0);
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(begin, end, v);
  if (begin == end || ec != std::errc() || stop != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

double option_number(const std::string& option, const std::string& text,
                     const std::string& expected) {
  const std::optional<double> v = read_number(text);
  if (!v) throw InputError(option + ": expected " + expected + ", got '" + text + "'");
  return *v;
}

long option_whole(const std::string& option, const std::string& text, long low, long high) {
  const double v = option_number(option, text, "a whole number");
  if (v != std::floor(v) || v < static_cast<double>(low) || v > static_cast<double>(high))
    throw InputError(option + " " + text + ": allowed whole numbers in [" + std::to_string(low) +
                     ", " + std::to_string(high) + "]");
  return static_cast<long>(v);
}

std::pair<double, double> option_pair(const std::string& option, const std::string& text,
                                      char separator, const std::string& expected) {
  const auto at = text.find(separator);
  if (at == std::string::npos)
    throw InputError(option + ": expected " + expected + ", got '" + text + "'");
  return {option_number(option, text.substr(0, at), expected),
          option_number(option, text.substr(at + 1), expected)};
}

bool option_on_off(const std::string& option, const std::string& text) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw InputError(option + ": expected on or off, got '" + text + "'");
}

std::pair<double, double> option_box_range(const std::string& option, const std::string& text) {
  if (text.find(':') == std::string::npos)
    throw InputError(option + " '" + text + "': expected FROM:TO, e.g. 0.1:0.6");
  const auto [low, high] = option_pair(option, text, ':', "FROM:TO");
  if (!(low >= 0 && high > low))
    throw InputError(option + " '" + text + "': allowed 0 <= FROM < TO");
  return {low, high};
}

void check_option_range(const std::string& option, double value, double low, double high,
                        const std::string& unit) {
  if (value >= low && value <= high) return;
  throw InputError(option + " " + ValueRange::number_text(value) + ": outside the allowed range [" +
                   ValueRange::number_text(low) + ", " + ValueRange::number_text(high) + "]" +
                   (unit.empty() ? "" : " " + unit));
}

void check_jobs(int jobs) {
  if (jobs < 0 || jobs > kMaxJobs)
    throw InputError("--jobs = " + std::to_string(jobs) + " is out of range; allowed [0, " +
                     std::to_string(kMaxJobs) + "]");
}

}  // namespace repose
