// The stage a later one follows: its points passed through in its order, over only once exhausted with every
// point told (whatever the order of the tells), and the later stage's indices beginning after all of its own.

#include "search/earlier_stage.hpp"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "engine/records/run_record.hpp"
#include "search/grid_sampler.hpp"
#include "search/search_spec.hpp"
#include "search/spec_fixtures.hpp"

namespace gaitsweep::search {
namespace {

TEST(EarlierStage, OverOnlyWhenExhaustedAndEveryPointToldAndItsIndicesCounted) {
  const SearchSpec spec = parse_search_spec(fixtures::small(), "test");  // 2 gaits x 3 x 3: 18 points
  EarlierStage stage(std::make_unique<GridSampler>(spec));
  GridSampler same(spec);
  std::vector<Candidate> given;
  while (std::optional<Candidate> c = stage.ask()) {
    const std::optional<Candidate> expected = same.ask();
    ASSERT_TRUE(expected);
    EXPECT_EQ(c->index, expected->index);
    EXPECT_EQ(c->values, expected->values);
    given.push_back(*c);
  }
  ASSERT_EQ(given.size(), 18u);
  EXPECT_EQ(stage.next_index(), 18u);
  EXPECT_FALSE(stage.over());  // exhausted, but nothing told yet
  // Told last to first: over at the last tell, and not before.
  for (std::size_t k = given.size(); k-- > 0;) {
    engine::RunRecord r;
    r.candidate = given[k].point_id;
    r.index = given[k].index;
    const bool over = stage.tell(given[k], r);
    EXPECT_EQ(over, k == 0) << "tell " << k;
    EXPECT_EQ(stage.over(), k == 0);
  }
}

}  // namespace
}  // namespace gaitsweep::search
