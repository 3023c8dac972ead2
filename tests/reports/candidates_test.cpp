// candidates.csv and the replicate statistics (reports/candidates.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/candidates.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

TEST(Candidates, ReplicatesAreSummarisedAndTheBestHasTheMostReplicates) {
  const std::vector<CandidateRow> rows =
      engine::candidate_table(replicated_log(), {"trot"}, engine::ScoreKind::mean);
  ASSERT_EQ(rows.size(), 3u);
  const engine::ReplicateStats& a = rows[0].stats;
  EXPECT_EQ(a.runs, 4u);
  EXPECT_DOUBLE_EQ(a.mean, 15.0);
  EXPECT_NEAR(a.std_dev, std::sqrt((25 + 25 + 225 + 225) / 3.0), 1e-12);
  EXPECT_NEAR(a.std_error, a.std_dev / 2, 1e-12);
  EXPECT_DOUBLE_EQ(a.median, 15.0);
  EXPECT_DOUBLE_EQ(a.cvar, 0.0);  // the worst quarter: the fall
  EXPECT_DOUBLE_EQ(a.fall_rate, 0.25);
  EXPECT_DOUBLE_EQ(rows[1].stats.mean, 55.0);
  // Point 2 scored 999 at a 2.5 s rung: not comparable with full-length runs. Point 1 has the higher mean,
  // point 0 the more replicates: the best is the one measured best (most replicates) at full length.
  const auto best = engine::best_candidates(rows, 1);
  ASSERT_TRUE(best[0].has_value());
  EXPECT_EQ(best[0]->candidate, 0u);
  const std::vector<CandidateRow> min_rows =
      engine::candidate_table(replicated_log(), {"trot"}, engine::ScoreKind::min);
  EXPECT_DOUBLE_EQ(min_rows[0].stats.score, 0.0);
  EXPECT_DOUBLE_EQ(min_rows[1].stats.score, 50.0);
  const fs::path csv = dir() / "candidates.csv";
  EXPECT_EQ(write_candidates_csv(rows, csv, {"g_c"}), 3u);
  const std::string text = slurp(csv);
  EXPECT_NE(text.find("gait,candidate,rung,g_c,runs,mean,std_dev,std_error,"), std::string::npos) << text;
  EXPECT_NE(text.find("trot,0,,0.04,4,15.0,"), std::string::npos) << text;
  EXPECT_NE(text.find("trot,2,2.5,0.06,1,999.0,"), std::string::npos) << text;
}

}  // namespace
}  // namespace gaitsweep::reports
