// JSON from outside: nesting is limited before parsing, so nothing that walks a document can overflow the
// stack.

#include "engine/json_input.hpp"

#include <string>

#include <gtest/gtest.h>

#include "engine/config_error.hpp"

namespace {
using gaitsweep::engine::kMaxJsonDepth;
using gaitsweep::engine::parse_json_input;
using gaitsweep::engine::try_parse_json;
using gaitsweep::engine::underflowing_number;

std::string nested(int depth) {
  return std::string(static_cast<std::size_t>(depth), '[') +
         std::string(static_cast<std::size_t>(depth), ']');
}

TEST(JsonInput, NestingUpToTheLimitParsesAndDeeperIsRefused) {
  EXPECT_TRUE(try_parse_json(nested(kMaxJsonDepth)).has_value());
  EXPECT_FALSE(try_parse_json(nested(kMaxJsonDepth + 1)).has_value());
  EXPECT_FALSE(try_parse_json(nested(1000000)).has_value());
  try {
    (void)parse_json_input("{\"a\": " + nested(200) + "}", "spec.json");
    FAIL() << "no error";
  } catch (const gaitsweep::engine::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("spec.json: nested deeper than 64 levels"), std::string::npos);
  }
}

TEST(JsonInput, BracketsInsideStringsDoNotCount) {
  const std::string text = "{\"a\": \"" + std::string(500, '[') + "\\\"" + std::string(500, '{') + "\"}";
  const auto j = try_parse_json(text);
  ASSERT_TRUE(j.has_value());
  EXPECT_EQ((*j)["a"].get<std::string>().size(), 1001u);
}

TEST(JsonInput, SyntaxErrorsNameTheSourceAndThePlace) {
  EXPECT_FALSE(try_parse_json("{\"g_c\": 0.05,,}").has_value());
  EXPECT_FALSE(try_parse_json("").has_value());
  try {
    (void)parse_json_input("{\"g_c\": 0.05,,}", "p.json");
    FAIL() << "no error";
  } catch (const gaitsweep::engine::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("p.json: not valid JSON (parse error at line 1, column 14"), std::string::npos) << m;
  }
}

// A NUL byte (a binary file, /dev/zero's bytes) is named with its place, not "unexpected end of input".
TEST(JsonInput, ANulByteIsNamedWithItsPlace) {
  try {
    (void)parse_json_input(std::string("{\"a\": 1,\n\"b\"\0: 2}", 17), "p.json");
    FAIL() << "no error";
  } catch (const gaitsweep::engine::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("p.json: a NUL byte at offset 12 (line 2)"), std::string::npos)
        << e.what();
  }
}

// A fuzzer's find: a number beyond a double is nlohmann's out_of_range, not a parse_error; it is bad input
// (exit 2) like any other, naming the number.
TEST(JsonInput, ANumberBeyondADoubleIsBadInput) {
  EXPECT_FALSE(try_parse_json("{\"g_c\": 1e400}").has_value());
  try {
    (void)parse_json_input("{\"g_c\": 1e400}", "p.json");
    FAIL() << "no error";
  } catch (const gaitsweep::engine::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("p.json: not valid JSON (number overflow parsing '1e400')"), std::string::npos) << m;
  }
}

// 1e-400 is below the smallest double: a parser reads it as 0, which is not what was written. Zero written
// any way, and the smallest subnormal, stay numbers.
TEST(JsonInput, ANumberTooSmallForADoubleIsBadInputNotZero) {
  EXPECT_EQ(underflowing_number(R"({"a": [1, {"g_c": 1e-400}]})"), "1e-400");
  EXPECT_EQ(underflowing_number("-2.5E-999"), "-2.5E-999");
  for (const char* fine : {"0", "0.0", "-0e7", "0.000e-400", "4.9e-324", "1e-300", "[]", "not json"})
    EXPECT_FALSE(underflowing_number(fine).has_value()) << fine;
  EXPECT_FALSE(try_parse_json("1e-400").has_value());
  EXPECT_EQ(try_parse_json("4.9e-324")->get<double>(), 4.9e-324);
  try {
    (void)parse_json_input(R"({"base": {"duration": 1e-400}})", "spec.json");
    FAIL() << "accepted";
  } catch (const gaitsweep::engine::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("spec.json: the number 1e-400 is too small for a double and would be read as 0"),
              std::string::npos)
        << m;
  }
}

}  // namespace
