// The statistics of an envelope level: Wilson's interval and the chance of judging a level on the wrong side.

#include "engine/records/envelope_cell.hpp"

#include <gtest/gtest.h>

namespace gaitsweep::engine {
namespace {

TEST(EnvelopeCell, WilsonsIntervalOfHalfOfSixteen) {
  const auto [lo, hi] = wilson_interval(8, 16);
  EXPECT_NEAR(lo, 0.2800, 1e-4);  // Wilson (1927) at z = 1.96
  EXPECT_NEAR(hi, 0.7200, 1e-4);
  EXPECT_EQ(wilson_interval(0, 16).first, 0.0);
  EXPECT_NEAR(wilson_interval(0, 16).second, 0.1936, 1e-4);
}

TEST(EnvelopeCell, TheChanceOfJudgingALevelOnTheWrongSide) {
  // P(B(16, 0.25) >= 8) and P(B(16, 0.75) < 8), summed by hand from the binomial terms.
  EXPECT_NEAR(misjudged_probability(16, 0.25), 0.027129, 1e-6);
  EXPECT_NEAR(misjudged_probability(16, 0.75), 0.007470, 1e-6);
  EXPECT_LT(misjudged_probability(64, 0.25), 1e-4);  // more replicates, surer
  EXPECT_EQ(misjudged_probability(16, 0.0), 0.0);
}

TEST(EnvelopeCell, TheCurveRunsFromTheEasyEndToTheHardOne) {
  EnvelopeCell friction;
  friction.range = {1.0, 0.05, "-", "friction"};
  friction.levels = {{0.05, 4, 1, 0, 0.1}, {1.0, 4, 0, 0, 0.8}, {0.5, 4, 0, 0, 0.5}};
  const std::vector<LevelResult> c = friction.curve();
  EXPECT_EQ(c.front().level, 1.0);
  EXPECT_EQ(c.back().level, 0.05);
  EXPECT_FALSE(friction.threshold());
  friction.bracket = std::make_pair(0.5, 0.05);
  EXPECT_DOUBLE_EQ(*friction.threshold(), 0.275);
  // 0/4 and 1/4 are not told from 50 % by Wilson's interval at n = 4 ([0, 0.49] excludes it; [0.05, 0.70]
  // holds it): the band is the one level.
  EXPECT_EQ(friction.fifty_percent_band(), std::make_optional(std::make_pair(0.05, 0.05)));
  friction.levels.push_back({0.2, 16, 8, 0, 0.1});
  EXPECT_EQ(friction.fifty_percent_band(), std::make_optional(std::make_pair(0.05, 0.2)));
}

}  // namespace
}  // namespace gaitsweep::engine
