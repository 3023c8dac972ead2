// A scenario's JSON: flat parameter keys, unknown keys named.

#include "engine/scenario_json.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "engine/params_json.hpp"
#include "engine/presets.hpp"
#include "engine/run_result_json.hpp"
#include "gaits/config_error.hpp"

namespace gaitsweep::engine {
namespace {
TEST(ScenarioJson, FlatParameterKeysAndUnknownKeys) {
  Scenario s;
  apply_scenario_json(s, {{"preset", "pace"}, {"controller", "both"}, {"duration", 3}, {"g_c", 0.05}},
                      "spec");
  EXPECT_EQ(s.params.gait, gaits::Gait::pace);
  EXPECT_EQ(s.params.controller, gaits::ControllerKind::both);
  EXPECT_DOUBLE_EQ(s.params.foot.g_c, 0.05);
  EXPECT_DOUBLE_EQ(s.duration, 3);
  try {
    apply_scenario_json(s, {{"durration", 3}}, "spec");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'durration' is unknown"), std::string::npos) << e.what();
  }
  Scenario back;
  apply_scenario_json(back, to_json(s), "x");
  EXPECT_EQ(to_json(back).dump(), to_json(s).dump());
}

}  // namespace
}  // namespace gaitsweep::engine
