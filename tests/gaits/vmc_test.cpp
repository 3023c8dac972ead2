#include "gaits/vmc.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "gaits/leg_kinematics.hpp"

namespace gaitsweep::gaits {
namespace {

// The wrench the ground gives the trunk when each stance foot pushes with -F_i: force F_i at the foot.
Eigen::Vector3d moment_on_trunk(const PerLeg<Eigen::Vector3d>& F) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d foot = hip_offsets()[i] + Eigen::Vector3d(0, kSideSign[i] * kHipLength, -0.27);
    m += foot.cross(F[i]);
  }
  return m;
}

TEST(Vmc, AttitudeSpringsOpposeATilt) {
  for (double angle : {0.05, -0.1, 0.2}) {
    const Eigen::Matrix3d pitch = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d roll = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Vector3d m_pitch = moment_on_trunk(vmc_attitude_forces(pitch, 80));
    const Eigen::Vector3d m_roll = moment_on_trunk(vmc_attitude_forces(roll, 80));
    EXPECT_LT(m_pitch.y() * angle, 0) << angle;  // restoring about the pitch axis
    EXPECT_LT(m_roll.x() * angle, 0) << angle;   // restoring about the roll axis
  }
  const PerLeg<Eigen::Vector3d> level = vmc_attitude_forces(Eigen::Matrix3d::Identity(), 80);
  for (const auto& f : level) EXPECT_EQ(f, Eigen::Vector3d::Zero());
}

TEST(Vmc, AttitudeForcesAreVerticalSprings) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const PerLeg<Eigen::Vector3d> F = vmc_attitude_forces(R, 80);
  // Eq. 21: k_att times the z of G = R^T H; front hips (x = +1) read +sin(0.1) for a nose-down pitch.
  EXPECT_NEAR(F[0].z(), 80 * std::sin(0.1), 1e-12);
  EXPECT_NEAR(F[3].z(), -80 * std::sin(0.1), 1e-12);
  EXPECT_EQ(F[0].x(), 0.0);
}

TEST(Vmc, HeadingForcesTurnTowardsTheTarget) {
  for (double dpsi : {0.3, -0.3, 1.0}) {
    const Eigen::Vector3d m = moment_on_trunk(vmc_heading_forces(dpsi, 0.0));
    EXPECT_GT(m.z() * dpsi, 0) << dpsi;
  }
  const PerLeg<Eigen::Vector3d> F = vmc_heading_forces(0.4, 0.0, 2.0);
  EXPECT_NEAR(F[0].x(), 2 * std::cos(0.4), 1e-12);
  EXPECT_EQ(F[2], -F[0]);
  EXPECT_EQ(F[1], F[0]);
}

TEST(Vmc, ActsOnlyWithMoreThanOneFootInStance) {
  EXPECT_FALSE(vmc_active({false, false, false, false}));
  EXPECT_FALSE(vmc_active({false, true, false, false}));
  EXPECT_TRUE(vmc_active({true, false, false, true}));
}

TEST(Vmc, TorqueIsMinusJacobianTransposeTimesForce) {
  const Eigen::Vector3d q(0.1, 0.8, -1.6);
  const Eigen::Matrix3d J = leg_jacobian(q, 1);
  const Eigen::Vector3d F(1, 2, 3);
  EXPECT_TRUE(vmc_torque(J, F).isApprox(-J.transpose() * F));
}

}  // namespace
}  // namespace gaitsweep::gaits

namespace gaitsweep::gaits {
namespace {

TEST(Vmc, AttitudeDamperOpposesTheTiltRate) {
  // Level trunk pitching nose-down (positive rate about y) and rolling (about x): the damper alone pushes
  // back.
  for (const Eigen::Vector3d& omega : {Eigen::Vector3d(0, 0.5, 0), Eigen::Vector3d(-0.4, 0, 0)}) {
    const Eigen::Vector3d m =
        moment_on_trunk(vmc_attitude_forces(Eigen::Matrix3d::Identity(), 0, omega, 100));
    EXPECT_LT(m.dot(omega), 0) << omega.transpose();
  }
  // d_att = 0 is the seed's springs exactly.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const PerLeg<Eigen::Vector3d> a = vmc_attitude_forces(R, 80),
                                b = vmc_attitude_forces(R, 80, Eigen::Vector3d(1, 2, 3), 0);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a[i], b[i]);
}

}  // namespace
}  // namespace gaitsweep::gaits
