// Settle once, reuse the world: a run in a reused world is bit-identical to one in a world built for it, in
// the chaotic cases too (gallop and pronk with both trackers, on the box field with a payload).

#include "engine/world_cache.hpp"

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "model_support.hpp"

namespace gaitsweep::engine {
namespace {

using testing::model;

Scenario scenario(const std::string& preset, bool rough) {
  Scenario s;
  s.preset = preset;
  s.params = preset_params(preset);
  s.params.controller = gaits::ControllerKind::both;
  s.duration = 3.0;
  s.seed = 3;
  if (rough) {
    s.terrain = TerrainKind::boxes;
    s.payload_mass = 2.0;
  }
  return s;
}

TEST(WorldCache, AReusedWorldRunsBitForBitLikeAFreshOne) {
  for (bool rough : {false, true}) {
    WorldCache cache;
    const Scenario gallop = scenario("gallop", rough), pronk = scenario("pronk", rough);
    const std::string fresh_gallop = to_json(run_scenario(model(), gallop)).dump();
    const std::string fresh_pronk = to_json(run_scenario(model(), pronk)).dump();
    // The same world serves both gaits in turn, and again: each run restores the settled snapshot.
    EXPECT_EQ(to_json(run_scenario(model(), gallop, nullptr, &cache)).dump(), fresh_gallop) << rough;
    EXPECT_EQ(to_json(run_scenario(model(), pronk, nullptr, &cache)).dump(), fresh_pronk) << rough;
    EXPECT_EQ(to_json(run_scenario(model(), gallop, nullptr, &cache)).dump(), fresh_gallop) << rough;
    EXPECT_EQ(cache.builds(), 1u);  // one world: the post-settle state does not depend on the gait
    EXPECT_EQ(cache.reuses(), 2u);
    EXPECT_NE(fresh_gallop, fresh_pronk);
  }
}

TEST(WorldCache, DifferentWorldsAreNotConfused) {
  WorldCache cache(2);
  Scenario a = scenario("trot", false), b = scenario("trot", true), c = scenario("trot", false);
  c.ground_friction = 0.8;
  const std::string ra = to_json(run_scenario(model(), a, nullptr, &cache)).dump();
  const std::string rb = to_json(run_scenario(model(), b, nullptr, &cache)).dump();
  const std::string rc = to_json(run_scenario(model(), c, nullptr, &cache)).dump();  // evicts a (capacity 2)
  EXPECT_EQ(cache.builds(), 3u);
  EXPECT_NE(ra, rb);
  EXPECT_NE(ra, rc);
  EXPECT_EQ(to_json(run_scenario(model(), a, nullptr, &cache)).dump(), ra);
  EXPECT_EQ(cache.builds(), 4u);
}

// Issue 26, class 6: a world is known by the contents of what it was built from. A copy of the model at
// another address reuses it; the same address holding an edited model (a heavier trunk) is another world,
// where the address-keyed cache restored the old model's settled state.
TEST(WorldCache, TheModelIsKnownByItsContentsNotItsAddress) {
  WorldCache cache(4);
  const Scenario a = scenario("trot", false);
  sim::A1Model m = model();
  const std::string first = to_json(run_scenario(m, a, nullptr, &cache)).dump();
  const sim::A1Model copy = m;
  EXPECT_EQ(to_json(run_scenario(copy, a, nullptr, &cache)).dump(), first);
  EXPECT_EQ(cache.builds(), 1u);
  EXPECT_EQ(cache.reuses(), 1u);
  m.links[static_cast<std::size_t>(m.trunk_link)].mass += 1.0;
  const std::string heavier = to_json(run_scenario(m, a, nullptr, &cache)).dump();
  EXPECT_EQ(cache.builds(), 2u);
  EXPECT_NE(heavier, first);
  WorldCache fresh;
  EXPECT_EQ(to_json(run_scenario(m, a, nullptr, &fresh)).dump(), heavier);  // as a fresh world runs it
  EXPECT_FALSE(m == copy);
  EXPECT_TRUE(copy == model());
  sim::WorldConfig c = world_config(a), d = c;
  EXPECT_TRUE(c == d);
  d.solver.linear_slop *= 2;
  EXPECT_FALSE(c == d);
}

}  // namespace
}  // namespace gaitsweep::engine
