#include "sim/bullet_world.hpp"
#include "sim/world_factory.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "model_support.hpp"
#include "sim/model_error.hpp"

namespace gaitsweep::sim {
namespace {

JointVector start_pose(const WorldConfig& c = {}) {
  JointVector q;
  for (int leg = 0; leg < 4; ++leg) q.segment<3>(3 * leg) = c.init_leg_q;
  return q;
}

JointVector stand_pd(const SimState& s, double kp = 55, double kd = 0.8) {
  return kp * (start_pose() - s.q) - kd * s.qd;
}

using testing::model;

TEST(BulletWorld, StartPoseFeetAreWhereTheFactSheetSays) {
  BulletWorld w(model(), WorldConfig{});
  const SimState& s = w.state();
  for (int f = 0; f < 4; ++f) {
    const Eigen::Vector3d p = s.R_world_base.transpose() * (s.feet[f].p_world - s.p_world_base);
    EXPECT_NEAR(std::abs(p.x()), 0.183, 1e-9);
    EXPECT_NEAR(std::abs(p.y()), 0.1308, 1e-9);
    EXPECT_NEAR(p.z(), -0.28284, 1e-5);
    EXPECT_EQ(p.x() > 0, f < 2);  // FR, FL in front
    EXPECT_EQ(p.y() > 0, f % 2);  // FL, RL on the left
  }
  EXPECT_NEAR(s.p_world_base.z(), 0.305, 1e-12);
}

TEST(BulletWorld, StandsOnJointPdWithTheSoftSettlingGains) {
  BulletWorld w(model(), WorldConfig{});
  ASSERT_FALSE(w.settle().has_value());
  EXPECT_DOUBLE_EQ(w.state().t, 0.0);
  double z_min = 1, z_max = 0;
  for (int i = 0; i < 5000; ++i) {
    ASSERT_FALSE(w.step(stand_pd(w.state())).has_value());
    const SimState& s = w.state();
    z_min = std::min(z_min, s.p_world_base.z());
    z_max = std::max(z_max, s.p_world_base.z());
    for (const FootState& f : s.feet) ASSERT_TRUE(f.contact) << "t = " << s.t;
  }
  // kp = 55 lets the knees sag: about 0.29 m rather than the geometric 0.303 m.
  EXPECT_GT(z_min, 0.285);
  EXPECT_LT(z_max, 0.295);
  double sum = 0;
  for (const FootState& f : w.state().feet) sum += f.normal_force;
  EXPECT_NEAR(sum, w.robot_mass() * 9.8, 0.01 * w.robot_mass() * 9.8);
  EXPECT_NEAR(w.state().t, 5.0, 1e-9);
  EXPECT_NEAR(w.state().R_world_base(2, 2), 1.0, 1e-4);
}

TEST(BulletWorld, ZeroTorqueCollapsesAndStaysFinite) {
  BulletWorld w(model(), WorldConfig{});
  for (int i = 0; i < 3000; ++i) ASSERT_FALSE(w.step(JointVector::Zero()).has_value());
  const SimState& s = w.state();
  EXPECT_LT(s.p_world_base.z(), 0.15);
  EXPECT_GT(s.p_world_base.z(), 0.05);
  EXPECT_TRUE(s.q.allFinite());
  EXPECT_LT(s.v_world.norm(), 0.05);  // at rest
}

TEST(BulletWorld, TorquesAreClippedToTheLimitAndRecorded) {
  BulletWorld w(model(), WorldConfig{});
  JointVector tau = JointVector::Constant(100.0);
  tau[4] = -100.0;
  tau[5] = 12.0;
  ASSERT_FALSE(w.step(tau).has_value());
  EXPECT_DOUBLE_EQ(w.state().tau[0], 33.5);
  EXPECT_DOUBLE_EQ(w.state().tau[4], -33.5);
  EXPECT_DOUBLE_EQ(w.state().tau[5], 12.0);
  // The clip changes the motion: the same command with a looser limit moves the joint faster.
  WorldConfig loose;
  loose.torque_limit = 100.0;
  BulletWorld w2(model(), loose);
  ASSERT_FALSE(w2.step(tau).has_value());
  EXPECT_GT(std::abs(w2.state().qd[0]), 2 * std::abs(w.state().qd[0]));
}

TEST(BulletWorld, JointLimitsHoldTheCalf) {
  BulletWorld w(model(), WorldConfig{});
  JointVector tau = JointVector::Zero();
  for (int leg = 0; leg < 4; ++leg) tau[3 * leg + 2] = -33.5;  // drive every knee into its lower limit
  for (int i = 0; i < 1500; ++i) ASSERT_FALSE(w.step(tau).has_value());
  // The limit is a soft constraint (ERP 0.2): a full motor torque presses about 0.1 rad into it, and the knee
  // comes stays there. Without the limit nothing would stop the calf (thigh-calf contact is a parent-child
  // pair).
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_GT(w.state().q[3 * leg + 2], -2.69653369433 - 0.15);
    EXPECT_LT(w.state().q[3 * leg + 2], -2.69653369433 + 0.05);
  }
}

// The joint limits entered as one constraint (WorldConfig::group_joint_limits) give the rows Bullet would
// give them one by one, in the same order: flail every joint so that many limits push at once, and the trunk
// and the joints follow the same path bit for bit, in both layouts. (With the limits in the order they were
// created instead of the one the world's sort gives them, the paths part within 20 steps.)
TEST(BulletWorld, GroupedJointLimitsChangeNoBit) {
  const double lower[3] = {-0.802851, -1.0471975512, -2.69653369433},
               upper[3] = {0.802851, 4.18879020479, -0.916297857297};
  for (bool merge : {false, true}) {
    std::vector<double> path[2];
    int most_at_limits = 0;
    for (bool grouped : {false, true}) {
      WorldConfig c;
      c.merge_fixed_links = merge;
      c.group_joint_limits = grouped;
      BulletWorld w(model(), c);
      for (int i = 0; i < 3000; ++i) {
        JointVector tau;
        for (int j = 0; j < 12; ++j) tau[j] = 33.5 * std::sin(0.0037 * i * (j + 3) + j);
        ASSERT_FALSE(w.step(tau).has_value());
        const SimState& s = w.state();
        path[grouped].insert(path[grouped].end(), s.p_world_base.data(), s.p_world_base.data() + 3);
        path[grouped].insert(path[grouped].end(), s.omega_world.data(), s.omega_world.data() + 3);
        path[grouped].insert(path[grouped].end(), s.q.data(), s.q.data() + 12);
        int at = 0;
        for (int j = 0; j < 12; ++j) at += s.q[j] <= lower[j % 3] + 1e-4 || s.q[j] >= upper[j % 3] - 1e-4;
        most_at_limits = std::max(most_at_limits, at);
      }
    }
    ASSERT_EQ(path[0].size(), path[1].size());
    EXPECT_EQ(std::memcmp(path[0].data(), path[1].data(), path[0].size() * sizeof(double)), 0) << merge;
    EXPECT_GE(most_at_limits, 4) << "the flailing must press several limits at once";
  }
}

// Dropped from 0.305 m onto soft knees, the feet splay; on a slippery floor they slide much further. With the
// product rule, robot 0 on ground 1 and robot 1 on ground 0 are the same world.
double foot_slide(double robot_mu, double ground_mu) {
  WorldConfig c;
  c.robot_friction = robot_mu;
  c.ground_friction = ground_mu;
  BulletWorld w(model(), c);
  const auto start = w.state().feet;
  for (int i = 0; i < 1500; ++i) EXPECT_FALSE(w.step(stand_pd(w.state(), 20, 0.5)).has_value());
  double slide = 0;
  for (int f = 0; f < 4; ++f) slide += (w.state().feet[f].p_world - start[f].p_world).head<2>().norm();
  return slide;
}

TEST(BulletWorld, FrictionCombinesAsAProduct) {
  const double grip = foot_slide(1.0, 1.0);
  const double slip_robot = foot_slide(0.0, 1.0);
  const double slip_ground = foot_slide(1.0, 0.0);
  EXPECT_EQ(slip_robot, slip_ground);
  EXPECT_GT(slip_robot, 2.5 * grip);
  EXPECT_LT(foot_slide(0.5, 0.5), slip_robot);  // 0.25 is still grip
}

// Standing with a payload: the feet carry the extra weight, and moving the payload forward moves load to the
// front.
SimState stand_with_payload(double x) {
  WorldConfig c;
  c.payload = Payload{5.0, Eigen::Vector3d(x, 0.0, 0.0)};
  BulletWorld w(model(), c);
  EXPECT_FALSE(w.settle().has_value());
  for (int i = 0; i < 2000; ++i) EXPECT_FALSE(w.step(stand_pd(w.state())).has_value());
  EXPECT_NEAR(w.robot_mass(), model().total_mass() + 5.0, 1e-9);
  return w.state();
}

TEST(BulletWorld, PayloadIsCarriedByTheFeet) {
  const SimState front = stand_with_payload(0.1);
  const SimState rear = stand_with_payload(-0.1);
  double sum = 0;
  for (const FootState& f : front.feet) sum += f.normal_force;
  EXPECT_NEAR(sum, (model().total_mass() + 5.0) * 9.8, 0.02 * sum);
  auto front_share = [](const SimState& s) {
    return (s.feet[0].normal_force + s.feet[1].normal_force) /
           (s.feet[0].normal_force + s.feet[1].normal_force + s.feet[2].normal_force +
            s.feet[3].normal_force);
  };
  EXPECT_GT(front_share(front), front_share(rear) + 0.1);
}

TEST(BulletWorld, TerrainBoxLiftsTheFootStandingOnIt) {
  WorldConfig c;
  c.terrain.boxes.push_back(TerrainBox{Eigen::Vector3d(0.183, -0.1308, 0.02),
                                       Eigen::Vector3d(0.05, 0.05, 0.02), Eigen::Vector3d::Zero()});
  BulletWorld w(model(), c);
  ASSERT_FALSE(w.settle().has_value());
  EXPECT_TRUE(w.state().feet[0].contact);
  EXPECT_NEAR(w.state().feet[0].p_world.z(), 0.04 + 0.02, 0.005);  // box top + sphere radius
  EXPECT_NEAR(w.state().feet[3].p_world.z(), 0.02, 0.005);
  EXPECT_LT(w.state().rpy.x(), -0.02);  // the right (-y) side is lifted: negative roll
}

TEST(BulletWorld, ParallelCopiesAreBitIdenticalToSerial) {
  auto trajectory = [] {
    BulletWorld w(model(), WorldConfig{});
    std::vector<double> out;
    JointVector tau;
    for (int i = 0; i < 800; ++i) {
      tau = stand_pd(w.state());
      tau[1] += 8.0 * std::sin(0.02 * i);  // something that moves
      EXPECT_FALSE(w.step(tau).has_value());
      const SimState& s = w.state();
      out.insert(out.end(), s.q.data(), s.q.data() + 12);
      out.insert(out.end(), s.p_world_base.data(), s.p_world_base.data() + 3);
      out.push_back(s.feet[0].normal_force);
    }
    return out;
  };
  const std::vector<double> serial = trajectory();
  std::vector<std::vector<double>> parallel(8);
  tbb::task_arena arena(2);
  arena.execute([&] { tbb::parallel_for(0, 8, [&](int i) { parallel[i] = trajectory(); }); });
  for (const auto& p : parallel) {
    ASSERT_EQ(p.size(), serial.size());
    EXPECT_EQ(std::memcmp(p.data(), serial.data(), serial.size() * sizeof(double)), 0);
  }
}

TEST(BulletWorld, NonPositiveDtIsRefusedByName) {
  WorldConfig c;
  c.dt = 0.0;
  try {
    BulletWorld w(model(), c);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("dt = 0"), std::string::npos) << e.what();
  }
}

TEST(BulletWorld, NonFiniteTorqueIsAFailureNotAPassOn) {
  BulletWorld w(model(), WorldConfig{});
  JointVector tau = JointVector::Zero();
  tau[3] = std::numeric_limits<double>::quiet_NaN();
  const auto failure = w.step(tau);
  ASSERT_TRUE(failure.has_value());
  EXPECT_NE(failure->reason.find("motor 3"), std::string::npos);
  EXPECT_TRUE(w.state().q.allFinite());
}

TEST(BulletWorld, SolverEarlyExitKeepsStandingCheap) {
  WorldConfig c;
  c.count_solver_iterations = true;
  BulletWorld w(model(), c);
  ASSERT_FALSE(w.settle().has_value());
  int total = 0;
  for (int i = 0; i < 500; ++i) {
    ASSERT_FALSE(w.step(stand_pd(w.state())).has_value());
    total += w.last_solver_iterations();
  }
  EXPECT_LT(total / 500.0,
            20.0);  // far below the 300 allowed: the 1e-7 residual exit works in double precision
  EXPECT_GT(total / 500.0, 1.0);
}

}  // namespace
}  // namespace gaitsweep::sim

namespace gaitsweep::sim {
namespace {

// The merged model is the same robot: same start feet, same standing, foot contacts still found on the
// sphere.
TEST(BulletWorld, MergedFixedLinksSimulateTheSameRobot) {
  WorldConfig merged_config;
  merged_config.merge_fixed_links = true;
  BulletWorld merged(default_a1_model(), merged_config);
  BulletWorld kept(default_a1_model(), WorldConfig{});
  for (int f = 0; f < 4; ++f)
    EXPECT_LT((merged.state().feet[f].p_world - kept.state().feet[f].p_world).norm(), 1e-9);
  ASSERT_FALSE(merged.settle().has_value());
  ASSERT_FALSE(kept.settle().has_value());
  for (int i = 0; i < 2000; ++i) {
    ASSERT_FALSE(merged.step(stand_pd(merged.state())).has_value());
    ASSERT_FALSE(kept.step(stand_pd(kept.state())).has_value());
  }
  EXPECT_NEAR(merged.state().p_world_base.z(), kept.state().p_world_base.z(), 1e-3);
  double sum = 0;
  for (const FootState& f : merged.state().feet) {
    EXPECT_TRUE(f.contact);
    sum += f.normal_force;
  }
  EXPECT_NEAR(sum, model().total_mass() * 9.8, 0.01 * sum);
  // A calf lying on the ground is not a foot contact: zero torque folds the legs onto the calves.
  BulletWorld folded(default_a1_model(), merged_config);
  for (int i = 0; i < 3000; ++i) ASSERT_FALSE(folded.step(JointVector::Zero()).has_value());
  BulletWorld folded_kept(default_a1_model(), WorldConfig{});
  for (int i = 0; i < 3000; ++i) ASSERT_FALSE(folded_kept.step(JointVector::Zero()).has_value());
  for (int f = 0; f < 4; ++f) EXPECT_EQ(folded.state().feet[f].contact, folded_kept.state().feet[f].contact);
}

}  // namespace
}  // namespace gaitsweep::sim
