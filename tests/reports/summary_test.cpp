// A search's summary and its printed table (reports/summary.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/summary.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

TEST(Summary, BestRunAndOutcomesPerGait) {
  const nlohmann::json s = to_json(search_summary(fixed_log(), {"trot", "walk"}));
  EXPECT_EQ(s["runs"], 4);
  EXPECT_EQ(s["by_gait"][0]["best"]["run_id"], id("a1"));
  EXPECT_EQ(s["by_gait"][0]["finished"], 2);
  EXPECT_EQ(s["by_gait"][1]["fallen"], 1);
  EXPECT_EQ(s["by_gait"][1]["failed"], 1);
  EXPECT_EQ(s["by_gait"][1]["best"]["run_id"], id("b2"));  // a fall scores 0 but still beats a failure
  EXPECT_FALSE(s["by_gait"][0].contains("candidates"));    // one run per point: no candidate table
  EXPECT_FALSE(s["by_gait"][0].contains("validation"));
}

// The table the search command prints, from the typed summary: per gait the counts, the best run's
// objective, v_base, CoT and point, and the files written; a gait whose runs all failed shows no CoT.
TEST(Summary, TheTablePrintsCountsAndEachGaitsBestRun) {
  const SearchSummary s = search_summary(fixed_log(), {"trot", "walk"});
  EXPECT_EQ(s.failed(), 1u);
  const std::string t = search_table(s, "out/x");
  std::istringstream lines(t);
  std::vector<std::string> l;
  for (std::string line; std::getline(lines, line);) l.push_back(line);
  ASSERT_EQ(l.size(), 5u) << t;
  EXPECT_EQ(l[0], "4 runs in out/x");
  EXPECT_EQ(l[1].rfind("gait", 0), 0u);
  EXPECT_EQ(l[2], "trot                    2        2      0      0     130.25    0.850   1.400  g_c=0.05")
      << t;
  EXPECT_EQ(l[3], "walk                    2        0      1      1       0.00    0.100   5.000  g_c=0.05")
      << t;
  EXPECT_EQ(l[4], "wrote out/x/results.jsonl, out/x/results.csv, out/x/summary.json");
}

}  // namespace
}  // namespace gaitsweep::reports
