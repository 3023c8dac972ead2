// Ranking with the falls told apart (search/fall_split.hpp): where the fall rate changes slowly across the
// box, a point whose few runs happened not to fall is ranked by its neighbourhood's rate, not by its luck;
// without a fall anywhere the ranking is the neighbourhood means' own.

#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "search/fall_split.hpp"
#include "search/landscape_support.hpp"
#include "search/refine_sampler.hpp"

namespace gaitsweep::search {
namespace {

using testing::rms_error;
using testing::unit_draw;

// A 2-D grid of 11 x 11 points whose runs fall at the rate 0.05 + 0.5 x (a fall scores 0) and walk to 300 +-
// 20 otherwise: the true mean (1 - rate) 300 is best at x = 0 and halves across the box. Every point runs
// twice; `lucky` (at x = 0.9, where 1 run in 2 falls) runs six times and never falls.
struct Falls {
  std::vector<PlacedSplit> split;
  std::vector<PlacedPoint> all;
  std::vector<double> truth, rate;
  std::size_t lucky = 0;
};

Falls falling_landscape() {
  Falls l;
  std::uint64_t draw = 0;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      const double x = i / 10.0, y = j / 10.0, rate = 0.05 + 0.5 * x;
      const bool lucky = i == 9 && j == 5;
      std::vector<double> objectives;
      std::vector<bool> ended;
      for (int k = 0; k < (lucky ? 6 : 2); ++k) {
        const bool fell = !lucky && unit_draw(++draw) < rate;
        objectives.push_back(fell ? 0.0 : 300 + 40 * (unit_draw(++draw) - 0.5));
        ended.push_back(fell);
      }
      if (lucky) l.lucky = l.split.size();
      const RankingRuns r = ranking_runs(objectives, ended);
      l.split.push_back({.x = {x, y}, .runs = r.split});
      l.all.push_back({.x = {x, y}, .runs = r.all});
      l.truth.push_back((1 - rate) * 300);
      l.rate.push_back(rate);
    }
  return l;
}

TEST(FallSplit, ALuckyPointIsRankedByItsNeighbourhoodsFallRate) {
  const Falls l = falling_landscape();
  const NeighbourhoodMeans pooled = neighbourhood_means(l.all);
  const FallSplitMeans split = fall_split_means(l.split);
  ASSERT_EQ(split.means.size(), l.split.size());
  // Told apart, the lucky point's rate is its neighbourhood's (about 1 in 2) and it ranks below every point
  // of the better half of the box (x <= 0.4, true means 225 and more against its 150).
  EXPECT_GT(split.rates[l.lucky], 0.3);
  EXPECT_LT(split.means[l.lucky], pooled.means[l.lucky]);
  for (std::size_t i = 0; i < l.split.size(); ++i) {
    if (l.split[i].x[0] <= 0.4) {
      EXPECT_GT(split.means[i], split.means[l.lucky]) << i;
    }
  }
  // The whole box is estimated better than by pooling whole runs, whose spread is mostly the falls (root
  // mean square error 14.6 against 25.3 here).
  EXPECT_LT(rms_error(split.means, l.truth), 0.8 * rms_error(pooled.means, l.truth));
  EXPECT_LT(split.rate_bandwidth, std::numeric_limits<double>::infinity());  // the rate varies: pooled
  EXPECT_LT(rms_error(split.rates, l.rate), 0.07);
}

TEST(FallSplit, WithoutAFallTheRankingIsTheNeighbourhoodMeans) {
  std::vector<PlacedSplit> split;
  std::vector<PlacedPoint> all;
  for (int i = 0; i < 12; ++i) {
    const std::vector<double> objectives = {100.0 + 7 * i, 90.0 + (i % 3) * 11};
    const RankingRuns r = ranking_runs(objectives, {false, false});
    split.push_back({.x = {i / 11.0}, .runs = r.split});
    all.push_back({.x = {i / 11.0}, .runs = r.all});
  }
  const FallSplitMeans s = fall_split_means(split);
  const NeighbourhoodMeans n = neighbourhood_means(all);
  EXPECT_EQ(s.means, n.means);
  EXPECT_TRUE(s.rates.empty());
}

TEST(FallSplit, RankingRunsTellTheFallsApart) {
  const RankingRuns r = ranking_runs({300, 0, 280, -5}, {false, true, false, true});
  EXPECT_EQ(r.all.runs, 4u);
  EXPECT_DOUBLE_EQ(r.all.mean, 575.0 / 4);
  EXPECT_EQ(r.split.ended, 2u);
  EXPECT_DOUBLE_EQ(r.split.ended_sum, -5.0);
  EXPECT_EQ(r.split.walked.runs, 2u);
  EXPECT_DOUBLE_EQ(r.split.walked.mean, 290.0);
}

}  // namespace
}  // namespace gaitsweep::search
