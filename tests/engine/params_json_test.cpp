#include "engine/params_json.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_json.hpp"
#include "gaits/config_error.hpp"

namespace gaitsweep::engine {
namespace {

std::string params_error_of(const nlohmann::json& j) {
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
  EXPECT_NE(params_error_of({{"g_cc", 0.05}}).find("params.json: parameter 'g_cc' is unknown; accepted:"),
            std::string::npos);
  EXPECT_NE(params_error_of({{"g_c", -1}}).find("g_c = -1 is out of range"), std::string::npos);
  EXPECT_NE(params_error_of({{"gait", "canter"}}).find("'canter'"), std::string::npos);
  EXPECT_NE(params_error_of({{"kp_joint", {1, 2}}}).find("kp_joint must be an array of 3"),
            std::string::npos);
  EXPECT_NE(params_error_of({{"controller", 3}}).find("controller must be a string"), std::string::npos);
  EXPECT_NE(params_error_of(nlohmann::json::array()).find("must be a JSON object"), std::string::npos);
}

}  // namespace
}  // namespace gaitsweep::engine
