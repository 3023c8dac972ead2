// The MuJoCo peer runs the same model: it must stand and trot like ours (a cross-check of both simulations).

#include "engine/mujoco_peer.hpp"

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "sim/mujoco/mujoco_world.hpp"

namespace gaitsweep::engine {
namespace {

TEST(MujocoPeer, StandsAtTheSameHeightAsOurWorld) {
  const sim::WorldConfig c;
  sim::MujocoWorld peer(sim::embedded_a1_urdf(), c);
  ASSERT_FALSE(peer.settle().has_value());
  for (int i = 0; i < 2000; ++i) ASSERT_FALSE(peer.step(sim::settling_torque({}, c, peer.state())));
  EXPECT_NEAR(peer.state().p_world_base.z(), 0.29, 0.01);
  double force = 0;
  for (const sim::FootState& f : peer.state().feet) {
    EXPECT_TRUE(f.contact);
    force += f.normal_force;
  }
  EXPECT_NEAR(force, 12.454 * 9.8, 0.03 * 12.454 * 9.8);
}

TEST(MujocoPeer, TrotsAtAboutOurSpeed) {
  const PeerFigures peer = mujoco_peer(500, 5.0);
  Scenario s;
  s.params = preset_params("trot");
  s.duration = 5.0;
  const RunResult ours = run_scenario(sim::default_a1_model(), s);
  EXPECT_FALSE(peer.trot_fell);
  EXPECT_GT(peer.trot_v_base, 0.7 * ours.v_base);
  EXPECT_LT(peer.trot_v_base, 1.3 * ours.v_base);
  EXPECT_GT(peer.standing_steps_per_s, 0);
}

}  // namespace
}  // namespace gaitsweep::engine
