// The rollout: the one closed loop. run_scenario is a rollout; a policy can step it; a pruner can read it.

#include "engine/rollout.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "sim/model_error.hpp"

namespace gaitsweep::engine {
namespace {

const sim::A1Model& model() {
  static const sim::A1Model m = sim::default_a1_model();
  return m;
}

Scenario trot(double duration) {
  Scenario s;
  s.params = preset_params("trot");
  s.duration = duration;
  return s;
}

TEST(Rollout, SteppedByHandGivesRunScenariosResultExactly) {
  const Scenario s = trot(2.0);
  Rollout r(model(), s);
  EXPECT_EQ(r.steps_total(), 2000);
  r.start();
  while (!r.finished()) r.step();
  EXPECT_EQ(to_json(r.finish()).dump(), to_json(run_scenario(model(), s)).dump());
}

TEST(Rollout, APolicyThatReplaysTheControllerGivesTheSameRun) {
  // The "policy" is a second copy of the scenario's controller, fed what the rollout sensed.
  const Scenario s = trot(1.0);
  Rollout r(model(), s);
  gaits::CpgController policy = scenario_controller(s);
  r.start();
  gaits::ControllerInput in;
  while (!r.finished()) {
    const sim::SimState& now = r.state();
    in.q = now.q;
    in.q_dot = now.qd;
    in.R_world_base = now.R_world_base;
    in.yaw = now.rpy.z();
    in.omega_base = now.omega_base;
    for (int leg = 0; leg < 4; ++leg) in.contact[leg] = now.feet[leg].contact;
    r.step(policy.update(in));
  }
  EXPECT_EQ(to_json(r.finish()).dump(), to_json(run_scenario(model(), s)).dump());
}

TEST(Rollout, MetricsSoFarGrowWithTheRun) {
  Rollout r(model(), trot(3.0));
  r.start();
  std::vector<double> objective, distance;
  while (!r.finished()) {
    r.step();
    if (r.steps_done() % 1000 == 0) {
      const RunResult m = r.metrics();
      objective.push_back(m.objective);
      distance.push_back(m.displacement_x);
      EXPECT_EQ(m.steps, r.steps_done());
    }
  }
  ASSERT_EQ(objective.size(), 3u);
  EXPECT_LT(distance[0], distance[1]);
  EXPECT_LT(distance[1], distance[2]);
  EXPECT_LT(objective[0], objective[2]);  // eq. 16 grows with the forward displacement
  EXPECT_EQ(to_json(r.metrics()).dump(), to_json(r.finish()).dump());
}

TEST(Rollout, StepOutsideStartIsALogicError) {
  Rollout r(model(), trot(0.01));
  EXPECT_THROW(r.step(), std::logic_error);
  r.start();
  while (!r.finished()) r.step();
  EXPECT_THROW(r.step(), std::logic_error);
}

TEST(Rollout, ASimulationFailureEndsTheRunAsFailedWithItsReason) {
  Rollout r(model(), trot(1.0));
  r.start();
  for (int i = 0; i < 10; ++i) r.step();
  gaits::ControllerOutput broken = r.controller().output();
  broken.tau[4] = std::numeric_limits<double>::quiet_NaN();  // a policy gone wrong
  r.step(broken);
  EXPECT_TRUE(r.finished());
  const RunResult result = r.finish();
  EXPECT_EQ(result.status, RunStatus::failed);
  EXPECT_NE(result.failure.find("non-finite torque command on motor 4"), std::string::npos);
  EXPECT_EQ(result.steps, 11);
  EXPECT_EQ(result.objective, 0.0);
  EXPECT_EQ(result.w_fall, 0.0);
  EXPECT_EQ(to_json(result)["status"], "failed");
}

TEST(Rollout, AnInvalidScenarioIsRefusedBeforeAnyWorldIsBuilt) {
  Scenario s = trot(1.0);
  s.payload_mass = 9.0;
  EXPECT_THROW(Rollout(model(), s), std::invalid_argument);
}

TEST(Rollout, MujocoGivesACompleteRunWithTerrainAndPayload) {
  if (!sim::backend_available(sim::Backend::mujoco)) GTEST_SKIP() << "mujoco is not built in";
  Scenario s = trot(3.0);
  s.backend = sim::Backend::mujoco;
  const RunResult flat = run_scenario(model(), s);
  EXPECT_EQ(flat.status, RunStatus::finished);
  EXPECT_GT(flat.displacement_x, 1.0);
  ASSERT_TRUE(flat.cot && flat.duty_cycle && flat.duty_ratio && flat.stance_time);
  EXPECT_GT(flat.objective, 0.0);
  // Every metric key is there, as for Bullet.
  const nlohmann::json j = to_json(flat);
  const nlohmann::json bullet = to_json(run_scenario(model(), trot(0.5)));
  for (const auto& [k, v] : bullet.items()) EXPECT_TRUE(j.contains(k)) << k;
  // The box field and a payload are simulated, not ignored: the run differs from the flat one.
  s.terrain = TerrainKind::boxes;
  s.payload_mass = 3.0;
  const RunResult rough = run_scenario(model(), s);
  EXPECT_NE(rough.displacement_x, flat.displacement_x);
  EXPECT_GT(rough.roll_std, flat.roll_std);
}

TEST(Rollout, FrictionIsHonouredOnEveryBackend) {
  for (sim::Backend b : {sim::Backend::bullet, sim::Backend::mujoco}) {
    if (!sim::backend_available(b)) continue;
    Scenario s = trot(2.0);
    s.backend = b;
    const double grip = run_scenario(model(), s).displacement_x;
    s.ground_friction = 0.05;
    const double ice = run_scenario(model(), s).displacement_x;
    EXPECT_LT(std::abs(ice), 0.5 * std::abs(grip)) << sim::to_string(b);
  }
}

}  // namespace
}  // namespace gaitsweep::engine
