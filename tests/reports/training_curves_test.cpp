// curves.csv and its figure (reports/training_curves.hpp).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "reports/training_curves.hpp"
#include "tests/reports/report_fixtures.hpp"

namespace gaitsweep::reports {
namespace {
using namespace test_fixtures;

// curves.csv: rows round-trip exactly, an empty mean stays empty (never NaN), a torn last line is dropped,
// and the figure plots the means against the steps.
TEST(TrainingCurves, RowsRoundTripAndTheFigureHoldsTheMeans) {
  const std::filesystem::path p = testing::scratch_dir("curves") / "curves.csv";
  const std::vector<std::string> names = {"policy_loss", "value_loss"};
  CurvesRow a{1, 256, 0, std::nullopt, std::nullopt, {0.1, 2.5}};
  CurvesRow b{2, 512, 7, -3.25, 43.8, {-0.003818076802417636, 1e-300}};
  std::string text = curves_header(names) + curves_line(a) + curves_line(b);
  EXPECT_EQ(curves_line(a), "1,256,0,,,0.1,2.5\n");
  {
    std::ofstream o(p);
    o << text << "3,768,9,-2.";  // a killed writer's last line
  }
  const Curves c = read_curves(p);
  EXPECT_EQ(c.diagnostic_names, names);
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_FALSE(c.rows[0].reward_mean.has_value());
  EXPECT_EQ(*c.rows[1].reward_mean, -3.25);
  EXPECT_EQ(c.rows[1].diagnostics, b.diagnostics);
  EXPECT_EQ(curves_line(c.rows[1]), curves_line(b));
  const Figure f = training_figure(c.rows, "t");
  ASSERT_EQ(f.panels.size(), 2u);
  EXPECT_EQ(f.panels[0].series[0].x, std::vector<double>{512});
  EXPECT_EQ(f.panels[1].series[0].y, std::vector<double>{43.8});
  {
    std::ofstream o(p);
    o << text << "3,768,nine,,,0,0\n";
  }
  EXPECT_THROW((void)read_curves(p), std::invalid_argument);
  std::filesystem::remove(p);
}

// The share of the final reward a curve had reached: the first row at or past the fraction of the steps,
// over the last row; nothing when the last reward is not positive or the fraction reaches the last row.
TEST(TrainingCurves, RewardShareIsTheRowAtTheFractionOverTheLast) {
  std::vector<CurvesRow> r = {CurvesRow{1, 100, 1, -5.0, 500.0, {}}, CurvesRow{2, 400, 2, 20.0, 800.0, {}},
                              CurvesRow{3, 700, 3, 45.0, 900.0, {}}, CurvesRow{4, 1000, 4, 50.0, 990.0, {}}};
  EXPECT_DOUBLE_EQ(*reward_share_at(r, 2.0 / 3.0), 0.9);  // 666.7 steps: the row at 700
  EXPECT_DOUBLE_EQ(*reward_share_at(r, 0.3), 0.4);        // 300 steps: the row at 400
  EXPECT_DOUBLE_EQ(*reward_share_at(r, 0.0), -0.1);
  EXPECT_FALSE(reward_share_at(r, 1.0).has_value());  // the last row against itself
  r[1].reward_mean.reset();
  EXPECT_FALSE(reward_share_at(r, 0.3).has_value());
  r[3].reward_mean = -1.0;
  EXPECT_FALSE(reward_share_at(r, 2.0 / 3.0).has_value());
  EXPECT_FALSE(reward_share_at({}, 0.5).has_value());
}

}  // namespace
}  // namespace gaitsweep::reports
