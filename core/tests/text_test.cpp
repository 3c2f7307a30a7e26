#include "core/text.hpp"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace gnomon::text {
namespace {

TEST(Text, TrimDropsBlanksTabsAndCarriageReturnsAtBothEnds) {
  EXPECT_EQ(trim("  a b\t\r"), "a b");
  EXPECT_EQ(trim("x"), "x");
  EXPECT_EQ(trim(" \t\r "), "");
  EXPECT_EQ(trim(""), "");
}

TEST(Text, SplitFieldsTrimsEachFieldAndKeepsEmptyOnes) {
  const std::vector<std::string_view> want{"time", "", "alt_ft", ""};
  EXPECT_EQ(split_fields(" time ,, alt_ft\t,\r"), want);
  EXPECT_EQ(split_fields(""), std::vector<std::string_view>{""});
  EXPECT_EQ(split_fields("1.5"), std::vector<std::string_view>{"1.5"});
}

}  // namespace
}  // namespace gnomon::text
