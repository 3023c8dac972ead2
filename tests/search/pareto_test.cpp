// Pareto dominance, NSGA-II's sorting and crowding, and the hypervolume, against values worked by hand.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "search/pareto.hpp"

namespace gaitsweep::search {
namespace {

TEST(Pareto, DominanceNeedsNoWorseEverywhereAndBetterSomewhere) {
  EXPECT_TRUE(dominates({1, 2}, {1, 3}));
  EXPECT_FALSE(dominates({1, 2}, {1, 2}));  // equal: neither
  EXPECT_FALSE(dominates({0, 3}, {1, 2}));  // a trade-off: neither
  EXPECT_FALSE(dominates({1, 3}, {1, 2}));
}

TEST(Pareto, AFeasiblePointBeatsAnyInfeasibleOneAndLessViolationBeatsMore) {
  const Evaluation feasible{{10, 10}, 0.0}, slightly{{0, 0}, 0.1}, badly{{-5, -5}, 2.0};
  EXPECT_TRUE(constrained_dominates(feasible, slightly));  // whatever the objectives
  EXPECT_FALSE(constrained_dominates(slightly, feasible));
  EXPECT_TRUE(constrained_dominates(slightly, badly));
  EXPECT_FALSE(constrained_dominates(badly, slightly));
}

TEST(Pareto, FrontsPeelInLayers) {
  // Front 0: (1,4), (2,2), (4,1); front 1: (3,3), (2,5); front 2: (4,5); the infeasible point last.
  const std::vector<Evaluation> p = {{{3, 3}, 0}, {{1, 4}, 0}, {{2, 2}, 0}, {{4, 5}, 0},
                                     {{4, 1}, 0}, {{2, 5}, 0}, {{0, 0}, 1}};
  const auto fronts = non_dominated_fronts(p);
  ASSERT_EQ(fronts.size(), 4u);
  EXPECT_EQ(fronts[0], (std::vector<std::size_t>{1, 2, 4}));
  EXPECT_EQ(fronts[1], (std::vector<std::size_t>{0, 5}));
  EXPECT_EQ(fronts[2], (std::vector<std::size_t>{3}));
  EXPECT_EQ(fronts[3], (std::vector<std::size_t>{6}));
}

TEST(Pareto, CrowdingGivesTheExtremesInfinityAndTheRestTheirNeighboursGap) {
  // f0 spans 0..4 and f1 4..0: the middle point (1, 2) has neighbours (0, 4) and (4, 0): (4 - 0) / 4 in each.
  const std::vector<Evaluation> p = {{{0, 4}, 0}, {{1, 2}, 0}, {{4, 0}, 0}, {{3, 1}, 0}};
  const std::vector<double> d = crowding_distances(p, {0, 1, 2, 3});
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(d[0], inf);
  EXPECT_EQ(d[2], inf);
  EXPECT_DOUBLE_EQ(d[1], (3.0 - 0.0) / 4 + (4.0 - 1.0) / 4);  // neighbours (0,4) and (3,1)
  EXPECT_DOUBLE_EQ(d[3], (4.0 - 1.0) / 4 + (2.0 - 0.0) / 4);  // neighbours (1,2) and (4,0)
}

TEST(Pareto, HypervolumeInTwoAndThreeDimensions) {
  // The union of [1,4]x[3,4], [2,4]x[2,4] and [3,4]x[1,4]: 3 + 2 + 1 = 6.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 3}, {2, 2}, {3, 1}}, {4, 4}), 6.0);
  // A dominated point and one past the reference add nothing.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 3}, {2, 2}, {3, 1}, {3, 3}, {5, 0}}, {4, 4}), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({}, {4, 4}), 0.0);
  // Two boxes of 4 and 2 that share a unit cube: 5.
  EXPECT_DOUBLE_EQ(hypervolume({{0, 0, 1}, {1, 1, 0}}, {2, 2, 2}), 5.0);
  EXPECT_DOUBLE_EQ(hypervolume({{1, 1, 1}}, {2, 2, 2}), 1.0);
}

}  // namespace
}  // namespace gaitsweep::search
