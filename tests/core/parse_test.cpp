#include "core/parse.h"

#include <gtest/gtest.h>

namespace si {
namespace {

TEST(ParseTest, FiniteDoubleIsStrict) {
  EXPECT_EQ(ParseFiniteDouble("08.0"), 8.0);
  EXPECT_EQ(ParseFiniteDouble(" -2.5 "), -2.5);
  EXPECT_EQ(ParseFiniteDouble("+1e2"), 100.0);
  EXPECT_FALSE(ParseFiniteDouble(""));
  EXPECT_FALSE(ParseFiniteDouble("8m"));
  EXPECT_FALSE(ParseFiniteDouble("nan"));
  EXPECT_FALSE(ParseFiniteDouble("inf"));
  EXPECT_FALSE(ParseFiniteDouble("1e999"));
}

TEST(ParseTest, IntegersAndLists) {
  EXPECT_EQ(ParseInteger("-12"), -12);
  EXPECT_FALSE(ParseInteger("1.5"));
  const auto list = ParseNumberList("1, 2  3,4.5");
  ASSERT_TRUE(list);
  EXPECT_EQ(*list, (std::vector<double>{1, 2, 3, 4.5}));
  EXPECT_FALSE(ParseNumberList("1,x,3"));
  EXPECT_TRUE(ParseNumberList("")->empty());
}

}  // namespace
}  // namespace si
