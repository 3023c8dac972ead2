#include "gaits/leg_kinematics.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "gaits/legs.hpp"

namespace gaitsweep::gaits {
namespace {

TEST(LegKinematics, FactSheetSanityValues) {
  for (double s : {-1.0, 1.0}) {
    const IkResult a = leg_ik(Eigen::Vector3d(0, s * 0.0838, -0.25), s);
    EXPECT_TRUE(a.reachable);
    EXPECT_NEAR(a.q[0], 0, 1e-9);
    EXPECT_NEAR(a.q[1], 0.89566, 1e-5);
    EXPECT_NEAR(a.q[2], -1.79133, 1e-5);
    const Eigen::Vector3d p = leg_fk(Eigen::Vector3d(0, std::numbers::pi / 4, -std::numbers::pi / 2), s);
    EXPECT_NEAR(p.x(), 0, 1e-12);
    EXPECT_NEAR(p.y(), s * 0.0838, 1e-12);
    EXPECT_NEAR(p.z(), -0.282843, 1e-6);
  }
}

TEST(LegKinematics, IkInvertsFkOverTheJointGrid) {
  int checked = 0;
  for (double s : {-1.0, 1.0})
    for (double q0 = -0.8; q0 <= 0.8; q0 += 0.1)
      for (double q1 = -1.0; q1 <= 1.5; q1 += 0.1)
        for (double q2 = -2.69; q2 <= -0.92; q2 += 0.1) {
          const Eigen::Vector3d q(q0, q1, q2);
          if (kThighLength * std::cos(q1) + kCalfLength * std::cos(q1 + q2) < 0.01)
            continue;  // foot above hip
          const IkResult ik = leg_ik(leg_fk(q, s), s);
          ASSERT_TRUE(ik.reachable);
          ASSERT_LT((ik.q - q).norm(), 1e-9) << q.transpose() << " side " << s;
          ++checked;
        }
  EXPECT_GT(checked, 5000);
}

TEST(LegKinematics, FkInvertsIkOverTheWorkspace) {
  int checked = 0;
  for (double s : {-1.0, 1.0})
    for (double x = -0.15; x <= 0.15; x += 0.02)
      for (double dy = -0.08; dy <= 0.08; dy += 0.02)
        for (double z = -0.34; z <= -0.12; z += 0.02) {
          const Eigen::Vector3d p(x, s * kHipLength + dy, z);
          const IkResult ik = leg_ik(p, s);
          if (!ik.reachable) continue;
          ASSERT_LT((leg_fk(ik.q, s) - p).norm(), 1e-9) << p.transpose();
          ++checked;
        }
  EXPECT_GT(checked, 2000);
}

TEST(LegKinematics, JacobianIsTheFiniteDifferenceOfFk) {
  const double eps = 1e-6;
  for (double s : {-1.0, 1.0})
    for (double q0 = -0.7; q0 <= 0.7; q0 += 0.35)
      for (double q1 = -0.8; q1 <= 1.6; q1 += 0.4)
        for (double q2 = -2.6; q2 <= -1.0; q2 += 0.4) {
          const Eigen::Vector3d q(q0, q1, q2);
          const Eigen::Matrix3d J = leg_jacobian(q, s);
          for (int c = 0; c < 3; ++c) {
            Eigen::Vector3d dq = Eigen::Vector3d::Zero();
            dq[c] = eps;
            const Eigen::Vector3d fd = (leg_fk(q + dq, s) - leg_fk(q - dq, s)) / (2 * eps);
            ASSERT_LT((J.col(c) - fd).norm(), 1e-6) << "column " << c << " at " << q.transpose();
          }
        }
}

TEST(LegKinematics, OutOfReachIsFlaggedAndFinite) {
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0.0838, -0.6), Eigen::Vector3d(0, 0.0, 0.0), Eigen::Vector3d(0.5, 0.5, 0.5)}) {
    const IkResult ik = leg_ik(p, 1);
    EXPECT_FALSE(ik.reachable) << p.transpose();
    EXPECT_TRUE(ik.q.allFinite());
  }
  const IkResult nan = leg_ik(Eigen::Vector3d(std::nan(""), 0, -0.2), 1);
  EXPECT_FALSE(nan.reachable);
  EXPECT_TRUE(nan.q.allFinite());
}

}  // namespace
}  // namespace gaitsweep::gaits
