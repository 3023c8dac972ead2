// Shrunk means: ranking points of unequal runs (search/shrinkage.hpp).

#include <gtest/gtest.h>

#include "engine/records/validation.hpp"
#include "search/candidate.hpp"
#include "search/lhs_sampler.hpp"
#include "search/refine_sampler.hpp"
#include "search/shrinkage.hpp"

namespace gaitsweep::search {
namespace {

TEST(Shrinkage, ALuckyRunDoesNotOutrankAReplicatedMean) {
  // Point 0: one run of 130; point 1: 30 runs around 112; the rest 1 run each around 100, spread 10.
  std::vector<PointRuns> p(12);
  p[0].objectives = {130};
  for (int k = 0; k < 30; ++k) p[1].objectives.push_back(112 + ((k % 2) ? 10 : -10));
  for (std::size_t i = 2; i < p.size(); ++i) p[i].objectives = {100 + 3.0 * static_cast<double>(i % 5) - 6};
  const std::vector<double> m = shrunk_means(p);
  EXPECT_GT(m[1], m[0]);      // the replicated point ranks first
  EXPECT_LT(m[0], 130 - 20);  // one run moves far towards the others' mean (about 103)
  EXPECT_GT(m[0], 100);
  // Thirty runs move less than one: their shrinkage factor is the larger.
  EXPECT_GT((m[1] - 103) / (112 - 103), (m[0] - 103) / (130 - 103));
  // Without any replicated point, the sample means are returned as they are.
  std::vector<PointRuns> single = {{{5}}, {{7}}, {{6}}};
  EXPECT_EQ(shrunk_means(single), (std::vector<double>{5, 7, 6}));
}

}  // namespace
}  // namespace gaitsweep::search
