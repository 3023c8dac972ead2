// The Latin hypercube whose levels include the bounds (search/lhs_sampler.hpp).

#include <set>

#include <gtest/gtest.h>

#include "engine/records/validation.hpp"
#include "search/candidate.hpp"
#include "search/lhs_sampler.hpp"
#include "search/refine_sampler.hpp"
#include "search/shrinkage.hpp"
#include "search/spec_fixtures.hpp"

namespace gaitsweep::search {
namespace {

using fixtures::spec_of;

using fixtures::lhs_spec;

TEST(LhsSampler, EveryDimensionTakesEachLevelOnceBothBoundsIncluded) {
  const SearchSpec spec = spec_of(lhs_spec());
  const LhsSampler lhs(spec);
  ASSERT_EQ(lhs.points(), 12u);
  for (std::size_t d = 0; d < 2; ++d) {
    std::set<double> levels;
    for (std::uint64_t p = 0; p < lhs.points(); ++p) levels.insert(lhs.point(p).values[d]);
    EXPECT_EQ(levels.size(), 12u) << d;  // a level each
    EXPECT_EQ(*levels.begin(), spec.dimensions[d].min) << d;
    EXPECT_EQ(*levels.rbegin(), spec.dimensions[d].max) << d;
  }
  // Not the diagonal: the two dimensions' orders differ.
  int same = 0;
  for (std::uint64_t p = 0; p < lhs.points(); ++p)
    same += (lhs.point(p).values[0] - 0.03) / 0.02 == (lhs.point(p).values[1] - 0.24) / 0.04 ? 1 : 0;
  EXPECT_LT(same, 12);
}

}  // namespace
}  // namespace gaitsweep::search
