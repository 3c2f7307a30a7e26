// The small writers and parsers the harness's files depend on.
#include <gtest/gtest.h>

#include <cmath>

#include "studies/base64.hpp"
#include "studies/csv_writer.hpp"
#include "studies/json_writer.hpp"
#include "studies/number_list.hpp"

namespace gnomon::harness {
namespace {

TEST(Writers, JsonNestsAndEscapes) {
  JsonWriter j;
  j.begin_object();
  j.key("a");
  j.value(1.5);
  j.key("s");
  j.value("x\"y\n");
  j.key("list");
  j.begin_array();
  j.value(1L);
  j.value(std::nan(""));
  j.end_array();
  j.key("empty");
  j.begin_object();
  j.end_object();
  j.end_object();
  EXPECT_EQ(j.str(),
            "{\n  \"a\": 1.5,\n  \"s\": \"x\\\"y\\n\",\n  \"list\": [\n    1,\n    null\n  ],\n"
            "  \"empty\": {}\n}");
}

TEST(Writers, JsonRejectsMismatchedBrackets) {
  JsonWriter j;
  j.begin_object();
  EXPECT_THROW(j.end_array(), std::logic_error);
  EXPECT_THROW(j.str(), std::logic_error);
}

TEST(Writers, CsvQuotesOnlyWhenNeeded) {
  CsvWriter csv({"a", "b"});
  csv.row({"1", "x,y"});
  csv.row({"say \"hi\"", ""});
  EXPECT_EQ(csv.text(), "a,b\n1,\"x,y\"\n\"say \"\"hi\"\"\",\n");
  EXPECT_THROW(csv.row({"1"}), std::logic_error);
}

TEST(Writers, Base64) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
}

TEST(Writers, Lists) {
  EXPECT_EQ(parse_positive_list("dt", "0.4,0.2,1e-1"), (std::vector<double>{0.4, 0.2, 0.1}));
  EXPECT_THROW(parse_positive_list("dt", "0.4,,0.1"), std::invalid_argument);
  EXPECT_THROW(parse_positive_list("dt", "0.4,x"), std::invalid_argument);
  EXPECT_THROW(parse_positive_list("dt", "0.4,-1"), std::invalid_argument);
  EXPECT_THROW(parse_positive_list("dt", "0.4,0"), std::invalid_argument);
  EXPECT_THROW(parse_positive_list("dt", "nan"), std::invalid_argument);
  EXPECT_THROW(parse_positive_list("dt", ""), std::invalid_argument);
  EXPECT_EQ(parse_name_list("cases", "a,b,a"), (std::vector<std::string>{"a", "b"}));
  EXPECT_THROW(parse_name_list("cases", "a,"), std::invalid_argument);
}

}  // namespace
}  // namespace gnomon::harness
