// The "did you mean" of the messages: a near miss finds the name meant, an unrelated name
// finds none.
#include <gtest/gtest.h>

#include "dem/near_miss.hpp"

namespace repose {
namespace {

TEST(NearMiss, FindsTheNameAMistypedOneMeant) {
  const std::vector<std::string> materials = {"glass", "aluminium", "steel"};
  EXPECT_EQ(nearest_name("aluminum", materials), "aluminium");  // one letter missing
  EXPECT_EQ(nearest_name("Steal", materials), "steel");         // another case, one letter
  const std::vector<std::string> keys = {"material", "count", "mass", "diameter"};
  EXPECT_EQ(nearest_name("cuont", keys), "count");  // two letters swapped: one edit
  EXPECT_EQ(nearest_name("dia-meter", keys), "diameter");
  EXPECT_EQ(did_you_mean("cuont", keys), " (did you mean 'count'?)");
}

TEST(NearMiss, SuggestsNothingForAnUnrelatedOrTheSameName) {
  const std::vector<std::string> keys = {"material", "count", "mass", "diameter"};
  EXPECT_EQ(nearest_name("colour", keys), "");
  EXPECT_EQ(nearest_name("x", keys), "");
  EXPECT_EQ(nearest_name("count", keys), "");  // the same name is not a near miss of itself
  EXPECT_EQ(did_you_mean("colour", keys), "");
}

}  // namespace
}  // namespace repose
