#include "rl/action_space.hpp"
#include "engine/enum_names.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "gaits/leg_kinematics.hpp"
#include "gaits/legs.hpp"

namespace gaitsweep::rl {
namespace {

TEST(ActionSpace, CartesianBoxAroundTheNominalFoot) {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(12);
  u.segment<3>(3) = Eigen::Vector3d(1.0, -1.0, 0.5);  // FL
  u[6] = 7.0;                                         // RR x, clipped to 1
  const ActionTargets t = action_targets(ActionSpace::cartesian, u);
  EXPECT_TRUE(t.p_desired[0].isApprox(Eigen::Vector3d(0.0, -0.0838, -0.25), 1e-15));
  EXPECT_TRUE(t.p_desired[1].isApprox(Eigen::Vector3d(0.1, 0.0838 - 0.05, -0.25 + 0.04), 1e-15));
  EXPECT_DOUBLE_EQ(t.p_desired[2].x(), 0.1);
  // The nominal foot is the fact sheet's IK pair (0, 0.89566, -1.79133).
  EXPECT_NEAR(t.q_desired[1], 0.89566, 1e-5);
  EXPECT_NEAR(t.q_desired[2], -1.79133, 1e-5);
  EXPECT_EQ(t.ik_clamped, 0);
}

TEST(ActionSpace, JointBoxAroundTheDefaultPose) {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(12);
  u.segment<3>(9) = Eigen::Vector3d(-1.0, 1.0, -1.0);
  const ActionTargets t = action_targets(ActionSpace::joint, u);
  EXPECT_TRUE(
      t.q_desired.segment<3>(0).isApprox(Eigen::Vector3d(0, std::numbers::pi / 4, -std::numbers::pi / 2)));
  EXPECT_TRUE(t.q_desired.segment<3>(9).isApprox(
      Eigen::Vector3d(-0.2, std::numbers::pi / 4 + 0.4, -std::numbers::pi / 2 - 0.4), 1e-15));
  EXPECT_TRUE(t.p_desired[3].isApprox(gaits::leg_fk(t.q_desired.segment<3>(9), +1.0), 1e-15));
}

// Eq. 14 at the target gives zero torque at rest; a foot 1 cm too high gets J^T K_p (0, 0, -0.01).
TEST(ActionSpace, TrackingIsTheCartesianPdOfEq14) {
  const ActionTargets t = action_targets(ActionSpace::cartesian, Eigen::VectorXd::Zero(12));
  gaits::ControllerInput in;
  in.q = t.q_desired;
  gaits::ControllerOutput out;
  const TrackingGains g;
  track(ActionSpace::cartesian, g, t, in, out);
  EXPECT_LT(out.tau.norm(), 1e-9);
  ActionTargets lower = t;
  lower.p_desired[0].z() -= 0.01;
  track(ActionSpace::cartesian, g, lower, in, out);
  const Eigen::Matrix3d J = gaits::leg_jacobian(in.q.segment<3>(0), -1.0);
  EXPECT_TRUE(out.tau.segment<3>(0).isApprox(J.transpose() * Eigen::Vector3d(0, 0, -7.0), 1e-12));
  EXPECT_LT(out.tau.segment<9>(3).norm(), 1e-9);
  EXPECT_THROW((void)engine::parse_enum<ActionSpace>("action", "torque"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitsweep::rl
