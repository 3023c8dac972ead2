// Means shrunk towards their neighbourhood (search/neighbourhood_shrinkage.hpp): on a smooth landscape
// measured by one noisy run per point they estimate the true means better than the points' own runs and than
// shrinking towards all points; where neighbours say nothing (an exact landscape), the points' own means
// rank.

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "search/dimension.hpp"
#include "search/landscape_support.hpp"
#include "search/neighbourhood_shrinkage.hpp"
#include "search/refine_sampler.hpp"

namespace gaitsweep::search {
namespace {

// A deterministic draw in [-1, 1) from an index.
double noise(std::uint64_t i) {
  return 2 * testing::unit_draw(i) - 1;
}

// A 2-D grid of 15 x 15 points, true mean a smooth bump peaking at (0.7, 0.3), one run each spread by +-60
// (about 35 standard deviation, the bump's full height 100), plus a few points with 4 runs so the spread of
// a point's runs is known.
struct Landscape {
  std::vector<PlacedPoint> points;
  std::vector<double> truth;
};

Landscape bump(double spread) {
  Landscape l;
  std::uint64_t draw = 0;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j) {
      const double x = i / 14.0, y = j / 14.0;
      const double f = 100 * std::exp(-((x - 0.7) * (x - 0.7) + (y - 0.3) * (y - 0.3)) / (2 * 0.2 * 0.2));
      const int runs = (i + j) % 7 == 0 ? 4 : 1;
      std::vector<double> r;
      for (int k = 0; k < runs; ++k) r.push_back(f + spread * noise(++draw));
      PointRuns p{.objectives = r};
      l.points.push_back({.x = {x, y}, .runs = summary_of(p)});
      l.truth.push_back(f);
    }
  return l;
}

using testing::rms_error;

TEST(NeighbourhoodShrinkage, PoolingNeighboursBeatsAPointsOwnNoisyRuns) {
  const Landscape l = bump(60);
  const NeighbourhoodMeans pooled = neighbourhood_means(l.points);
  std::vector<double> own;
  std::vector<PointSummary> summaries;
  for (const PlacedPoint& p : l.points) {
    own.push_back(p.runs.mean);
    summaries.push_back(p.runs);
  }
  const double e_pooled = rms_error(pooled.means, l.truth);
  const double e_own = rms_error(own, l.truth);
  const double e_global = rms_error(shrunk_means(summaries), l.truth);
  EXPECT_TRUE(std::isfinite(pooled.bandwidth));  // the data chose to pool
  EXPECT_LT(e_pooled, 0.5 * e_own) << e_pooled << " against " << e_own;
  EXPECT_LT(e_pooled, 0.7 * e_global) << e_pooled << " against " << e_global;
  // Its best point lies near the bump's top (0.7, 0.3), one grid step or two: the own runs' best need not.
  std::size_t best = 0;
  for (std::size_t i = 1; i < pooled.means.size(); ++i)
    if (pooled.means[i] > pooled.means[best]) best = i;
  EXPECT_GT(l.truth[best], 90.0);
}

TEST(NeighbourhoodShrinkage, WhereRunsAreExactAPointsOwnMeanRanks) {
  // Nearly no noise: the neighbours must not move a point off its own measured mean.
  const Landscape l = bump(1e-6);
  const NeighbourhoodMeans pooled = neighbourhood_means(l.points);
  for (std::size_t i = 0; i < l.points.size(); ++i) EXPECT_NEAR(pooled.means[i], l.points[i].runs.mean, 1e-3);
}

// A flat landscape (every point 100, one run each spread by +-60) but for one point, 160, that a refinement
// ran 12 times. Its neighbours say 100, and the spread of the sample means is about their noise, so tau^2's
// estimate is near 0; its own 12 runs must still weigh at least as much as its neighbourhood, so it ranks
// first, and not among the lucky single runs.
TEST(NeighbourhoodShrinkage, TheBestMeasuredPointsOwnRunsWeighAtLeastAsMuchAsItsNeighbours) {
  std::vector<PlacedPoint> points;
  std::uint64_t draw = 1000;
  std::size_t special = 0;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j) {
      const bool refined = i == 3 && j == 11;
      const int runs = refined ? 12 : (i + j) % 7 == 0 ? 4 : 1;
      std::vector<double> r;
      for (int k = 0; k < runs; ++k) r.push_back((refined ? 160.0 : 100.0) + 60 * noise(++draw));
      if (refined) special = points.size();
      points.push_back({.x = {i / 14.0, j / 14.0}, .runs = summary_of(PointRuns{.objectives = r})});
    }
  const NeighbourhoodMeans m = neighbourhood_means(points);
  const double own = points[special].runs.mean;
  ASSERT_GT(own, 140.0);
  EXPECT_GE(m.means[special], 0.5 * (100.0 + own) - 5.0) << "own mean " << own;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i != special) {
      EXPECT_LT(m.means[i], m.means[special]) << i;
    }
  }
}

TEST(NeighbourhoodShrinkage, CoordinatesAreScaledToTheBoxAndNamesNeverNeighbour) {
  Dimension h, w, alpha, terrain;
  h.values = {0.17, 0.19, 0.25};
  w.min = 0.8;
  w.max = 1.2;
  alpha.min = 1;
  alpha.max = 100;
  alpha.log = true;
  terrain.values = {0, 1};
  terrain.labels = {"flat", "boxes"};
  const std::vector<double> x = scaled_coordinates({h, w, alpha}, {0.19, 1.1, 10});
  ASSERT_EQ(x.size(), 3u);
  EXPECT_NEAR(x[0], 0.25, 1e-12);  // (0.19 - 0.17) / (0.25 - 0.17)
  EXPECT_NEAR(x[1], 0.75, 1e-12);
  EXPECT_NEAR(x[2], 0.5, 1e-12);  // log scale: 10 is half-way from 1 to 100
  EXPECT_GE(scaled_coordinates({terrain}, {1})[0], 1e3);
}

}  // namespace
}  // namespace gaitsweep::search
