// The grid sampler: the Cartesian product of the dimensions' values, once each, in a stable order.

#include "search/grid_sampler.hpp"

#include <set>

#include <gtest/gtest.h>

#include "search/random_sampler.hpp"
#include "search/search_spec.hpp"
#include "search/shard.hpp"
#include "search/spec_fixtures.hpp"

namespace gaitsweep::search {
namespace {
using fixtures::small;
TEST(GridSampler, EnumeratesTheCartesianProductOnceInAStableOrder) {
  const SearchSpec s = parse_search_spec(small(), "x");
  GridSampler g(s);
  ASSERT_EQ(g.size(), 18u);
  std::set<std::pair<std::size_t, std::vector<double>>> seen;
  std::vector<Candidate> order;
  while (auto c = g.ask()) {
    EXPECT_TRUE(seen.insert({c->gait_index, c->values}).second) << "duplicate at " << c->index;
    order.push_back(*c);
  }
  EXPECT_EQ(order.size(), 18u);
  // The last dimension varies fastest; gaits are the outermost loop.
  EXPECT_EQ(order[0].values, (std::vector<double>{0.04, 0.8}));
  EXPECT_EQ(order[1].values, (std::vector<double>{0.04, 1.0}));
  EXPECT_EQ(order[3].values, (std::vector<double>{0.05, 0.8}));
  EXPECT_EQ(order[9].gait_index, 1u);
  GridSampler again(s);
  for (const Candidate& c : order) EXPECT_EQ(again.ask()->values, c.values);
}

}  // namespace
}  // namespace gaitsweep::search
