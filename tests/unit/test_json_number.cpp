// Finite numbers go into JSON as numbers, NaN and infinities as null.
#include <gtest/gtest.h>

#include <limits>

#include "io/json_number.hpp"

namespace repose {
namespace {

TEST(JsonNumber, FiniteIsANumberElseNull) {
  EXPECT_TRUE(json_number(31.25).is_number_float());
  EXPECT_EQ(json_number(31.25).get<double>(), 31.25);
  EXPECT_EQ(json_number(-0.0).get<double>(), 0.0);
  EXPECT_EQ(json_number(1e308).get<double>(), 1e308);
  EXPECT_TRUE(json_number(std::numeric_limits<double>::quiet_NaN()).is_null());
  EXPECT_TRUE(json_number(std::numeric_limits<double>::infinity()).is_null());
  EXPECT_TRUE(json_number(-std::numeric_limits<double>::infinity()).is_null());
}

TEST(JsonNumber, DumpsAsTheNumberOrNull) {
  const nlohmann::json j = {{"a", json_number(0.5)},
                            {"b", json_number(std::numeric_limits<double>::quiet_NaN())}};
  EXPECT_EQ(j.dump(), R"({"a":0.5,"b":null})");
}

}  // namespace
}  // namespace repose
