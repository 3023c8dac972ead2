// The physics-world interface, on every backend this build has: standing, terrain, payload, snapshots.

#include "sim/physics_world.hpp"
#include "engine/enum_names.hpp"

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "model_support.hpp"
#include "sim/model_error.hpp"
#include "sim/world_factory.hpp"

namespace gaitsweep::sim {
namespace {

using testing::model;

class EveryBackend : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    if (!backend_available(GetParam())) GTEST_SKIP() << engine::name_of(GetParam()) << " is not built in";
  }
  std::unique_ptr<PhysicsWorld> world(const WorldConfig& c = {}) const {
    return make_world(GetParam(), model(), c);
  }
};

double total_normal_force(const SimState& s) {
  double f = 0;
  for (const FootState& foot : s.feet) f += foot.normal_force;
  return f;
}

// 600 steps of the settling PD plus a swinging FR thigh: joint angles, base position and a foot force.
std::vector<double> trajectory(PhysicsWorld& w) {
  std::vector<double> out;
  for (int i = 0; i < 600; ++i) {
    JointVector tau = settling_torque({}, w.config(), w.state());
    tau[1] += 8.0 * std::sin(0.02 * i);
    EXPECT_FALSE(w.step(tau).has_value());
    const SimState& s = w.state();
    out.insert(out.end(), s.q.data(), s.q.data() + 12);
    out.insert(out.end(), s.p_world_base.data(), s.p_world_base.data() + 3);
    out.push_back(s.feet[0].normal_force);
    out.push_back(s.t);
  }
  return out;
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST_P(EveryBackend, StandsOnTheSettlingPdWithTheWholeWeightOnTheFeet) {
  const std::unique_ptr<PhysicsWorld> w = world();
  ASSERT_FALSE(w->settle().has_value());
  EXPECT_EQ(w->state().t, 0.0);
  for (int i = 0; i < 1000; ++i) ASSERT_FALSE(w->step(settling_torque({}, w->config(), w->state())));
  EXPECT_NEAR(w->state().p_world_base.z(), 0.29, 0.01);
  for (const FootState& f : w->state().feet) EXPECT_TRUE(f.contact);
  EXPECT_NEAR(total_normal_force(w->state()), w->robot_mass() * 9.8, 0.03 * w->robot_mass() * 9.8);
  EXPECT_NEAR(w->robot_mass(), 12.454, 0.01);
  // The ground's whole force on the feet (normal and friction, world frame): it holds the weight up, each
  // foot's normal part is its force along the flat ground's normal, and its horizontal impulse over 0.2 s is
  // the robot's change of horizontal momentum (standing, the robot rocks a little: a few cm/s).
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), impulse = Eigen::Vector3d::Zero();
  const Eigen::Vector3d v0 = w->state().v_world;
  for (int i = 0; i < 200; ++i) {
    ASSERT_FALSE(w->step(settling_torque({}, w->config(), w->state())));
    for (const FootState& foot : w->state().feet) {
      f += foot.force_world / 200;
      impulse += foot.force_world * w->config().dt;
      EXPECT_NEAR(foot.force_world.z(), foot.normal_force, 1e-6 * w->robot_mass() * 9.8);
    }
  }
  EXPECT_NEAR(f.z(), w->robot_mass() * 9.8, 0.02 * w->robot_mass() * 9.8);
  const Eigen::Vector3d dp = w->robot_mass() * (w->state().v_world - v0);
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(impulse[a], dp[a], 0.02 + 0.2 * std::abs(dp[a])) << "axis " << a;
}

TEST_P(EveryBackend, CarriesThePayload) {
  auto stand = [&](double payload) {
    WorldConfig c;
    c.payload.mass = payload;
    c.payload.p_trunk = Eigen::Vector3d(0.1, 0, 0);
    const std::unique_ptr<PhysicsWorld> w = world(c);
    EXPECT_FALSE(w->settle().has_value());
    double front = 0, all = 0;  // averaged: one step's split between the feet is noisy on rigid contacts
    for (int i = 0; i < 2000; ++i) {
      EXPECT_FALSE(w->step(settling_torque({}, w->config(), w->state())));
      if (i < 1000) continue;
      front += w->state().feet[0].normal_force + w->state().feet[1].normal_force;
      all += total_normal_force(w->state());
    }
    EXPECT_NEAR(w->robot_mass(), model().total_mass() + payload, 1e-9);
    EXPECT_NEAR(all / 1000, w->robot_mass() * 9.8, 0.03 * w->robot_mass() * 9.8);
    return front / all;
  };
  EXPECT_GT(stand(5.0), stand(0.0) + 0.05);  // the payload sits ahead of the COM: the front feet carry more
}

TEST_P(EveryBackend, ATerrainBoxLiftsTheFootStandingOnIt) {
  WorldConfig c;
  c.terrain.boxes.push_back(TerrainBox{Eigen::Vector3d(0.183, -0.1308, 0.02),
                                       Eigen::Vector3d(0.05, 0.05, 0.02), Eigen::Vector3d::Zero()});
  const std::unique_ptr<PhysicsWorld> w = world(c);
  ASSERT_FALSE(w->settle().has_value());
  EXPECT_TRUE(w->state().feet[0].contact);
  EXPECT_NEAR(w->state().feet[0].p_world.z(), 0.04 + 0.02, 0.006);  // box top + sphere radius
  EXPECT_NEAR(w->state().feet[3].p_world.z(), 0.02, 0.006);
  EXPECT_LT(w->state().rpy.x(), -0.02);  // the right (-y) side is lifted: negative roll
}

TEST_P(EveryBackend, ARestoredSnapshotContinuesBitForBit) {
  const std::unique_ptr<PhysicsWorld> w = world();
  ASSERT_FALSE(w->settle().has_value());
  const std::unique_ptr<WorldSnapshot> snap = w->snapshot();
  (void)trajectory(*w);  // the world moves on ...
  w->restore(*snap);     // ... and comes back
  EXPECT_EQ(w->state().t, 0.0);
  const std::vector<double> first = trajectory(*w);
  w->restore(*snap);
  EXPECT_TRUE(bit_identical(first, trajectory(*w))) << "two continuations from one snapshot differ";
  // Another world of the same backend, model and config continues the snapshot exactly as the first does.
  w->restore(*snap);
  const std::vector<double> reference = trajectory(*w);
  const std::unique_ptr<PhysicsWorld> other = world();
  other->restore(*snap);
  EXPECT_TRUE(bit_identical(reference, trajectory(*other)));
  // And the continuation really moves: a snapshot is not a frozen world.
  EXPECT_NE(reference[12 * 0 + 1], reference[reference.size() - 17 + 1]);
}

TEST_P(EveryBackend, ABaseForceGivesTheTrunkItsImpulseAndARestoreClearsIt) {
  // A sideways push of J = 6 N s over 20 ms while the PD holds the stance: the trunk's lateral speed right
  // after it is of the order of J / M: less what the feet's friction takes back in those 20 ms, more because
  // the legs, held by their feet, lag behind the trunk the force acts on.
  const std::unique_ptr<PhysicsWorld> w = world();
  ASSERT_FALSE(w->settle().has_value());
  const std::unique_ptr<WorldSnapshot> snap = w->snapshot();
  const double impulse = 6.0, duration = 0.02, mass = w->robot_mass();
  w->set_base_force(Eigen::Vector3d(0, impulse / duration, 0));
  for (int i = 0; i < 20; ++i)
    ASSERT_FALSE(w->step(settling_torque({}, w->config(), w->state())).has_value());
  w->set_base_force(Eigen::Vector3d::Zero());
  const double v_y = w->state().v_world.y();
  EXPECT_GT(v_y, 0.3 * impulse / mass);
  EXPECT_LT(v_y, 1.3 * impulse / mass);
  // restore() drops a force still set: the world continues as one never pushed.
  w->restore(*snap);
  const std::vector<double> unpushed = trajectory(*w);
  w->restore(*snap);
  w->set_base_force(Eigen::Vector3d(0, 500, 0));
  w->restore(*snap);
  EXPECT_TRUE(bit_identical(unpushed, trajectory(*w)));
}

TEST_P(EveryBackend, ResetReturnsToTheBuiltState) {
  const std::unique_ptr<PhysicsWorld> w = world();
  const SimState built = w->state();
  ASSERT_FALSE(w->settle().has_value());
  EXPECT_GT((w->state().p_world_base - built.p_world_base).norm(), 1e-3);
  w->reset();
  EXPECT_EQ(w->state().p_world_base, built.p_world_base);
  EXPECT_EQ(w->state().q, built.q);
}

TEST_P(EveryBackend, InfoNamesTheBackendAndItsSettings) {
  const PhysicsInfo info = world()->info();
  EXPECT_EQ(info.backend, engine::name_of(GetParam()));
  EXPECT_FALSE(info.version.empty());
  bool has_dt = false;
  for (const auto& [k, v] : info.settings) has_dt = has_dt || (k == "dt" && v == 0.001);
  EXPECT_TRUE(has_dt);
}

INSTANTIATE_TEST_SUITE_P(Backends, EveryBackend, ::testing::Values(Backend::bullet, Backend::mujoco),
                         [](const ::testing::TestParamInfo<Backend>& i) {
                           return std::string(engine::name_of(i.param));
                         });

// The checks every backend shares (PhysicsWorld::step): a non-finite command fails before any step, naming
// the motor and the time, and leaves the world as it was; a command beyond the limit is clipped.
TEST_P(EveryBackend, ANonFiniteCommandFailsBeforeTheStepAndALargeOneIsClipped) {
  const std::unique_ptr<PhysicsWorld> w = world();
  const SimState before = w->state();
  JointVector tau = JointVector::Zero();
  tau[3] = std::nan("");
  const std::optional<SimFailure> f = w->step(tau);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->reason, "non-finite torque command on motor 3 at t = 0 s");
  EXPECT_EQ(w->state().t, before.t);
  EXPECT_EQ(w->state().q, before.q);
  tau[3] = 1e6;
  ASSERT_FALSE(w->step(tau).has_value());
  EXPECT_DOUBLE_EQ(w->state().tau[3], w->config().torque_limit);
  EXPECT_DOUBLE_EQ(w->state().tau[0], 0.0);
}

// A state that is not a number, or a trunk faster than 50 m/s, is a blow-up, named with its time.
TEST(CheckState, NamesWhatIsNotANumberAndABlowUp) {
  SimState s;
  s.t = 0.25;
  EXPECT_FALSE(check_state(s).has_value());
  s.v_world = Eigen::Vector3d(60, 0, 0);
  EXPECT_EQ(check_state(s)->reason, "simulation blew up (trunk speed above 50 m/s) at t = 0.25 s");
  s.qd[5] = std::nan("");
  EXPECT_EQ(check_state(s)->reason, "non-finite joint velocity at t = 0.25 s");
  s.q[0] = INFINITY;
  EXPECT_EQ(check_state(s)->reason, "non-finite joint angle at t = 0.25 s");
}

}  // namespace
}  // namespace gaitsweep::sim
