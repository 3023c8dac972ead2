// Which bounds a search's answer and its indistinguishable contenders lie on (reports/range_bounds.hpp).

#include <gtest/gtest.h>

#include "reports/range_bounds.hpp"

namespace gaitsweep::reports {
namespace {

const std::vector<engine::DimensionRange> kRanges = {
    {.name = "d_step", .low = 0.02, .high = 0.04, .continuous = false},
    {.name = "h", .low = 0.23, .high = 0.28, .continuous = false},
    {.name = "w", .low = 1, .high = 1, .continuous = false}};

TEST(RangeBounds, TheAnswerOnABoundIsNamedWithHowManyOfTheBestShareIt) {
  const std::vector<nlohmann::json> best = {{{"d_step", 0.04}, {"h", 0.25}, {"w", 1}},
                                            {{"d_step", 0.04}, {"h", 0.23}, {"w", 1}},
                                            {{"d_step", 0.04}, {"h", 0.23}, {"w", 1}},
                                            {{"d_step", 0.03}, {"h", 0.23}, {"w", 1}},
                                            {{"d_step", 0.04}, {"h", 0.26}, {"w", 1}}};
  const std::vector<BoundFinding> f = bound_findings(kRanges, best);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].dimension, "d_step");
  EXPECT_TRUE(f[0].upper);
  EXPECT_TRUE(f[0].answer);
  EXPECT_EQ(f[0].count, 4u);
  EXPECT_EQ(
      bound_text(f[0]),
      "d_step at its upper bound 0.04 for the answer and 4 of the 5 best: the optimum may lie outside the "
      "range");
  // h: not the answer, but 3 of the 5 best.
  EXPECT_EQ(f[1].dimension, "h");
  EXPECT_FALSE(f[1].upper);
  EXPECT_FALSE(f[1].answer);
  EXPECT_EQ(f[1].count, 3u);
  EXPECT_NE(bound_text(f[1]).find("3 of the 5 best (not the answer)"), std::string::npos);
  // A one-value range (w) has no face; an interior answer alone names nothing.
  EXPECT_TRUE(bound_findings(kRanges, {{{"d_step", 0.03}, {"h", 0.25}, {"w", 1}}}).empty());
  EXPECT_EQ(to_json(f[0])["side"], "upper");
}

TEST(RangeBounds, InAContinuousRangeWithinFivePercentOfTheWidthIsOnTheBound) {
  const std::vector<engine::DimensionRange> r = {
      {.name = "d_step", .low = 0.02, .high = 0.04, .continuous = true}};
  // 0.0393 is 3.5 % of the width below the top; 0.0385 is 7.5 %.
  ASSERT_EQ(bound_findings(r, {{{"d_step", 0.0393}}}).size(), 1u);
  EXPECT_EQ(
      bound_text(bound_findings(r, {{{"d_step", 0.0393}}})[0]),
      "d_step at its upper bound 0.04 (within 5 % of the range) for the answer: the optimum may lie outside "
      "the range");
  EXPECT_TRUE(bound_findings(r, {{{"d_step", 0.0385}}}).empty());
}

}  // namespace
}  // namespace gaitsweep::reports
