// The random sampler: the same seed draws the same points, another seed others.

#include "search/random_sampler.hpp"

#include <set>

#include <gtest/gtest.h>

#include "search/grid_sampler.hpp"
#include "search/search_spec.hpp"
#include "search/shard.hpp"
#include "search/spec_fixtures.hpp"

namespace gaitsweep::search {
namespace {
using fixtures::small;
TEST(RandomSampler, SameSeedSamePointsOtherSeedOthers) {
  nlohmann::json j = small();
  j["sampler"] = "random";
  j["trials"] = 20;
  j["dimensions"][0] = {{"name", "g_c"}, {"min", 0.04}, {"max", 0.06}};
  j["dimensions"].push_back({{"name", "G_p_cart"}, {"min", 1000}, {"max", 5000}, {"log", true}});
  const SearchSpec a = parse_search_spec(j, "x");
  j["seed"] = 1;
  const SearchSpec b = parse_search_spec(j, "x");
  RandomSampler ra(a), ra2(a), rb(b);
  EXPECT_EQ(ra.size(), 40u);
  int differ = 0;
  while (auto c = ra.ask()) {
    EXPECT_EQ(ra2.ask()->values, c->values);
    differ += rb.ask()->values != c->values;
    EXPECT_GE(c->values[0], 0.04);
    EXPECT_LT(c->values[0], 0.06);
    EXPECT_TRUE(c->values[1] == 0.8 || c->values[1] == 1.0 || c->values[1] == 1.2);
    EXPECT_GE(c->values[2], 1000);
    EXPECT_LE(c->values[2], 5000);
  }
  EXPECT_EQ(differ, 40);
  EXPECT_EQ(RandomSampler(a).at(17).values, ra2.at(17).values);
}

}  // namespace
}  // namespace gaitsweep::search
