#include "gaits/gait_params.hpp"
#include "engine/enum_names.hpp"

#include <gtest/gtest.h>

#include "gaits/config_error.hpp"

namespace gaitsweep::gaits {
namespace {

GaitParams trot() {
  GaitParams p;
  p.hopf = HopfParams{.mu = 1, .alpha = 70, .w = 1.2, .omega_swing = 50.3, .omega_stance = 25.1};
  p.foot.h = 0.27;
  return p;
}

std::string error_of(const GaitParams& p) {
  try {
    validate(p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(GaitParams, SimplifiedGainsFollowSectionIIC1) {
  GaitParams p = trot();
  set_param(p, "G_p_joint", 150);
  set_param(p, "G_d_joint", 2);
  set_param(p, "G_p_cart", 2500);
  set_param(p, "G_d_cart", 40);
  EXPECT_EQ(p.joint_gains.kp, Eigen::Vector3d(300, 150, 150));
  EXPECT_EQ(p.joint_gains.kd, Eigen::Vector3d(2, 0.5, 0.5));
  EXPECT_EQ(p.cartesian_gains.kp, Eigen::Vector3d::Constant(5000));
  EXPECT_EQ(p.cartesian_gains.kd, Eigen::Vector3d::Constant(40));
  EXPECT_DOUBLE_EQ(get_param(p, "G_p_cart"), 2500);
}

TEST(GaitParams, SetAndGetRoundTripEveryName) {
  for (const ParamInfo& info : param_table()) {
    GaitParams p = trot();
    const double v = info.min + 0.37 * (info.max - info.min);
    set_param(p, info.key, v);
    EXPECT_DOUBLE_EQ(get_param(p, info.key), v) << info.key;
  }
}

TEST(GaitParams, OutOfRangeNamesFieldValueAndRange) {
  GaitParams p = trot();
  try {
    set_param(p, "g_c", -0.02);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "g_c = -0.02 is out of range; expected 0 <= g_c <= 0.15 [m]");
  }
  p.foot.h = 0.5;
  EXPECT_NE(error_of(p).find("h = 0.5"), std::string::npos);
}

TEST(GaitParams, UnknownNameListsTheAcceptedOnes) {
  GaitParams p = trot();
  try {
    set_param(p, "step_length", 0.1);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'step_length' is unknown"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("d_step"), std::string::npos);
  }
}

TEST(GaitParams, UnreachableFootTargetIsRefused) {
  GaitParams p = trot();
  p.foot.h = 0.35;
  p.foot.g_p = 0.03;  // 0.38 m below the hip with the knee limit at 0.359
  const std::string err = error_of(p);
  EXPECT_NE(err.find("out of reach"), std::string::npos) << err;
  EXPECT_EQ(error_of(trot()), "");
}

TEST(GaitParams, InconsistentPhiIsRefused) {
  GaitParams p = trot();
  p.phi(0, 1) = 1.0;
  EXPECT_NE(error_of(p).find("phi"), std::string::npos);
}

TEST(GaitParams, ControllerNames) {
  EXPECT_EQ(engine::parse_enum<ControllerKind>("controller", "both"), ControllerKind::both);
  EXPECT_THROW((void)engine::parse_enum<ControllerKind>("controller", "mpc"), ConfigError);
}

}  // namespace
}  // namespace gaitsweep::gaits
