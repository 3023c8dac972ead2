// The rollout: the one closed loop. run_scenario is a rollout; a policy can step it; a pruner can read it.

#include "engine/rollout.hpp"

#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/cpg_control.hpp"
#include "engine/enum_names.hpp"
#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scenario_json.hpp"
#include "engine/trace.hpp"
#include "engine/world_cache.hpp"
#include "gaits/leg_kinematics.hpp"
#include "model_support.hpp"
#include "rl/policy_control.hpp"
#include "sim/model_error.hpp"

namespace gaitsweep::engine {
namespace {

using testing::model;

Scenario trot(double duration) {
  Scenario s;
  s.params = preset_params("trot");
  s.duration = duration;
  return s;
}

TEST(Rollout, SteppedByHandGivesRunScenariosResultExactly) {
  const Scenario s = trot(2.0);
  Rollout r(model(), s, make_cpg_control(s));
  EXPECT_EQ(r.steps_total(), 2000);
  r.start();
  while (!r.finished()) r.step();
  EXPECT_EQ(to_json(r.metrics()).dump(), to_json(run_scenario(model(), s)).dump());
}

TEST(Rollout, APolicyThatReplaysTheControllerGivesTheSameRun) {
  // The "policy" is a second copy of the scenario's controller, fed what the rollout sensed.
  const Scenario s = trot(1.0);
  Rollout r(model(), s, make_cpg_control(s));
  gaits::CpgController policy = start_cpg(s);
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
  EXPECT_EQ(to_json(r.metrics()).dump(), to_json(run_scenario(model(), s)).dump());
}

TEST(Rollout, MetricsSoFarGrowWithTheRun) {
  Rollout r(model(), trot(3.0), make_cpg_control(trot(3.0)));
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
}

TEST(Rollout, EachControllerOwnsItsTraceColumnsAndMetricTerms) {
  const Scenario s = trot(0.2);
  std::ostringstream cpg_csv, policy_csv;
  TraceWriter cpg_trace(cpg_csv), policy_trace(policy_csv);
  Rollout cpg(model(), s, make_cpg_control(s), &cpg_trace);
  rl::ActionTargets stand;
  for (int leg = 0; leg < 4; ++leg)
    stand.p_desired[leg] = Eigen::Vector3d(0, 0.0838 * gaits::kSideSign[leg], -0.25);
  auto tracker = std::make_unique<rl::PolicyControl>(rl::ActionSpace::cartesian, rl::TrackingGains{});
  tracker->set_targets(stand);
  Rollout policy(model(), s, std::move(tracker), &policy_trace);
  for (Rollout* r : {&cpg, &policy}) {
    r->start();
    while (!r->finished()) r->step();
  }
  const std::string cpg_header = cpg_csv.str().substr(0, cpg_csv.str().find('\n'));
  const std::string policy_header = policy_csv.str().substr(0, policy_csv.str().find('\n'));
  // The CPG's states come right after t, as the seed's Fig. 15 plots them; a policy has none.
  EXPECT_EQ(cpg_header.rfind("t,r_FR,theta_FR,r_dot_FR,theta_dot_FR,r_FL,", 0), 0u) << cpg_header;
  EXPECT_EQ(policy_header.rfind("t,p_des_FR_x,", 0), 0u) << policy_header;
  EXPECT_EQ(cpg_header.substr(cpg_header.find(",p_des_FR_x,")), policy_header.substr(1));
  // Eq. 17: the trot's synchronised pairs weigh o_fb; a policy has no gait, so w_fb = 0.
  EXPECT_EQ(cpg.metrics().w_fb, s.objective.w_fb);
  EXPECT_GT(cpg.metrics().o_fb, 0.0);
  EXPECT_EQ(policy.metrics().w_fb, 0.0);
}

TEST(Rollout, StepOutsideStartIsALogicError) {
  Rollout r(model(), trot(0.01), make_cpg_control(trot(0.01)));
  EXPECT_THROW(r.step(), std::logic_error);
  r.start();
  while (!r.finished()) r.step();
  EXPECT_THROW(r.step(), std::logic_error);
}

TEST(Rollout, ASimulationFailureEndsTheRunAsFailedWithItsReason) {
  Rollout r(model(), trot(1.0), make_cpg_control(trot(1.0)));
  r.start();
  for (int i = 0; i < 10; ++i) r.step();
  gaits::ControllerOutput broken = r.controller().output();
  broken.tau[4] = std::numeric_limits<double>::quiet_NaN();  // a policy gone wrong
  r.step(broken);
  EXPECT_TRUE(r.finished());
  const RunResult result = r.metrics();
  EXPECT_EQ(result.status, RunStatus::failed);
  EXPECT_NE(result.failure.find("non-finite torque command on motor 4"), std::string::npos);
  EXPECT_EQ(result.steps, 11);
  EXPECT_EQ(result.objective, 0.0);
  EXPECT_EQ(result.w_fall, 0.0);
  EXPECT_EQ(to_json(result)["status"], "failed");
}

TEST(Rollout, APushMovesTheTrunkSidewaysOnceAndIsWrittenOnlyWhenGiven) {
  Scenario s = trot(3.0);
  const RunResult calm = run_scenario(model(), s);
  EXPECT_FALSE(to_json(s).contains("push"));  // no push: the scenario (and its run id) as before
  s.push = {6.0, 1.0, 0.05};                  // 6 N s towards +y at t = 1 s
  EXPECT_TRUE(to_json(s).contains("push"));
  Rollout r(model(), s, make_cpg_control(s));
  r.start();
  double v_y_before = 0, v_y_after = 0;
  while (!r.finished()) {
    r.step();
    if (r.steps_done() == 1000) v_y_before = r.state().v_world.y();
    if (r.steps_done() == 1050) v_y_after = r.state().v_world.y();
  }
  const double mass = r.world().robot_mass();
  EXPECT_GT(v_y_after - v_y_before, 0.3 * 6.0 / mass);
  EXPECT_LT(v_y_after - v_y_before, 1.3 * 6.0 / mass);
  // The same world cache runs a calm scenario next exactly as a fresh world does: the push did not stay.
  WorldCache cache(2);
  (void)run_scenario(model(), s, nullptr, &cache);
  EXPECT_EQ(to_json(run_scenario(model(), trot(3.0), nullptr, &cache)), to_json(calm));
}

TEST(Rollout, AnInvalidScenarioIsRefusedBeforeAnyWorldIsBuilt) {
  Scenario s = trot(1.0);
  s.payload_mass = 21.0;
  EXPECT_THROW(Rollout(model(), s, make_cpg_control(s)), std::invalid_argument);
}

TEST(Rollout, MujocoGivesACompleteRunWithTerrainAndPayload) {
  if (!sim::backend_available(sim::Backend::mujoco)) GTEST_SKIP() << "mujoco is not built in";
  Scenario s = trot(3.0);
  s.backend = sim::Backend::mujoco;
  const RunResult flat = run_scenario(model(), s);
  EXPECT_EQ(flat.status, RunStatus::finished);
  EXPECT_GT(flat.displacement_x, 1.0);
  ASSERT_TRUE(flat.cot && flat.period_T && flat.duty_ratio && flat.stance_time);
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
    EXPECT_LT(std::abs(ice), 0.5 * std::abs(grip)) << name_of(b);
  }
}

}  // namespace
}  // namespace gaitsweep::engine
