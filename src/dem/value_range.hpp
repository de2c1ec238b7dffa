// An interval of allowed values, open or closed at either end, with the text the input
// checks print for it ("(0, 1]", "[0, inf)"). Used by the engine's own checks of materials
// and pairs and by the scenario's key table.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace repose {

struct ValueRange {
  double lo = -INFINITY;
  bool lo_closed = false;
  double hi = INFINITY;
  bool hi_closed = false;

  bool contains(double v) const {
    return std::isfinite(v) && (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi);
  }
  // "(0, 10]", "[0, inf)", "(0, 1e13]".
  std::string text() const {
    std::string t(1, lo_closed ? '[' : '(');
    t += std::isinf(lo) ? "-inf" : number_text(lo);
    t += ", ";
    t += std::isinf(hi) ? "inf" : number_text(hi);
    t += hi_closed ? ']' : ')';
    return t;
  }
  // A number as input messages print it: 6 significant digits, an exponent without '+' or
  // leading zeros (1e13, 1e-6).
  static std::string number_text(double v) {
    std::ostringstream t;
    t << v;
    std::string s = t.str();
    const auto e = s.find('e');
    if (e == std::string::npos) return s;
    std::string exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    if (exponent[0] == '+' || exponent[0] == '-') exponent.erase(0, 1);
    while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
    return s.substr(0, e) + (negative ? "e-" : "e") + exponent;
  }
};

// The common shapes.
constexpr ValueRange positive_range(double hi = INFINITY) {
  return {0.0, false, hi, hi < INFINITY};
}
constexpr ValueRange non_negative_range(double hi = INFINITY) {
  return {0.0, true, hi, hi < INFINITY};
}

}  // namespace repose
