#include "mocks/dataset/text.hpp"

#include <gtest/gtest.h>

#include "temp_folder.hpp"

namespace ravon::mocks::dataset {
namespace {

TEST(Text, ContentLinesNumberEveryLineAndDropBlanksAndComments) {
  const auto lines = content_lines("# header\r\n\n a,b \r\nc", CommentLines::kSkipHash);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].number, 3u);
  EXPECT_EQ(lines[0].text, "a,b");
  EXPECT_EQ(lines[1].number, 4u);
  EXPECT_EQ(content_lines("# kept\n", CommentLines::kKeep).size(), 1u);
}

TEST(Text, SplitsCsvAndWhitespace) {
  EXPECT_EQ(split_csv(" 1, 2 ,,3"), (std::vector<std::string_view>{"1", "2", "", "3"}));
  EXPECT_EQ(split_whitespace("  a\tb   c "), (std::vector<std::string_view>{"a", "b", "c"}));
  EXPECT_TRUE(split_whitespace("   ").empty());
}

TEST(Text, NumbersMustBeCompleteAndFinite) {
  const TextLocation where{"f.txt", 7};
  EXPECT_DOUBLE_EQ(*parse_finite_double("-1.5e3", where, "x"), -1500);
  EXPECT_EQ(parse_finite_double("1.5x", where, "x").error().message, "f.txt:7: x: '1.5x' is not a number");
  EXPECT_EQ(parse_finite_double("", where, "x").error().message, "f.txt:7: x: empty field");
  EXPECT_FALSE(parse_finite_double("inf", where, "x"));
  EXPECT_FALSE(parse_finite_double("1e999", where, "x"));
  EXPECT_EQ(*parse_int64("-42", where, "n"), -42);
  EXPECT_EQ(parse_uint64("-1", where, "n").error().message, "f.txt:7: n: '-1' is not an integer");
  EXPECT_EQ(parse_uint64("99999999999999999999", where, "n").error().message,
            "f.txt:7: n: '99999999999999999999' is out of range");
  EXPECT_EQ(*parse_hex_uint64("0x1F", where, "id"), 31u);
  EXPECT_EQ(*parse_hex_uint64("18FF50E5", where, "id"), 0x18FF50E5u);
}

TEST(Text, SecondsBecomeExactNanoseconds) {
  const TextLocation where{"t.txt", 1};
  EXPECT_EQ(*parse_seconds_as_ns("1403715273.262142976", where, "t"), 1403715273262142976);
  EXPECT_EQ(*parse_seconds_as_ns("0.1", where, "t"), 100'000'000);
  EXPECT_EQ(*parse_seconds_as_ns("1.000000e-01", where, "t"), 100'000'000);
  EXPECT_EQ(*parse_seconds_as_ns("-2.5", where, "t"), -2'500'000'000);
  EXPECT_EQ(*parse_seconds_as_ns("7", where, "t"), 7'000'000'000);
  EXPECT_EQ(*parse_seconds_as_ns(".5", where, "t"), 500'000'000);
  EXPECT_FALSE(parse_seconds_as_ns("1.2.3", where, "t"));
  EXPECT_FALSE(parse_seconds_as_ns(".", where, "t"));
  EXPECT_FALSE(parse_seconds_as_ns("nan", where, "t"));
  EXPECT_FALSE(parse_seconds_as_ns("99999999999999999999", where, "t"));
  EXPECT_EQ(*parse_seconds_as_ns("9223372036.854775807", where, "t"), INT64_MAX);
  EXPECT_EQ(parse_seconds_as_ns("9223372036.854775808", where, "t").error().message,
            "t.txt:1: t: '9223372036.854775808' is out of range");
}

TEST(Text, ReadingAMissingFileGivesTheOsReason) {
  testing::TempFolder temp;
  auto text = read_text_file(temp.path() / "absent.txt");
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error().code, hal::ErrorCode::kIo);
  EXPECT_NE(text.error().message.find("absent.txt: No such file or directory"), std::string::npos);
  testing::write_file(temp.path() / "present.txt", "abc\n");
  EXPECT_EQ(*read_text_file(temp.path() / "present.txt"), "abc\n");
}

TEST(Text, AbsurdlyNestedYamlIsRefusedBeforeParsing) {
  EXPECT_TRUE(check_yaml_shape("a: [1, [2, {b: 3}]]\n  c: 4\n", "s.yaml"));
  const std::string deep = "a: " + std::string(100'000, '[') + std::string(100'000, ']') + "\n";
  auto nested = check_yaml_shape("x: 1\n" + deep, "s.yaml");
  ASSERT_FALSE(nested);
  EXPECT_EQ(nested.error().message, "s.yaml:2: nested deeper than 32 levels; refusing to parse");
  auto indented = check_yaml_shape("a:\n" + std::string(200, ' ') + "b: 1\n", "s.yaml");
  ASSERT_FALSE(indented);
  EXPECT_EQ(indented.error().message, "s.yaml:2: indented deeper than 128 columns; refusing to parse");
}

}  // namespace
}  // namespace ravon::mocks::dataset
