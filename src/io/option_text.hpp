// The one reader of option text ("0.45", "0.1:0.6", "A,B", "10") for the jobs' options, with
// messages that name the option and what it expects, so that the command line and the
// Python module refuse the same input with the same words. Numbers are read by
// std::from_chars (to the last bit, no locale, no rounding of their own).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace repose {

// A finite number written as the whole text (an optional leading '+'), else nothing: the one
// way option text becomes a number, whichever message its reader gives.
std::optional<double> read_number(std::string_view text);

// A finite number; throws InputError "<option>: expected <expected>, got '<text>'".
double option_number(const std::string& option, const std::string& text,
                     const std::string& expected);

// A whole number in [low, high]; throws InputError naming the range.
long option_whole(const std::string& option, const std::string& text, long low, long high);

// "A<separator>B" as two finite numbers, e.g. "0.2,0.8" or "0.1:0.6".
std::pair<double, double> option_pair(const std::string& option, const std::string& text,
                                      char separator, const std::string& expected);

// "on" or "off"; throws InputError naming the option and the two.
bool option_on_off(const std::string& option, const std::string& text);

// "FROM:TO" with 0 <= FROM < TO, the box of a calibration's design.
std::pair<double, double> option_box_range(const std::string& option, const std::string& text);

// A number in [low, high] (a value already read, e.g. from Python), refused naming the option.
void check_option_range(const std::string& option, double value, double low, double high,
                        const std::string& unit = "");

// --jobs of the jobs that run many one-thread runs at once: [0, 1024], 0 one per core.
constexpr int kMaxJobs = 1024;
void check_jobs(int jobs);

}  // namespace repose
