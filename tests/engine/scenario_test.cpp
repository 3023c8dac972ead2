#include "engine/scenario.hpp"
#include "engine/enum_names.hpp"

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "engine/terrain_field.hpp"
#include "gaits/random.hpp"

namespace gaitsweep::engine {
namespace {

TEST(Scenario, WorldOfAScenarioCarriesTerrainPayloadAndFriction) {
  Scenario s;
  s.params = preset_params("trot");
  EXPECT_TRUE(world_config(s).terrain.boxes.empty());
  s.terrain = TerrainKind::boxes;
  s.payload_mass = 3.0;
  s.ground_friction = 0.8;
  s.seed = 9;
  const sim::WorldConfig c = world_config(s);
  EXPECT_EQ(c.terrain.boxes.size(), 102u);
  EXPECT_DOUBLE_EQ(c.payload.mass, 3.0);
  EXPECT_LE(std::abs(c.payload.p_trunk.x()), 0.15);
  EXPECT_LE(std::abs(c.payload.p_trunk.y()), 0.05);
  EXPECT_LE(std::abs(c.payload.p_trunk.z()), 0.05);
  EXPECT_DOUBLE_EQ(c.ground_friction, 0.8);
  s.payload_mass = 21.0;
  EXPECT_THROW(validate(s), std::invalid_argument);
  EXPECT_THROW((void)parse_enum<TerrainKind>("terrain", "mud"), std::invalid_argument);
}

// A push that does not end before the run does is refused (it was silently ignored): named, with its times.
TEST(Scenario, APushAfterTheRunsEndIsRefused) {
  Scenario s;
  s.params = preset_params("trot");
  s.duration = 1.0;
  s.push.impulse = 10;
  validate(s);  // a prefix of a longer pushed run (a halving rung) is a valid scenario
  try {
    require_push_within_run(s);
    ADD_FAILURE() << "accepted a push at 2 s in a 1 s run";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(
        std::string(e.what()).find("push.time = 2 s with push.duration = 0.1 s ends at 2.1 s, not before "
                                   "the run's end (duration = 1 s)"),
        std::string::npos)
        << e.what();
  }
  s.push.time = 0.5;
  require_push_within_run(s);
  s.push.impulse = 0;  // no push: its time does not matter
  s.push.time = 5;
  require_push_within_run(s);
}

// The accepted push's ends are measurements: a 500 N s push, however short, leaves the robot fallen, not a
// blow-up (1 000 N s, accepted before, sent the trunk past 50 m/s and the run failed); past them is refused.
TEST(Scenario, EveryAcceptedPushSimulatesAndOneBeyondIsRefused) {
  static const sim::A1Model model = sim::default_a1_model();
  for (const double impulse : {500.0, -500.0}) {
    Scenario s;
    s.params = preset_params("trot");
    s.duration = 2.5;
    s.push = {.impulse = impulse, .time = 1.0, .duration = 0.001};
    validate(s);
    const RunResult r = run_scenario(model, s);
    EXPECT_EQ(r.status, RunStatus::fallen) << impulse << ": " << r.failure;
  }
  Scenario s;
  s.params = preset_params("trot");
  s.push.impulse = 501;
  try {
    validate(s);
    ADD_FAILURE() << "accepted a 501 N s push";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("push.impulse = 501"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-500 <= push.impulse <= 500"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitsweep::engine
