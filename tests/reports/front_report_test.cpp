// The multi-objective search's report: the table's means with intervals and statuses, the CSV's columns, and
// the figure's cloud, front and interval crosses.

#include "reports/front_report.hpp"

#include <gtest/gtest.h>

namespace gaitsweep::reports {
namespace {

engine::FrontEstimate estimate(double v, double v_se, double cot, double cot_se, int runs, int falls) {
  engine::FrontEstimate e;
  e.runs = runs;
  e.falls = falls;
  e.measured = runs - falls;
  e.mean = {v, cot};
  e.std_error = {v_se, cot_se};
  e.constraint_value = {static_cast<double>(falls) / runs};
  return e;
}

engine::Front two_point_front() {
  engine::Front f;
  f.objectives = {{"v_forward", true, 0.0}, {"cot", false, 3.0}};
  f.constraints = {"fall_rate <= 0.05"};
  f.holdout = 16;
  f.confidence = 0.95;
  engine::GaitFront g;
  g.gait = "trot/hand";
  g.screened = 264;
  g.feasible = 190;
  g.cloud = {{0.4, 0.8}, {0.9, 1.2}, {0.6, 1.5}};
  engine::FrontPoint a;
  a.candidate = 17;
  a.point = {{"omega_swing", 35.1}, {"d_step", 0.03}};
  a.screen = estimate(0.41, 0.01, 0.79, 0.02, 2, 0);
  a.fresh = estimate(0.40, 0.01, 0.80, 0.02, 16, 0);
  engine::FrontPoint b = a;
  b.candidate = 40;
  b.fresh = estimate(0.38, 0.01, 0.85, 0.02, 16, 0);
  b.status = engine::FrontStatus::dominated;
  b.dominated_by = 17;
  g.points = {a, b};
  g.hypervolume = 0.4 * 2.2;
  f.gaits = {g};
  return f;
}

TEST(FrontReport, TheTableGivesFreshMeansWithTheirIntervalsAndEachPointsStatus) {
  const std::string t = front_table(two_point_front());
  EXPECT_NE(t.find("### trot/hand: 1 of 2 validated points on the front (264 screened, 190 feasible on the "
                   "screen's runs); hypervolume 0.88"),
            std::string::npos)
      << t;
  // 1.96 x 0.01 = 0.0196 and 1.96 x 0.02 = 0.039.
  EXPECT_NE(t.find("| 17 | front | 0.4 ± 0.02 | 0.8 ± 0.039 | 0/16 | 0.41, 0.79 (2 runs) | omega_swing 35.1, "
                   "d_step 0.03 |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| 40 | dominated by 17 |"), std::string::npos) << t;
  EXPECT_NE(t.find("(fall_rate <= 0.05)"), std::string::npos);
}

TEST(FrontReport, TheCsvHasARowPerValidatedPointWithItsHalfWidths) {
  const std::string csv = front_csv(two_point_front());
  EXPECT_EQ(
      csv,
      "gait,candidate,status,dominated_by,v_forward,v_forward_half_width,v_forward_screen,cot,cot_half_width,"
      "cot_screen,runs,falls,omega_swing,d_step\n"
      "trot/hand,17,front,,0.4,0.01959963985,0.41,0.8,0.03919927969,0.79,16,0,35.1,0.03\n"
      "trot/hand,40,dominated,17,0.38,0.01959963985,0.41,0.85,0.03919927969,0.79,16,0,35.1,0.03\n");
}

TEST(FrontReport, TheFigureDrawsTheCloudUnjoinedTheFrontJoinedAndACrossPerPoint) {
  const Figure fig = front_figure(two_point_front());
  ASSERT_EQ(fig.panels.size(), 1u);
  const Panel& p = fig.panels[0];
  EXPECT_EQ(p.xlabel, "v_forward (max)");
  EXPECT_EQ(p.ylabel, "cot (min)");
  // The cloud, two crosses of two segments, and the front (the point whose status is front).
  ASSERT_EQ(p.series.size(), 1u + 4u + 1u);
  EXPECT_FALSE(p.series[0].line);
  EXPECT_EQ(p.series[0].x.size(), 3u);
  EXPECT_EQ(p.series.back().label, "trot/hand");
  EXPECT_EQ(p.series.back().x, std::vector<double>{0.40});
  // The dominated point's cross spans its interval in speed: 0.38 -+ 0.0196.
  EXPECT_NEAR(p.series[1].x[0], 0.38 - 0.0196, 1e-4);
  EXPECT_NEAR(p.series[1].x[1], 0.38 + 0.0196, 1e-4);
}

}  // namespace
}  // namespace gaitsweep::reports
