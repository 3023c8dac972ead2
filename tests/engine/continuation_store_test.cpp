// Runs that continue instead of starting over: a run continued from a shorter run's end state gives the
// result of the same run simulated from t = 0, bit for bit, in the chaotic cases (both trackers, a gallop on
// the box field, a push across the checkpoint, a fall that ends the shorter run), while simulating only what
// the shorter run did not.

#include "engine/continuation_store.hpp"

#include <gtest/gtest.h>

#include "engine/config_error.hpp"
#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_json.hpp"
#include "model_support.hpp"

namespace gaitsweep::engine {
namespace {

using testing::model;

Scenario scenario(const std::string& preset, double duration, std::vector<double> checkpoints) {
  Scenario s;
  s.preset = preset;
  s.params = preset_params(preset);
  s.params.controller = gaits::ControllerKind::both;
  s.duration = duration;
  s.checkpoints = std::move(checkpoints);
  s.seed = 5;
  return s;
}

std::string text(const RunResult& r) {
  return to_json(r).dump();
}

TEST(ContinuationStore, AContinuedRunIsTheRunSimulatedFromTheStart) {
  Scenario rough = scenario("gallop", 1.2, {0.4, 0.8});
  rough.terrain = TerrainKind::boxes;
  rough.payload_mass = 2.0;
  Scenario pushed = scenario("trot", 1.2, {0.4, 0.8});
  pushed.push = {.impulse = 4.0, .time = 0.75, .duration = 0.1};  // acting across the checkpoint at 0.8 s
  for (const Scenario& full : {scenario("trot", 1.2, {0.4, 0.8}), rough, pushed}) {
    const std::string simulated = text(run_scenario(model(), full));
    WorldCache cache;
    ContinuationStore store;
    Scenario first = full, second = full;
    first.duration = 0.4;
    first.checkpoints = {0.4};
    second.duration = 0.8;
    second.checkpoints = {0.4, 0.8};
    const RunResult r1 = run_continuing(model(), first, cache, store);
    EXPECT_EQ(r1.continued_steps, 0);
    EXPECT_EQ(store.size(), 1u);
    EXPECT_EQ(text(r1), text(run_scenario(model(), first)));
    const RunResult r2 = run_continuing(model(), second, cache, store);
    EXPECT_EQ(r2.continued_steps, 400);  // took the first run's 400 steps
    EXPECT_EQ(text(r2), text(run_scenario(model(), second)));
    const RunResult r3 = run_continuing(model(), full, cache, store);
    EXPECT_EQ(r3.continued_steps, 800);
    EXPECT_EQ(r3.steps, 1200);
    EXPECT_EQ(text(r3), simulated) << full.preset;
    EXPECT_EQ(store.size(), 0u);  // each end state is taken once; the last run keeps none
  }
}

TEST(ContinuationStore, TheCheckpointIsWhatMakesTheRunsEqual) {
  // Bullet's restore drops the contact manifolds (their warm-start impulses) and rebuilds the broadphase.
  // Often nothing of that reaches the next step, but not always: without the restore at each checkpoint in
  // the simulated run too, a continued run would not be that run. The dropped state is a warm start: the
  // motion differs in the last digits, not in kind.
  Scenario rough = scenario("gallop", 2.0, {0.3, 0.7, 1.1, 1.6});
  rough.terrain = TerrainKind::boxes;
  rough.payload_mass = 2.0;
  Scenario pushed = scenario("bound", 2.0, {0.3, 0.7, 1.1, 1.6});
  pushed.push = {.impulse = 4.0, .time = 1.05, .duration = 0.1};
  int differ = 0;
  for (const Scenario& full : {scenario("trot", 2.0, {0.3, 0.7, 1.1, 1.6}), rough, pushed}) {
    WorldCache cache;
    ContinuationStore store;
    RunResult continued;
    for (std::size_t k = 0; k < full.checkpoints.size(); ++k) {  // 0.3 s, then on from each end state
      Scenario rung = full;
      rung.duration = full.checkpoints[k];
      rung.checkpoints.resize(k + 1);
      (void)run_continuing(model(), rung, cache, store);
    }
    continued = run_continuing(model(), full, cache, store);
    EXPECT_EQ(continued.continued_steps, 1600);
    const RunResult checkpointed = run_scenario(model(), full);
    EXPECT_EQ(text(continued), text(checkpointed)) << full.preset;
    Scenario plain_scenario = full;
    plain_scenario.checkpoints.clear();
    const RunResult plain = run_scenario(model(), plain_scenario);
    differ += text(plain) != text(checkpointed) ? 1 : 0;
    EXPECT_NEAR(plain.displacement_x, checkpointed.displacement_x, 0.01) << full.preset;
  }
  EXPECT_GE(differ, 1);
}

TEST(ContinuationStore, AFallThatEndedTheShorterRunEndsTheLongerOneWithoutSimulating) {
  Scenario full = scenario("pronk", 4.0, {2.0});
  full.params.controller = gaits::ControllerKind::cartesian;
  full.params.foot.d_step = 0.15;  // a pronk that falls early
  full.stop_on_fall = true;
  const RunResult simulated = run_scenario(model(), full);
  ASSERT_TRUE(simulated.fallen_eq18);
  ASSERT_LT(simulated.t_end, 2.0);
  Scenario first = full;
  first.duration = 2.0;
  WorldCache cache;
  ContinuationStore store;
  (void)run_continuing(model(), first, cache, store);
  const RunResult continued = run_continuing(model(), full, cache, store);
  EXPECT_EQ(continued.continued_steps, continued.steps);  // nothing left to simulate
  EXPECT_EQ(text(continued), text(simulated));
}

TEST(ContinuationStore, OnlyTheSameScenarioContinues) {
  const Scenario full = scenario("trot", 0.8, {0.4});
  Scenario first = full;
  first.duration = 0.4;
  Scenario other = full;
  other.params.foot.g_c = 0.06;
  WorldCache cache;
  ContinuationStore store;
  (void)run_continuing(model(), first, cache, store);
  const RunResult r = run_continuing(model(), other, cache, store);
  EXPECT_EQ(r.continued_steps, 0);
  EXPECT_EQ(text(r), text(run_scenario(model(), other)));
  EXPECT_EQ(store.size(), 1u);
  Scenario replicate = full;
  replicate.replicate = 1;
  EXPECT_EQ(run_continuing(model(), replicate, cache, store).continued_steps, 0);
}

TEST(ContinuationStore, AnEvictedStateIsSimulatedAgainWithTheSameResult) {
  const Scenario a = scenario("trot", 0.8, {0.4}), b = scenario("pace", 0.8, {0.4});
  Scenario a1 = a, b1 = b;
  a1.duration = b1.duration = 0.4;
  WorldCache cache;
  ContinuationStore store(1);
  (void)run_continuing(model(), a1, cache, store);
  (void)run_continuing(model(), b1, cache, store);  // evicts a1's state
  EXPECT_EQ(store.size(), 1u);
  const RunResult ra = run_continuing(model(), a, cache, store);
  const RunResult rb = run_continuing(model(), b, cache, store);
  EXPECT_EQ(ra.continued_steps, 0);
  EXPECT_EQ(rb.continued_steps, 400);
  EXPECT_EQ(text(ra), text(run_scenario(model(), a)));
  EXPECT_EQ(text(rb), text(run_scenario(model(), b)));
}

TEST(ContinuationStore, KeysFollowTheCheckpoints) {
  const Scenario s = scenario("trot", 10.0, {2.5, 5.0});
  Scenario prefix = s;
  prefix.duration = 5.0;
  EXPECT_EQ(continued_key(s), end_state_key(prefix));
  EXPECT_TRUE(keeps_end_state(prefix));
  EXPECT_FALSE(keeps_end_state(s));
  EXPECT_FALSE(continued_key(scenario("trot", 10.0, {})).has_value());
  EXPECT_FALSE(continued_key(scenario("trot", 2.5, {2.5})).has_value());  // its only checkpoint is its end
}

TEST(ContinuationStore, CheckpointsAreValidatedAndRoundTrip) {
  Scenario s = scenario("trot", 5.0, {2.5, 5.0});
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(j["checkpoints"], nlohmann::json::parse("[2.5, 5.0]"));
  Scenario back;
  apply_scenario_json(back, j, "test");
  EXPECT_EQ(back.checkpoints, s.checkpoints);
  EXPECT_FALSE(to_json(scenario("trot", 5.0, {})).contains("checkpoints"));  // old ids stay
  s.checkpoints = {2.5, 6.0};
  try {
    validate(s);
    FAIL() << "a checkpoint after the end was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoints[1] = 6"), std::string::npos) << e.what();
  }
  Scenario t;
  EXPECT_THROW(apply_scenario_json(t, nlohmann::json::parse(R"({"checkpoints": [3, 2]})"), "test"),
               ConfigError);
  EXPECT_THROW(apply_scenario_json(t, nlohmann::json::parse(R"({"checkpoints": 2})"), "test"), ConfigError);
}

}  // namespace
}  // namespace gaitsweep::engine
