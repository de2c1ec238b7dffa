// Records a verification figure (test, quantity, expected, measured) so that the table in
// docs/verification.md is written from what the tests really measured. Active only when
// REPOSE_VERIFICATION_TABLE names a file; lines are appended as tab-separated values.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace repose::testing {

// One row of the table: expected and error as the table prints them.
inline void append_row(const std::string& test, const std::string& quantity,
                       const std::string& expected, double measured, const std::string& error) {
  const char* path = std::getenv("REPOSE_VERIFICATION_TABLE");
  if (path == nullptr || *path == '\0') return;
  if (FILE* f = std::fopen(path, "a")) {
    std::fprintf(f, "%s\t%s\t%s\t%.6g\t%s\n", test.c_str(), quantity.c_str(), expected.c_str(),
                 measured, error.c_str());
    std::fclose(f);
  }
}

inline std::string table_number(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

inline void record(const std::string& test, const std::string& quantity, double expected,
                   double measured) {
  const double err = expected != 0.0 ? (measured - expected) / std::fabs(expected) : measured;
  append_row(test, quantity, table_number("%.6g", expected), measured, table_number("%.3g", err));
}

// A figure checked against an upper bound: the expected column reads "<= bound".
inline void record_bound(const std::string& test, const std::string& quantity, double bound,
                         double measured) {
  append_row(test, quantity, "<= " + table_number("%.6g", bound), measured, "-");
}

}  // namespace repose::testing

#include <gtest/gtest.h>

namespace repose::testing {

// EXPECT_NEAR that also records the figure for the verification table.
inline void expect_near_recorded(const std::string& test, const std::string& quantity,
                                 double expected, double measured, double tolerance) {
  record(test, quantity, expected, measured);
  EXPECT_NEAR(measured, expected, tolerance) << test << ": " << quantity;
}

// EXPECT_LE (and not NaN) that also records the figure as a bound.
inline void expect_at_most_recorded(const std::string& test, const std::string& quantity,
                                    double bound, double measured) {
  record_bound(test, quantity, bound, measured);
  EXPECT_LE(measured, bound) << test << ": " << quantity;
  EXPECT_FALSE(std::isnan(measured)) << test << ": " << quantity;
}

}  // namespace repose::testing
