// Flattened columns and CSV fields (reports/flatten.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/flatten.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

TEST(Flatten, NamesNestedFieldsAndLegs) {
  const Columns c =
      flatten(nlohmann::json::parse(R"({"a":1,"p":{"g_c":0.05},"legs":[{"leg":"FR","s":2}],"t":[7,8]})"));
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].first, "a");
  EXPECT_EQ(c[1].first, "legs.FR.s");
  EXPECT_EQ(c[2].first, "p.g_c");
  EXPECT_EQ(c[4].first, "t.1");
  EXPECT_EQ(csv_field("x,y"), "\"x,y\"");
  EXPECT_EQ(csv_field(nullptr), "");
  EXPECT_EQ(csv_field(0.1), "0.1");
}

}  // namespace
}  // namespace gaitsweep::reports
