// The search report's sensitivity tables (reports/search_report.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/search_report.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

TEST(SearchReport, SensitivityMeansAndBestsPerValue) {
  const SearchReport r = build_search_report(fixed_log(), {"trot", "walk"}, {{"g_c", {0.04, 0.05}, 0, 0}});
  ASSERT_EQ(r.sensitivity.size(), 1u);
  EXPECT_DOUBLE_EQ(r.sensitivity[0][0][0].mean, 120.5);
  EXPECT_DOUBLE_EQ(r.sensitivity[0][0][1].best, 130.25);
  EXPECT_EQ(r.sensitivity[0][1][0].runs, 1u);  // the failed walk run counts, as 0
  EXPECT_EQ(r.top[0][0].run_id, id("a1"));
  const std::string md = search_report_markdown(r, "T");
  EXPECT_NE(md.find("| trot | 2 | 2 | 0 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | `00000000000000a1` | 0.05 | 130.2 | 0.85 | 1.4 | 1.4 | finished |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0.04 | 120.50 | 120.50 | 1 | 0.00 | 0.00 | 1 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace gaitsweep::reports
