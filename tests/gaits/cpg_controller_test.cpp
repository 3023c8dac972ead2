#include "gaits/cpg_controller.hpp"

#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "gaits/leg_kinematics.hpp"

namespace gaitsweep::gaits {
namespace {

GaitParams trot(ControllerKind kind) {
  GaitParams p;
  p.hopf = HopfParams{.mu = 1,
                      .alpha = 70,
                      .w = 1.2,
                      .omega_swing = 16 * std::numbers::pi,
                      .omega_stance = 8 * std::numbers::pi};
  p.foot.h = 0.27;
  p.controller = kind;
  p.joint_gains = JointGains{Eigen::Vector3d(320, 160, 160), Eigen::Vector3d(2.5, 0.625, 0.625)};
  p.cartesian_gains = simplified_cartesian_gains(2500, 44);
  return p;
}

ControllerInput standing() {
  ControllerInput in;
  for (int leg = 0; leg < 4; ++leg) in.q.segment<3>(3 * leg) = Eigen::Vector3d(0, 0.8, -1.6);
  in.contact = {true, true, true, true};
  return in;
}

TEST(CpgController, BothIsTheSumOfJointAndCartesian) {
  const HopfState s0 = initial_hopf_state(phase_offsets(Gait::trot), 3);
  CpgController joint(trot(ControllerKind::joint), s0, 0.001);
  CpgController cart(trot(ControllerKind::cartesian), s0, 0.001);
  CpgController both(trot(ControllerKind::both), s0, 0.001);
  ControllerInput in = standing();
  in.q_dot.setConstant(0.3);
  for (int i = 0; i < 50; ++i) {
    const Vector12d t = joint.update(in).tau + cart.update(in).tau;
    EXPECT_LT((both.update(in).tau - t).norm(), 1e-9);
  }
}

TEST(CpgController, DesiredAnglesAreTheIkOfTheDesiredFeet) {
  CpgController c(trot(ControllerKind::cartesian), initial_hopf_state(phase_offsets(Gait::trot), 1), 0.001);
  for (int i = 0; i < 100; ++i) {
    const ControllerOutput& out = c.update(standing());
    for (int leg = 0; leg < 4; ++leg) {
      EXPECT_LT((leg_fk(out.q_desired.segment<3>(3 * leg), kSideSign[leg]) - out.p_desired[leg]).norm(),
                1e-9);
      EXPECT_LT((out.p_actual[leg] - leg_fk(Eigen::Vector3d(0, 0.8, -1.6), kSideSign[leg])).norm(), 1e-12);
    }
    EXPECT_EQ(out.ik_clamped, 0);
  }
}

TEST(CpgController, VmcAddsNothingWithFewerThanTwoFeetDown) {
  GaitParams with_vmc = trot(ControllerKind::cartesian);
  with_vmc.k_att = 80;
  with_vmc.heading_control = true;
  with_vmc.psi_target = 0.4;
  const HopfState s0 = initial_hopf_state(with_vmc.phi, 5);
  CpgController plain(trot(ControllerKind::cartesian), s0, 0.001);
  CpgController vmc(with_vmc, s0, 0.001);
  ControllerInput in = standing();
  in.R_world_base = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  in.contact = {false, true, false, false};
  EXPECT_EQ(plain.update(in).tau, vmc.update(in).tau);
  EXPECT_FALSE(vmc.output().vmc_applied);
  in.contact = {true, true, false, false};
  const Vector12d diff = vmc.update(in).tau - plain.update(in).tau;
  EXPECT_TRUE(vmc.output().vmc_applied);
  EXPECT_GT(diff.segment<3>(0).norm(), 0.1);  // FR in stance gets VMC torque
  EXPECT_EQ(diff.segment<3>(6).norm(), 0.0);  // RR in swing gets none
}

TEST(CpgController, TracksTheCpgItIntegrates) {
  const GaitParams p = trot(ControllerKind::cartesian);
  HopfState expected = initial_hopf_state(p.phi, 9);
  CpgController c(p, expected, 0.001);
  for (int i = 0; i < 20; ++i) {
    (void)c.update(standing());
    expected = hopf_step(p.hopf, p.phi, expected, 0.001);
  }
  EXPECT_EQ(c.cpg_state().theta, expected.theta);
  EXPECT_EQ(c.cpg_state().r, expected.r);
}

// With the Tegotae feedback (sigma > 0) the rates a trace reports are those the controller integrated:
// under the feet's loads of the last update, not the open-loop eq. 1.
TEST(CpgController, ItsRatesCarryTheTegotaeTermOfTheLastLoads) {
  GaitParams p = trot(ControllerKind::cartesian);
  p.hopf.sigma = 0.1;
  CpgController c(p, initial_hopf_state(p.phi, 9), 0.001);
  ControllerInput in = standing();
  in.normal_force = {40.0, 0.0, 10.0, 25.0};
  (void)c.update(in);
  const HopfRates loaded = hopf_rates(p.hopf, p.phi, c.cpg_state(), Eigen::Vector4d(40.0, 0.0, 10.0, 25.0));
  const HopfRates open_loop = hopf_rates(p.hopf, p.phi, c.cpg_state());
  EXPECT_EQ(c.cpg_rates().theta_dot, loaded.theta_dot);
  EXPECT_GT((loaded.theta_dot - open_loop.theta_dot).cwiseAbs().maxCoeff(), 0.1);
}

}  // namespace
}  // namespace gaitsweep::gaits
