// The trackers against torques computed by hand: a J^T mix-up or a flipped damping sign fails here.

#include "gaits/pd_control.hpp"

#include <gtest/gtest.h>

namespace gaitsweep::gaits {
namespace {

TEST(PdControl, JointPdIsEquation13ElementWise) {
  const JointGains g{Eigen::Vector3d(100, 50, 20), Eigen::Vector3d(2, 1, 0.5)};
  const Eigen::Vector3d tau = joint_pd(g, Eigen::Vector3d(0.1, 0.8, -1.5), Eigen::Vector3d(0.0, 1.0, -1.6),
                                       Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.0, -2.0, 4.0));
  // kp (q_d - q) + kd (q_dot_d - q_dot)
  EXPECT_NEAR(tau[0], 100 * 0.1 + 2 * (0 - 1.0), 1e-12);   // 8
  EXPECT_NEAR(tau[1], 50 * -0.2 + 1 * (0 + 2.0), 1e-12);   // -8
  EXPECT_NEAR(tau[2], 20 * 0.1 + 0.5 * (0 - 4.0), 1e-12);  // 0
  // A moving joint with no position error is braked, not pushed: the damping opposes the velocity.
  const Eigen::Vector3d brake = joint_pd(g, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                         Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1));
  EXPECT_LT(brake[0], 0);
  EXPECT_LT(brake[1], 0);
  EXPECT_LT(brake[2], 0);
}

TEST(PdControl, CartesianPdIsEquation14ThroughTheTransposedJacobian) {
  // A non-symmetric Jacobian: J and J^T give different torques.
  Eigen::Matrix3d J;
  J << 1, 2, 0,  //
      0, 1, 3,   //
      4, 0, 1;
  const CartesianGains g{Eigen::Vector3d(1000, 2000, 500), Eigen::Vector3d(10, 20, 5)};
  const Eigen::Vector3d p_d(0.01, 0.0, -0.27), p(0.0, 0.005, -0.26);
  const Eigen::Vector3d v_d(0.0, 0.0, 0.0), v(0.2, 0.0, -0.1);
  // F = Kp (p_d - p) + Kd (v_d - v) = (10 - 2, -10 - 0, -5 + 0.5) = (8, -10, -4.5)
  // tau = J^T F = (1*8 + 0*-10 + 4*-4.5, 2*8 + 1*-10 + 0*-4.5, 0*8 + 3*-10 + 1*-4.5) = (-10, 6, -34.5)
  const Eigen::Vector3d tau = cartesian_pd(g, J, p_d, p, v_d, v);
  EXPECT_NEAR(tau[0], -10.0, 1e-12);
  EXPECT_NEAR(tau[1], 6.0, 1e-12);
  EXPECT_NEAR(tau[2], -34.5, 1e-12);
  // With J instead of J^T the first torque would be 1*8 + 2*-10 + 0 = -12.
  EXPECT_GT(std::abs(tau[0] - (J * Eigen::Vector3d(8, -10, -4.5))[0]), 1.0);
}

TEST(PdControl, SimplifiedGainsAreSectionIIC1) {
  const JointGains j = simplified_joint_gains(100, 8);
  EXPECT_EQ(j.kp, Eigen::Vector3d(200, 100, 100));
  EXPECT_EQ(j.kd, Eigen::Vector3d(8, 2, 2));
  const CartesianGains c = simplified_cartesian_gains(2500, 40);
  EXPECT_EQ(c.kp, Eigen::Vector3d::Constant(5000));
  EXPECT_EQ(c.kd, Eigen::Vector3d::Constant(40));
}

}  // namespace
}  // namespace gaitsweep::gaits
