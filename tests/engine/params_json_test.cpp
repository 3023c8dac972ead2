#include "engine/params_json.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_json.hpp"
#include "gaits/config_error.hpp"

namespace gaitsweep::engine {
namespace {

std::string error_of(const nlohmann::json& j) {
  gaits::GaitParams p;
  try {
    apply_params_json(p, j, "params.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ParamsJson, MultiplesOfPi) {
  EXPECT_DOUBLE_EQ(json_number("16pi", "x"), 16 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(json_number("8*pi", "x"), 8 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(json_number("pi/8", "x"), std::numbers::pi / 8);
  EXPECT_DOUBLE_EQ(json_number("-pi", "x"), -std::numbers::pi);
  EXPECT_DOUBLE_EQ(json_number(0.25, "x"), 0.25);
  EXPECT_THROW((void)json_number("sixteen", "x"), gaits::ConfigError);
}

TEST(ParamsJson, RoundTrip) {
  gaits::GaitParams p = preset_params("walk/fast");
  p.heading_control = true;
  p.psi_target = 0.3;
  gaits::GaitParams q;
  apply_params_json(q, params_to_json(p), "x");
  EXPECT_EQ(params_to_json(q).dump(), params_to_json(p).dump());
  EXPECT_EQ(q.gait, gaits::Gait::walk);
  EXPECT_EQ(q.joint_gains.kd, p.joint_gains.kd);
}

TEST(ParamsJson, ErrorsNameTheFileTheKeyAndTheAcceptedValues) {
  EXPECT_NE(error_of({{"g_cc", 0.05}}).find("params.json: parameter 'g_cc' is unknown; accepted:"),
            std::string::npos);
  EXPECT_NE(error_of({{"g_c", -1}}).find("g_c = -1 is out of range"), std::string::npos);
  EXPECT_NE(error_of({{"gait", "canter"}}).find("'canter'"), std::string::npos);
  EXPECT_NE(error_of({{"kp_joint", {1, 2}}}).find("kp_joint must be an array of 3"), std::string::npos);
  EXPECT_NE(error_of({{"controller", 3}}).find("controller must be a string"), std::string::npos);
  EXPECT_NE(error_of(nlohmann::json::array()).find("must be a JSON object"), std::string::npos);
}

TEST(Presets, EveryPresetIsValidAndTraceableToTheSeed) {
  const std::vector<std::string> names = preset_names();
  EXPECT_GE(names.size(), 6u + 6u * 2 + 4u * 2);
  for (const std::string& n : names) {
    EXPECT_NO_THROW(gaits::validate(preset_params(n))) << n;
    EXPECT_FALSE(preset_source(n).empty()) << n;
  }
}

TEST(Presets, TrotHandSetIsTheSeedsTableISet) {
  const gaits::GaitParams p = preset_params("trot");
  EXPECT_DOUBLE_EQ(p.hopf.omega_swing, 16 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(p.hopf.omega_stance, 8 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(p.foot.d_step, 0.04);
  EXPECT_DOUBLE_EQ(p.hopf.alpha, 70);
  EXPECT_DOUBLE_EQ(p.hopf.w, 1.2);
  EXPECT_EQ(p.cartesian_gains.kd, Eigen::Vector3d::Constant(44));
  EXPECT_EQ(p.joint_gains.kp, Eigen::Vector3d(320, 160, 160));
  const gaits::GaitParams grid = preset_params("trot/grid-best");
  EXPECT_DOUBLE_EQ(grid.foot.d_step, 0.03);
  EXPECT_DOUBLE_EQ(preset_params("trot/fast").hopf.omega_swing, 32 * std::numbers::pi);
  EXPECT_EQ(preset_params("gallop").controller, gaits::ControllerKind::both);
  EXPECT_THROW((void)preset_params("trot/turbo"), gaits::ConfigError);
}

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
