// A candidate's scenario: per-point CPG starts (search/candidate.hpp, point_start).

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

TEST(PointStarts, EachPointHasItsOwnAndKeepsThemWhicheverStageAsks) {
  nlohmann::json j = lhs_spec();
  const SearchSpec per_point = spec_of(j);
  j.erase("starts");
  const SearchSpec shared = spec_of(j);
  const engine::Scenario base = base_scenario(per_point, 0);
  Candidate a;
  a.point_id = 1;
  a.values = {0.04, 0.25};
  Candidate b = a;
  b.values = {0.045, 0.25};
  // Shared: replicate 0 of every point starts alike; per point: apart.
  EXPECT_EQ(scenario_for(shared, base, a).replicate, scenario_for(shared, base, b).replicate);
  EXPECT_NE(scenario_for(per_point, base, a).replicate, scenario_for(per_point, base, b).replicate);
  // The start follows the coordinates, not the id (a refined point of the screen's coordinates is the same
  // run), and replicate k is start + k.
  Candidate a2 = a;
  a2.point_id = kRefinePoints + 5;
  a2.replicate = 3;
  EXPECT_EQ(scenario_for(per_point, base, a2).replicate, scenario_for(per_point, base, a).replicate + 3);
  EXPECT_GE(scenario_for(per_point, base, a).replicate, 1u);
  EXPECT_LE(scenario_for(per_point, base, a).replicate, kPointStarts);
  // Fresh replicates (the validation's) are the same for every point, whatever the starts.
  a.replicate = b.replicate = engine::kFreshReplicates + 2;
  EXPECT_EQ(scenario_for(per_point, base, a).replicate, engine::kFreshReplicates + 2);
  EXPECT_EQ(scenario_for(per_point, base, b).replicate, engine::kFreshReplicates + 2);
}

}  // namespace
}  // namespace gaitsweep::search
